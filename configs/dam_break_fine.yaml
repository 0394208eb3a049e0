# Single resolution at the fine size of the VSP runs, l0 = 0.005/sqrt(7) m = 1.89 mm, to 5 s:
# the reference for the cost and accuracy of VSP-MPS (fluid block filled with whole particles).
extends: dam_break.yaml
name: dam_break_fine
scene: {l0: 0.0018898223650461362}
time: {end: 5.0}
output: {frame_interval: 0.05}
