# Paper Fig. 14 — cable FRCs for several (symmetric) absorber positions.
#
# Caption as extracted (intact):
#   "Fig. 14 Frequency response for different absorber locations with $\epsilon = 0.01$. The
#   other system parameters are $\alpha_{11} = \alpha_{12} = .01$,
#   $\alpha_{21} = \alpha_{22} = 0.2$, s = 2, $f_L^* = 100$, $\alpha = 0.1$,
#   $c_{d1}^* = c_{d2}^* = 30$, $k_{11} = k_{12} = \pi^4$, $\gamma_1 = \pi^4/2$,
#   $\gamma_1 = \pi^4/2$, $C_{L0}^* = 28$, $F^* = 1.2534e^2$, G = 0.3763,
#   $\lambda = 0.9988$, and $\bar{\mu}^* = 0.2$. (Color figure online)"
#
# Readings / choices:
# - The positions xi_1, xi_2 are swept (absent from the list). The text: "as the absorbers move
#   toward the midpoint of the cable from both sides ...", i.e. symmetric pairs (xi, 1 - xi).
# - The pairs were in the lost legend. OUR CHOICE: (0.05, 0.95), (0.1, 0.9), (0.2, 0.8),
#   (0.3, 0.7), (0.4, 0.6) -- the last close to the midpoint, where the text says the response
#   saturates. The base (0.1, 0.9) is the position of every other figure.
# - "\gamma_1 = \pi^4/2, \gamma_1 = \pi^4/2" read as gamma_1 = gamma_2 = pi^4/2.
# - sigma_range [-300, 300] is OUR CHOICE.
name: fig14
title: "Fig. 14: effect of the absorber positions (symmetric pairs)"
caption: >-
  Fig. 14 Frequency response for different absorber locations with $\epsilon = 0.01$. The other
  system parameters are $\alpha_{11} = \alpha_{12} = .01$, $\alpha_{21} = \alpha_{22} = 0.2$,
  s = 2, $f_L^* = 100$, $\alpha = 0.1$, $c_{d1}^* = c_{d2}^* = 30$, $k_{11} = k_{12} = \pi^4$,
  $\gamma_1 = \pi^4/2$, $\gamma_1 = \pi^4/2$, $C_{L0}^* = 28$, $F^* = 1.2534e^2$, G = 0.3763,
  $\lambda = 0.9988$, and $\bar{\mu}^* = 0.2$. (Color figure online)
notes: >-
  Complete caption; starred, epsilon = 0.01, k = pi^4, gamma = pi^4/2, f_L* = 100, alpha = 0.1,
  c* = 30. Sweeps the two absorbers' positions as symmetric pairs (xi, 1 - xi) with
  xi = 0.05, 0.1, 0.2, 0.3, 0.4 (our choice; legend lost); sigma range [-300, 300] is our choice.
scaling: {epsilon: 0.01, starred: true}
cable: {s: 2, lam: 0.9988, mu: 0.2, f_L: 100, alpha: 0.1}
wake: {G: 0.3763, C_L0: 28, F: "1.2534e2"}
absorbers:
  - {xi: 0.1, alpha1: 0.01, alpha2: 0.2, k: "pi**4", gamma: "pi**4/2", c: 30}   # xi swept
  - {xi: 0.9, alpha1: 0.01, alpha2: 0.2, k: "pi**4", gamma: "pi**4/2", c: 30}
lift: {model: wake}
mode: 1
sigma_range: [-300, 300]   # our choice
sweep:
  parameter: absorbers.xi   # one list per curve: [xi_1, xi_2]
  values: [[0.05, 0.95], [0.1, 0.9], [0.2, 0.8], [0.3, 0.7], [0.4, 0.6]]   # our choice
  labels: ["xi = 0.05, 0.95", "xi = 0.1, 0.9", "xi = 0.2, 0.8", "xi = 0.3, 0.7", "xi = 0.4, 0.6"]
