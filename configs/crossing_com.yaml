# Paper §4.1 crossing test with the centre-of-mass entry criterion (VSP-MPS): the particle
# splits as soon as its centre is inside; daughters left behind coalesce in the coarse region.
extends: crossing_whole.yaml
name: crossing_com
method:
  refinement: {type: center_of_mass}
