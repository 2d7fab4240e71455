# drake_300m.yaml with one Stockbridge damper 1.2 m from a clamp (vivgym/lines/dampers.py).
# The damper's numbers illustrate a two-resonance damper sized for a conductor of this weight;
# they are not a manufacturer's product.
conductor: {catalog: drake}
span: 300.0
tension: {fraction_rts: 0.20}
wind: {speed: 3.0, strouhal: 0.2, air_density: 1.204}
dampers:
  - position: 1.2                  # m from the clamp
    clamp_mass: 0.8                # kg
    branches:
      - {mass: 1.6, frequency: 9.0, damping_ratio: 0.1}
      - {mass: 1.0, frequency: 28.0, damping_ratio: 0.1}
