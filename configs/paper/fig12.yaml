# Paper Fig. 12 — cable FRCs for several absorber dashpot constants c_dp*.
#
# Caption as extracted (intact):
#   "Fig. 12 Frequency response curves for different values of damping in absorber with
#   $\epsilon = 0.01$. The other system parameters are $\xi_1 = 0.1$, $\xi_2 = 0.9$,
#   $\alpha_{11} = \alpha_{12} = .01$, $\alpha_{21} = \alpha_{22} = 0.2$;
#   $k_{11} = k_{12} = \pi^4$, s = 2, $f_L^* = 100$, $\alpha = 0.1$, $\gamma_1 = k_{11}/2$,
#   $\gamma_1 = k_{11}/2$, $C_{L0}^* = 28$, $F^* = 1.2534e^2$, G = 0.3763,
#   $\lambda = 0.9988$, and $\bar{\mu}^* = 0.2$. (Color figure online)"
#
# Readings / choices:
# - The text says Fig. 12 varies "damping of the cable", the caption "damping in absorber". The
#   caption prints the cable damping mu* = 0.2 and omits c_dp*, so the ABSORBER damping c is
#   swept (both absorbers).
# - "\gamma_1 = k_{11}/2, \gamma_1 = k_{11}/2" read as gamma_1 = gamma_2 = k_11/2 = pi^4/2.
# - The c* values were in the lost legend. OUR CHOICE: 10, 30, 100, 300 (30 is the value of the
#   other figures; the text says large damping makes the response linear, hence 300). The base
#   c = 30 is only a reference.
# - sigma_range [-300, 300] is OUR CHOICE.
name: fig12
title: "Fig. 12: effect of the absorber damping c_dp*"
caption: >-
  Fig. 12 Frequency response curves for different values of damping in absorber with
  $\epsilon = 0.01$. The other system parameters are $\xi_1 = 0.1$, $\xi_2 = 0.9$,
  $\alpha_{11} = \alpha_{12} = .01$, $\alpha_{21} = \alpha_{22} = 0.2$;
  $k_{11} = k_{12} = \pi^4$, s = 2, $f_L^* = 100$, $\alpha = 0.1$, $\gamma_1 = k_{11}/2$,
  $\gamma_1 = k_{11}/2$, $C_{L0}^* = 28$, $F^* = 1.2534e^2$, G = 0.3763, $\lambda = 0.9988$,
  and $\bar{\mu}^* = 0.2$. (Color figure online)
notes: >-
  Complete caption; starred, epsilon = 0.01, k = pi^4, gamma = k/2, f_L* = 100, alpha = 0.1.
  Sweeps the absorbers' dashpot c* (the caption's "damping in absorber"; the text's "damping of
  the cable" conflicts with the printed mu* = 0.2) over 10, 30, 100, 300 (our choice; legend
  lost); sigma range [-300, 300] is our choice.
scaling: {epsilon: 0.01, starred: true}
cable: {s: 2, lam: 0.9988, mu: 0.2, f_L: 100, alpha: 0.1}
wake: {G: 0.3763, C_L0: 28, F: "1.2534e2"}
absorbers:
  - {xi: 0.1, alpha1: 0.01, alpha2: 0.2, k: "pi**4", gamma: "pi**4/2", c: 30}   # c swept
  - {xi: 0.9, alpha1: 0.01, alpha2: 0.2, k: "pi**4", gamma: "pi**4/2", c: 30}
lift: {model: wake}
mode: 1
sigma_range: [-300, 300]   # our choice
sweep:
  parameter: absorbers.c
  values: [10, 30, 100, 300]   # our choice (legend lost)
