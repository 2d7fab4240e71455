# Paper Fig. 7 — cable frequency response: wake oscillator vs sinusoidal lift.
#
# Caption as extracted (split: the head stops at "\alpha_{11} =", the tail is printed after the
# first paragraph on Fig. 10):
#   head: "Fig. 7 (i) Comparison of the frequency response of the cable with wake oscillator and
#   sinusoidal force corresponding average value of q_y , and (ii) frequency response curves for
#   sinusoidal force with maximum and minimum value of q_y for $\epsilon = 0.01$. The other
#   system parameters are $\xi_1 = 0.1$, $\xi_2 = 0.9$, $\alpha_{11} =$"
#   tail: "$\alpha_{12} = .01, \alpha_{21} = \alpha_{22} = 0.2, k_{11} = k_{12} = \pi^4/2.5,
#   s = 2, f_L^* = 1000, \alpha = 0, c_{d1}^* = c_{d2}^* = 30, \gamma_1 = k_{11}/2,
#   \gamma_1 = k_{11}/2, C_{L0}^* = 28, F^* = 1.2534e^2, G = 0.3763, \lambda = 0.9988, and
#   \bar{\mu}^* = 0.2.$ (Color figure online)"
#
# Readings / choices:
# - The tail belongs to Fig. 7 (it starts with "\alpha_{12}", completing the head's
#   "\alpha_{11} ="). The reassembled set equals Fig. 6's, which fits the text: Fig. 7 uses the
#   wake amplitudes of Fig. 6 to scale the sinusoidal force; alpha = 0 as the text says.
# - "\gamma_1 = k_{11}/2, \gamma_1 = k_{11}/2" read as gamma_1 = gamma_2 = k_11/2.
# - The sinusoidal amplitudes q0 ("average", "maximum", "minimum" of q_y over the frequency
#   range) are NOT printed: they are computed from the Fig. 6 wake FRC. The q0 values below are
#   STAND-INS (our choice), to be replaced once Fig. 6 is computed:
#     mean: the uncoupled Van der Pol amplitude C_L0* sqrt(b1/b12) = 28 sqrt(2/3) = 22.86 for a
#           sine mode (b1 = 1, b12 = 3/2; physics.md Sec. 5) -- q_y tends to it far from
#           lock-in; max/min: 1.5x and 0.5x that value (pure placeholders).
#   q0 is starred like C_L0 (physical q0 = eps q0*) and tied to the normalisation b1 = int Y^2 = 1
#   of the mode shape (q scales as 1/|Y|).
# - sigma_range [-300, 300] is OUR CHOICE.
name: fig7
title: "Fig. 7: cable FRC with wake-oscillator vs sinusoidal lift (mean, max, min of q_y)"
caption: >-
  Fig. 7 (i) Comparison of the frequency response of the cable with wake oscillator and
  sinusoidal force corresponding average value of q_y , and (ii) frequency response curves for
  sinusoidal force with maximum and minimum value of q_y for $\epsilon = 0.01$. The other system
  parameters are $\xi_1 = 0.1$, $\xi_2 = 0.9$, $\alpha_{11} =$ [caption split in the extraction]
  $\alpha_{12} = .01, \alpha_{21} = \alpha_{22} = 0.2, k_{11} = k_{12} = \pi^4/2.5, s = 2,
  f_L^* = 1000, \alpha = 0, c_{d1}^* = c_{d2}^* = 30, \gamma_1 = k_{11}/2, \gamma_1 = k_{11}/2,
  C_{L0}^* = 28, F^* = 1.2534e^2, G = 0.3763, \lambda = 0.9988, and \bar{\mu}^* = 0.2.$
  (Color figure online)
notes: >-
  Caption split in two; reassembled, the set equals Fig. 6's (starred, epsilon = 0.01, alpha = 0,
  gamma = k/2). Panel (i) compares the wake-oscillator FRC with a sinusoidal lift of amplitude the
  mean q_y; panel (ii) with sinusoidal lifts of amplitude the max and min q_y. Those amplitudes
  come from the Fig. 6 wake FRC and are not printed: the q0 values here are stand-ins (mean = the
  uncoupled wake amplitude 28 sqrt(2/3), max/min = 1.5x/0.5x it) to be replaced by computed ones.
  sigma range [-300, 300] is our choice.
scaling: {epsilon: 0.01, starred: true}
cable: {s: 2, lam: 0.9988, mu: 0.2, f_L: 1000, alpha: 0}
wake: {G: 0.3763, C_L0: 28, F: "1.2534e2"}
absorbers:
  - {xi: 0.1, alpha1: 0.01, alpha2: 0.2, k: "pi**4/2.5", gamma: "(pi**4/2.5)/2", c: 30}
  - {xi: 0.9, alpha1: 0.01, alpha2: 0.2, k: "pi**4/2.5", gamma: "(pi**4/2.5)/2", c: 30}
lift: {model: wake}
mode: 1
sigma_range: [-300, 300]   # our choice
panels:
  - label: "(i), (ii) wake oscillator"
    set: {lift.model: wake}
  - label: "(i) sinusoidal, q0 = mean q_y (stand-in)"
    set: {lift.model: sinusoidal, lift.q0: "28*(2/3)**0.5"}
  - label: "(ii) sinusoidal, q0 = max q_y (stand-in)"
    set: {lift.model: sinusoidal, lift.q0: "1.5*28*(2/3)**0.5"}
  - label: "(ii) sinusoidal, q0 = min q_y (stand-in)"
    set: {lift.model: sinusoidal, lift.q0: "0.5*28*(2/3)**0.5"}
