# Dam break (Martin & Moyce 1952, n^2 = 2): a water column L x 2L at the left wall of a closed
# tank 4L x 3L, L = 0.08 m, l0 = L/40 (3200 fluid particles).  Paper §3.2.
name: dam_break
scene:
  l0: 0.002
  tank: {width: 0.32, height: 0.24, closed_top: true}
  fluid:
    - {x: [0.0, 0.08], y: [0.0, 0.16]}
fluid: {rho: 988.0, nu: 1.0e-6, g: 9.8}
method:
  kernel: {type: cubic_spline, h_factor: 2.1}
  gradient: {type: momentum_conserving}
  laplacian: {type: koshizuka}
  pressure: {type: cg, tol: 1.0e-6}  # 1e-8 buys nothing measurable: sweeps/ppe_tolerance.yaml
  surface: {type: nsd, threshold: 1.0e-3}
  collision: {type: pairwise, fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, swept: true, passes: 3}
  ppe: {gamma: 0.008, negative_pressure: clamp}
time: {end: 1.0, cfl: 0.5, dt_max: 1.0e-3}  # cfl: configs/sweeps/collision_swept.yaml
output: {frame_interval: 0.02}
diagnostics: {dam_break: true}
