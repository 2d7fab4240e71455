"""The Galerkin reduced-order model (ROM, paper Eq. 38) and its integrators.

- :mod:`~vivgym.physics.rom.equations` — the equations: parameter vector (layout), linear and
  cubic terms, right-hand side, linear matrix, energy;
- :mod:`~vivgym.physics.rom.lawson` — the fast batched fourth-order Lawson integrator;
- :mod:`~vivgym.physics.rom.reference` — scipy ``solve_ivp`` reference integration.

The matrix exponential the Lawson method uses is in :mod:`vivgym.physics.linalg`.
"""

from vivgym.physics.rom.equations import (
    A_C,
    A_GAMMA,
    A_INV_ALPHA2,
    A_K,
    A_Y,
    ABSORBER_STRIDE,
    HEAD,
    P_CL0_SQ,
    P_DAMPING,
    P_F,
    P_G,
    P_INV_MASS,
    P_KAPPA,
    P_LIFT,
    P_OMEGA_S,
    P_STIFFNESS,
    P_WAKE,
    P_WAKE_RATIO,
    X_ABSORBERS,
    X_DQ,
    X_DY,
    X_Q,
    X_Y,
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
    "ABSORBER_STRIDE",
    "A_C",
    "A_GAMMA",
    "A_INV_ALPHA2",
    "A_K",
    "A_Y",
    "DEFAULT_STEPS_PER_PERIOD",
    "HEAD",
    "P_CL0_SQ",
    "P_DAMPING",
    "P_F",
    "P_G",
    "P_INV_MASS",
    "P_KAPPA",
    "P_LIFT",
    "P_OMEGA_S",
    "P_STIFFNESS",
    "P_WAKE",
    "P_WAKE_RATIO",
    "X_ABSORBERS",
    "X_DQ",
    "X_DY",
    "X_Q",
    "X_Y",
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
