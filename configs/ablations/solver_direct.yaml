# Solver: scipy sparse direct (SuperLU), the exact reference.
extends: ../dam_break.yaml
name: dam_break_direct
method:
  pressure: {type: direct}
