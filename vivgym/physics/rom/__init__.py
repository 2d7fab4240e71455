"""The Galerkin reduced-order model (ROM, paper Eq. 38) and its integrators.

- :mod:`~vivgym.physics.rom.equations` — the equations: parameter vector (layout), linear and
  cubic terms, right-hand side, linear matrix, energy;
- :mod:`~vivgym.physics.rom.lawson` — the fast batched fourth-order Lawson integrator;
- :mod:`~vivgym.physics.rom.reference` — scipy ``solve_ivp`` reference integration.

The matrix exponential the Lawson method uses is in :mod:`vivgym.physics.linalg`.
"""

from vivgym.physics.rom.equations import (
    HEAD,
    RomParameters,
    cubic_terms,
    energy,
    flow_damping,
    linear_matrix,
    linear_terms,
    rhs,
    rom_parameters,
    state_size,
)
from vivgym.physics.rom.lawson import DEFAULT_STEPS_PER_PERIOD, LawsonBatch, step_size
from vivgym.physics.rom.reference import integrate_reference

__all__ = [
    "DEFAULT_STEPS_PER_PERIOD",
    "HEAD",
    "LawsonBatch",
    "RomParameters",
    "cubic_terms",
    "energy",
    "flow_damping",
    "integrate_reference",
    "linear_matrix",
    "linear_terms",
    "rhs",
    "rom_parameters",
    "state_size",
    "step_size",
]
