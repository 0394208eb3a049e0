# Ablation: no collision step (non-penetration left to pressure alone).
extends: ../dam_break.yaml
name: dam_break_no_collision
method:
  collision: {type: none}
