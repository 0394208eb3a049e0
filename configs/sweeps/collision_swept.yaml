# Swept against end-of-step collision detection across the Courant number (issue 11): the
# L/40 dam break to 1 s.  The end-of-step test (MPS-Basic's) misses pairs that pass through
# each other within one step, which is what made a larger time step cluster and penetrate;
# one Jacobi pass lets a particle pushed out of one contact close on another, which three
# passes catch.
#
#   NUMBA_NUM_THREADS=1 mpsframe sweep configs/sweeps/collision_swept.yaml -o sweeps/collision_swept --jobs 2
base: ../dam_break.yaml
overrides:
  output.frame_interval: 0.05
  method.pressure.tol: 1.0e-8  # as measured (the default became 1e-6 after this sweep)
axes:
  time.cfl: [0.2, 0.5, 0.7, 1.0]
variants:
  swept: {method.collision.swept: true, method.collision.passes: 1}
  end_of_step: {method.collision.swept: false, method.collision.passes: 1}
  swept_3_passes: {method.collision.swept: true, method.collision.passes: 3}
metrics:
  - front_rms
  - {type: front_rms, shift: 0.2}
  - time_to_divergence
  - wall_penetrations
  - nearest_pair
  - paired_share
  - {type: paired_share, distance: 0.7}
  - pressure_noise
  - density_error
  - ppe_iterations
  - run_wall_time
