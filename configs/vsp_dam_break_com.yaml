# The VSP dam break with the centre-of-mass entry criterion (the paper's previous algorithm).
extends: vsp_dam_break.yaml
name: vsp_dam_break_com
method:
  refinement: {type: center_of_mass}
