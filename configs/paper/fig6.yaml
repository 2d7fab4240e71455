# Paper Fig. 6 — frequency response of the wake variable q_y.
#
# Caption as extracted (intact):
#   "Fig. 6 Frequency response of the wake variable for $\epsilon = 0.01$. The other system
#   parameters are $\xi_1 = 0.1$, $\xi_2 = 0.9$, $\alpha_{11} = \alpha_{12} = .01$,
#   $\alpha_{21} = \alpha_{22} = 0.2$; $k_{11} = k_{12} = \pi^4/2.5$, s = 2, $f_L^* = 1000$,
#   $\alpha = 0$, $c_{d1}^* = c_{d2}^* = 30$, $\gamma_1 = k_{11}/2$, $\gamma_1 = k_{11}/2$,
#   $C_{L0}^* = 28$, $F^* = 1.2534e^2$, G = 0.3763, $\lambda = 0.9988$, and
#   $\bar{\mu}^* = 0.2$. (Color figure online)"
#
# Readings / choices:
# - Starred values (physics.md Sec. 4), eps = 0.01. F* = 1.2534e^2 means 1.2534 x 10^2.
# - "\gamma_1 = k_{11}/2, \gamma_1 = k_{11}/2" is the usual typo for gamma_1 = gamma_2 = k_11/2.
# - alpha = 0 (no stall), as the text explains for the wake-vs-sinusoid comparison (Fig. 7).
# - sigma_range [-300, 300] is OUR CHOICE (the plotted range is lost with the figure); it must
#   contain both "critical values" of sigma the text describes near sigma = 0.
name: fig6
title: "Fig. 6: frequency response of the wake variable"
caption: >-
  Fig. 6 Frequency response of the wake variable for $\epsilon = 0.01$. The other system
  parameters are $\xi_1 = 0.1$, $\xi_2 = 0.9$, $\alpha_{11} = \alpha_{12} = .01$,
  $\alpha_{21} = \alpha_{22} = 0.2$; $k_{11} = k_{12} = \pi^4/2.5$, s = 2, $f_L^* = 1000$,
  $\alpha = 0$, $c_{d1}^* = c_{d2}^* = 30$, $\gamma_1 = k_{11}/2$, $\gamma_1 = k_{11}/2$,
  $C_{L0}^* = 28$, $F^* = 1.2534e^2$, G = 0.3763, $\lambda = 0.9988$, and
  $\bar{\mu}^* = 0.2$. (Color figure online)
notes: >-
  Complete caption; starred values with epsilon = 0.01, no stall (alpha = 0), nonlinear absorbers
  with gamma = k/2 = pi^4/5. The figure plots the steady wake amplitude q_y against sigma; the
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
