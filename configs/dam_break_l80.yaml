# Resolution study: the dam break at l0 = L/80 (12800 fluid particles).
extends: dam_break.yaml
name: dam_break_l80
scene: {l0: 0.001}
