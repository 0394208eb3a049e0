# Ablation: classic MPS kernel re/r - 1 (re = 2.1 l0) instead of the cubic spline.
extends: ../dam_break.yaml
name: dam_break_classic_kernel
method:
  kernel: {type: classic, re_factor: 2.1}
  # the classic kernel is not normalised, so n0 depends on h: one h for all (single
  # resolution: the same as h of each particle's own size)
  smoothing: {type: fixed}
