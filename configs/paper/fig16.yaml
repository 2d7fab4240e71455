# Paper Fig. 16 — cable FRCs for several stall parameters alpha.
#
# Caption as extracted (intact):
#   "Fig. 16 Frequency response for different values of stall parameter with $\epsilon = 0.01$.
#   The other system parameters are $\xi_1 = 0.1, \xi_2 = 0.9, \alpha_{11} = \alpha_{12} = .01,
#   \alpha_{21} = \alpha_{22} = 0.2, f_L^* = 100, s = 2, c_{d1}^* = c_{d2}^* = 30,
#   k_{11} = k_{12} = \pi^4, \gamma_1 = \pi^4/2, \gamma_1 = \pi^4/2, C_{L0}^* = 28,
#   F^* = 1.2534e^2, G = 0.3763, \lambda = 0.9988, and \bar{\mu}^* = 0.2$.
#   (Color figure online)"
#
# Readings / choices:
# - The stall parameter alpha is swept (absent from the list); it is not rescaled by epsilon.
# - The alpha values were in the lost legend. OUR CHOICE: 0, 0.01, 0.1, 0.2 (0, 0.01 and 0.1 are
#   the values the paper uses elsewhere). The base alpha = 0.1 (Figs. 10-15, 17) is a reference.
# - "\gamma_1 = \pi^4/2, \gamma_1 = \pi^4/2" read as gamma_1 = gamma_2 = pi^4/2.
# - sigma_range [-300, 300] is OUR CHOICE.
name: fig16
title: "Fig. 16: effect of the stall parameter alpha"
caption: >-
  Fig. 16 Frequency response for different values of stall parameter with $\epsilon = 0.01$.
  The other system parameters are $\xi_1 = 0.1, \xi_2 = 0.9, \alpha_{11} = \alpha_{12} = .01,
  \alpha_{21} = \alpha_{22} = 0.2, f_L^* = 100, s = 2, c_{d1}^* = c_{d2}^* = 30,
  k_{11} = k_{12} = \pi^4, \gamma_1 = \pi^4/2, \gamma_1 = \pi^4/2, C_{L0}^* = 28,
  F^* = 1.2534e^2, G = 0.3763, \lambda = 0.9988, and \bar{\mu}^* = 0.2$. (Color figure online)
notes: >-
  Complete caption; starred, epsilon = 0.01, k = pi^4, gamma = pi^4/2, f_L* = 100, c* = 30.
  Sweeps the stall parameter alpha over 0, 0.01, 0.1, 0.2 (our choice; legend lost); sigma range
  [-300, 300] is our choice.
scaling: {epsilon: 0.01, starred: true}
cable: {s: 2, lam: 0.9988, mu: 0.2, f_L: 100, alpha: 0.1}   # alpha swept
wake: {G: 0.3763, C_L0: 28, F: "1.2534e2"}
absorbers:
  - {xi: 0.1, alpha1: 0.01, alpha2: 0.2, k: "pi**4", gamma: "pi**4/2", c: 30}
  - {xi: 0.9, alpha1: 0.01, alpha2: 0.2, k: "pi**4", gamma: "pi**4/2", c: 30}
lift: {model: wake}
mode: 1
sigma_range: [-300, 300]   # our choice
sweep:
  parameter: cable.alpha
  values: [0, 0.01, 0.1, 0.2]   # our choice (legend lost)
