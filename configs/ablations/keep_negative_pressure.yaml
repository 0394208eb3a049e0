# Ablation: keep negative pressure (no clamp after the solve).
extends: ../dam_break.yaml
name: dam_break_keep_negative_pressure
method:
  ppe: {negative_pressure: keep}
