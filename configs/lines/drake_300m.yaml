# ACSR Drake on a 300 m span at 20 % of its rated tensile strength (vivgym/lines/config.py).
conductor: {catalog: drake}        # EI = EI_min = 43.9 N m^2 (wires free to slip)
span: 300.0                        # m
tension: {fraction_rts: 0.20}      # 28 kN
wind: {speed: 3.0, strouhal: 0.2, air_density: 1.204}
