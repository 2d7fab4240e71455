# Paper Fig. 11 — cable FRCs for several in-span (clamp) masses alpha_1p.
#
# Caption as extracted (intact):
#   "Fig. 11 Frequency response curves for different values of inspan mass with
#   $\epsilon = 0.01$. The other system parameters are $\xi_1 = 0.1, \xi_2 = 0.9,
#   \alpha_{21} = \alpha_{22} = .1, k_{11} = k_{12} = \pi^4, s =$ $2, f_L^* = 100,
#   \alpha = 0.1, c_{d1}^* = c_{d2}^* = 30, \gamma_1 = k_{11}/2, \gamma_1 =$ $k_{11}/2,
#   C_{L0}^* = 28, F^* = 1.2534e^2, G = 0.3763, \lambda = 0.9988,$ and $\bar{\mu}^* = 0.2$.
#   (Color figure online)"
#
# Readings / choices:
# - alpha_1p is swept (absent from the list, as expected).
# - alpha_2p = .1 is printed (every other starred set has 0.2). The caption is cleanly extracted,
#   so we keep 0.1.
# - "\gamma_1 = k_{11}/2, \gamma_1 = k_{11}/2" read as gamma_1 = gamma_2 = k_11/2 = pi^4/2.
# - The alpha_1p values were in the lost legend. OUR CHOICE: 0, 0.01, 0.05, 0.1 (0.01 is the
#   value of every other figure; the base alpha1 = 0.01 is only a reference).
# - sigma_range [-300, 300] is OUR CHOICE.
name: fig11
title: "Fig. 11: effect of the in-span mass alpha_1p"
caption: >-
  Fig. 11 Frequency response curves for different values of inspan mass with $\epsilon = 0.01$.
  The other system parameters are $\xi_1 = 0.1, \xi_2 = 0.9, \alpha_{21} = \alpha_{22} = .1,
  k_{11} = k_{12} = \pi^4, s =$ $2, f_L^* = 100, \alpha = 0.1, c_{d1}^* = c_{d2}^* = 30,
  \gamma_1 = k_{11}/2, \gamma_1 =$ $k_{11}/2, C_{L0}^* = 28, F^* = 1.2534e^2, G = 0.3763,
  \lambda = 0.9988,$ and $\bar{\mu}^* = 0.2$. (Color figure online)
notes: >-
  Complete caption; starred, epsilon = 0.01, k = pi^4, gamma = k/2, f_L* = 100, alpha = 0.1,
  c* = 30, and a suspended mass alpha2 = 0.1 (printed; 0.2 elsewhere). Sweeps the in-span mass
  alpha1 of both absorbers over 0, 0.01, 0.05, 0.1 (our choice; legend lost); sigma range
  [-300, 300] is our choice.
scaling: {epsilon: 0.01, starred: true}
cable: {s: 2, lam: 0.9988, mu: 0.2, f_L: 100, alpha: 0.1}
wake: {G: 0.3763, C_L0: 28, F: "1.2534e2"}
absorbers:
  - {xi: 0.1, alpha1: 0.01, alpha2: 0.1, k: "pi**4", gamma: "pi**4/2", c: 30}   # alpha1 swept
  - {xi: 0.9, alpha1: 0.01, alpha2: 0.1, k: "pi**4", gamma: "pi**4/2", c: 30}
lift: {model: wake}
mode: 1
sigma_range: [-300, 300]   # our choice
sweep:
  parameter: absorbers.alpha1
  values: [0, 0.01, 0.05, 0.1]   # our choice (legend lost)
