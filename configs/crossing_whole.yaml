# Paper §4.1 crossing test: one coarse particle (l0 = 5 mm) whose centre starts on the
# coarse/fine boundary x = 0.1 m, moving right at 0.1 m/s, no gravity, no walls, full solver.
# Whole-particle entry: it splits once its whole disc is inside and ends as 7 equal particles.
name: crossing_whole
scene:
  l0: 0.005
  fluid:
    - {x: [0.0975, 0.1025], y: [0.0, 0.005], velocity: [0.1, 0.0]}
  domain: [[0.0, 0.3], [-0.1, 0.1]]
  initial_pressure: zero
fluid: {rho: 988.0, nu: 1.0e-6, g: 0.0}
method:
  refinement: {type: whole_particle}
  # the collision these runs were measured with (docs/avsp.md, docs/vsp.md); the swept,
  # three-pass default is measured on the single-resolution dam break only
  collision: {type: pairwise, swept: false, passes: 1}
  smoothing: {type: fixed}      # the paper's method (the test reproduces its §4.1)
  coalescing: {type: nearest}
intervals: auto
regions:
  - type: static
    shape: {type: rectangle, x: [0.1, 0.3], y: [-0.1, 0.1]}
    volume: auto
time: {end: 0.6, cfl: 0.2, dt_max: 1.0e-3}
output: {frame_interval: 0.02}
