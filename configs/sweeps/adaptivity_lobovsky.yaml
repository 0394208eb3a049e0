# Adaptivity on the speed-accuracy chart (issue 21, point 4), Lobovsky et al. (2014) dam break
# to tau = 7.15: uniform H/20, H/40 (the default), H/60, H/80 and the fine size H/40/sqrt(7)
# (lobovsky_fine.yaml), the static fine band at the downstream wall (lobovsky_vsp.yaml) and the
# flow-driven refinement (lobovsky_flow.yaml); each point's accuracy is its sensors' RMS
# against the experiment, its cost its wall time (one thread per run, runs in turn):
#
#   NUMBA_NUM_THREADS=1 mpsframe sweep configs/sweeps/adaptivity_lobovsky.yaml -o sweeps/adaptivity_lobovsky --jobs 1
#   mpsframe plot-sweep sweeps/adaptivity_lobovsky --error "rms[S1]" --cost run_wall_time
base: ../lobovsky_dam_break.yaml
variants:
  h20: {scene.l0: 0.015}
  h40: {}
  h60: {scene.l0: 0.005}
  h80: {scene.l0: 0.00375}
  fine: {scene.l0: 0.0028347335475692}
  vsp:
    method.refinement.type: whole_particle
    method.surface.threshold: 1.0e-2
    intervals.fine: [0.0229, 0.9286]
    regions:
      - type: static
        shape: {type: rectangle, x: [1.41, 1.61], y: [0.0, 0.6]}
        volume: auto
    diagnostics.probes: &finest
      - {name: S1, wall: right, at: 0.003, read: finest}
      - {name: S2, wall: right, at: 0.015, read: finest}
      - {name: S3, wall: right, at: 0.030, read: finest}
      - {name: S4, wall: right, at: 0.080, read: finest}
  flow:
    method.refinement.type: whole_particle
    method.surface.threshold: 1.0e-2
    intervals.fine: [0.0229, 0.9286]
    regions:
      - type: combine
        mode: all
        of:
          - {type: approach, horizon: 0.05, min_speed: 0.2}
          - {type: static, shape: {type: rectangle, x: [1.21, 1.61], y: [0.0, 0.6]}}
        hold: 4
        volume: auto
    diagnostics.probes: *finest
metrics:
  - run_wall_time
  - mean_particles
  - {type: experiment_pressure, probe: S1, sensor: 1, column: "rms[S1]"}
  - {type: experiment_pressure, probe: S2, sensor: 2, column: "rms[S2]"}
  - {type: experiment_pressure, probe: S3, sensor: 3, column: "rms[S3]"}
  - {type: experiment_pressure, probe: S1, sensor: 1, quantity: peak_error, column: "peak_error[S1]"}
  - {type: experiment_pressure, probe: S2, sensor: 2, quantity: peak_error, column: "peak_error[S2]"}
  - {type: experiment_pressure, probe: S1, sensor: 1, quantity: plateau_error, column: "plateau_error[S1]"}
  - {type: experiment_pressure, probe: S2, sensor: 2, quantity: plateau_error, column: "plateau_error[S2]"}
  - {type: experiment_pressure, probe: S3, sensor: 3, quantity: plateau_error, column: "plateau_error[S3]"}
  - wall_penetrations
  - max_velocity
