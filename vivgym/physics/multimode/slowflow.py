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

import numba
import numpy as np
from numpy.typing import NDArray

from vivgym.physics.multimode.equations import MultiModeParameters

__all__ = ["SlowFlowModel", "coupled_modes", "slow_flow_model", "slow_rhs"]


@dataclass(frozen=True)
class SlowFlowModel:
    """Coefficients of the multi-mode slow flow (module docstring), physical units.

    Attributes
    ----------
    omegas, modal_masses : ndarray, shape (K,)
        ``ω_j``, ``m_j``.
    cable : ndarray, shape (K, K)
        ``U``: column ``j`` is mode ``j``'s cable part in the basis coordinates.
    absorbers : ndarray, shape (n, K)
        ``φ_pj``.
    omega_s, expansion : float
        ``ω̄_s`` and ``Ω``.
    detuning : ndarray, shape (K,)
        ``Δ_j``.
    decay, lift : ndarray, shape (K, K)
        ``D̂_jk/(2m_j)`` and ``L̂_jk/(2Ω m_j)``.
    stretch : ndarray, shape (K, K)
        ``Ŝ``; ``stretch_gain`` (K,) is ``(λ/2)/(2Ω m_j)``.
    relative : ndarray, shape (n, K)
        ``ρ_pj``; ``cubic_gain`` (n,) is ``3γ_p``.
    wake_gain, cl0_sq, wake_phase : float
        ``ω̄_s G/2``, ``C_L0²``, ``w`` (all 0 without wake).
    wake_tensor : ndarray, shape (K, K, K, K)
        ``4 B⁻¹W``.
    feedback : ndarray, shape (K, K), complex
        ``(F̄/2) Ω u_k + (iA/(2ω̄_s)) Ω² u_k`` as columns ``k``.
    wake : bool
        Van der Pol wake on.
    """

    omegas: NDArray[np.float64]
    modal_masses: NDArray[np.float64]
    cable: NDArray[np.float64]
    absorbers: NDArray[np.float64]
    omega_s: float
    expansion: float
    detuning: NDArray[np.float64]
    decay: NDArray[np.float64]
    lift: NDArray[np.float64]
    stretch: NDArray[np.float64]
    stretch_gain: NDArray[np.float64]
    relative: NDArray[np.float64]
    cubic_gain: NDArray[np.float64]
    wake_gain: float
    cl0_sq: float
    wake_phase: float
    wake_tensor: NDArray[np.float64]
    feedback: NDArray[np.complex128]
    wake: bool

    @property
    def modes(self) -> int:
        """``K``."""
        return len(self.omegas)

    def arrays(self) -> tuple:
        """The arguments of :func:`slow_rhs` after the state."""
        inv = 1.0 / (2.0 * self.expansion * self.modal_masses)
        return (self.detuning, np.ascontiguousarray(self.decay),
                np.ascontiguousarray(self.lift), np.ascontiguousarray(self.stretch),
                self.stretch_gain, np.ascontiguousarray(self.relative),
                self.cubic_gain * 1.0, inv,
                np.array([self.wake_gain, self.cl0_sq, self.wake_phase]),
                np.ascontiguousarray(self.wake_tensor), np.ascontiguousarray(self.feedback))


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


def slow_flow_model(params: MultiModeParameters, near: NDArray[np.float64],
                    expansion: float | None = None) -> SlowFlowModel:
    """The slow flow of the ROM ``params`` about its structural modes nearest ``near`` (the
    basis frequencies), expanded about ``expansion`` (``Ω``; default the mode frequency
    nearest ``ω̄_s``, which for one mode is that mode's: the single-mode slow flow)."""
    omegas, masses, U, phi = coupled_modes(params, np.asarray(near, dtype=float))
    ws = params.omega_s
    big = float(omegas[np.argmin(np.abs(omegas - ws))]) if expansion is None else expansion
    rho = params.y_absorbers @ U - phi  # (n, K)
    damping = U.T @ params.damping @ U + np.einsum("p,pj,pk->jk", params.c, rho, rho)
    two_wm = 2.0 * big * masses
    on = 1.0 if params.wake else 0.0
    eps = params.G * params.C_L0 ** 2
    wake_tensor = 4.0 * np.einsum("im,mjkl->ijkl", np.linalg.inv(params.overlap),
                                  params.quartic)
    feedback = (U * (0.5 * params.F * big) + 1j * U * (0.5 * params.A * big ** 2 / ws)) * on
    return SlowFlowModel(
        omegas=omegas, modal_masses=masses, cable=U, absorbers=phi, omega_s=ws,
        expansion=big, detuning=ws - big - (omegas ** 2 - big ** 2) / (2.0 * big),
        decay=damping / (2.0 * masses[:, None]),
        lift=(U.T @ params.lift) / two_wm[:, None],
        stretch=U.T @ params.slope @ U, stretch_gain=0.5 * params.lam / two_wm,
        relative=rho, cubic_gain=3.0 * params.gamma,
        wake_gain=0.5 * ws * params.G * on, cl0_sq=params.C_L0 ** 2 * on,
        wake_phase=-ws * eps * eps / 16.0 * on, wake_tensor=wake_tensor * on,
        feedback=feedback, wake=params.wake)


@numba.njit(cache=True)
def slow_rhs(a: NDArray, b: NDArray, detuning: NDArray, decay: NDArray, lift: NDArray,
             stretch: NDArray, stretch_gain: NDArray, relative: NDArray, cubic_gain: NDArray,
             inv_2wm: NDArray, wake: NDArray, tensor: NDArray, feedback: NDArray,
             da: NDArray, db: NDArray) -> None:
    """``(A', B')`` of the slow flow (module docstring) into ``da``, ``db`` (complex, (K,))."""
    K = a.shape[0]
    sa = np.zeros(K, dtype=np.complex128)
    for i in range(K):
        for j in range(K):
            sa[i] += stretch[i, j] * a[j]
    quad = 0j
    herm = 0j
    for i in range(K):
        quad += a[i] * sa[i]
        herm += np.conj(a[i]) * sa[i]
    for j in range(K):
        nonlinear = stretch_gain[j] * (quad * np.conj(sa[j]) + 2.0 * herm.real * sa[j])
        acc = -1j * detuning[j] * a[j]
        for k in range(K):
            acc -= decay[j, k] * a[k] + 1j * lift[j, k] * b[k]
        da[j] = acc + 1j * nonlinear
    for p in range(relative.shape[0]):
        r = 0j
        for k in range(K):
            r += relative[p, k] * a[k]
        force = cubic_gain[p] * (r.real * r.real + r.imag * r.imag) * r
        for j in range(K):
            da[j] += 1j * inv_2wm[j] * relative[p, j] * force
    gain, cl0_sq, phase = wake[0], wake[1], wake[2]
    for i in range(K):
        sat = 0j
        for j in range(K):
            for k in range(K):
                bjk = b[j] * b[k]
                for m in range(K):
                    sat += tensor[i, j, k, m] * bjk * np.conj(b[m])
        acc = gain * (cl0_sq * b[i] - sat) + 1j * phase * b[i]
        for k in range(K):
            acc += feedback[i, k] * a[k]
        db[i] = acc

