# Paper Fig. 15 — cable FRCs for several tension parameters s.
#
# Caption as extracted (intact apart from one OCR slip):
#   "Fig. 15 Frequency response for different values of tension with $\epsilon = 0.01$. The
#   other system parameters are $\xi_1 = 0.1$, $\xi_2 = 0.9$, $\alpha_{11} = \alpha_{12} = .01$,
#   $\alpha_{21} = \alpha_{22} = 0.2$, $f_L^* = 100$, $\alpha = 0.1$,
#   $c_{d1}^* = c_{d2}^* = 30$, $k_{11} = k_{12} = \pi^4$, $\gamma_1 = \pi^4/2$,
#   $\gamma_1 = \pi^4/2$, $\zeta_{L0}^* = 28$, $F^* = 1.2534e^2$, G = 0.3763,
#   $\lambda = 0.9988$, and $\bar{\mu}^* = 0.2$. (Color figure online)"
#
# Readings / choices:
# - s is swept (absent from the list). "\zeta_{L0}^* = 28" is an OCR slip for C_{L0}^* = 28.
# - lambda = 1 - 2 s^2 r^2/L^2 depends on s, but the caption holds lambda = 0.9988 fixed; we keep
#   it fixed (with r^2/L^2 = 1.5e-4 implied by s = 2, lambda would be 0.9997 at s = 1 and
#   0.9952 at s = 4).
# - The s values were in the lost legend. OUR CHOICE: 1, 2, 3, 4 (bare first frequencies
#   pi sqrt(pi^2 + 2 s^2) = 10.8, 13.3, 15.6, 20.3). The base s = 2 is only a reference.
# - "\gamma_1 = \pi^4/2, \gamma_1 = \pi^4/2" read as gamma_1 = gamma_2 = pi^4/2.
# - sigma_range [-300, 300] is OUR CHOICE.
name: fig15
title: "Fig. 15: effect of the cable tension parameter s"
caption: >-
  Fig. 15 Frequency response for different values of tension with $\epsilon = 0.01$. The other
  system parameters are $\xi_1 = 0.1$, $\xi_2 = 0.9$, $\alpha_{11} = \alpha_{12} = .01$,
  $\alpha_{21} = \alpha_{22} = 0.2$, $f_L^* = 100$, $\alpha = 0.1$, $c_{d1}^* = c_{d2}^* = 30$,
  $k_{11} = k_{12} = \pi^4$, $\gamma_1 = \pi^4/2$, $\gamma_1 = \pi^4/2$, $\zeta_{L0}^* = 28$,
  $F^* = 1.2534e^2$, G = 0.3763, $\lambda = 0.9988$, and $\bar{\mu}^* = 0.2$.
  (Color figure online)
notes: >-
  Complete caption ("zeta_L0*" read as C_L0*); starred, epsilon = 0.01, k = pi^4,
  gamma = pi^4/2, f_L* = 100, alpha = 0.1, c* = 30, lambda held at 0.9988 as printed. Sweeps the
  tension parameter s over 1, 2, 3, 4 (our choice; legend lost); sigma range [-300, 300] is our
  choice.
scaling: {epsilon: 0.01, starred: true}
cable: {s: 2, lam: 0.9988, mu: 0.2, f_L: 100, alpha: 0.1}   # s swept
wake: {G: 0.3763, C_L0: 28, F: "1.2534e2"}   # caption: zeta_L0* = 28 (OCR slip for C_L0*)
absorbers:
  - {xi: 0.1, alpha1: 0.01, alpha2: 0.2, k: "pi**4", gamma: "pi**4/2", c: 30}
  - {xi: 0.9, alpha1: 0.01, alpha2: 0.2, k: "pi**4", gamma: "pi**4/2", c: 30}
lift: {model: wake}
mode: 1
sigma_range: [-300, 300]   # our choice
sweep:
  parameter: cable.s
  values: [1, 2, 3, 4]   # our choice (legend lost)
