# Paper Fig. 2 — time response, method of multiple scales vs numerical simulation of the ROM.
#
# Caption as extracted (the START of the caption is lost; only this tail survives, printed
# just before Fig. 3's caption in the text file):
#   "[...] .01, $\alpha_{21} = \alpha_{22} = .2$, $k_{11} = k_{12} = 2\pi^4$, s = 2,
#   $f_L = 0.2$, $\alpha = 0.01$, $c_{d1} = c_{d2} = 0$, $\gamma_1 = \gamma_2 = 0$,
#   $C_{L0} = 0.28$, $F = 1.2534e^{-2}$, G = 0.3763, $\lambda = 0.9988$, $\bar{\mu} = 0.002$,
#   and $\sigma = -0.1$. (Color figure online)"
#
# Readings / choices (ours):
# - The lost head is assumed identical to Fig. 3's: xi_1 = 0.1, xi_2 = 0.9,
#   alpha_11 = alpha_12 = .01 (the tail starts with ".01", which fits "alpha_11 = alpha_12 =").
# - epsilon is LOST with the head. We assume 0.01 as in Fig. 3 (lead's instruction). Caveat: the
#   text says Figs. 2-4 are "for different values of epsilon" and then discusses only Figs. 3
#   (0.01) and 4 (0.001); with the same epsilon Figs. 2 and 3 would have identical parameter sets,
#   so a third value (most likely epsilon = 0.1) is an equally plausible reading. Since the
#   values are unstarred, epsilon only moves the shedding frequency
#   (omega_s = omega_y + eps^2 sigma).
# - sigma: the caption says -0.1, the text (Sec. 4.1) says "sigma = 0.1". We follow the caption.
# - Unstarred (physical) values: f_L = 0.2 is f_L* = 2000 at eps = 0.01 (as in Figs. 8-9),
#   C_L0 = 0.28 is C_L0* = 28, F = 1.2534e-2 is F* = 125.34; but mu = 0.002 is mu* = 20, not
#   the 0.2 of Figs. 6-17. Transcribed as printed.
# - mode 1: the text says lock-in near the first mode (omega_y = omega_1).
name: fig2
title: "Fig. 2: time response, MMS vs numerical simulation (head of caption lost)"
caption: >-
  [start of caption lost in the extraction] .01, $\alpha_{21} = \alpha_{22} = .2$,
  $k_{11} = k_{12} = 2\pi^4$, s = 2, $f_L = 0.2$, $\alpha = 0.01$, $c_{d1} = c_{d2} = 0$,
  $\gamma_1 = \gamma_2 = 0$, $C_{L0} = 0.28$, $F = 1.2534e^{-2}$, G = 0.3763,
  $\lambda = 0.9988$, $\bar{\mu} = 0.002$, and $\sigma = -0.1$. (Color figure online)
notes: >-
  Only the tail of the caption survives. We assume the lost head matches Fig. 3 (xi = 0.1/0.9,
  alpha1 = 0.01, epsilon = 0.01); epsilon = 0.1 is an equally plausible reading of "different
  values of epsilon". Unstarred values; sigma = -0.1 from the caption (the text says +0.1). Two
  linear (gamma = 0), undamped (c = 0) absorbers at k = 2 pi^4; time response at one detuning.
scaling: {epsilon: 0.01, starred: false}   # epsilon assumed (lost with the caption head)
cable: {s: 2, lam: 0.9988, mu: 0.002, f_L: 0.2, alpha: 0.01}
wake: {G: 0.3763, C_L0: 0.28, F: 1.2534e-2}
absorbers:
  - {xi: 0.1, alpha1: 0.01, alpha2: 0.2, k: "2*pi**4", gamma: 0, c: 0}   # xi, alpha1 assumed
  - {xi: 0.9, alpha1: 0.01, alpha2: 0.2, k: "2*pi**4", gamma: 0, c: 0}
lift: {model: wake}
mode: 1
sigma: -0.1   # caption; the text says 0.1
