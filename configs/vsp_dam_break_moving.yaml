# The VSP dam break with its fine rectangle moving (paper §4.2): the rectangle x in [0.16, 0.32]
# (the static one of vsp_dam_break.yaml) translated by x(t) = -0.04 (1 - cos(pi t / 2.5)), i.e.
# it drifts 0.08 m to the left and back over 5 s, so the front passes through a moving boundary.
extends: vsp_dam_break.yaml
name: vsp_dam_break_moving
regions:
  - type: moving
    shape: {type: rectangle, x: [0.16, 0.40], y: [0.0, 0.24]}
    motion: {type: sinusoidal, amplitude: [-0.0502654825, 0.0], frequency: 0.2}
    volume: auto
