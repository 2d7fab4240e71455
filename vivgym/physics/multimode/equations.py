"""The multi-mode Galerkin ROM of cable, absorbers and wake (``../shared/physics.md`` §3, §7).

With ``w = Σ_j Y_j y_j``, ``Q = Σ_j Y_j q_j`` (the same ``K`` shapes, :mod:`.basis`), the
absorbers as point forces and their clamps as point masses, the energy (weak) form gives::

    M ÿ + D ẏ + K y + (λ/2)(yᵀS y) S y + Σ_p Y_p R_p = f_L B q
    α2p v̈_p = R_p,        R_p = k_p r_p + γ_p r_p³ + c_p ṙ_p,   r_p = Y_pᵀ y − v_p
    B q̈ − ω̄_s G (C_L0² B q̇ − 4 W(q, q, q̇)) + ω̄_s² B q = ω̄_s F̄ B ẏ + A B ÿ

    M = B + Σ α1p Y_p Y_pᵀ,   D = 2μ̄ B + 2 f_L ᾱ B/ω̄_s,   K = C + 2s² S,
    W(q, q, q̇)_i = Σ_jkl W_ijkl q_j q_k q̇_l

(``B``, ``S``, ``C``, ``W``: overlap, slope, curvature and quartic integrals). ``F̄`` is the
paper's velocity coupling, ``A`` an optional acceleration coupling (Facchinetti et al. 2004;
0 in the paper). For ``K = 1`` this is exactly :mod:`vivgym.physics.rom` (``M = b1 + Σα1p
Y_p²``, ``κ = λ b2²/2``, ``4 b12/b1``); with damping, stall, lift and both couplings off it
conserves :func:`energy`.

State ``x = (y_1, ẏ_1, …, y_K, ẏ_K, q_1, q̇_1, …, q_K, q̇_K, v_1, v̇_1, …)``: for ``K = 1`` the
layout of the single-mode ROM; velocities sit in the odd rows. Parameters travel as one flat
vector per trajectory (:func:`parameter_layout`), so that a batch with different parameters
is one 2-D array, and the model is invariant in form under a change of time unit
(:meth:`MultiModeParameters.in_time_unit`).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from functools import lru_cache

import numba
import numpy as np
from numpy.typing import ArrayLike, NDArray

from vivgym.params import System
from vivgym.physics.linalg import (
    sparse_row_dot,
    sparse_row_triple,
    sparse_row_triple_shared,
    sparse_rows,
)
from vivgym.physics.multimode.basis import MultiModeBasis

__all__ = [
    "MultiModeParameters",
    "cubic_pattern",
    "cubic_terms",
    "dense_pattern",
    "energy",
    "linear_matrix",
    "linear_terms",
    "multimode_parameters",
    "pair_products",
    "parameter_layout",
    "rhs",
    "shared_tensor_wake",
    "state_size",
    "system_parameters",
    "tensor_wake",
    "wake_block",
    "with_zero_row",
    "work_size",
]


def state_size(modes: int, n_absorbers: int) -> int:
    """Length ``4K + 2n`` of the state."""
    return 4 * modes + 2 * n_absorbers


def _pairs(modes: int) -> int:
    return modes * (modes + 1) // 2


def parameter_layout(modes: int, n_absorbers: int) -> dict[str, int]:
    """Offsets of the blocks of the flat parameter vector, and its length ``"size"``.

    Head (7): ``ω̄_s``, ``G C_L0²``, ``4G``, ``F̄`` and ``A`` (the wake ones times the wake
    switch), ``λ/2``, wake switch. Then, row-major: ``−M⁻¹K``, ``−M⁻¹D``, ``M⁻¹ f_L B``,
    ``M⁻¹S``, ``S`` (K × K each), the wake tensor ``(B⁻¹W)_{i l (jk)}`` over pairs ``j ≤ k``
    (off-diagonal pairs doubled), and per absorber ``Y_p`` (K), ``M⁻¹Y_p`` (K), ``1/α2p``,
    ``k_p``, ``γ_p``, ``c_p``.
    """
    k2 = modes * modes
    out = {"head": 0, "stiffness": 7}
    out["damping"] = out["stiffness"] + k2
    out["lift"] = out["damping"] + k2
    out["stretch"] = out["lift"] + k2
    out["slope"] = out["stretch"] + k2
    out["wake"] = out["slope"] + k2
    out["absorbers"] = out["wake"] + k2 * _pairs(modes)
    out["stride"] = 2 * modes + 4
    out["size"] = out["absorbers"] + out["stride"] * n_absorbers
    return out


@dataclass(frozen=True)
class MultiModeParameters:
    """Explicit physical parameters of the multi-mode ROM (module docstring).

    Attributes
    ----------
    mass, damping, stiffness : ndarray, shape (K, K)
        ``M``, ``D`` (structural and stall), ``K``.
    slope : ndarray, shape (K, K)
        ``S = ∫Y_i'Y_j'``.
    lam : float
        Mid-plane stretching coefficient ``λ``.
    lift : ndarray, shape (K, K)
        ``f_L B``: modal lift per unit wake coordinate.
    overlap : ndarray, shape (K, K)
        ``B``: the wake's mass matrix.
    quartic : ndarray, shape (K, K, K, K)
        ``W``.
    omega_s, G, C_L0, F, A : float
        Shedding frequency and wake parameters (``A``: acceleration coupling).
    wake : bool
        Van der Pol wake on.
    y_absorbers : ndarray, shape (n, K)
        ``Y_j(ξ_p)``.
    alpha2, k, gamma, c : ndarray, shape (n,)
        Absorbers' suspended masses, linear and cubic stiffness, damping.
    """

    mass: NDArray[np.float64]
    damping: NDArray[np.float64]
    stiffness: NDArray[np.float64]
    slope: NDArray[np.float64]
    lam: float
    lift: NDArray[np.float64]
    overlap: NDArray[np.float64]
    quartic: NDArray[np.float64]
    omega_s: float
    G: float
    C_L0: float
    F: float
    A: float
    wake: bool
    y_absorbers: NDArray[np.float64]
    alpha2: NDArray[np.float64]
    k: NDArray[np.float64]
    gamma: NDArray[np.float64]
    c: NDArray[np.float64]

    @property
    def modes(self) -> int:
        """``K``."""
        return self.mass.shape[0]

    @property
    def n_absorbers(self) -> int:
        """``n``."""
        return len(self.alpha2)

    def in_time_unit(self, unit: float) -> MultiModeParameters:
        """The same model with time measured in units of ``unit`` times the present one
        (``τ' = τ/unit``): every rate scales by ``unit`` (``D``, ``c_p``, ``ω̄_s``), every
        stiffness and force per displacement by ``unit²`` (``K``, ``λ``, ``f_L``, ``k_p``,
        ``γ_p``); ``G``, ``C_L0``, ``F̄``, ``A`` and the masses are unchanged."""
        u, u2 = float(unit), float(unit) ** 2
        return dataclasses.replace(
            self, damping=self.damping * u, stiffness=self.stiffness * u2, lam=self.lam * u2,
            lift=self.lift * u2, omega_s=self.omega_s * u, k=self.k * u2,
            gamma=self.gamma * u2, c=self.c * u)

    @property
    def vector(self) -> NDArray[np.float64]:
        """The flat parameter vector of the kernels (:func:`parameter_layout`)."""
        K, n = self.modes, self.n_absorbers
        lay = parameter_layout(K, n)
        inv_mass = np.linalg.inv(self.mass)
        on = 1.0 if self.wake else 0.0
        out = np.empty(lay["size"])
        out[:7] = [self.omega_s, on * self.G * self.C_L0 ** 2, on * 4.0 * self.G, on * self.F,
                   on * self.A, 0.5 * self.lam, on]
        for name, matrix in (("stiffness", -inv_mass @ self.stiffness),
                             ("damping", -inv_mass @ self.damping),
                             ("lift", inv_mass @ self.lift), ("stretch", inv_mass @ self.slope),
                             ("slope", self.slope)):
            out[lay[name]:lay[name] + K * K] = matrix.ravel()
        out[lay["wake"]:lay["absorbers"]] = wake_block(np.linalg.inv(self.overlap),
                                                      self.quartic)
        for p in range(n):
            base = lay["absorbers"] + lay["stride"] * p
            yp = self.y_absorbers[p]
            out[base:base + K] = yp
            out[base + K:base + 2 * K] = inv_mass @ yp
            out[base + 2 * K:base + 2 * K + 4] = [1.0 / self.alpha2[p], self.k[p],
                                                  self.gamma[p], self.c[p]]
        return out


def wake_block(inv_overlap: NDArray, quartic: NDArray) -> NDArray[np.float64]:
    """The wake tensor's block of the parameter vector: ``(B⁻¹W)_{i l (jk)}`` over pairs
    ``j ≤ k`` (off-diagonal pairs doubled), flattened row-major (:func:`parameter_layout`)."""
    wake = np.einsum("im,mjkl->iljk", inv_overlap, quartic)
    rows, cols = np.triu_indices(quartic.shape[0])
    return (wake[:, :, rows, cols] * np.where(rows == cols, 1.0, 2.0)).ravel()


def multimode_parameters(basis: MultiModeBasis, *, s: float, lam: float, mu: float,
                         f_L: float, alpha: float, omega_s: float, G: float, C_L0: float,
                         F: float, A: float = 0.0, wake: bool = True,
                         alpha1: ArrayLike = (), alpha2: ArrayLike = (), k: ArrayLike = (),
                         gamma: ArrayLike = (), c: ArrayLike = ()) -> MultiModeParameters:
    """Assemble the ROM matrices of a cable on ``basis`` (module docstring), in the paper's
    dimensionless variables (time unit ``T₀``; physical, unstarred values).

    ``mu`` is ``μ̄`` (distributed damping ``2μ̄ẇ``), ``alpha`` the stall parameter ``ᾱ``;
    absorber arrays follow ``basis.y_absorbers``' rows.
    """
    if not omega_s > 0.0:
        raise ValueError(f"omega_s: must be > 0, got {omega_s!r}")
    y_p = np.asarray(basis.y_absorbers, dtype=float)
    arrays = [np.asarray(a, dtype=float).reshape(-1) for a in (alpha1, alpha2, k, gamma, c)]
    if any(len(a) != len(y_p) for a in arrays):
        raise ValueError("absorbers: alpha1, alpha2, k, gamma and c need one entry per "
                         f"absorber of the basis ({len(y_p)})")
    a1, a2, kk, gg, cc = arrays
    B = basis.overlap
    return MultiModeParameters(
        mass=B + np.einsum("p,pi,pj->ij", a1, y_p, y_p),
        damping=(2.0 * mu + 2.0 * f_L * alpha / omega_s) * B,
        stiffness=basis.curvature + 2.0 * s * s * basis.slope,
        slope=basis.slope.copy(), lam=float(lam), lift=f_L * B, overlap=B.copy(),
        quartic=basis.quartic, omega_s=float(omega_s), G=float(G), C_L0=float(C_L0),
        F=float(F), A=float(A), wake=bool(wake), y_absorbers=y_p, alpha2=a2, k=kk,
        gamma=gg, c=cc)


@numba.njit(cache=True, inline="always")
def linear_terms(x: NDArray, p: NDArray, out: NDArray, columns: int, K: int, n: int
                 ) -> None:
    """Write the linear part of ``ẋ`` into ``out`` (shape ``(d, C)``, states as columns;
    ``p`` of shape ``(P, C)``); ``K`` modes and ``n`` absorbers passed explicitly so that a
    caller compiled for fixed values gets constant loop bounds."""
    st = 7
    dm = st + K * K
    lf = dm + K * K
    ab = st + 5 * K * K + K * K * (K * (K + 1) // 2)
    stride = 2 * K + 4
    wq = 2 * K
    va = 4 * K
    for b in range(columns):
        for i in range(K):
            acc = 0.0
            for j in range(K):
                acc += (p[st + K * i + j, b] * x[2 * j, b]
                        + p[dm + K * i + j, b] * x[2 * j + 1, b]
                        + p[lf + K * i + j, b] * x[wq + 2 * j, b])
            out[2 * i + 1, b] = acc
            out[2 * i, b] = x[2 * i + 1, b]
    for m in range(n):
        base = ab + stride * m
        for b in range(columns):
            r = -x[va + 2 * m, b]
            rd = -x[va + 2 * m + 1, b]
            for j in range(K):
                r += p[base + j, b] * x[2 * j, b]
                rd += p[base + j, b] * x[2 * j + 1, b]
            reaction = p[base + 2 * K + 1, b] * r + p[base + 2 * K + 3, b] * rd
            for i in range(K):
                out[2 * i + 1, b] -= p[base + K + i, b] * reaction
            out[va + 2 * m, b] = x[va + 2 * m + 1, b]
            out[va + 2 * m + 1, b] = reaction * p[base + 2 * K, b]
    for b in range(columns):
        ws = p[0, b]
        for i in range(K):
            out[wq + 2 * i, b] = x[wq + 2 * i + 1, b]
            out[wq + 2 * i + 1, b] = (ws * (p[1, b] * x[wq + 2 * i + 1, b]
                                            + p[3, b] * x[2 * i + 1, b])
                                      - ws * ws * x[wq + 2 * i, b]
                                      + p[4, b] * out[2 * i + 1, b])


def cubic_pattern(params: ArrayLike, K: int, n: int) -> tuple[NDArray[np.int64], ...]:
    """Index tables of the cubic terms' coefficients that are not exact zeros anywhere in a
    batch: what :func:`cubic_terms` sums (:func:`vivgym.physics.linalg.sparse_rows`).

    Parameters
    ----------
    params : array_like, shape (B, P) or (P,)
        Parameter vectors (:func:`parameter_layout`); an entry is kept where any is nonzero, so
        all-ones vectors give the dense tables.
    K, n : int
        Modes and absorbers.

    Returns
    -------
    tuple of ndarray
        ``(slope_at, slope_rows, stretch_at, stretch_rows, wake_at, wake_rows)``:
        coefficient rows of ``S`` and ``M⁻¹S`` (``y_j`` rows ``2j``) per mode ``i``, and of the
        wake tensor ``(B⁻¹W)_{i m (jk)}`` with its rows (pair ``jk`` of
        :func:`pair_products`, ``q̇_m`` at ``2K + 2m + 1``). Padding points at row ``P``,
        which the caller appends as zeros (:func:`with_zero_row`).
    """
    params = np.atleast_2d(np.asarray(params, dtype=float))
    lay = parameter_layout(K, n)
    kept = np.any(params != 0.0, axis=0)
    zero = params.shape[1]
    i, j = np.indices((K, K))
    tables: list[NDArray[np.int64]] = []
    for name in ("slope", "stretch"):
        at = lay[name] + K * i + j
        tables.extend(sparse_rows(kept[at], at, 2 * j, zero))
    pairs = _pairs(K)
    i, m, q = np.indices((K, K, pairs))
    at = (lay["wake"] + (K * i + m) * pairs + q).reshape(K, K * pairs)
    rows = np.stack([q, 2 * K + 2 * m + 1], axis=-1).reshape(K, K * pairs, 2)
    tables.extend(sparse_rows(kept[at], at, rows, zero))
    return tuple(tables)


def with_zero_row(p: NDArray) -> NDArray[np.float64]:
    """``p`` (shape ``(P, …)``) with a row of zeros appended: the padding row of
    :func:`cubic_pattern`'s tables."""
    return np.concatenate([p, np.zeros((1, *p.shape[1:]), dtype=p.dtype)])


@numba.njit(cache=True, inline="always")
def pair_products(x: NDArray, out: NDArray, columns: int, K: int) -> None:
    """``out[(jk), :] = q_j q_k`` over pairs ``j ≤ k`` in row-major order (the wake tensor's
    last index)."""
    wq = 2 * K
    q = 0
    for j in range(K):
        for k in range(j, K):
            for b in range(columns):
                out[q, b] = x[wq + 2 * j, b] * x[wq + 2 * k, b]
            q += 1


@numba.njit(cache=True, inline="always")
def _tensor_wake(x: NDArray, c: NDArray, pattern: tuple, work: NDArray, out: NDArray,
                 columns: int, K: int, row_sum) -> None:
    pair_products(x, work, columns, K)
    wake_at, wake_rows = pattern[4], pattern[5]
    for i in range(K):
        saturation = out[2 * K + 2 * i + 1]
        for b in range(columns):
            saturation[b] = 0.0
        row_sum(c, wake_at, wake_rows, work, x, i, saturation, columns)


@numba.njit(cache=True, inline="always")
def tensor_wake(x: NDArray, c: NDArray, pattern: tuple, work: NDArray, out: NDArray,
                columns: int, K: int) -> None:
    """``out[2K + 2i + 1] = Σ_(m, jk) (B⁻¹W)_{i m (jk)} q_j q_k q̇_m`` over the nonzero
    coefficients of :func:`cubic_pattern`, read per column from ``c`` (``p`` itself): a
    ``wake_form`` of :func:`cubic_terms`."""
    _tensor_wake(x, c, pattern, work, out, columns, K, sparse_row_triple)


@numba.njit(cache=True, inline="always")
def shared_tensor_wake(x: NDArray, c: NDArray, pattern: tuple, work: NDArray, out: NDArray,
                       columns: int, K: int) -> None:
    """As :func:`tensor_wake` with the tensor the same for every column: ``c`` one column of
    ``p`` (shape ``(P + 1,)``)."""
    _tensor_wake(x, c, pattern, work, out, columns, K, sparse_row_triple_shared)


@numba.njit(cache=True, inline="always")
def cubic_terms(x: NDArray, p: NDArray, out: NDArray, columns: int, K: int, n: int,
                pattern: tuple, work: NDArray, wake: object, wake_form) -> None:
    """Write the cubic part of ``ẋ`` (stretching, absorber cubic springs, wake saturation;
    layout as :func:`linear_terms`). Only the velocity rows are nonzero.

    ``p`` (shape ``(P + 1, C)``) ends in a row of zeros (:func:`with_zero_row`);
    ``pattern`` holds the tables of :func:`cubic_pattern` (sums over them skip exact zeros
    only); ``work`` is scratch of :func:`work_size` rows. The wake saturation's sums
    ``Σ W q q q̇`` are written by ``wake_form(x, wake, pattern, work, out, columns, K)``:
    :func:`tensor_wake` with ``wake = p``, :func:`shared_tensor_wake` with one column of
    ``p`` when the tensor is the same for the whole batch, or, on a sine basis,
    :func:`~vivgym.physics.multimode.sine_wake.sine_wake_sum` with its tables.
    """
    slope_at, slope_rows, stretch_at, stretch_rows = pattern[0], pattern[1], pattern[2], \
        pattern[3]
    pairs = K * (K + 1) // 2
    ab = 7 + 5 * K * K + K * K * pairs
    stride = 2 * K + 4
    wq = 2 * K
    va = 4 * K
    tension = work[pairs + K]  # yᵀSy, the stretching's extra tension over λ/2
    for b in range(columns):
        tension[b] = 0.0
    for i in range(K):
        sy = work[pairs + i]  # (S y)_i
        for b in range(columns):
            sy[b] = 0.0
        sparse_row_dot(p, slope_at, slope_rows, x, i, sy, columns)
        for b in range(columns):
            tension[b] += x[2 * i, b] * sy[b]
    for i in range(K):
        force = out[2 * i + 1]
        for b in range(columns):
            out[2 * i, b] = 0.0
            force[b] = 0.0
        sparse_row_dot(p, stretch_at, stretch_rows, x, i, force, columns)
        for b in range(columns):
            force[b] *= -p[5, b] * tension[b]
    for m in range(n):
        base = ab + stride * m
        for b in range(columns):
            r = -x[va + 2 * m, b]
            for j in range(K):
                r += p[base + j, b] * x[2 * j, b]
            reaction = p[base + 2 * K + 2, b] * r * r * r
            for i in range(K):
                out[2 * i + 1, b] -= p[base + K + i, b] * reaction
            out[va + 2 * m, b] = 0.0
            out[va + 2 * m + 1, b] = reaction * p[base + 2 * K, b]
    wake_form(x, wake, pattern, work, out, columns, K)  # the stretching's work is done
    for i in range(K):
        saturation = out[wq + 2 * i + 1]
        for b in range(columns):
            out[wq + 2 * i, b] = 0.0
            saturation[b] = -p[0, b] * p[2, b] * saturation[b] + p[4, b] * out[2 * i + 1, b]


def work_size(K: int) -> int:
    """Rows of :func:`cubic_terms`' scratch: the pair products, ``S y`` and ``yᵀSy``, or the
    ``K² + 1`` frequencies of the sine basis's wake form, whichever is more."""
    return max(_pairs(K) + K + 1, K * K + 1)


@lru_cache(maxsize=64)
def dense_pattern(K: int, n: int) -> tuple[NDArray[np.int64], ...]:
    """:func:`cubic_pattern` keeping every coefficient: the dense computation."""
    return cubic_pattern(np.ones(parameter_layout(K, n)["size"]), K, n)


@numba.njit(cache=True)
def _rhs(x: NDArray, p: NDArray, K: int, n: int, pattern: tuple, work: NDArray) -> NDArray:
    out = np.empty_like(x)
    tmp = np.empty_like(x)
    linear_terms(x, p, out, x.shape[1], K, n)
    cubic_terms(x, p, tmp, x.shape[1], K, n, pattern, work, p, tensor_wake)
    out += tmp
    return out


def rhs(x: ArrayLike, p: ArrayLike, K: int, n: int) -> NDArray[np.float64]:
    """Full right-hand side ``ẋ = f(x; p)`` for one state (shape ``(d,)``) or states as
    columns (shape ``(d, C)`` with ``p`` of shape ``(P, C)``), summing every coefficient
    (:func:`dense_pattern`): the reference the integrator's sparse sums are tested against."""
    x = np.asarray(x, dtype=float)
    p = np.asarray(p, dtype=float)
    x2 = np.ascontiguousarray(x.reshape((x.shape[0], -1)))
    p2 = with_zero_row(np.ascontiguousarray(p.reshape((p.shape[0], -1))))
    if p2.shape[1] != x2.shape[1]:
        p2 = np.ascontiguousarray(np.broadcast_to(p2, (p2.shape[0], x2.shape[1])))
    work = np.empty((work_size(K), x2.shape[1]))
    return _rhs(x2, p2, K, n, dense_pattern(K, n), work).reshape(x.shape)


def linear_matrix(p: NDArray, K: int, n: int) -> NDArray[np.float64]:
    """The matrix ``L`` with ``L x = linear_terms(x)`` for one parameter vector ``p``."""
    p = np.ascontiguousarray(p, dtype=float)
    d = state_size(K, n)
    matrix = np.empty((d, d))
    linear_terms(np.eye(d), np.repeat(p[:, None], d, axis=1), matrix, d, K, n)
    return matrix


def energy(x: ArrayLike, params: MultiModeParameters) -> NDArray[np.float64]:
    """``½ẏᵀMẏ + ½Σα2p v̇_p² + ½yᵀKy + (λ/8)(yᵀSy)² + Σ(½k_p r_p² + ¼γ_p r_p⁴)``, conserved
    with damping, stall, lift and the couplings off."""
    x = np.asarray(x, dtype=float)
    K = params.modes
    y, yd = x[..., 0:2 * K:2], x[..., 1:2 * K:2]
    v, vd = x[..., 4 * K::2], x[..., 4 * K + 1::2]
    r = y @ params.y_absorbers.T - v
    quad = np.einsum("...i,ij,...j->...", y, params.slope, y)
    return (0.5 * np.einsum("...i,ij,...j->...", yd, params.mass, yd)
            + 0.5 * np.sum(params.alpha2 * vd ** 2, axis=-1)
            + 0.5 * np.einsum("...i,ij,...j->...", y, params.stiffness, y)
            + params.lam / 8.0 * quad ** 2
            + np.sum(0.5 * params.k * r ** 2 + 0.25 * params.gamma * r ** 4, axis=-1))


def system_parameters(system: System, basis: MultiModeBasis, omega_s: float
                      ) -> MultiModeParameters:
    """:func:`multimode_parameters` of a paper parameter set (starred values converted with
    :meth:`System.physical`), the multi-mode counterpart of
    :func:`vivgym.physics.rom.rom_parameters`."""
    phys = system.physical()
    cab, wake, absorbers = phys.cable, phys.wake, phys.absorbers
    if len(absorbers) != len(basis.y_absorbers):
        raise ValueError("basis: computed for a different number of absorbers")
    return multimode_parameters(
        basis, s=cab.s, lam=cab.lam, mu=cab.mu, f_L=cab.f_L, alpha=cab.alpha,
        omega_s=omega_s, G=wake.G, C_L0=wake.C_L0, F=wake.F,
        wake=phys.lift.model == "wake",
        alpha1=[a.alpha1 for a in absorbers], alpha2=[a.alpha2 for a in absorbers],
        k=[a.k for a in absorbers], gamma=[a.gamma for a in absorbers],
        c=[a.c for a in absorbers])
