"""The method-of-multiple-scales slow flow (paper Eq. 33, in the form of physics.md §4).

Around the linear mode ``φ = (1, φ_1, …, φ_n)`` of the ROM's undamped structure at ``ω_y``
(``φ_p = Ψ_p Y_p`` for the exact mode), with ``y = A e^{iω_y τ} + c.c.``,
``q = B e^{iω̄_s τ} + c.c.`` and ``Δ = ω̄_s − ω_y``, first-order averaging of the ROM gives, in the
rotating variable ``Ã = A e^{−iΔτ}``,

    Ã' = −iΔ Ã − (d/2m) Ã + i (3 κ_eff / (2 ω_y m)) |Ã|² Ã − i c B,     c = f_L b1 / (2 ω_y m)
    B' = (ω̄_s G/2) (C_L0² − 4 r |B|²) B + (ω_y F̄/2) Ã,                  r = b12/b1

    m     = M + Σ α2p φ_p²                       (modal mass)
    d     = 2μ̄ b1 + 2 f_L ᾱ b1/ω̄_s + Σ c_p (Y_p − φ_p)²
    κ_eff = κ + Σ γ_p (Y_p − φ_p)⁴

(with sinusoidal lift, ``B = q0/2`` is fixed). The system is autonomous and invariant under a
common phase shift of ``(Ã, B)``; with ``Ã = ½ a e^{iθ}``, ``B = ½ q e^{iφ}``, ``Γ = φ − θ`` it
becomes the polar flow of Eq. 33::

    a' = −(d/2m) a + c q sin Γ
    q' = g(q) q + (ω_y F̄/2) a cos Γ,          g(q) = (ω̄_s G/2)(C_L0² − r q²)
    Γ' = Δ − 3 κ_eff a²/(8 ω_y m) + c (q/a) cos Γ − (ω_y F̄/2)(a/q) sin Γ

Amplitudes ``a`` (of the modal coordinate ``y``) and ``q`` are physical, not divided by ``ε``.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from vivgym.physics.rom import RomParameters

__all__ = [
    "SlowFlowCoefficients",
    "polar_jacobian",
    "polar_rhs",
    "rotating_rhs",
    "slow_flow_coefficients",
    "structural_mode",
]


def structural_mode(params: RomParameters, near: float) -> tuple[float, NDArray[np.float64]]:
    """Undamped linear mode of the ROM's structure (cable coordinate and suspended masses)
    whose frequency is closest to ``near``.

    Returns
    -------
    omega : float
        Its frequency ``ω_y``.
    phi : ndarray, shape (n,)
        Suspended-mass amplitudes ``φ_p`` per unit cable amplitude (``Ψ_p Y_p`` for the exact
        mode).
    """
    n = params.n_absorbers
    yp, k = params.y_absorbers, params.k
    mass = np.diag(np.concatenate([[params.modal_mass], params.alpha2]))
    stiff = np.zeros((n + 1, n + 1))
    stiff[0, 0] = params.stiffness + np.sum(k * yp ** 2)
    stiff[0, 1:] = stiff[1:, 0] = -k * yp
    stiff[1:, 1:] = np.diag(k)
    inv_sqrt = 1.0 / np.sqrt(np.diag(mass))
    w2, vectors = np.linalg.eigh(stiff * inv_sqrt[:, None] * inv_sqrt[None, :])
    omega = np.sqrt(np.clip(w2, 0.0, None))
    j = int(np.argmin(np.abs(omega - near)))
    mode = vectors[:, j] * inv_sqrt
    if abs(mode[0]) < 1e-12 * np.max(np.abs(mode)):
        raise ValueError("the mode nearest the requested frequency does not move the cable")
    return float(omega[j]), mode[1:] / mode[0]


@dataclass(frozen=True)
class SlowFlowCoefficients:
    """Coefficients of the slow flow (physical units), see the module docstring.

    Attributes
    ----------
    omega_y, omega_s : float
        Linear frequency of the mode and shedding frequency; ``Δ = ω̄_s − ω_y``.
    modal_mass, kappa_eff : float
        ``m``, ``κ_eff``.
    damping_fixed, stall_gain : float
        ``d = damping_fixed + stall_gain/ω̄_s`` with ``damping_fixed = 2μ̄ b1 + Σ c_p (Y_p −
        φ_p)²`` and ``stall_gain = 2 f_L ᾱ b1``.
    lift_gain : float
        ``f_L b1``.
    G, C_L0, F, wake_ratio : float
        Wake parameters and ``r = b12/b1``.
    wake : bool
        Van der Pol wake, or fixed harmonic ``B = q0/2`` (sinusoidal lift).
    q0 : float
        Harmonic wake amplitude for sinusoidal lift.
    """

    omega_y: float
    omega_s: float
    modal_mass: float
    damping_fixed: float
    stall_gain: float
    kappa_eff: float
    lift_gain: float
    G: float
    C_L0: float
    F: float
    wake_ratio: float
    wake: bool
    q0: float

    @property
    def damping(self) -> float:
        """``d = 2μ̄ b1 + 2 f_L ᾱ b1/ω̄_s + Σ c_p (Y_p − φ_p)²``."""
        return self.damping_fixed + self.stall_gain / self.omega_s

    def at_shedding_frequency(self, omega_s: float) -> SlowFlowCoefficients:
        """The same coefficients at another shedding frequency (stall and wake terms follow)."""
        return dataclasses.replace(self, omega_s=float(omega_s))

    @property
    def detuning(self) -> float:
        """``Δ = ω̄_s − ω_y``."""
        return self.omega_s - self.omega_y

    @property
    def coupling(self) -> float:
        """``c = f_L b1/(2 ω_y m)``: lift on the cable amplitude equation."""
        return self.lift_gain / (2.0 * self.omega_y * self.modal_mass)

    @property
    def decay(self) -> float:
        """``d/(2m)``: linear decay rate of the cable amplitude."""
        return self.damping / (2.0 * self.modal_mass)

    @property
    def backbone(self) -> float:
        """``3 κ_eff/(8 ω_y m)``: the Duffing backbone is ``ω = ω_y + backbone · a²``."""
        return 3.0 * self.kappa_eff / (8.0 * self.omega_y * self.modal_mass)

    def wake_gain(self, q: ArrayLike) -> NDArray[np.float64]:
        """``g(q) = (ω̄_s G/2)(C_L0² − r q²)``: net growth rate of the wake amplitude."""
        q = np.asarray(q, dtype=float)
        return 0.5 * self.omega_s * self.G * (self.C_L0 ** 2 - self.wake_ratio * q * q)


def slow_flow_coefficients(params: RomParameters, omega_y: float,
                           q0: float = 0.0) -> SlowFlowCoefficients:
    """Slow-flow coefficients of the ROM ``params`` about its mode nearest ``omega_y``.

    Parameters
    ----------
    params : RomParameters
        The ROM (basis, absorber settings, flow); the same object the ROM integrates, so
        retuned absorbers change ``ω_y``, ``φ_p`` and every coefficient consistently.
    omega_y : float
        The basis frequency (selects the mode).
    q0 : float
        Harmonic wake amplitude (used when ``params.wake`` is false).
    """
    omega, phi = structural_mode(params, omega_y)
    rel = params.y_absorbers - phi
    # params.damping holds 2μ̄ b1 + 2 f_L ᾱ b1/ω̄_s
    structural = params.damping - params.stall_gain / params.omega_s
    return SlowFlowCoefficients(
        omega_y=omega,
        omega_s=params.omega_s,
        modal_mass=params.modal_mass + float(np.sum(params.alpha2 * phi ** 2)),
        damping_fixed=structural + float(np.sum(params.c * rel ** 2)),
        stall_gain=params.stall_gain,
        kappa_eff=params.kappa + float(np.sum(params.gamma * rel ** 4)),
        lift_gain=params.lift_gain,
        G=params.G,
        C_L0=params.C_L0,
        F=params.F,
        wake_ratio=params.wake_ratio,
        wake=params.wake,
        q0=float(q0),
    )


def rotating_rhs(z: ArrayLike, co: SlowFlowCoefficients) -> NDArray[np.float64]:
    """Right-hand side of the slow flow in the rotating frame (no singularity at ``a = 0``).

    Parameters
    ----------
    z : array_like, shape (..., 4)
        ``(Re Ã, Im Ã, Re B, Im B)``; ``a = 2|Ã|``, ``q = 2|B|``.
    co : SlowFlowCoefficients
        The coefficients.
    """
    z = np.asarray(z, dtype=float)
    A = z[..., 0] + 1j * z[..., 1]
    B = z[..., 2] + 1j * z[..., 3]
    if not co.wake:
        B = np.full_like(A, 0.5 * co.q0)
    dA = ((-1j * co.detuning - co.decay
           + 1j * (3.0 * co.kappa_eff / (2.0 * co.omega_y * co.modal_mass)) * np.abs(A) ** 2) * A
          - 1j * co.coupling * B)
    if co.wake:
        dB = co.wake_gain(2.0 * np.abs(B)) * B + 0.5 * co.omega_y * co.F * A
    else:
        dB = np.zeros_like(B)
    return np.stack([dA.real, dA.imag, dB.real, dB.imag], axis=-1)


def polar_rhs(state: ArrayLike, co: SlowFlowCoefficients) -> NDArray[np.float64]:
    """The polar slow flow ``(a', q', Γ')`` of Eq. 33 (singular at ``a = 0`` or ``q = 0``).

    With sinusoidal lift ``q`` is fixed at ``q0`` (``q' = 0``) and ``Γ`` is the phase of the
    lift relative to the cable.
    """
    state = np.asarray(state, dtype=float)
    a, q, gamma = state[..., 0], state[..., 1], state[..., 2]
    c, half_f = co.coupling, 0.5 * co.omega_y * co.F
    da = -co.decay * a + c * q * np.sin(gamma)
    if co.wake:
        dq = co.wake_gain(q) * q + half_f * a * np.cos(gamma)
        dphi = -half_f * (a / q) * np.sin(gamma)
    else:
        dq = np.zeros_like(q)
        dphi = np.zeros_like(q)
    dtheta = -co.detuning + co.backbone * a * a - c * (q / a) * np.cos(gamma)
    return np.stack([da, dq, dphi - dtheta], axis=-1)


def polar_jacobian(state: ArrayLike, co: SlowFlowCoefficients) -> NDArray[np.float64]:
    """Jacobian of :func:`polar_rhs` by central differences, shape ``(..., 3, 3)``.

    Steps are relative to each coordinate; the polar flow is smooth away from ``a, q = 0``.
    """
    state = np.asarray(state, dtype=float)
    out = np.empty((*state.shape[:-1], 3, 3))
    for j in range(3):
        if j < 2:
            size = 1e-6 * np.maximum(np.abs(state[..., j]), 1e-3)
        else:
            size = np.full(state.shape[:-1], 1e-6)
        plus = state.copy()
        minus = state.copy()
        plus[..., j] += size
        minus[..., j] -= size
        out[..., :, j] = (polar_rhs(plus, co) - polar_rhs(minus, co)) / (2.0 * size[..., None])
    return out
