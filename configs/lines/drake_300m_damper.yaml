# drake_300m.yaml with one Stockbridge damper 1.2 m from a clamp (vivgym/lines/dampers.py).
# generic_2r_medium: a clamp of 0.8 kg and branches of 1.6 kg at 9 Hz and 1.0 kg at 28 Hz
# (damping ratio 0.1), illustrative numbers of a two-resonance damper sized for a conductor of
# this weight, not a manufacturer's product.
conductor: {catalog: drake}
span: 300.0
tension: {fraction_rts: 0.20}
wind: {speed: 3.0, strouhal: 0.2, air_density: 1.204}
dampers:
  - {catalog: generic_2r_medium, position: 1.2}    # m from the clamp
