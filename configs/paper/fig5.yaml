# Paper Fig. 5 — time response with and without nonlinearity in the absorbers, three detunings.
#
# Caption as extracted (GARBLED: the head repeats itself and ends in junk; its tail is printed
# after Fig. 6's caption and the following paragraph):
#   head: "Fig.5 Comparison of time response of the system with and without nonlinearity in
#   vibration absorber for (i) $\epsilon^2 \sigma = -0.1$, (ii) $\epsilon^2 \sigma = 0$, and
#   $\epsilon^2 \sigma = 0.1$. The other system parameters are $\xi_1 = 0.1$, $\xi_2 = 0.9$,
#   $\alpha_{11} = \alpha_{12} = .01$, $\alpha_{21} = \alpha_{22} = .2$, $k_{11} = k_{12} = .01$,
#   $\alpha_{21} = \alpha_{22} = .2$, $k_{11} = k_{12} = .01$, [... the same pair repeated ...]
#   $k_{21} = .01$, $k_{22} = .0$, $\alpha_{23} = .01$, $\alpha_{23} ="
#   tail: "$2\pi^4$, s = 2, $f_L = 20$, $\alpha = 0.01$, $c_{d1} = c_{d2} = 0$,
#   $\gamma_1 = \gamma_2 = 0$, $C_{L0} = 0.28$, $F = 1.2534e^{-2}$, G = 0.3763,
#   $\lambda = 0.9988$, and $\bar{\mu} = 0.002$. (Color figure online)"
#
# Readings / choices (ours):
# - The orphan tail "2\pi^4, s = 2, f_L = 20, ..." is Fig. 5's: it completes the head's
#   "k_{11} = k_{12} =" (k = 2 pi^4 as in Figs. 2-4), has unstarred values like Figs. 2-4 and no
#   sigma (which Fig. 5 gives in its head). The repeated "k_{11} = k_{12} = .01" and the
#   "k_{21}, k_{22}, alpha_{23}" fragments are extraction junk (there are two absorbers).
# - f_L = 20 (printed) is 100x the f_L = 0.2 of Figs. 2-4. Kept as printed; 0.2 is a possible
#   alternative if "20" is an extraction slip.
# - The detunings are given as eps^2 sigma = -0.1, 0, 0.1 (the "(iii)" label is missing). The
#   caption gives no epsilon; the text fixes eps = 0.01 "in the remaining analysis", so
#   sigma = (eps^2 sigma)/eps^2 = -1000, 0, 1000.
# - "with and without nonlinearity": gamma = 0 (printed) is the linear absorber; the NONLINEAR
#   absorber's gamma is not given anywhere. OUR CHOICE: gamma = k/2 = pi^4 (the ratio gamma = k/2
#   used by Figs. 6-7 and 10-17). The time responses compare both at each detuning.
name: fig5
title: "Fig. 5: time response with linear vs nonlinear absorbers at three detunings"
caption: >-
  Fig.5 Comparison of time response of the system with and without nonlinearity in vibration
  absorber for (i) $\epsilon^2 \sigma = -0.1$, (ii) $\epsilon^2 \sigma = 0$, and
  $\epsilon^2 \sigma = 0.1$. The other system parameters are $\xi_1 = 0.1$, $\xi_2 = 0.9$,
  $\alpha_{11} = \alpha_{12} = .01$, $\alpha_{21} = \alpha_{22} = .2$, $k_{11} = k_{12} = .01$,
  $\alpha_{21} = \alpha_{22} = .2$, $k_{11} = k_{12} = .01$, $\alpha_{21} = \alpha_{22} = .2$,
  $k_{11} = k_{12} = .01$, $\alpha_{21} = \alpha_{22} = .2$, $k_{11} = k_{12} = .01$,
  $\alpha_{21} = \alpha_{22} = .2$, $k_{21} = .01$, $k_{22} = .0$, $\alpha_{23} = .01$,
  $\alpha_{23} =$ [caption garbled and split in the extraction] $2\pi^4$, s = 2, $f_L = 20$,
  $\alpha = 0.01$, $c_{d1} = c_{d2} = 0$, $\gamma_1 = \gamma_2 = 0$, $C_{L0} = 0.28$,
  $F = 1.2534e^{-2}$, G = 0.3763, $\lambda = 0.9988$, and $\bar{\mu} = 0.002$.
  (Color figure online)
notes: >-
  Garbled caption; we read k = 2 pi^4 and f_L = 20 from the orphan tail, the rest as Figs. 2-4
  (unstarred). The detunings eps^2 sigma = -0.1, 0, 0.1 become sigma = -1000, 0, 1000 with
  eps = 0.01 (the text's choice for the remaining analysis). Each panel compares the linear
  absorber (gamma = 0, printed) with a nonlinear one whose gamma is not given: our choice is
  gamma = k/2 = pi^4.
scaling: {epsilon: 0.01, starred: false}   # not in the caption: the text's eps = 0.01
cable: {s: 2, lam: 0.9988, mu: 0.002, f_L: 20, alpha: 0.01}   # f_L = 20 as printed (Figs 2-4: 0.2)
wake: {G: 0.3763, C_L0: 0.28, F: 1.2534e-2}
absorbers:
  - {xi: 0.1, alpha1: 0.01, alpha2: 0.2, k: "2*pi**4", gamma: 0, c: 0}
  - {xi: 0.9, alpha1: 0.01, alpha2: 0.2, k: "2*pi**4", gamma: 0, c: 0}
lift: {model: wake}
mode: 1
sigma: [-1000, 0, 1000]   # eps^2 sigma = -0.1, 0, 0.1 with eps = 0.01
sweep:
  parameter: absorbers.gamma
  values: [0, "2*pi**4/2"]   # gamma = 0 printed; gamma = k/2 = pi^4 is OUR CHOICE
  labels: ["linear absorber (gamma = 0)", "nonlinear absorber (gamma = k/2 = pi^4, our choice)"]
panels:
  - {label: "(i) eps^2 sigma = -0.1", sigma: -1000}
  - {label: "(ii) eps^2 sigma = 0", sigma: 0}
  - {label: "(iii) eps^2 sigma = 0.1", sigma: 1000}
