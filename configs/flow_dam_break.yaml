# Flow-driven refinement (docs/avsp.md, "Flow-driven regions"): the VSP dam break's scene and
# method, but the fine region is the water that will reach a wall within 0.05 s at its present
# closing speed (approach), in the right half of the tank: the surge arrives at the downstream
# wall already fine, and the water away from it stays coarse.  Members stay 4 cycles after
# they last qualified.  Not yet measured against the fine run (issue 21).
extends: vsp_dam_break.yaml
name: flow_dam_break
regions:
  - type: combine
    mode: all
    of:
      - {type: approach, horizon: 0.05, min_speed: 0.2}
      - {type: static, shape: {type: rectangle, x: [0.16, 0.32], y: [0.0, 0.24]}}
    hold: 4
    volume: auto
