"""The Galerkin reduced-order model (ROM) of cable, absorbers and wake (paper Eq. 38).

Energy (weak) form of ``../shared/physics.md`` §3, with ``w = Y(ξ) y(τ)``, ``Q = Y(ξ) q(τ)``::

    M ÿ + d ẏ + K y + κ y³ + Σ_p Y_p R_p = f_L b1 q
    α2p v̈_p = R_p,          R_p = k_p r_p + γ_p r_p³ + c_p ṙ_p,   r_p = Y_p y − v_p
    q̈ = ω̄_s G (C_L0² − 4 (b12/b1) q²) q̇ − ω̄_s² q + ω̄_s F̄ ẏ

    M = b1 + Σ α1p Y_p²,  d = 2 μ̄ b1 + 2 f_L ᾱ b1 / ω̄_s,  K = ∫Y''² + 2 s² b2,  κ = λ b2² / 2

State ``x = (y, ẏ, q, q̇, v_1, v̇_1, …, v_n, v̇_n)``. With the sinusoidal lift of paper Fig. 7 the
wake equation becomes ``q̈ = −ω̄_s² q`` with ``q(0) = q0, q̇(0) = 0``, i.e. ``q = q0 cos ω̄_s τ``.

The right-hand side is split into a linear part and a cubic part, each written once in
:func:`linear_terms` and :func:`cubic_terms`; the full right-hand side is their sum and the
linear matrix used by the exponential integrator is built from :func:`linear_terms` itself.
Parameters travel as a flat float64 vector (layout :data:`HEAD` + 5 per absorber) so that a
batch of trajectories with different parameters is one 2-D array.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numba
import numpy as np
from numpy.typing import ArrayLike, NDArray

from vivgym.params import System
from vivgym.physics.basis import ModalBasis

__all__ = [
    "ABSORBER_STRIDE",
    "A_C",
    "A_GAMMA",
    "A_INV_ALPHA2",
    "A_K",
    "A_Y",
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
    "RomParameters",
    "cubic_terms",
    "energy",
    "flow_damping",
    "linear_matrix",
    "linear_terms",
    "rhs",
    "rom_parameters",
    "state_size",
]


HEAD = 11
"""Number of leading entries of the parameter vector before the per-absorber blocks."""
# Layout: 0 1/M, 1 d, 2 K, 3 κ, 4 f_L b1, 5 ω̄_s, 6 G, 7 C_L0², 8 4 b12/b1, 9 F̄, 10 wake on (1/0);
# absorber p at HEAD + 5p: Y_p, 1/α2p, k_p, γ_p, c_p. (No division and no literal constant in
# the kernels, so that they compile to pure float32 arithmetic for float32 arrays.)
(P_INV_MASS, P_DAMPING, P_STIFFNESS, P_KAPPA, P_LIFT, P_OMEGA_S, P_G, P_CL0_SQ, P_WAKE_RATIO,
 P_F, P_WAKE) = range(HEAD)
"""Names of the head entries of the parameter vector (``1/M``, ``d``, ``K``, ``κ``, ``f_L b1``,
``ω̄_s``, ``G``, ``C_L0²``, ``4 b12/b1``, ``F̄``, wake on)."""
ABSORBER_STRIDE = 5
"""Entries per absorber block; absorber ``p``'s block starts at ``HEAD + ABSORBER_STRIDE p``."""
A_Y, A_INV_ALPHA2, A_K, A_GAMMA, A_C = range(ABSORBER_STRIDE)
"""Offsets in an absorber block: ``Y_p``, ``1/α2p``, ``k_p``, ``γ_p``, ``c_p``."""
X_Y, X_DY, X_Q, X_DQ, X_ABSORBERS = range(5)
"""Indices of the state ``x``: ``y``, ``ẏ``, ``q``, ``q̇``; absorber ``p``'s ``v_p`` at
``X_ABSORBERS + 2p``, ``v̇_p`` next."""


@numba.njit(cache=True)
def flow_damping(structural: float, stall_gain: float, omega_s: float) -> float:
    """Modal damping ``d = 2μ̄ b1 + 2 f_L ᾱ b1/ω̄_s`` from its structural part ``2μ̄ b1``, the
    stall gain ``2 f_L ᾱ b1`` and the shedding frequency ``ω̄_s`` (the stall term of Eq. 9a)."""
    return structural + stall_gain / omega_s


def state_size(n_absorbers: int) -> int:
    """Length ``4 + 2n`` of the ROM state vector."""
    return 4 + 2 * n_absorbers


@dataclass(frozen=True)
class RomParameters:
    """Explicit, physical parameters of the ROM right-hand side.

    Attributes
    ----------
    modal_mass : float
        ``M = b1 + Σ α1p Y_p²``.
    damping : float
        ``d = 2 μ̄ b1 + 2 f_L ᾱ b1/ω̄_s`` (structural plus stall damping).
    stall_gain : float
        ``2 f_L ᾱ b1``, so that the stall part of ``damping`` is ``stall_gain/ω̄_s``.
    stiffness : float
        ``K = ∫Y''² + 2 s² b2``.
    kappa : float
        Mid-plane stretching ``κ = λ b2²/2``.
    lift_gain : float
        ``f_L b1``, the modal lift per unit ``q``.
    omega_s : float
        Shedding frequency ``ω̄_s``.
    G, C_L0, F : float
        Wake-oscillator parameters (physical).
    wake_ratio : float
        ``b12/b1``.
    wake : bool
        Van der Pol wake (``True``) or harmonic ``q`` (sinusoidal lift, ``False``).
    y_absorbers, alpha2, k, gamma, c : ndarray, shape (n,)
        Mode amplitude at each absorber and the absorber's suspended mass, linear and cubic
        stiffness and damping.
    """

    modal_mass: float
    damping: float
    stall_gain: float
    stiffness: float
    kappa: float
    lift_gain: float
    omega_s: float
    G: float
    C_L0: float
    F: float
    wake_ratio: float
    wake: bool
    y_absorbers: NDArray[np.float64]
    alpha2: NDArray[np.float64]
    k: NDArray[np.float64]
    gamma: NDArray[np.float64]
    c: NDArray[np.float64]

    @property
    def n_absorbers(self) -> int:
        """Number of absorbers."""
        return len(self.y_absorbers)

    @property
    def vector(self) -> NDArray[np.float64]:
        """The flat parameter vector of the kernels."""
        head = [1.0 / self.modal_mass, self.damping, self.stiffness, self.kappa, self.lift_gain,
                self.omega_s, self.G, self.C_L0 ** 2, 4.0 * self.wake_ratio, self.F,
                1.0 if self.wake else 0.0]
        blocks = np.stack([self.y_absorbers, 1.0 / self.alpha2, self.k, self.gamma, self.c], axis=1)
        return np.concatenate([np.array(head, dtype=float), blocks.ravel()])

    def with_absorber_settings(self, k: ArrayLike | None = None,
                               c: ArrayLike | None = None,
                               gamma: ArrayLike | None = None) -> RomParameters:
        """Retune absorbers without recomputing the basis (``k_p`` enters only via ``R_p``)."""
        n = self.n_absorbers
        changes = {}
        for name, value in (("k", k), ("c", c), ("gamma", gamma)):
            if value is not None:
                arr = np.broadcast_to(np.asarray(value, dtype=float), (n,)).copy()
                if not np.all(np.isfinite(arr)) or np.any(arr < 0.0):
                    raise ValueError(f"{name}: absorber settings must be finite and >= 0, "
                                     f"got {arr.tolist()}")
                changes[name] = arr
        return dataclasses.replace(self, **changes)


def rom_parameters(system: System, basis: ModalBasis, omega_s: float) -> RomParameters:
    """Assemble the ROM parameters of a system on a given basis at shedding frequency ``ω̄_s``.

    Parameters
    ----------
    system : System
        Parameter set; starred values are converted with :meth:`System.physical`.
    basis : ModalBasis
        The Galerkin mode (may have been computed for other absorber settings).
    omega_s : float
        Shedding frequency ``ω̄_s > 0``.
    """
    if not omega_s > 0.0:
        raise ValueError(f"omega_s: must be > 0, got {omega_s!r}")
    phys = system.physical()
    cab, wake = phys.cable, phys.wake
    absorbers = phys.absorbers
    if len(absorbers) != len(basis.y_absorbers):
        raise ValueError("basis: computed for a different number of absorbers")
    y_p = np.asarray(basis.y_absorbers, dtype=float)
    alpha1 = np.array([a.alpha1 for a in absorbers], dtype=float)
    return RomParameters(
        modal_mass=basis.b1 + float(np.sum(alpha1 * y_p ** 2)),
        damping=flow_damping(2.0 * cab.mu * basis.b1, 2.0 * cab.f_L * cab.alpha * basis.b1,
                             float(omega_s)),
        stall_gain=2.0 * cab.f_L * cab.alpha * basis.b1,
        stiffness=basis.b3 + 2.0 * cab.s ** 2 * basis.b2,
        kappa=0.5 * cab.lam * basis.b2 ** 2,
        lift_gain=cab.f_L * basis.b1,
        omega_s=float(omega_s),
        G=wake.G,
        C_L0=wake.C_L0,
        F=wake.F,
        wake_ratio=basis.b12 / basis.b1,
        wake=phys.lift.model == "wake",
        y_absorbers=y_p,
        alpha2=np.array([a.alpha2 for a in absorbers], dtype=float),
        k=np.array([a.k for a in absorbers], dtype=float),
        gamma=np.array([a.gamma for a in absorbers], dtype=float),
        c=np.array([a.c for a in absorbers], dtype=float),
    )


@numba.njit(cache=True, inline="always")
def linear_terms(x: NDArray, p: NDArray, out: NDArray, columns: int, n: int) -> None:
    """Write the linear part of ``ẋ`` into ``out`` (every term but the cubic ones).

    Parameters
    ----------
    x : ndarray, shape (d, C)
        ``C`` states as columns.
    p : ndarray, shape (P, C)
        Their parameter vectors as columns.
    out : ndarray, shape (d, C)
        Output, overwritten.
    columns, n : int
        ``C`` and the number of absorbers, passed explicitly so that a caller compiled for
        fixed values gets constant loop bounds.
    """
    for b in range(columns):
        out[1, b] = p[4, b] * x[2, b] - p[1, b] * x[1, b] - p[2, b] * x[0, b]
    for i in range(n):
        base = HEAD + 5 * i
        for b in range(columns):
            yp = p[base, b]
            r = yp * x[0, b] - x[4 + 2 * i, b]
            rd = yp * x[1, b] - x[5 + 2 * i, b]
            reaction = p[base + 2, b] * r + p[base + 4, b] * rd
            out[1, b] -= yp * reaction
            out[4 + 2 * i, b] = x[5 + 2 * i, b]
            out[5 + 2 * i, b] = reaction * p[base + 1, b]
    for b in range(columns):
        ws = p[5, b]
        out[0, b] = x[1, b]
        out[1, b] *= p[0, b]
        out[2, b] = x[3, b]
        out[3, b] = (p[10, b] * ws * (p[6, b] * p[7, b] * x[3, b] + p[9, b] * x[1, b])
                     - ws * ws * x[2, b])


@numba.njit(cache=True, inline="always")
def cubic_terms(x: NDArray, p: NDArray, out: NDArray, columns: int, n: int) -> None:
    """Write the cubic part of ``ẋ`` (stretching, absorber cubic springs, wake saturation).

    Same layout as :func:`linear_terms`. Only the velocity rows 1, 3, 5, … are nonzero.
    """
    for b in range(columns):
        y = x[0, b]
        out[0, b] = 0.0
        out[1, b] = -p[3, b] * y * y * y
        out[2, b] = 0.0
        q = x[2, b]
        out[3, b] = -(p[10, b] * p[5, b] * p[6, b] * p[8, b]) * q * q * x[3, b]
    for i in range(n):
        base = HEAD + 5 * i
        for b in range(columns):
            yp = p[base, b]
            r = yp * x[0, b] - x[4 + 2 * i, b]
            reaction = p[base + 3, b] * r * r * r
            out[1, b] -= yp * reaction
            out[4 + 2 * i, b] = 0.0
            out[5 + 2 * i, b] = reaction * p[base + 1, b]
    for b in range(columns):
        out[1, b] *= p[0, b]


@numba.njit(cache=True)
def rhs(x: NDArray, p: NDArray) -> NDArray:
    """Full right-hand side ``ẋ = f(x; p)`` for one state ``x`` (shape ``(d,)``) or a batch of
    states as columns (shape ``(d, C)`` with ``p`` of shape ``(P, C)``)."""
    x2 = x.reshape((x.shape[0], -1))
    p2 = p.reshape((p.shape[0], -1))
    out = np.empty_like(x2)
    tmp = np.empty_like(x2)
    n = (p.shape[0] - HEAD) // 5
    linear_terms(x2, p2, out, x2.shape[1], n)
    cubic_terms(x2, p2, tmp, x2.shape[1], n)
    out += tmp
    return out.reshape(x.shape)


def linear_matrix(p: NDArray) -> NDArray[np.float64]:
    """The matrix ``L`` of the linear part, ``L x = linear_terms(x)``, built column by column.

    Parameters
    ----------
    p : ndarray, shape (P,)
        One parameter vector.
    """
    p = np.ascontiguousarray(p, dtype=float)
    d = state_size((p.shape[0] - HEAD) // 5)
    units = np.eye(d)
    matrix = np.empty((d, d))
    linear_terms(units, np.repeat(p[:, None], d, axis=1), matrix, d, (d - 4) // 2)
    return matrix


def energy(x: ArrayLike, params: RomParameters) -> NDArray[np.float64]:
    """Mechanical energy ``½Mẏ² + ½Σα2p v̇_p² + ½Ky² + ¼κy⁴ + Σ(½k_p r_p² + ¼γ_p r_p⁴)``.

    Conserved when damping, stall, lift and wake coupling are zero.

    Parameters
    ----------
    x : array_like, shape (..., 4 + 2n)
        States.
    params : RomParameters
        The ROM parameters.
    """
    x = np.asarray(x, dtype=float)
    y, yd = x[..., 0], x[..., 1]
    v, vd = x[..., 4::2], x[..., 5::2]
    r = params.y_absorbers * y[..., None] - v
    return (0.5 * params.modal_mass * yd ** 2 + 0.5 * np.sum(params.alpha2 * vd ** 2, axis=-1)
            + 0.5 * params.stiffness * y ** 2 + 0.25 * params.kappa * y ** 4
            + np.sum(0.5 * params.k * r ** 2 + 0.25 * params.gamma * r ** 4, axis=-1))
