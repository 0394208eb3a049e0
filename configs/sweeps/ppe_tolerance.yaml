# What the PPE tolerance buys (issue 11): 1e-4, 1e-6, 1e-8 (the default) on the L/40 dam break
# to 1 s, at the old and the new Courant number: the front, the compression (the interior's
# number density against n0: the volume the fluid loses or gains), the pressure's step-to-step
# noise and the PPE's cost.
#
#   NUMBA_NUM_THREADS=1 mpsframe sweep configs/sweeps/ppe_tolerance.yaml -o sweeps/ppe_tolerance --jobs 2
base: ../dam_break.yaml
overrides:
  output.frame_interval: 0.05
axes:
  method.pressure.tol: [1.0e-4, 1.0e-6, 1.0e-8]
  time.cfl: [0.2, 0.5]
metrics:
  - front_rms
  - {type: front_rms, shift: 0.2}
  - density_error
  - pressure_noise
  - ppe_iterations
  - wall_penetrations
  - nearest_pair
  - paired_share
  - volume_drift
  - run_wall_time
