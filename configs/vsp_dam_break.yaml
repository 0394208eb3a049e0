# VSP-MPS dam break (paper §3, §4.1): coarse l0 = 5 mm (512 fluid particles), a static fine
# region over the right half of the tank (x >= 2L), whole-particle entry, to 5 s.  Coarse
# particles that enter split into 7 (l = 1.89 mm); fine particles that leave coalesce back to
# whole coarse particles.  Size-aware as avsp_obstacle.yaml (smoothing per particle, target
# volume coalescing, fine V_max 6.5/7); the paper's method: vsp_dam_break_paper.yaml.
extends: dam_break.yaml
name: vsp_dam_break
scene: {l0: 0.005}
method:
  refinement: {type: whole_particle}
  # the collision these runs were measured with (docs/avsp.md, docs/vsp.md); the swept,
  # three-pass default is measured on the single-resolution dam break only
  collision: {type: pairwise, swept: false, passes: 1}
  surface: {type: nsd, threshold: 1.0e-2}
intervals: {coarse: auto, fine: [0.0229, 0.9286], eq23: printed}
regions:
  - type: static
    shape: {type: rectangle, x: [0.16, 0.32], y: [0.0, 0.24]}
    volume: auto
time: {end: 5.0, cfl: 0.2}  # as measured (dam_break.yaml's single resolution takes 0.5)
output: {frame_interval: 0.05}
