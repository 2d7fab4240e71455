"""The multiple-scales slow flow of the multi-mode ROM, and its steady states.

The ``K`` structural modes of the ROM's undamped linear structure nearest its basis
frequencies (cable part ``u_j``, normalised to ``u_j[j] = 1``, suspended masses ``φ_pj``;
for an exact-mode basis ``u_j = e_j`` and ``φ_pj = Ψ_p(ω_j) Y_j(ξ_p)``) are orthogonal in the
full mass, with modal masses ``m_j``. With ``y = Σ_j u_j (A_j e^{iω̄_s τ} + c.c.)`` and
``q = B e^{iω̄_s τ} + c.c.`` (every mode and the wake in the frame of the shedding frequency:
the modes of the band are close, ``|ω_j − ω̄_s| ≪ ω̄_s``), first-order averaging gives::

    A_j' = −iΔ_j A_j − Σ_k ω_k D̂_jk A_k/(2ω_j m_j) + i N_j(A)/(2ω_j m_j) − i Σ_k L̂_jk B_k/(2ω_j m_j)
    B'   = (ω̄_s G/2)(C_L0² B − 4 B⁻¹W(B, B, B̄)) + i w B + (F̄/2) Σ_k ω_k u_k A_k
           + (i A/(2ω̄_s)) Σ_k ω_k² u_k A_k

    Δ_j = ω̄_s − ω_j,   D̂ = UᵀDU + Σ_p c_p ρ_p ρ_pᵀ,   L̂ = Uᵀ f_L B,   ρ_pj = Y_pᵀu_j − φ_pj
    N(A) = (λ/2)[(AᵀŜA) ŜĀ + 2 (A^HŜA) ŜA] + Σ_p 3γ_p |ρ_pᵀA|² (ρ_pᵀA) ρ_p,   Ŝ = UᵀSU

with ``w = −ω̄_s (G C_L0²)²/16`` the wake's second-order limit-cycle phase rate (the default of
:mod:`vivgym.physics.slowflow`). For ``K = 1`` this is exactly the single-mode slow flow of
:mod:`vivgym.physics.slowflow` (tested). The flow is invariant under a common phase shift of
``(A, B)``; its steady states are relative equilibria ``(A, B) e^{iντ}``, whose response
frequency is ``ω̄_s + ν``. More than one may be stable at the same wind (one per mode that can
lock in): which one the system sits on depends on where it comes from, the hysteresis of a
wind sweep.
"""

from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np
from numpy.typing import NDArray

from vivgym.physics.multimode.equations import MultiModeParameters

__all__ = ["SlowFlowModel", "SteadyState", "slow_flow_model", "slow_rhs", "steady_state"]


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
    omega_s : float
        ``ω̄_s``.
    decay, lift : ndarray, shape (K, K)
        ``ω_k D̂_jk/(2ω_j m_j)`` and ``L̂_jk/(2ω_j m_j)``.
    stretch : ndarray, shape (K, K)
        ``Ŝ``; ``stretch_gain`` (K,) is ``(λ/2)/(2ω_j m_j)``.
    relative : ndarray, shape (n, K)
        ``ρ_pj``; ``cubic_gain`` (n,) is ``3γ_p``.
    wake_gain, cl0_sq, wake_phase : float
        ``ω̄_s G/2``, ``C_L0²``, ``w`` (all 0 without wake).
    wake_tensor : ndarray, shape (K, K, K, K)
        ``4 B⁻¹W``.
    feedback : ndarray, shape (K, K), complex
        ``(F̄/2) ω_k u_k + (iA/(2ω̄_s)) ω_k² u_k`` as columns ``k``.
    wake : bool
        Van der Pol wake on.
    """

    omegas: NDArray[np.float64]
    modal_masses: NDArray[np.float64]
    cable: NDArray[np.float64]
    absorbers: NDArray[np.float64]
    omega_s: float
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
        inv = 1.0 / (2.0 * self.omegas * self.modal_masses)
        return (self.omega_s - self.omegas, np.ascontiguousarray(self.decay),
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


def slow_flow_model(params: MultiModeParameters, near: NDArray[np.float64]
                    ) -> SlowFlowModel:
    """The slow flow of the ROM ``params`` about its structural modes nearest ``near`` (the
    basis frequencies; module docstring)."""
    omegas, masses, U, phi = coupled_modes(params, np.asarray(near, dtype=float))
    rho = params.y_absorbers @ U - phi  # (n, K)
    damping = U.T @ params.damping @ U + np.einsum("p,pj,pk->jk", params.c, rho, rho)
    two_wm = 2.0 * omegas * masses
    on = 1.0 if params.wake else 0.0
    ws = params.omega_s
    eps = params.G * params.C_L0 ** 2
    wake_tensor = 4.0 * np.einsum("im,mjkl->ijkl", np.linalg.inv(params.overlap),
                                  params.quartic)
    feedback = (U * omegas[None, :] * (0.5 * params.F)
                + 1j * U * (omegas ** 2)[None, :] * (0.5 * params.A / ws)) * on
    return SlowFlowModel(
        omegas=omegas, modal_masses=masses, cable=U, absorbers=phi, omega_s=ws,
        decay=damping * omegas[None, :] / two_wm[:, None],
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


# --- Steady states --------------------------------------------------------------------------

_C = np.array([0.0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0, 1.0])
_A = np.array([[0, 0, 0, 0, 0, 0],
               [1 / 5, 0, 0, 0, 0, 0],
               [3 / 40, 9 / 40, 0, 0, 0, 0],
               [44 / 45, -56 / 15, 32 / 9, 0, 0, 0],
               [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729, 0, 0],
               [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656, 0],
               [35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84]])
_E = np.array([71 / 57600, 0, -71 / 16695, 71 / 1920, -17253 / 339200, 22 / 525, -1 / 40])
"""Dormand–Prince 5(4) tableau (the last row of ``_A`` is the fifth-order solution)."""


@numba.njit(cache=True)
def _flow(z: NDArray, args: tuple, out: NDArray) -> None:
    K = z.shape[0] // 2
    da = np.empty(K, dtype=np.complex128)
    db = np.empty(K, dtype=np.complex128)
    slow_rhs(z[:K], z[K:], args[0], args[1], args[2], args[3], args[4], args[5], args[6],
             args[7], args[8], args[9], args[10], da, db)
    out[:K] = da
    out[K:] = db


@numba.njit(cache=True)
def _integrate(z: NDArray, args: tuple, duration: float, h: float, rtol: float
               ) -> tuple[NDArray, float]:
    """Dormand–Prince 5(4) with step control from ``z`` over ``duration``; returns the end
    state and the last accepted step."""
    d = z.shape[0]
    k = np.empty((7, d), dtype=np.complex128)
    stage = np.empty(d, dtype=np.complex128)
    t = 0.0
    _flow(z, args, k[0])
    while t < duration:
        h = min(h, duration - t)
        for s in range(1, 7):
            for i in range(d):
                acc = z[i]
                for r in range(s):
                    acc += h * _A[s, r] * k[r, i]
                stage[i] = acc
            _flow(stage, args, k[s])
        err = 0.0
        for i in range(d):
            e = 0j
            for r in range(7):
                e += _E[r] * k[r, i]
            scale = rtol * (abs(z[i]) + abs(stage[i])) + 1e-14
            err = max(err, abs(h * e) / scale)
        if err <= 1.0:
            t += h
            z[:] = stage
            k[0] = k[6]
        h *= min(4.0, max(0.2, 0.9 * (1.0 / max(err, 1e-10)) ** 0.2))
    return z, h


@dataclass(frozen=True)
class SteadyState:
    """The end of a settling integration of the slow flow.

    Attributes
    ----------
    a, b : ndarray, shape (K,), complex
        ``A_j``, ``B_j`` (physical: the modal coordinate ``y_j`` swings ``2|A_j|``).
    nu : float
        Rotation rate of the relative equilibrium: response frequency ``ω̄_s + ν``.
    steady : bool
        Whether a stable relative equilibrium was reached (Newton-polished, residual below
        tolerance, every eigenvalue but the phase's in the left half plane).
    residual : float
        ``|f(z) − iνz|/|z|`` at the end.
    time : float
        Slow time integrated.
    """

    a: NDArray[np.complex128]
    b: NDArray[np.complex128]
    nu: float
    steady: bool
    residual: float
    time: float


def _rotation(z: NDArray, f: NDArray) -> tuple[float, float]:
    norm2 = float(np.vdot(z, z).real)
    nu = float(np.vdot(z, f).imag) / norm2
    return nu, float(np.linalg.norm(f - 1j * nu * z)) / np.sqrt(norm2)


def _polish(z: NDArray, args: tuple, nu: float, iterations: int = 12
            ) -> tuple[NDArray, float, bool]:
    """Newton on ``f(z) = iνz`` with the phase of the largest entry fixed (real unknowns)."""
    d = z.shape[0]
    pivot = int(np.argmax(np.abs(z)))
    z = z * np.exp(-1j * np.angle(z[pivot]))
    f = np.empty(d, dtype=np.complex128)

    def residual(u: NDArray) -> NDArray:
        zz = u[:d] + 1j * u[d:2 * d]
        _flow(zz, args, f)
        r = f - 1j * u[-1] * zz
        return np.concatenate([r.real, r.imag, [u[d + pivot]]])

    u = np.concatenate([z.real, z.imag, [nu]])
    scale = np.max(np.abs(z))
    for _ in range(iterations):
        r = residual(u)
        jac = np.empty((len(u), len(u)))
        for j in range(len(u)):
            step = 1e-7 * (scale if j < 2 * d else max(abs(u[-1]), 1e-6))
            du = u.copy()
            du[j] += step
            jac[:, j] = (residual(du) - r) / step
        try:
            delta = np.linalg.solve(jac, -r)
        except np.linalg.LinAlgError:
            return u[:d] + 1j * u[d:2 * d], float(u[-1]), False
        u += delta
        if np.max(np.abs(delta[:2 * d])) < 1e-12 * scale:
            return u[:d] + 1j * u[d:2 * d], float(u[-1]), True
    return u[:d] + 1j * u[d:2 * d], float(u[-1]), False


def _stable(z: NDArray, args: tuple, nu: float) -> bool:
    """Eigenvalues of the flow linearised in the frame rotating with ``ν``, the phase mode
    (zero) removed, all in the left half plane."""
    d = z.shape[0]
    f0 = np.empty(d, dtype=np.complex128)
    f1 = np.empty(d, dtype=np.complex128)
    _flow(z, args, f0)
    scale = np.max(np.abs(z))
    jac = np.empty((2 * d, 2 * d))
    base = np.concatenate([(f0 - 1j * nu * z).real, (f0 - 1j * nu * z).imag])
    for j in range(2 * d):
        dz = z.copy()
        step = 1e-7 * scale
        dz[j % d] += step if j < d else 1j * step
        _flow(dz, args, f1)
        g = f1 - 1j * nu * dz
        jac[:, j] = (np.concatenate([g.real, g.imag]) - base) / step
    ev = np.linalg.eigvals(jac)
    ev = np.delete(ev, int(np.argmin(np.abs(ev))))
    return bool(np.all(ev.real < 1e-9 * max(1.0, np.max(np.abs(ev)))))


def steady_state(model: SlowFlowModel, a0: NDArray, b0: NDArray, *,
                 max_time: float | None = None, chunk: float | None = None,
                 rtol: float = 1e-7, tol: float = 1e-10) -> SteadyState:
    """Settle the slow flow from ``(a0, b0)`` onto a stable relative equilibrium.

    Integrates in chunks (Dormand–Prince 5(4)); after each chunk tries Newton from the
    current state and accepts the result when it converges, is stable and lies close to the
    trajectory (so that the attractor reached from ``(a0, b0)`` is the one returned: the
    hysteresis of a sweep follows from the starting states).

    Parameters
    ----------
    model : SlowFlowModel
        The slow flow.
    a0, b0 : array_like, shape (K,), complex
        Start.
    max_time : float, optional
        Longest slow time integrated (default ``200`` decay times of the slowest mode).
    chunk : float, optional
        Integration between Newton attempts (default five decay times).
    rtol : float
        Relative tolerance of the integrator.
    tol : float
        Residual ``|f − iνz|/|z|`` accepted as steady, in units of ``ω̄_s``.
    """
    args = model.arrays()
    slowest = float(np.min(np.abs(np.diag(model.decay)))) or 1e-6 * model.omega_s
    chunk = 5.0 / slowest if chunk is None else float(chunk)
    max_time = 200.0 / slowest if max_time is None else float(max_time)
    z = np.concatenate([np.asarray(a0, dtype=np.complex128),
                        np.asarray(b0, dtype=np.complex128)])
    f = np.empty_like(z)
    h = 0.1 / model.omega_s
    t = 0.0
    nu, res = 0.0, np.inf
    while t < max_time:
        z, h = _integrate(z, args, chunk, h, rtol)
        t += chunk
        _flow(z, args, f)
        nu, res = _rotation(z, f)
        if res < 1e-3 * slowest:
            zp, nup, ok = _polish(z, args, nu)
            if ok and np.linalg.norm(np.abs(zp) - np.abs(z)) < 0.05 * np.linalg.norm(z) \
                    and _stable(zp, args, nup):
                _flow(zp, args, f)
                nup, res = _rotation(zp, f)
                K = model.modes
                return SteadyState(zp[:K], zp[K:], nup, res < tol * model.omega_s, res, t)
    K = model.modes
    return SteadyState(z[:K], z[K:], nu, False, res, t)
