# Adaptivity on the speed-accuracy chart (issue 21, point 4), the moving-obstacle dam break to
# 2 s: uniform 5 mm (coarse), 4 mm, 2.5 mm and the fine size 5/sqrt(7) mm, the static fine
# rectangle (vsp_obstacle.yaml's), geometric AVSP (avsp_obstacle.yaml) and flow-driven AVSP
# (avsp_obstacle_flow.yaml); accuracy against the uniform fine run made beforehand, cost the
# wall time (one thread per run, runs in turn):
#
#   NUMBA_NUM_THREADS=1 mpsframe run configs/mps_obstacle.yaml -o runs/reference_mps_obstacle.h5
#   NUMBA_NUM_THREADS=1 mpsframe sweep configs/sweeps/adaptivity_obstacle.yaml -o sweeps/adaptivity_obstacle --jobs 1
#   mpsframe plot-sweep sweeps/adaptivity_obstacle --error "near_body_depth[all]" --cost run_wall_time
base: ../avsp_obstacle.yaml
variants:
  coarse: &uniform
    method.refinement.type: none
    method.surface.threshold: 1.0e-3
    regions: []
  l4mm: {<<: *uniform, scene.l0: 0.004}
  l2_5mm: {<<: *uniform, scene.l0: 0.0025}
  fine: {<<: *uniform, scene.l0: 0.0018898223650461362}
  vsp:
    regions:
      - type: static
        shape: {type: rectangle, x: [0.06, 0.32], y: [0.0, 0.11]}
        volume: auto
  avsp: {}
  avsp_flow:
    regions:
      - type: combine
        mode: any
        of:
          - {type: adaptive, body: 0, distance: 0.02}
          - {type: approach, horizon: 0.1, min_speed: 0.2, solids: bodies}
        hold: 4
        buffer: 0.005
        volume: auto
metrics:
  - run_wall_time
  - mean_particles
  - max_velocity
  - {type: phase_impulse, window: first_impact, reference: runs/reference_mps_obstacle.h5,
     column: "phase_impulse[first_impact]"}
  - {type: phase_impulse, window: return, reference: runs/reference_mps_obstacle.h5,
     column: "phase_impulse[return]"}
  - {type: near_body_depth, window: first_impact, reference: runs/reference_mps_obstacle.h5,
     column: "near_body_depth[first_impact]"}
  - {type: near_body_depth, reference: runs/reference_mps_obstacle.h5,
     column: "near_body_depth[all]"}
