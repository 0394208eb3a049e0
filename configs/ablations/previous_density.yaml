# Ablation: PND source term with n^n (eq. 13 as printed) instead of n* at the predicted positions.
extends: ../dam_break.yaml
name: dam_break_previous_density
method:
  ppe: {source_density: previous}
