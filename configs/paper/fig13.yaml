# Paper Fig. 13 — cable FRCs for several absorber linear stiffnesses k_p.
#
# Caption as extracted (intact):
#   "Fig. 13 Frequency response for different values of linear stiffness in absorber with
#   $\epsilon = 0.01$. The other system parameters are $\xi_1 = 0.1, \xi_2 = 0.9,
#   \alpha_{11} = \alpha_{12} = .01, \alpha_{21} = \alpha_{22} = 0.2, s = 2, f_L^* = 100,
#   \alpha = 0.1, c_{d1}^* = c_{d2}^* = 30, \gamma_1 = \pi^4/2, \gamma_1 = \pi^4/2,
#   C_{L0}^* = 28, F^* = 1.2534e^2, G = 0.3763, \lambda = 0.9988, and <math>\bar{\mu}^* = 0.2$.
#   (Color figure online)"
#
# Readings / choices:
# - k is swept (absent from the list). gamma is printed as the number pi^4/2 (not k/2), so it is
#   held fixed while k varies.
# - "\gamma_1 = \pi^4/2, \gamma_1 = \pi^4/2" read as gamma_1 = gamma_2 = pi^4/2.
# - The k values were in the lost legend. OUR CHOICE: pi^4/2.5, pi^4/2, pi^4, 2 pi^4 (the values
#   the paper uses elsewhere, plus pi^4/2). The absorbers' own frequencies sqrt(k/alpha2) are then
#   13.96, 15.61, 22.07, 31.21 against the bare first cable frequency pi sqrt(pi^2 + 8) = 13.28.
#   The base k = pi^4 (the value of Figs. 10-17) is only a reference.
# - sigma_range [-300, 300] is OUR CHOICE.
name: fig13
title: "Fig. 13: effect of the absorber linear stiffness k_p"
caption: >-
  Fig. 13 Frequency response for different values of linear stiffness in absorber with
  $\epsilon = 0.01$. The other system parameters are $\xi_1 = 0.1, \xi_2 = 0.9,
  \alpha_{11} = \alpha_{12} = .01, \alpha_{21} = \alpha_{22} = 0.2, s = 2, f_L^* = 100,
  \alpha = 0.1, c_{d1}^* = c_{d2}^* = 30, \gamma_1 = \pi^4/2, \gamma_1 = \pi^4/2, C_{L0}^* = 28,
  F^* = 1.2534e^2, G = 0.3763, \lambda = 0.9988, and <math>\bar{\mu}^* = 0.2$.
  (Color figure online)
notes: >-
  Complete caption; starred, epsilon = 0.01, f_L* = 100, alpha = 0.1, c* = 30, gamma = pi^4/2
  held fixed. Sweeps the linear stiffness k of both absorbers over pi^4/2.5, pi^4/2, pi^4, 2 pi^4
  (our choice; legend lost); sigma range [-300, 300] is our choice.
scaling: {epsilon: 0.01, starred: true}
cable: {s: 2, lam: 0.9988, mu: 0.2, f_L: 100, alpha: 0.1}
wake: {G: 0.3763, C_L0: 28, F: "1.2534e2"}
absorbers:
  - {xi: 0.1, alpha1: 0.01, alpha2: 0.2, k: "pi**4", gamma: "pi**4/2", c: 30}   # k swept
  - {xi: 0.9, alpha1: 0.01, alpha2: 0.2, k: "pi**4", gamma: "pi**4/2", c: 30}
lift: {model: wake}
mode: 1
sigma_range: [-300, 300]   # our choice
sweep:
  parameter: absorbers.k
  values: ["pi**4/2.5", "pi**4/2", "pi**4", "2*pi**4"]   # our choice (legend lost)
