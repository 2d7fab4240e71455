# Paper Fig. 9 — nonlinear vibration absorber (NVA) vs nonlinear energy sink (NES).
#
# Caption as extracted (intact):
#   "Fig. 9 Comparison of frequency response curves corresponding to nonlinear vibration
#   absorber and nonlinear energy sink shown by Magenta and Red colors, respectively, with
#   $\epsilon = 0.01$. The other system parameters are $\xi_1 = 0.1$, $\xi_2 = 0.9$,
#   $\alpha_{11} = \alpha_{12} = .01$, $\alpha_{21} = \alpha_{22} = 0.2$;
#   $k_{11} = k_{12} = \pi^4/2.5$, s = 2, $f_L^* = 2000$, $\alpha = 0.01$,
#   $\gamma_1 = k_{11}$, $\gamma_1 = k_{11}$, $c_{d1}^* = c_{d2}^* = 30$, $C_{L0}^* = 28$,
#   $F^* = 1.2534e^2$, G = 0.3763, $\lambda = 0.9988$, and $\bar{\mu}^* = 0.2$.
#   (Color figure online)"
#
# Readings / choices:
# - NVA: k = pi^4/2.5 (printed). NES: "does not have any linear stiffness" (text), so k = 0.
# - "\gamma_1 = k_{11}, \gamma_1 = k_{11}" read as gamma_1 = gamma_2 = k_11 = pi^4/2.5, and the
#   SAME gamma (the number pi^4/2.5, not "k") is kept for the NES, whose k is 0: the caption
#   gives one parameter list for both curves.
# - sigma_range [-300, 300] is OUR CHOICE.
name: fig9
title: "Fig. 9: nonlinear vibration absorber (k = pi^4/2.5) vs nonlinear energy sink (k = 0)"
caption: >-
  Fig. 9 Comparison of frequency response curves corresponding to nonlinear vibration absorber
  and nonlinear energy sink shown by Magenta and Red colors, respectively, with
  $\epsilon = 0.01$. The other system parameters are $\xi_1 = 0.1$, $\xi_2 = 0.9$,
  $\alpha_{11} = \alpha_{12} = .01$, $\alpha_{21} = \alpha_{22} = 0.2$;
  $k_{11} = k_{12} = \pi^4/2.5$, s = 2, $f_L^* = 2000$, $\alpha = 0.01$, $\gamma_1 = k_{11}$,
  $\gamma_1 = k_{11}$, $c_{d1}^* = c_{d2}^* = 30$, $C_{L0}^* = 28$, $F^* = 1.2534e^2$,
  G = 0.3763, $\lambda = 0.9988$, and $\bar{\mu}^* = 0.2$. (Color figure online)
notes: >-
  Complete caption; starred values with epsilon = 0.01 as in Fig. 8 but gamma = pi^4/2.5 (= k of
  the NVA). Two curves: the NVA (k = pi^4/2.5) and the NES (k = 0, no linear stiffness, same
  gamma). The sigma range [-300, 300] is our choice.
scaling: {epsilon: 0.01, starred: true}
cable: {s: 2, lam: 0.9988, mu: 0.2, f_L: 2000, alpha: 0.01}
wake: {G: 0.3763, C_L0: 28, F: "1.2534e2"}
absorbers:
  - {xi: 0.1, alpha1: 0.01, alpha2: 0.2, k: "pi**4/2.5", gamma: "pi**4/2.5", c: 30}
  - {xi: 0.9, alpha1: 0.01, alpha2: 0.2, k: "pi**4/2.5", gamma: "pi**4/2.5", c: 30}
lift: {model: wake}
mode: 1
sigma_range: [-300, 300]   # our choice
sweep:
  parameter: absorbers.k
  values: ["pi**4/2.5", 0]
  labels: ["NVA (k = pi^4/2.5)", "NES (k = 0)"]
