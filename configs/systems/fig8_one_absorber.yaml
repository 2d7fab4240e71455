# Paper Fig. 8 conductor with a single absorber at xi = 0.1 (an environment variant: the
# number of absorbers is set by the parameter set). Values as in configs/paper/fig8.yaml.
name: fig8_one_absorber
title: "Fig. 8 conductor, one absorber at xi = 0.1"
scaling: {epsilon: 0.01, starred: true}
cable: {s: 2, lam: 0.9988, mu: 0.2, f_L: 2000, alpha: 0.01}
wake: {G: 0.3763, C_L0: 28, F: "1.2534e2"}
absorbers:
  - {xi: 0.1, alpha1: 0.01, alpha2: 0.2, k: "pi**4/2.5", gamma: 0, c: 30}
lift: {model: wake}
mode: 1
