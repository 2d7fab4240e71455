# Paper Fig. 8 — linear vs nonlinear absorber: cable FRCs for several cubic stiffnesses gamma.
#
# Caption as extracted (intact):
#   "Fig. 8 Comparison of the frequency response curves for linear vibration absorber
#   ($\gamma_{1p} = 0$) with nonlinear vibration absorber ($\gamma_{1p} \neq 0$)
#   $\epsilon = 0.01$. The other system parameters are $\xi_1 = 0.1, \xi_2 = 0.9,
#   \alpha_{11} = \alpha_{12} = .01, \alpha_{21} = \alpha_{22} = 0.2, k_{11} = k_{12} =
#   \pi^4/2.5, s = 2, f_L^* = 2000, \alpha = 0.01, c_{d1}^* = c_{d2}^* = 30, C_{L0}^* = 28,
#   F^* = 1.2534e^2, G = 0.3763, \lambda = 0.9988, and <math>\bar{\mu}^* = 0.2$.
#   (Color figure online)"
#
# Readings / choices:
# - gamma (caption: gamma_{1p}, i.e. gamma_p of both absorbers) is swept; it is absent from the
#   parameter list, as expected. The nonzero values were in the lost legend. OUR CHOICE:
#   0 (linear, printed), k/2 (used by Figs. 6-7), k (used by Fig. 9) and 2k.
# - The base gamma below (0) is only the reference value; the sweep sets both absorbers.
# - sigma_range [-300, 300] is OUR CHOICE (physics.md checked this set at sigma in [-200, 200]).
name: fig8
title: "Fig. 8: linear (gamma = 0) vs nonlinear absorbers"
caption: >-
  Fig. 8 Comparison of the frequency response curves for linear vibration absorber
  ($\gamma_{1p} = 0$) with nonlinear vibration absorber ($\gamma_{1p} \neq 0$) $\epsilon = 0.01$.
  The other system parameters are $\xi_1 = 0.1, \xi_2 = 0.9, \alpha_{11} = \alpha_{12} = .01,
  \alpha_{21} = \alpha_{22} = 0.2, k_{11} = k_{12} = \pi^4/2.5, s = 2, f_L^* = 2000,
  \alpha = 0.01, c_{d1}^* = c_{d2}^* = 30, C_{L0}^* = 28, F^* = 1.2534e^2, G = 0.3763,
  \lambda = 0.9988, and <math>\bar{\mu}^* = 0.2$. (Color figure online)
notes: >-
  Complete caption; starred values with epsilon = 0.01. Sweeps the cubic stiffness gamma of both
  absorbers; only gamma = 0 is printed, the nonzero values (k/2, k, 2k with k = pi^4/2.5) are our
  choice, as is the sigma range [-300, 300].
scaling: {epsilon: 0.01, starred: true}
cable: {s: 2, lam: 0.9988, mu: 0.2, f_L: 2000, alpha: 0.01}
wake: {G: 0.3763, C_L0: 28, F: "1.2534e2"}
absorbers:
  - {xi: 0.1, alpha1: 0.01, alpha2: 0.2, k: "pi**4/2.5", gamma: 0, c: 30}   # gamma swept
  - {xi: 0.9, alpha1: 0.01, alpha2: 0.2, k: "pi**4/2.5", gamma: 0, c: 30}
lift: {model: wake}
mode: 1
sigma_range: [-300, 300]   # our choice
sweep:
  parameter: absorbers.gamma
  values: [0, "pi**4/5", "pi**4/2.5", "2*pi**4/2.5"]   # nonzero values: our choice
  labels: ["gamma = 0 (linear)", "gamma = k/2", "gamma = k", "gamma = 2k"]
