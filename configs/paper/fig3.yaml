# Paper Fig. 3 — time response, method of multiple scales vs numerical simulation, eps = 0.01.
#
# Caption as extracted (split: the tail is printed after the caption's head, which is intact):
#   "Fig. 3 Comparison of time response of the system obtained from the method of multiple
#   scales (solid line) and numerical simulation (dashed line) for (i) the response of cable, and
#   (ii) the response of wind-excitation with $\epsilon = 0.01$. The other system parameters are
#   $\xi_1 = 0.1$, $\xi_2 = 0.9$, $\alpha_{11} = \alpha_{12} =$ .01, $\alpha_{21} = \alpha_{22} =
#   .2$, $k_{11} = k_{12} = 2\pi^4$, s = 2, $f_L = 0.2$, $\alpha = 0.01$, $c_{d1} = c_{d2} = 0$,
#   $\gamma_1 = \gamma_2 = 0$, $C_{L0} = 0.28$, $F = 1.2534e^{-2}$, G = 0.3763,
#   $\lambda = 0.9988$, $\bar{\mu} = 0.002$, and $\sigma = -0.1$. (Color figure online)"
#
# Readings:
# - sigma: the caption says -0.1, the text (Sec. 4.1) says "sigma = 0.1". We follow the caption.
# - Unstarred (physical) values (physics.md Sec. 4). mu = 0.002 corresponds to mu* = 20 at
#   eps = 0.01, not to the mu* = 0.2 of Figs. 6-17; transcribed as printed.
# - Panels (i) cable response y, (ii) wake variable q: both come from one simulation, so no
#   panels here.
name: fig3
title: "Fig. 3: time response, MMS vs numerical simulation, epsilon = 0.01"
caption: >-
  Fig. 3 Comparison of time response of the system obtained from the method of multiple scales
  (solid line) and numerical simulation (dashed line) for (i) the response of cable, and (ii) the
  response of wind-excitation with $\epsilon = 0.01$. The other system parameters are
  $\xi_1 = 0.1$, $\xi_2 = 0.9$, $\alpha_{11} = \alpha_{12} =$ .01, $\alpha_{21} = \alpha_{22} =
  .2$, $k_{11} = k_{12} = 2\pi^4$, s = 2, $f_L = 0.2$, $\alpha = 0.01$, $c_{d1} = c_{d2} = 0$,
  $\gamma_1 = \gamma_2 = 0$, $C_{L0} = 0.28$, $F = 1.2534e^{-2}$, G = 0.3763,
  $\lambda = 0.9988$, $\bar{\mu} = 0.002$, and $\sigma = -0.1$. (Color figure online)
notes: >-
  Complete caption. Unstarred values with epsilon = 0.01; sigma = -0.1 from the caption (the text
  says +0.1). Two linear (gamma = 0), undamped (c = 0) absorbers at k = 2 pi^4, xi = 0.1/0.9.
  Time response of the cable (i) and of the wake variable (ii) at one detuning.
scaling: {epsilon: 0.01, starred: false}
cable: {s: 2, lam: 0.9988, mu: 0.002, f_L: 0.2, alpha: 0.01}
wake: {G: 0.3763, C_L0: 0.28, F: 1.2534e-2}
absorbers:
  - {xi: 0.1, alpha1: 0.01, alpha2: 0.2, k: "2*pi**4", gamma: 0, c: 0}
  - {xi: 0.9, alpha1: 0.01, alpha2: 0.2, k: "2*pi**4", gamma: 0, c: 0}
lift: {model: wake}
mode: 1
sigma: -0.1   # caption; the text says 0.1
