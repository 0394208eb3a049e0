# Solver: scipy BiCGSTAB + Jacobi.
extends: ../dam_break.yaml
name: dam_break_bicgstab
method:
  pressure: {type: bicgstab, tol: 1.0e-8}
