# Ablation: classic MPS kernel re/r - 1 (re = 2.1 l0) instead of the cubic spline.
extends: ../dam_break.yaml
name: dam_break_classic_kernel
method:
  kernel: {type: classic, re_factor: 2.1}
