# Wall pressure against experiment (issue 14, point 2): the Lobovsky et al. (2014) dam break
# (H = 300 mm, configs/lobovsky_dam_break.yaml, l0 = H/40) to tau = t sqrt(g/H) = 7.15, its
# probes S1-S3 against the sensors' medians (RMS over tau 2-7 in rho g H, the impact's peak,
# the arrival and the plateau, no time shift) and the noise (RMS of the probe minus its 25 ms
# moving average after the arrival; noise_late: from tau 3.5), for the default and one
# change at a time: the resolution, the time step, the PND source's weight and density, the
# conceptual particles' pressure, the collision, particle shifting and an artificial sound
# speed in the PPE.  Results and discussion: docs/validation.md, "Wall pressure against
# experiment".
#
#   NUMBA_NUM_THREADS=1 mpsframe sweep configs/sweeps/lobovsky_pressure.yaml -o sweeps/lobovsky_pressure --jobs 2
#   python docs/scripts/lobovsky_pressure.py sweeps/lobovsky_pressure/runs/*.h5
base: ../lobovsky_dam_break.yaml
variants:
  default: {}
  l0_H20: {scene.l0: 0.015}
  l0_H60: {scene.l0: 0.005}
  cfl_0.2: {time.cfl: 0.2}
  cfl_1.0: {time.cfl: 1.0}
  dt_max_2ms: {time.dt_max: 2.0e-3}
  gamma_0: {method.ppe.gamma: 0.0}
  gamma_0.05: {method.ppe.gamma: 0.05}
  source_previous: {method.ppe.source_density: previous}
  nsd_extrapolated: {method.surface.conceptual_pressure: extrapolated}
  end_of_step_collision: {method.collision.swept: false, method.collision.passes: 1}
  shifting_inverse_square: {method.shifting: {type: inverse_square, coefficient: 0.01}}
  shifting_fickian: {method.shifting: {type: fickian, coefficient: 2.0}}
  sound_speed_20: {method.ppe.sound_speed: 20.0}  # 11.7 sqrt(gH)
  sound_speed_10: {method.ppe.sound_speed: 10.0}  # 5.8 sqrt(gH): below the still tank's limit
metrics:
  - {type: experiment_pressure, probe: S1, sensor: 1, column: "rms[S1]"}
  - {type: experiment_pressure, probe: S2, sensor: 2, column: "rms[S2]"}
  - {type: experiment_pressure, probe: S3, sensor: 3, column: "rms[S3]"}
  - {type: experiment_pressure, probe: S1, sensor: 1, quantity: noise, column: "noise[S1]"}
  - {type: experiment_pressure, probe: S2, sensor: 2, quantity: noise, column: "noise[S2]"}
  - {type: experiment_pressure, probe: S1, sensor: 1, quantity: noise_late, column: "noise_late[S1]"}
  - {type: experiment_pressure, probe: S2, sensor: 2, quantity: noise_late, column: "noise_late[S2]"}
  - {type: experiment_pressure, probe: S1, sensor: 1, quantity: peak_error, column: "peak_error[S1]"}
  - {type: experiment_pressure, probe: S2, sensor: 2, quantity: peak_error, column: "peak_error[S2]"}
  - {type: experiment_pressure, probe: S1, sensor: 1, quantity: arrival_error, column: "arrival_error[S1]"}
  - {type: experiment_pressure, probe: S1, sensor: 1, quantity: plateau_error, column: "plateau_error[S1]"}
  - {type: experiment_pressure, probe: S1, sensor: 1, quantity: in_band, column: "in_band[S1]"}
  - nearest_pair
  - wall_penetrations
  - run_wall_time
