# Resolution study: the dam break at l0 = L/20 (800 fluid particles).
extends: dam_break.yaml
name: dam_break_l20
scene: {l0: 0.004}
