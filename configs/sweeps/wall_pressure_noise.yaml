# Wall-pressure noise on the L/40 dam break (issue 14, a first measurement), to 0.6 s: three
# transducers on the right wall (3, 16 and 32 mm above the floor) and the step-to-step noise
# of the lower two after the impact (t >= 0.2 s; the front reaches the wall at ~0.19 s), in
# rho g H, for the default and one change of the pressure solve (an artificial sound speed
# among them), the time step or the kernel at a time.  The front against Martin & Moyce, the
# closest pair, the PPE's iterations and the cost say what a quieter setting gives up.
# 13 points (results and discussion:
# docs/validation.md, "Wall pressure on the dam break").  The classic kernel (re/r - 1) is not
# normalised, so it needs one smoothing length for all (smoothing fixed; per_particle, the
# default, refuses it when the sweep is read): on this single-size scene that is the same h.
#
#   NUMBA_NUM_THREADS=1 mpsframe sweep configs/sweeps/wall_pressure_noise.yaml -o sweeps/wall_pressure_noise --jobs 2
#   python docs/scripts/wall_pressure_noise.py sweeps/wall_pressure_noise
base: ../dam_break.yaml
overrides:
  time.end: 0.6
  diagnostics.probes:
    - {name: P1, wall: right, at: 0.003}
    - {name: P2, wall: right, at: 0.016}
    - {name: P3, wall: right, at: 0.032}
variants:
  default: {}
  gamma_0: {method.ppe.gamma: 0.0}
  gamma_0.05: {method.ppe.gamma: 0.05}
  gamma_0.2: {method.ppe.gamma: 0.2}
  source_previous: {method.ppe.source_density: previous}
  cfl_0.1: {time.cfl: 0.1}
  cfl_0.2: {time.cfl: 0.2}
  cfl_1.0: {time.cfl: 1.0}
  tol_1e-10: {method.pressure.tol: 1.0e-10}
  keep_negative: {method.ppe.negative_pressure: keep}
  classic_kernel: {method.kernel.type: classic, method.smoothing.type: fixed}
  sound_speed_12.5: {method.ppe.sound_speed: 12.5}  # 10 sqrt(gH)
  sound_speed_5: {method.ppe.sound_speed: 5.0}  # 4 sqrt(gH): below the still tank's limit
metrics:
  - {type: pressure_noise, probe: P1, start: 0.2, column: "pressure_noise[P1]"}
  - {type: pressure_noise, probe: P2, start: 0.2, column: "pressure_noise[P2]"}
  - front_rms
  - run_wall_time
  - nearest_pair
  - ppe_iterations
  - wall_penetrations
