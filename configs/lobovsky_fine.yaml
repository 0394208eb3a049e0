# The Lobovsky et al. (2014) dam break (lobovsky_dam_break.yaml) at uniform resolution at the
# variable-size runs' fine size, l0 = H/40 / sqrt(7) = 2.835 mm (22 400 fluid particles): the
# reference lobovsky_vsp.yaml and lobovsky_flow.yaml are held against (docs/avsp.md).
extends: lobovsky_dam_break.yaml
name: lobovsky_fine
scene: {l0: 0.0028347335475692}
