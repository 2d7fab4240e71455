# Paper Fig. 10 — cable FRCs for several suspended masses alpha_2p, (i) damped, (ii) undamped.
#
# Caption as extracted (GARBLED and split: the head ends in a repeated fragment; its tail is
# printed after Fig. 11's caption):
#   head: "Fig. 10 Frequency response curves for different values of suspended mass with
#   $\epsilon = 0.01$ (i) with $c_{dp}^* \neq 0$, and (ii) with $c_{dp}^* = 0$. The other system
#   parameters are $\xi_1 = 0.1$, $\xi_2 = 0.9$, $\alpha_{11} = \alpha_{12} = .01$,
#   $k_{11} = k_{12} = \pi^4$, s = 2, $f_L^* = 100$, $\alpha = 0.1$, $c_{d1}^* = 100$,
#   $\alpha = 0.01$, $c_{d1}^* = 100$, $\alpha = 0.$"
#   tail: "$c_{d2}^* = 30, \, \gamma_1 = k_{11}/2, \, \gamma_1 = k_{11}/2, \, C_{L0}^* = 28,
#   \, F^* = 1.2534e^3, \, G = 0.3763, \, \lambda = 0.9988, \, \text{and} \, \bar{\mu}^* = 0.2.$
#   (Color figure online)"
#
# Readings / choices (ours):
# - The tail is Fig. 10's: it starts with "c_{d2}^*", completing the head's "c_{d1}^* =", and it
#   lacks alpha_2p (the swept quantity); Fig. 11's own caption is complete.
# - alpha (stall): the head repeats "alpha = 0.1 / 0.01 / 0." in a loop (the same extraction
#   fault as Fig. 5's). We take the first, 0.1, which is also the value of Figs. 11-17, which
#   share k = pi^4, f_L* = 100 and gamma = k/2 with this set.
# - c*: the looping fragment prints "c_{d1}^* = 100" twice, the clean tail "c_{d2}^* = 30". We
#   read c_d1* = c_d2* = 30 (the tail, and Figs. 6-9 and 11-17 all print c* = 30; the "100" is
#   most likely the f_L* = 100 just before, re-emitted by the loop). Panel (ii) sets c* = 0.
# - F*: the tail prints 1.2534e^3; every other starred caption except Fig. 17 prints 1.2534e^2.
#   We use F* = 1.2534e2 = 125.34: the e^3 sits in the corrupted part of the extraction, and
#   Figs. 11-16 (same k, f_L*, alpha, c*, gamma family) all print e^2. To use the printed value
#   instead, set wake.F to "1.2534e3".
# - "\gamma_1 = k_{11}/2, \gamma_1 = k_{11}/2" read as gamma_1 = gamma_2 = k_11/2 = pi^4/2.
# - The alpha_2p values were in the lost legend. OUR CHOICE: 0.05, 0.1, 0.2, 0.4 (covering the
#   0.1 of Fig. 11 and the 0.2 of the other figures). The base alpha2 = 0.2 is only a reference.
# - sigma_range [-300, 300] is OUR CHOICE.
name: fig10
title: "Fig. 10: effect of the suspended mass alpha_2p, (i) with and (ii) without absorber damping"
caption: >-
  Fig. 10 Frequency response curves for different values of suspended mass with
  $\epsilon = 0.01$ (i) with $c_{dp}^* \neq 0$, and (ii) with $c_{dp}^* = 0$. The other system
  parameters are $\xi_1 = 0.1$, $\xi_2 = 0.9$, $\alpha_{11} = \alpha_{12} = .01$,
  $k_{11} = k_{12} = \pi^4$, s = 2, $f_L^* = 100$, $\alpha = 0.1$, $c_{d1}^* = 100$,
  $\alpha = 0.01$, $c_{d1}^* = 100$, $\alpha = 0.$ [caption garbled and split in the extraction]
  $c_{d2}^* = 30, \, \gamma_1 = k_{11}/2, \, \gamma_1 = k_{11}/2, \, C_{L0}^* = 28, \,
  F^* = 1.2534e^3, \, G = 0.3763, \, \lambda = 0.9988, \, \text{and} \, \bar{\mu}^* = 0.2.$
  (Color figure online)
notes: >-
  Garbled, split caption. Our reading: starred, epsilon = 0.01, k = pi^4, f_L* = 100, alpha = 0.1
  (first of the looping values), c* = 30 in panel (i) (the clean tail; the fragment's "100" taken
  as a loop artefact) and c* = 0 in panel (ii), gamma = k/2, F* = 125.34 (the tail's 1.2534e^3 is
  taken as an extraction slip; all sibling figures print e^2). The swept suspended masses
  0.05, 0.1, 0.2, 0.4 and the sigma range [-300, 300] are our choice.
scaling: {epsilon: 0.01, starred: true}
cable: {s: 2, lam: 0.9988, mu: 0.2, f_L: 100, alpha: 0.1}   # alpha: first of the looping values
wake: {G: 0.3763, C_L0: 28, F: "1.2534e2"}   # printed 1.2534e^3: read as e^2 (see header)
absorbers:
  - {xi: 0.1, alpha1: 0.01, alpha2: 0.2, k: "pi**4", gamma: "pi**4/2", c: 30}   # alpha2 swept
  - {xi: 0.9, alpha1: 0.01, alpha2: 0.2, k: "pi**4", gamma: "pi**4/2", c: 30}
lift: {model: wake}
mode: 1
sigma_range: [-300, 300]   # our choice
sweep:
  parameter: absorbers.alpha2
  values: [0.05, 0.1, 0.2, 0.4]   # our choice (legend lost)
panels:
  - label: "(i) c* = 30"
  - label: "(ii) c* = 0"
    set: {absorbers.c: 0}
