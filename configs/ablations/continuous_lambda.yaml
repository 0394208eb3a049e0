# Ablation: the paper's continuous lambda_1, lambda_2 and n0 = 1 instead of the lattice rule.
extends: ../dam_break.yaml
name: dam_break_continuous_lambda
method:
  normalisation: continuous
