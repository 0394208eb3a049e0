# A fixed square body (0.04 m) submerged in still water 0.16 m deep: after the water settles it
# must feel the buoyancy rho g V_body = 15.5 N/m upwards (Archimedes).
name: archimedes
scene:
  l0: 0.005
  tank: {width: 0.2, height: 0.2, closed_top: false}
  fluid:
    - {x: [0.0, 0.2], y: [0.0, 0.16]}
fluid: {rho: 988.0, nu: 1.0e-6, g: 9.8}
bodies:
  - type: rigid
    shape: {type: rectangle, x: [0.08, 0.12], y: [0.06, 0.10]}
    motion: {type: fixed}
time: {end: 1.0, cfl: 0.2, dt_max: 1.0e-3}
output: {frame_interval: 0.1}
