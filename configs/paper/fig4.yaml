# Paper Fig. 4 — time response, method of multiple scales vs numerical simulation, eps = 0.001.
#
# Caption as extracted (split: the head is cut after "\alpha_{11} = \alpha_{12} =" and the tail
# reappears later, after the paragraph on Fig. 7(i)):
#   head: "Fig. 4 Comparison of time response of the system obtained from the method of multiple
#   scales (solid line) and numerical simulation (dashed line) for (i) the response of cable, and
#   (ii) the response of wind-excitation with $\epsilon = 0.001$. The other system parameters are
#   $\xi_1 = 0.1$, $\xi_2 = 0.9$, $\alpha_{11} = \alpha_{12} =$"
#   tail: ".01, $\alpha_{21} = \alpha_{22} = .2$, $k_{11} = k_{12} = 2\pi^4$, s = 2,
#   $f_L = 0.2$, $\alpha = 0.01$, $c_{d1} = c_{d2} = 0$, $\gamma_1 = \gamma_2 = 0$,
#   $C_{L0} = 0.28$, $F = 1.2534e^{-2}$, G = 0.3763, $\lambda = 0.9988$, $\bar{\mu} = 0.002$,
#   and $\sigma = -0.1$. (Color figure online)"
#
# Readings:
# - We join the head with the first orphan tail that follows it in the text (the one after the
#   Fig. 7(i) paragraph); all three orphan tails of Figs. 2-4 are identical, so the pairing does
#   not change any value.
# - sigma: the caption says -0.1, the text (Sec. 4.1) says "sigma = 0.1". We follow the caption.
# - Unstarred values: the physical system equals Fig. 3's; only epsilon (hence the shedding
#   frequency omega_s = omega_y + eps^2 sigma) differs, which is the point of the comparison.
name: fig4
title: "Fig. 4: time response, MMS vs numerical simulation, epsilon = 0.001"
caption: >-
  Fig. 4 Comparison of time response of the system obtained from the method of multiple scales
  (solid line) and numerical simulation (dashed line) for (i) the response of cable, and (ii) the
  response of wind-excitation with $\epsilon = 0.001$. The other system parameters are
  $\xi_1 = 0.1$, $\xi_2 = 0.9$, $\alpha_{11} = \alpha_{12} =$ [caption split in the extraction]
  .01, $\alpha_{21} = \alpha_{22} = .2$, $k_{11} = k_{12} = 2\pi^4$, s = 2, $f_L = 0.2$,
  $\alpha = 0.01$, $c_{d1} = c_{d2} = 0$, $\gamma_1 = \gamma_2 = 0$, $C_{L0} = 0.28$,
  $F = 1.2534e^{-2}$, G = 0.3763, $\lambda = 0.9988$, $\bar{\mu} = 0.002$, and
  $\sigma = -0.1$. (Color figure online)
notes: >-
  Caption split in two in the extraction; reassembled (the tail is identical to Fig. 3's).
  Same unstarred values as Fig. 3 but epsilon = 0.001; sigma = -0.1 from the caption (the text
  says +0.1). Time response of the cable (i) and of the wake variable (ii).
scaling: {epsilon: 0.001, starred: false}
cable: {s: 2, lam: 0.9988, mu: 0.002, f_L: 0.2, alpha: 0.01}
wake: {G: 0.3763, C_L0: 0.28, F: 1.2534e-2}
absorbers:
  - {xi: 0.1, alpha1: 0.01, alpha2: 0.2, k: "2*pi**4", gamma: 0, c: 0}
  - {xi: 0.9, alpha1: 0.01, alpha2: 0.2, k: "2*pi**4", gamma: 0, c: 0}
lift: {model: wake}
mode: 1
sigma: -0.1   # caption; the text says 0.1
