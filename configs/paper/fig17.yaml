# Paper Fig. 17 — cable FRCs for several wake-oscillator (Van der Pol) coefficients G.
#
# Caption as extracted (intact):
#   "Fig. 17 Frequency response for different values of wake oscillator damping coefficient with
#   $\epsilon = 0.01$. The other system parameters are $\xi_1 = 0.1$, $\xi_2 = 0.9$,
#   $\alpha_{11} = \alpha_{12} = .01$, $\alpha_{21} = \alpha_{22} = 0.2$, $f_L^* = 100$, s = 2,
#   $c_{d1}^* = c_{d2}^* = 30$, $k_{11} = k_{12} = \pi^4$, $\gamma_1 = \pi^4/2$,
#   $\gamma_1 = \pi^4/2$, $C_{L0}^* = 28$, $F^* = 1.2534e^4$, $\alpha = 0.1$,
#   $\lambda = 0.9988$, and $\bar{\mu}^* = 0.2$. (Color figure online)"
#
# Readings / choices (ours):
# - Swept: G. The "damping coefficient" of the wake oscillator
#   Q'' - omega_s G (C_L0^2 - 4 Q^2) Q' + omega_s^2 Q = omega_s F Q' is G, and G is the one
#   parameter missing from this caption (C_L0* and F* are printed). The caption is Fig. 16's with
#   "G = 0.3763" replaced by "alpha = 0.1" (Fig. 16 sweeps alpha, Fig. 17 sweeps G).
# - F*: printed 1.2534e^4 = 12534, i.e. physical F = eps^2 F* = 1.2534, 100x the 1.2534e^2 of
#   Figs. 6-16. Unlike Fig. 10's e^3, this caption is cleanly extracted and was visibly edited
#   for this figure, so we KEEP THE PRINTED VALUE. The alternative reading (a slip for e^2, so
#   that only G differs from Fig. 16) is one override away: wake.F: "1.2534e2". If the computed
#   curves look unlike the text's description ("increases the maximum amplitude without any
#   significant change in the effective bandwidth"), try it.
# - The G values were in the lost legend. OUR CHOICE: 0.1, 0.2, 0.3763, 0.8 (around the 0.3763
#   of every other figure, which is the base value here, only a reference).
# - "\gamma_1 = \pi^4/2, \gamma_1 = \pi^4/2" read as gamma_1 = gamma_2 = pi^4/2.
# - sigma_range [-300, 300] is OUR CHOICE.
name: fig17
title: "Fig. 17: effect of the wake-oscillator coefficient G"
caption: >-
  Fig. 17 Frequency response for different values of wake oscillator damping coefficient with
  $\epsilon = 0.01$. The other system parameters are $\xi_1 = 0.1$, $\xi_2 = 0.9$,
  $\alpha_{11} = \alpha_{12} = .01$, $\alpha_{21} = \alpha_{22} = 0.2$, $f_L^* = 100$, s = 2,
  $c_{d1}^* = c_{d2}^* = 30$, $k_{11} = k_{12} = \pi^4$, $\gamma_1 = \pi^4/2$,
  $\gamma_1 = \pi^4/2$, $C_{L0}^* = 28$, $F^* = 1.2534e^4$, $\alpha = 0.1$,
  $\lambda = 0.9988$, and $\bar{\mu}^* = 0.2$. (Color figure online)
notes: >-
  Complete caption; starred, epsilon = 0.01, same set as Fig. 16 with alpha = 0.1. The swept
  "wake oscillator damping coefficient" is G (the only wake parameter not printed). F* is taken
  as printed, 1.2534e^4 = 12534 (100x the other figures); the reading F* = 125.34 is the
  alternative. The G values 0.1, 0.2, 0.3763, 0.8 and the sigma range [-300, 300] are our choice.
scaling: {epsilon: 0.01, starred: true}
cable: {s: 2, lam: 0.9988, mu: 0.2, f_L: 100, alpha: 0.1}
wake: {G: 0.3763, C_L0: 28, F: "1.2534e4"}   # G swept; F* as printed (others: 1.2534e2)
absorbers:
  - {xi: 0.1, alpha1: 0.01, alpha2: 0.2, k: "pi**4", gamma: "pi**4/2", c: 30}
  - {xi: 0.9, alpha1: 0.01, alpha2: 0.2, k: "pi**4", gamma: "pi**4/2", c: 30}
lift: {model: wake}
mode: 1
sigma_range: [-300, 300]   # our choice
sweep:
  parameter: wake.G
  values: [0.1, 0.2, 0.3763, 0.8]   # our choice (legend lost)
