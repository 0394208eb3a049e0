# The VSP dam break with its fine rectangle moving (paper §4.2): the rectangle x in [0.16, 0.40]
# (wider than the tank, so only its left edge matters: the static region of vsp_dam_break.yaml)
# translated by x(t) = -0.04 (1 - cos(pi t / 2.5)), i.e. its edge drifts from 2L to L (the
# column's face) over 2.5 s and back by 5 s, following the water back during the sloshing.  The
# surge front crosses 2L at t ~ 0.1 s, when the edge has moved 0.3 mm, so the front itself sees
# a nearly static boundary (measured: fronts 0.02 % of L apart; docs/avsp.md also runs a fast
# variant, --set 'regions.0.motion.amplitude=[-1.0, 0.0]' --set regions.0.motion.frequency=1.0).
extends: vsp_dam_break.yaml
name: vsp_dam_break_moving
regions:
  - type: moving
    shape: {type: rectangle, x: [0.16, 0.40], y: [0.0, 0.24]}
    motion: {type: sinusoidal, amplitude: [-0.0502654825, 0.0], frequency: 0.2}
    volume: auto
