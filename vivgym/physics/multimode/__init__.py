"""The multi-mode model: the Galerkin ROM on ``K`` coupled modes with the wake projected on
the same modes, its batched integrator, and its multiple-scales slow flow.

- :mod:`~vivgym.physics.multimode.basis` — the modes and their integrals;
- :mod:`~vivgym.physics.multimode.equations` — the ROM (parameters, linear and cubic terms,
  energy);
- :mod:`~vivgym.physics.multimode.sine_wake` — the wake saturation on a bare span's sines,
  by the cosine series of ``Q²`` instead of the tensor;
- :mod:`~vivgym.physics.multimode.lawson` — the batched Lawson-RK4 integrator;
- :mod:`~vivgym.physics.multimode.slowflow` — the slow flow;
- :mod:`~vivgym.physics.multimode.condensation` — dampers as point impedances on a band of
  sines, the modes outside the band condensed (the slow flow with dampers, and the ROM's
  matched dampers);
- :mod:`~vivgym.physics.multimode.steady` — its steady states: relative equilibria, and
  settling from a seed;
- :mod:`~vivgym.physics.multimode.orbit` — its relative periodic orbits (two modes
  beating).

For ``K = 1`` each reduces to the single-mode model of :mod:`vivgym.physics.rom` and
:mod:`vivgym.physics.slowflow` (tested to round-off).
"""
