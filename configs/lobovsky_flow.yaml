# The Lobovsky et al. (2014) dam break with flow-driven refinement (docs/avsp.md, "Flow-driven
# regions"): fine particles where the water will reach a wall within 0.05 s at its closing
# speed (approach), within 0.4 m of the downstream wall, so the surge arrives at the sensors
# already fine and the water that has settled coarsens again.  Otherwise as lobovsky_vsp.yaml.
extends: lobovsky_vsp.yaml
name: lobovsky_flow
regions:
  - type: combine
    mode: all
    of:
      - {type: approach, horizon: 0.05, min_speed: 0.2}
      - {type: static, shape: {type: rectangle, x: [1.21, 1.61], y: [0.0, 0.6]}}
    hold: 4
    volume: auto
