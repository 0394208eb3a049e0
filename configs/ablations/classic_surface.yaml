# Ablation: classic surface detection (n < beta n0 -> P = 0) instead of NSD.
extends: ../dam_break.yaml
name: dam_break_classic_surface
method:
  surface: {type: classic, beta: 0.8}
