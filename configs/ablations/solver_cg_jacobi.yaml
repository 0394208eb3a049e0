# Solver: Jacobi-preconditioned CG without deflation.
extends: ../dam_break.yaml
name: dam_break_cg_jacobi
method:
  pressure: {type: cg, deflation: false}
