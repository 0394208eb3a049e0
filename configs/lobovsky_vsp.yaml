# The Lobovsky et al. (2014) dam break (lobovsky_dam_break.yaml, coarse l0 = H/40) with fine
# particles (l0^2 / 7) only in a static band 0.2 m wide at the downstream wall, where the
# sensors are: the surge splits into daughters as it enters the band and coalesces back when it
# runs out of it.  The wall probes read the wall layer (read: wall): on this run it is closer to
# the experiment than reading the fine fluid at the face (read: finest; docs/avsp.md).  Method
# as vsp_dam_break.yaml (size-aware, whole-particle entry).
extends: lobovsky_dam_break.yaml
name: lobovsky_vsp
method:
  refinement: {type: whole_particle}
  surface: {type: nsd, threshold: 1.0e-2}
intervals: {coarse: auto, fine: [0.0229, 0.9286], eq23: printed}
regions:
  - type: static
    shape: {type: rectangle, x: [1.41, 1.61], y: [0.0, 0.6]}
    volume: auto
diagnostics:
  probes:
    - {name: S1, wall: right, at: 0.003, read: wall}
    - {name: S2, wall: right, at: 0.015, read: wall}
    - {name: S3, wall: right, at: 0.030, read: wall}
    - {name: S4, wall: right, at: 0.080, read: wall}
