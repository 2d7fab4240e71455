# Variant: one absorber (configs/systems/fig8_one_absorber.yaml), sensor at the quarter span.
extends: default
parameters: systems/fig8_one_absorber
sensor: {position: 0.25}
