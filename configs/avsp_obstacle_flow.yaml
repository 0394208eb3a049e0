# The AVSP obstacle (avsp_obstacle.yaml) with a flow-driven fine region (docs/avsp.md,
# "Flow-driven regions"): fine within 0.02 m of the body as there, and also wherever the water
# will reach the body within 0.1 s at its closing speed (approach, bodies only), so the surge
# meets the body already fine instead of being split at the last 0.02 m.
extends: avsp_obstacle.yaml
name: avsp_obstacle_flow
regions:
  - type: combine
    mode: any
    of:
      - {type: adaptive, body: 0, distance: 0.02}
      - {type: approach, horizon: 0.1, min_speed: 0.2, solids: bodies}
    hold: 4
    buffer: 0.005
    volume: auto
