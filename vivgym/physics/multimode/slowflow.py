"""The multiple-scales slow flow of the multi-mode ROM, and its steady states.

The ``K`` structural modes of the ROM's undamped linear structure nearest its basis
frequencies (cable part ``u_j``, normalised to ``u_j[j] = 1``, suspended masses ``φ_pj``;
for an exact-mode basis ``u_j = e_j`` and ``φ_pj = Ψ_p(ω_j) Y_j(ξ_p)``) are orthogonal in the
full mass, with modal masses ``m_j``. The cable is expanded about one frequency ``Ω`` (the
basis frequency nearest ``ω̄_s``), ``y = Σ_j u_j (A_j e^{iΩτ} + c.c.)``, the wake about
``ω̄_s``, ``q = B e^{iω̄_s τ} + c.c.``; in the frame of ``ω̄_s`` (``Ã = A e^{−i(ω̄_s−Ω)τ}``,
written ``A`` below) first-order averaging gives::

    A_j' = −iΔ_j A_j − Σ_k D̂_jk A_k/(2m_j) + i N_j(A)/(2Ω m_j) − i Σ_k L̂_jk B_k/(2Ω m_j)
    B'   = (ω̄_s G/2)(C_L0² B − 4 B⁻¹W(B, B, B̄)) + i w B + (F̄/2) Ω Σ_k u_k A_k
           + (i A/(2ω̄_s)) Ω² Σ_k u_k A_k

    Δ_j = ω̄_s − Ω − (ω_j² − Ω²)/(2Ω),   D̂ = UᵀDU + Σ_p c_p ρ_p ρ_pᵀ,   L̂ = Uᵀ f_L B,
    ρ_pj = Y_pᵀu_j − φ_pj,
    N(A) = (λ/2)[(AᵀŜA) ŜĀ + 2 (A^HŜA) ŜA] + Σ_p 3γ_p |ρ_pᵀA|² (ρ_pᵀA) ρ_p,   Ŝ = UᵀSU

with ``w = −ω̄_s (G C_L0²)²/16`` the wake's second-order limit-cycle phase rate (the default of
:mod:`vivgym.physics.slowflow`). A mode off ``Ω`` keeps its exact linear detuning
``(ω_j² − Ω²)/(2Ω)`` (the neighbours of the band are 1 % apart, and the square of that is a
tenth of a conductor's damping rate: a first-order ``ω_j − Ω`` would favour one side).
For ``K = 1`` this is exactly the single-mode slow flow of
:mod:`vivgym.physics.slowflow` (tested). The flow is invariant under a common phase shift of
``(A, B)``; its steady states are relative equilibria ``(A, B) e^{iντ}``, whose response
frequency is ``ω̄_s + ν``. More than one may be stable at the same wind (one per mode that can
lock in): which one the system sits on depends on where it comes from, the hysteresis of a
wind sweep. Steady states: :mod:`vivgym.physics.multimode.steady`.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numba
import numpy as np
from numpy.typing import ArrayLike, NDArray

from vivgym.physics.multimode.equations import MultiModeParameters
from vivgym.physics.multimode.sine_wake import (
    NO_SERIES,
    basis_sine_numbers,
    series_contraction,
    sine_wake_tables,
)

__all__ = ["SlowFlowModel", "absorber_dynamic_stiffness", "coupled_modes",
           "free_wake_phase_rate", "slow_flow_model", "slow_jacobian", "slow_rhs",
           "suspended_stiffness"]


@dataclass(frozen=True)
class SlowFlowModel:
    """Coefficients of the multi-mode slow flow (module docstring), physical units, in the
    form ``A' = −Λ A − i L B + i Γ N(A)``, ``B' = …`` of :func:`slow_rhs`.

    Attributes
    ----------
    omegas, modal_masses : ndarray, shape (K,)
        ``ω_j``, ``m_j`` of the structural modes (for the impedance form: the basis
        frequencies and the diagonal of ``M``).
    cable : ndarray, shape (K, K)
        ``U``: column ``j`` is mode ``j``'s cable part in the basis coordinates (identity
        in the impedance form, whose amplitudes are the basis coordinates).
    omega_s, expansion : float
        ``ω̄_s`` and the expansion frequency ``Ω``.
    linear : ndarray, shape (K, K), complex
        ``Λ``: ``iΔ_j δ_jk + D̂_jk/(2m_j)`` (modal form), or
        ``i(ω̄_s − Ω) + (2iΩM)⁻¹ Z(Ω)`` (impedance form).
    lift : ndarray, shape (K, K)
        ``L``: ``L̂_jk/(2Ω m_j)``, or ``(2ΩM)⁻¹ f_L B``.
    gain : ndarray, shape (K, K)
        ``Γ``: ``δ_jk/(2Ω m_j)``, or ``(2ΩM)⁻¹``.
    stretch : ndarray, shape (K, K)
        ``Ŝ``; ``half_lambda`` is ``λ/2``.
    relative : ndarray, shape (n, K)
        ``ρ_pj``; ``cubic_gain`` (n,) is ``3γ_p`` (modal form only).
    wake_gain, cl0_sq, wake_phase : float
        ``ω̄_s G/2``, ``C_L0²``, ``w`` (all 0 without wake).
    wake_tensor : ndarray, shape (K, K, K, K)
        ``4 B⁻¹W``.
    feedback : ndarray, shape (K, K), complex
        ``(F̄/2) Ω u_k + (iA/(2ω̄_s)) Ω² u_k`` as columns ``k``.
    wake : bool
        Van der Pol wake on.
    form : str
        ``"modal"`` or ``"impedance"`` (:func:`slow_flow_model`), or ``"condensed"`` (the
        impedance form on a sine band with condensed point impedances,
        :func:`vivgym.physics.multimode.condensation.condensed_slow_flow`).
    sine_numbers : ndarray of int, shape (K,), optional
        The mode numbers when the basis is the bare span's sines: the wake saturation is
        then summed by the cosine series of :mod:`vivgym.physics.multimode.sine_wake`
        instead of over the tensor's entries.
    """

    omegas: NDArray[np.float64]
    modal_masses: NDArray[np.float64]
    cable: NDArray[np.float64]
    omega_s: float
    expansion: float
    linear: NDArray[np.complex128]
    lift: NDArray[np.float64]
    gain: NDArray[np.float64]
    stretch: NDArray[np.float64]
    half_lambda: float
    relative: NDArray[np.float64]
    cubic_gain: NDArray[np.float64]
    wake_gain: float
    cl0_sq: float
    wake_phase: float
    wake_tensor: NDArray[np.float64]
    feedback: NDArray[np.complex128]
    wake: bool
    form: str = "modal"
    sine_numbers: NDArray[np.int64] | None = None

    @property
    def modes(self) -> int:
        """``K``."""
        return len(self.omegas)

    @property
    def slowest_decay_rate(self) -> float:
        """The smallest real part of ``Λ``'s eigenvalues: the slowest linear decay of the
        cable (``min Re Λ_jj`` when ``Λ`` is diagonal; with dampers, ``M⁻¹`` couples the modes
        and a diagonal entry can even be negative while every eigenvalue decays)."""
        return float(np.min(np.linalg.eigvals(self.linear).real))

    @property
    def detuning(self) -> NDArray[np.float64]:
        """``Im Λ_jj``: each mode's detuning from ``ω̄_s`` (``Δ_j`` of the modal form)."""
        return np.diag(self.linear).imag.copy()

    def arrays(self) -> tuple:
        """The arguments of :func:`slow_rhs` after the state (made once per model)."""
        return self._arrays

    @cached_property
    def _arrays(self) -> tuple:
        return (np.ascontiguousarray(self.linear, dtype=np.complex128),
                np.ascontiguousarray(self.lift), np.ascontiguousarray(self.gain),
                np.ascontiguousarray(self.stretch), np.ascontiguousarray(self.relative),
                self.cubic_gain * 1.0,
                np.array([self.wake_gain, self.cl0_sq, self.wake_phase, self.half_lambda,
                          float(_is_diagonal(self.linear)),
                          float(all(_is_diagonal(m) for m in (self.lift, self.gain,
                                                              self.stretch, self.feedback)))]),
                *self._sparse_wake(), np.ascontiguousarray(self.feedback), *self._series())

    def _series(self) -> tuple[tuple, float]:
        """The cosine-series tables of a sine basis and their factor ``4`` (``4 B⁻¹W``, ``B =
        I``), or empty tables."""
        if self.sine_numbers is None:
            return NO_SERIES, 0.0
        return sine_wake_tables(self.sine_numbers), 4.0 if self.wake else 0.0

    def _sparse_wake(self) -> tuple[NDArray[np.int64], NDArray[np.float64]]:
        """The wake tensor's entries ``(i, j ≤ k, m)`` above round-off (pairs ``j < k``
        doubled): most vanish for modes near a sine (``W_ijkl`` is nonzero only where
        ``i ± j ± k ± l = 0`` for sines); none on a sine basis (:meth:`_series`)."""
        K = self.modes
        if self.sine_numbers is not None:
            return np.zeros((0, 4), dtype=np.int64), np.zeros(0)
        t = self.wake_tensor
        cut = 1e-13 * max(float(np.max(np.abs(t))), 1e-300)
        i, j, k, m = np.meshgrid(*(np.arange(K),) * 4, indexing="ij")
        value = t * np.where(j == k, 1.0, 2.0)
        keep = (j <= k) & (np.abs(value) > cut)  # C order: i, then j ≤ k, then m
        return (np.stack([i[keep], j[keep], k[keep], m[keep]], axis=1).astype(np.int64),
                value[keep].astype(float))


def coupled_modes(params: MultiModeParameters, near: NDArray[np.float64]
                  ) -> tuple[NDArray, NDArray, NDArray, NDArray]:
    """The undamped structural modes of the ROM nearest the frequencies ``near`` (one each).

    Returns ``ω_j`` (K,), ``m_j`` (K,), ``U`` (K, K) and ``φ`` (n, K).
    """
    K, n = params.modes, params.n_absorbers
    yp, k = params.y_absorbers, params.k
    mass = np.zeros((K + n, K + n))
    mass[:K, :K] = params.mass
    mass[K:, K:] = np.diag(params.alpha2)
    stiff = np.zeros((K + n, K + n))
    stiff[:K, :K] = params.stiffness + np.einsum("p,pi,pj->ij", k, yp, yp)
    stiff[:K, K:] = -(yp * k[:, None]).T
    stiff[K:, :K] = stiff[:K, K:].T
    stiff[K:, K:] = np.diag(k)
    chol = np.linalg.cholesky(mass)
    inv = np.linalg.inv(chol)
    w2, vectors = np.linalg.eigh(inv @ stiff @ inv.T)
    omegas = np.sqrt(np.clip(w2, 0.0, None))
    vectors = inv.T @ vectors
    picked = []
    for j, target in enumerate(near):
        order = np.argsort(np.abs(omegas - target))
        choice = next(i for i in order if i not in picked)
        picked.append(choice)
        if abs(vectors[j, choice]) < 1e-12 * np.max(np.abs(vectors[:K, choice])):
            raise ValueError(f"the mode nearest omega {target:.6g} does not move basis mode "
                             f"{j}")
    modes = vectors[:, picked] / np.array([vectors[j, c] for j, c in enumerate(picked)])
    masses = np.einsum("ij,ik,kj->j", modes, mass, modes)
    return omegas[picked], masses, modes[:K], modes[K:]


def free_wake_phase_rate(omega_s: float, epsilon: float) -> float:
    """``w = −ω̄_s ε²/16`` (``ε = G C_L0²``): the free Van der Pol wake's second-order phase
    rate, by which its limit cycle runs slower than ``ω̄_s``."""
    return -omega_s * epsilon * epsilon / 16.0


def absorber_dynamic_stiffness(params: MultiModeParameters, omega: float
                               ) -> NDArray[np.complex128]:
    """``S_p(ω) = −κ_p α2p ω²/(κ_p − α2p ω²)``, ``κ_p = k_p + iωc_p``: the force each
    suspended absorber applies per unit harmonic displacement of its attachment point."""
    return suspended_stiffness(omega, params.alpha2, params.k, params.c)


def suspended_stiffness(omega: float, alpha2: ArrayLike, k: ArrayLike, c: ArrayLike
                        ) -> NDArray[np.complex128]:
    """``−κ α2 ω²/(κ − α2 ω²)``, ``κ = k + iωc``: the dynamic stiffness of suspended masses
    ``alpha2`` on springs ``k`` and dashpots ``c`` at ``omega`` (elementwise)."""
    kappa = np.asarray(k, dtype=float) + 1j * omega * np.asarray(c, dtype=float)
    alpha2 = np.asarray(alpha2, dtype=float)
    return -kappa * alpha2 * omega ** 2 / (kappa - alpha2 * omega ** 2)


def slow_flow_model(params: MultiModeParameters, near: NDArray[np.float64],
                    expansion: float | None = None, form: str = "modal") -> SlowFlowModel:
    """The slow flow of the ROM ``params``.

    ``form="modal"`` (module docstring): about its undamped structural modes nearest
    ``near`` (the basis frequencies), expanded about ``expansion`` (``Ω``; default the mode
    frequency nearest ``ω̄_s``, which for one mode is that mode's: the single-mode slow
    flow), absorber damping a perturbation of those modes.

    ``form="impedance"``: on the cable's basis coordinates, expanded about ``Ω = ω̄_s``
    (``expansion`` ignored), each absorber eliminated exactly by its complex dynamic
    stiffness ``S_p(Ω) = −κ_p α2p Ω²/(κ_p − α2p Ω²)``, ``κ_p = k_p + iΩc_p``::

        2iΩ M A' = −Z A − N(A) + f_L B B,    Z = K − Ω²M + iΩD + Σ_p S_p Y_p Y_pᵀ

    right for heavily damped absorbers resonating in the band (the modal form is first order
    in their damping); it needs linear absorbers (``γ_p = 0``).
    """
    ws = params.omega_s
    on = 1.0 if params.wake else 0.0
    eps = params.G * params.C_L0 ** 2
    wake_tensor = 4.0 * np.einsum("im,mjkl->ijkl", np.linalg.inv(params.overlap),
                                  params.quartic) * on
    sine = basis_sine_numbers(params.slope, params.overlap, params.quartic)
    if form == "impedance":
        if np.any(params.gamma != 0.0):
            raise ValueError("form: 'impedance' needs linear absorbers (gamma = 0)")
        big = ws
        K = params.modes
        dyn = absorber_dynamic_stiffness(params, big)
        Z = (params.stiffness - big ** 2 * params.mass + 1j * big * params.damping
             + np.einsum("p,pi,pj->ij", dyn, params.y_absorbers, params.y_absorbers))
        inv = np.linalg.inv(2.0 * big * params.mass)
        return SlowFlowModel(
            omegas=np.asarray(near, dtype=float), modal_masses=np.diag(params.mass).copy(),
            cable=np.eye(K), omega_s=ws, expansion=big,
            linear=-1j * inv @ Z, lift=inv @ params.lift, gain=inv,
            stretch=params.slope.copy(), half_lambda=0.5 * params.lam,
            relative=np.zeros((0, K)), cubic_gain=np.zeros(0),
            wake_gain=0.5 * ws * params.G * on, cl0_sq=params.C_L0 ** 2 * on,
            wake_phase=free_wake_phase_rate(ws, eps) * on, wake_tensor=wake_tensor,
            feedback=(np.eye(K) * (0.5 * params.F * big)
                      + 1j * np.eye(K) * (0.5 * params.A * big ** 2 / ws)) * on,
            wake=params.wake, form=form, sine_numbers=sine)
    if form != "modal":
        raise ValueError(f"form: must be 'modal' or 'impedance', got {form!r}")
    omegas, masses, U, phi = coupled_modes(params, np.asarray(near, dtype=float))
    big = float(omegas[np.argmin(np.abs(omegas - ws))]) if expansion is None else expansion
    rho = params.y_absorbers @ U - phi  # (n, K)
    damping = U.T @ params.damping @ U + np.einsum("p,pj,pk->jk", params.c, rho, rho)
    two_wm = 2.0 * big * masses
    detuning = ws - big - (omegas ** 2 - big ** 2) / (2.0 * big)
    feedback = (U * (0.5 * params.F * big) + 1j * U * (0.5 * params.A * big ** 2 / ws)) * on
    return SlowFlowModel(
        omegas=omegas, modal_masses=masses, cable=U, omega_s=ws, expansion=big,
        linear=1j * np.diag(detuning) + damping / (2.0 * masses[:, None]),
        lift=(U.T @ params.lift) / two_wm[:, None], gain=np.diag(1.0 / two_wm),
        stretch=U.T @ params.slope @ U, half_lambda=0.5 * params.lam,
        relative=rho, cubic_gain=3.0 * params.gamma,
        wake_gain=0.5 * ws * params.G * on, cl0_sq=params.C_L0 ** 2 * on,
        wake_phase=free_wake_phase_rate(ws, eps) * on, wake_tensor=wake_tensor,
        feedback=feedback, wake=params.wake, form=form, sine_numbers=sine)


def _is_diagonal(matrix: NDArray) -> bool:
    """Every off-diagonal entry of a square ``matrix`` is an exact zero (the bare band's
    matrices: :func:`slow_rhs` then skips them)."""
    return not np.any(matrix[~np.eye(matrix.shape[0], dtype=bool)])


@numba.njit(cache=True, inline="always")
def _stretching(a: NDArray, stretch: NDArray, sa: NDArray, diagonal: bool = False
                ) -> tuple[complex, float]:
    """``sa = ŜA`` into ``sa``; returns ``quad = AᵀŜA`` and ``herm = A^HŜA`` (real: ``Ŝ`` is
    symmetric); ``diagonal``: ``Ŝ``'s off-diagonal zeros skipped."""
    K = a.shape[0]
    for i in range(K):
        if diagonal:
            sa[i] = stretch[i, i] * a[i]
            continue
        sa[i] = 0.0
        for j in range(K):
            sa[i] += stretch[i, j] * a[j]
    quad = 0j
    herm = 0.0
    for i in range(K):
        quad += a[i] * sa[i]
        herm += (np.conj(a[i]) * sa[i]).real
    return quad, herm


@numba.njit(cache=True)
def rhs_scratch(K: int, series: tuple) -> tuple[NDArray, NDArray]:
    """Scratch of :func:`slow_rhs` for ``K`` modes and the cosine-series tables ``series``:
    five complex rows of ``K`` and the series' work column."""
    return (np.empty((5, K), dtype=np.complex128),
            np.empty((max(series[4][0], 1), 1), dtype=np.complex128))


@numba.njit(cache=True, inline="always")  # inlined: the call's cost was a quarter of a step
def slow_rhs(a: NDArray, b: NDArray, linear: NDArray, lift: NDArray, gain: NDArray,
             stretch: NDArray, relative: NDArray, cubic_gain: NDArray, scalars: NDArray,
             wake_index: NDArray, wake_value: NDArray, feedback: NDArray, series: tuple,
             series_scale: float, da: NDArray, db: NDArray, scratch: NDArray,
             work: NDArray) -> None:
    """``(A', B')`` of the slow flow into ``da``, ``db`` (complex, (K,)):
    ``A' = −ΛA − iLB + iΓN(A)``, ``B' = g(C_L0² B − T(B, B, B̄)) + iwB + Φ A``
    (:class:`SlowFlowModel`; ``scalars = (g, C_L0², w, λ/2, ·, ·)``, the last two flags
    that ``Λ``, and ``L``, ``Γ``, ``Ŝ``, ``Φ``, are diagonal, so that their zeros are skipped;
    the wake tensor ``T`` as the sparse entries of :meth:`SlowFlowModel.arrays`, plus
    ``series_scale`` times the cosine series of ``series`` on a sine basis; ``scratch`` and
    ``work`` from :func:`rhs_scratch`, so that nothing is allocated)."""
    K = a.shape[0]
    sa, force, sat, conj_b = scratch[0], scratch[1], scratch[2], scratch[3]
    diagonal = scalars[5] != 0.0
    quad, herm = _stretching(a, stretch, sa, diagonal)
    for j in range(K):
        force[j] = scalars[3] * (quad * np.conj(sa[j]) + 2.0 * herm * sa[j])
    for p in range(relative.shape[0]):
        r = 0j
        for k in range(K):
            r += relative[p, k] * a[k]
        cubic = cubic_gain[p] * (r.real * r.real + r.imag * r.imag) * r
        for j in range(K):
            force[j] += relative[p, j] * cubic
    for j in range(K):  # the dense sum's arithmetic, less its exact zeros
        acc = 0j
        if diagonal and scalars[4] != 0.0:
            acc += -linear[j, j] * a[j] - 1j * lift[j, j] * b[j] + 1j * gain[j, j] * force[j]
        elif diagonal:
            for k in range(K):
                if k == j:
                    acc += (-linear[j, k] * a[k] - 1j * lift[j, k] * b[k]
                            + 1j * gain[j, k] * force[k])
                else:
                    acc += -linear[j, k] * a[k]
        else:
            for k in range(K):
                acc += (-linear[j, k] * a[k] - 1j * lift[j, k] * b[k]
                        + 1j * gain[j, k] * force[k])
        da[j] = acc
    g, cl0_sq, phase = scalars[0], scalars[1], scalars[2]
    for i in range(K):
        sat[i] = 0.0
    for e in range(wake_value.shape[0]):
        i, j, k, m = wake_index[e, 0], wake_index[e, 1], wake_index[e, 2], wake_index[e, 3]
        sat[i] += wake_value[e] * b[j] * b[k] * np.conj(b[m])
    if series[4][0] > 0:
        for i in range(K):
            conj_b[i] = np.conj(b[i])
        summed = scratch[4:5].T  # (K, 1)
        series_contraction(b.reshape((K, 1)), 0, conj_b.reshape((K, 1)), 0, summed, 0, 1,
                           series, work, 1, K)
        for i in range(K):
            sat[i] += series_scale * summed[i, 0]
    for i in range(K):
        acc = g * (cl0_sq * b[i] - sat[i]) + 1j * phase * b[i]
        if diagonal:
            acc += feedback[i, i] * a[i]
        else:
            for k in range(K):
                acc += feedback[i, k] * a[k]
        db[i] = acc


@numba.njit(cache=True)
def slow_jacobian(a: NDArray, b: NDArray, linear: NDArray, lift: NDArray, gain: NDArray,
                  stretch: NDArray, relative: NDArray, cubic_gain: NDArray, scalars: NDArray,
                  wake_index: NDArray, wake_value: NDArray, feedback: NDArray, series: tuple,
                  series_scale: float, p: NDArray, q: NDArray) -> None:
    """The Wirtinger derivatives of :func:`slow_rhs` at ``z = (A, B)``: ``p = ∂f/∂z`` and
    ``q = ∂f/∂z̄`` (complex, ``(2K, 2K)``; ``df = p dz + q dz̄``).

    With ``sa = ŜA``, ``quad = AᵀŜA``, ``herm = A^HŜA`` (real), ``r_p = ρ_pᵀA``::

        ∂N_j/∂A_k = (λ/2)(2 sa_k s̄a_j + 2 s̄a_k sa_j + 2 herm Ŝ_jk) + Σ_p 2·3γ_p |r_p|² ρ_pj ρ_pk
        ∂N_j/∂Ā_k = (λ/2)(quad Ŝ_jk + 2 sa_j sa_k) + Σ_p 3γ_p r_p² ρ_pj ρ_pk

    and ``∂T_i/∂B_l``, ``∂T_i/∂B̄_m`` of the saturation term by term (over the tensor's entries,
    or over the cosine series of a sine basis).
    """
    K = a.shape[0]
    for i in range(2 * K):
        for j in range(2 * K):
            p[i, j] = 0.0
            q[i, j] = 0.0
    half_lambda = scalars[3]
    sa = np.empty(K, dtype=np.complex128)
    quad, herm = _stretching(a, stretch, sa)
    dn = np.empty((K, K), dtype=np.complex128)  # ∂N/∂A
    dnc = np.empty((K, K), dtype=np.complex128)  # ∂N/∂Ā
    for j in range(K):
        for k in range(K):
            dn[j, k] = half_lambda * (2.0 * sa[k] * np.conj(sa[j]) + 2.0 * np.conj(sa[k]) * sa[j]
                                      + 2.0 * herm * stretch[j, k])
            dnc[j, k] = half_lambda * (quad * stretch[j, k] + 2.0 * sa[j] * sa[k])
    for m in range(relative.shape[0]):
        r = 0j
        for k in range(K):
            r += relative[m, k] * a[k]
        mod2 = r.real * r.real + r.imag * r.imag
        for j in range(K):
            for k in range(K):
                rr = cubic_gain[m] * relative[m, j] * relative[m, k]
                dn[j, k] += 2.0 * mod2 * rr
                dnc[j, k] += r * r * rr
    for j in range(K):
        for k in range(K):
            acc = -linear[j, k]
            accc = 0j
            for m in range(K):
                acc += 1j * gain[j, m] * dn[m, k]
                accc += 1j * gain[j, m] * dnc[m, k]
            p[j, k] = acc
            q[j, k] = accc
            p[j, K + k] = -1j * lift[j, k]
            p[K + j, k] = feedback[j, k]
    g, cl0_sq, phase = scalars[0], scalars[1], scalars[2]
    for i in range(K):
        p[K + i, K + i] += g * cl0_sq + 1j * phase
    for e in range(wake_value.shape[0]):  # −g ∂T/∂B, −g ∂T/∂B̄
        i, j, k, m = wake_index[e, 0], wake_index[e, 1], wake_index[e, 2], wake_index[e, 3]
        v = -g * wake_value[e]
        p[K + i, K + j] += v * b[k] * np.conj(b[m])
        p[K + i, K + k] += v * b[j] * np.conj(b[m])
        q[K + i, K + m] += v * b[j] * b[k]
    pair_slots, pair_weight, gather_slots, gather_weight, count = series
    if count[0] > 0:
        c = np.zeros(count[0], dtype=np.complex128)  # the series' coefficients c_f
        dc = np.zeros((count[0], K), dtype=np.complex128)  # ∂c_f/∂B_n
        pair = 0
        for j in range(K):
            for k in range(j, K):
                s0, s1 = pair_slots[pair, 0], pair_slots[pair, 1]
                w = pair_weight[pair]
                c[s0] += w * b[j] * b[k]
                c[s1] -= w * b[j] * b[k]
                dc[s0, j] += w * b[k]
                dc[s0, k] += w * b[j]
                dc[s1, j] -= w * b[k]
                dc[s1, k] -= w * b[j]
                pair += 1
        scale = -g * series_scale
        for i in range(K):
            for m in range(K):
                s0, s1 = gather_slots[i, m, 0], gather_slots[i, m, 1]
                w0, w1 = gather_weight[i, m, 0], gather_weight[i, m, 1]
                q[K + i, K + m] += scale * (w0 * c[s0] + w1 * c[s1])
                for n in range(K):
                    p[K + i, K + n] += (scale * np.conj(b[m])
                                        * (w0 * dc[s0, n] + w1 * dc[s1, n]))
