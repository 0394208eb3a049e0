# Ablation: classic MPS gradient (P_j - P_min) instead of eq. 9.
extends: ../dam_break.yaml
name: dam_break_classic_gradient
method:
  gradient: {type: classic}
