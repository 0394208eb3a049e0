# The repository's dam break with the Wendland C2 kernel of the mpsframe-wendland plugin.
# Everything else (scene, fluid, solver, surface, time) comes from the base file.
extends: ../../../configs/dam_break.yaml
name: dam_break_wendland
method:
  kernel: {type: wendland_c2}
