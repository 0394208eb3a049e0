# Solver: CG preconditioned by pyamg smoothed aggregation, hierarchy reused 10 steps.
extends: ../dam_break.yaml
name: dam_break_amg
method:
  pressure: {type: amg, tol: 1.0e-8, reuse_steps: 10}
