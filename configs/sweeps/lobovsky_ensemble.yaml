# An ensemble of the Lobovsky et al. (2014) dam break (configs/lobovsky_dam_break.yaml, H/40),
# compared as the experiment is: its curves are medians over about 100 repetitions.  The eight
# realizations differ only in g, raised by k x 1e-13 relative (k = 0-7): below anything
# physical, but the flow after the impact is chaotic and carries the difference up to the
# probes' scale within tenths of a second, as an experiment's repetitions differ in what no
# one controls.  docs/scripts/lobovsky_pressure.py --ensemble takes the median over the runs
# point by point and compares it (and each run) with the sensors.  Results: docs/validation.md,
# "Wall pressure against experiment", "A median over realizations".
#
#   NUMBA_NUM_THREADS=1 mpsframe sweep configs/sweeps/lobovsky_ensemble.yaml -o sweeps/lobovsky_ensemble --jobs 2
#   python docs/scripts/lobovsky_pressure.py sweeps/lobovsky_ensemble/runs/*.h5 --ensemble -o ensemble.png
base: ../lobovsky_dam_break.yaml
variants:
  g0: {fluid.g: 9.81}
  g1: {fluid.g: 9.810000000001}
  g2: {fluid.g: 9.810000000002}
  g3: {fluid.g: 9.810000000003}
  g4: {fluid.g: 9.810000000004}
  g5: {fluid.g: 9.810000000005}
  g6: {fluid.g: 9.810000000006}
  g7: {fluid.g: 9.810000000007}
metrics:
  - {type: experiment_pressure, probe: S1, sensor: 1, column: "rms[S1]"}
  - {type: experiment_pressure, probe: S2, sensor: 2, column: "rms[S2]"}
  - {type: experiment_pressure, probe: S3, sensor: 3, column: "rms[S3]"}
  - {type: experiment_pressure, probe: S1, sensor: 1, quantity: noise_late, column: "noise_late[S1]"}
  - {type: experiment_pressure, probe: S2, sensor: 2, quantity: noise_late, column: "noise_late[S2]"}
  - {type: experiment_pressure, probe: S3, sensor: 3, quantity: noise_late, column: "noise_late[S3]"}
  - nearest_pair
