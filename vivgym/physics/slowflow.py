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

import numba
import numpy as np
from numpy.typing import ArrayLike, NDArray

from vivgym.physics.rom import HEAD, RomParameters, flow_damping

__all__ = [
    "K_BACKBONE",
    "K_CL0_SQ",
    "K_COUPLING",
    "K_DECAY",
    "K_DETUNING",
    "K_FEEDBACK",
    "K_FOUR_R",
    "K_Q0_HALF",
    "K_WAKE",
    "K_WAKE_GAIN",
    "SLOW_HEAD",
    "SlowFlowCoefficients",
    "absorber_amplitude",
    "absorber_amplitudes",
    "branch_frequency",
    "modal_sums",
    "pack_slow_vector",
    "polar_jacobian",
    "polar_rhs",
    "rotating_rhs",
    "slow_flow_coefficients",
    "slow_rhs",
    "slow_vector_from_rom",
    "structural_branch",
    "structural_mode",
    "wake_frame_rhs",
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
        return flow_damping(self.damping_fixed, self.stall_gain, self.omega_s)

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
        return float(self.vector[3])

    @property
    def decay(self) -> float:
        """``d/(2m)``: linear decay rate of the cable amplitude."""
        return float(self.vector[1])

    @property
    def backbone(self) -> float:
        """``3 κ_eff/(8 ω_y m)``: the Duffing backbone is ``ω = ω_y + backbone · a²``."""
        return 3.0 * self.kappa_eff / (8.0 * self.omega_y * self.modal_mass)

    @property
    def vector(self) -> NDArray[np.float64]:
        """The flat coefficient vector of :func:`slow_rhs` (layout :data:`SLOW_HEAD`)."""
        out = np.empty(SLOW_HEAD)
        pack_slow_vector(self.omega_y, self.omega_s, self.modal_mass, self.damping,
                         self.kappa_eff, self.lift_gain, self.G, self.C_L0 ** 2,
                         4.0 * self.wake_ratio, self.F, 1.0 if self.wake else 0.0, self.q0, out)
        return out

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
    omega, _ = structural_mode(params, omega_y)
    mass, absorber_damping, kappa_eff = modal_sums(params.vector, omega)
    # params.damping holds 2μ̄ b1 + 2 f_L ᾱ b1/ω̄_s
    structural = params.damping - params.stall_gain / params.omega_s
    return SlowFlowCoefficients(
        omega_y=omega,
        omega_s=params.omega_s,
        modal_mass=mass,
        damping_fixed=structural + absorber_damping,
        stall_gain=params.stall_gain,
        kappa_eff=kappa_eff,
        lift_gain=params.lift_gain,
        G=params.G,
        C_L0=params.C_L0,
        F=params.F,
        wake_ratio=params.wake_ratio,
        wake=params.wake,
        q0=float(q0),
    )


SLOW_HEAD = 10
"""Length of the slow-flow coefficient vector: 0 Δ, 1 D = d/2m, 2 3κ_eff/(2ω_y m), 3 c,
4 ω̄_s G/2, 5 C_L0², 6 4r, 7 ω_y F̄/2, 8 wake on (1/0), 9 q0/2."""
(K_DETUNING, K_DECAY, K_BACKBONE, K_COUPLING, K_WAKE_GAIN, K_CL0_SQ, K_FOUR_R, K_FEEDBACK,
 K_WAKE, K_Q0_HALF) = range(SLOW_HEAD)
"""Names of the slow-flow coefficient vector's entries (in the order above)."""


@numba.njit(cache=True)
def pack_slow_vector(omega_y: float, omega_s: float, modal_mass: float, damping: float,
                     kappa_eff: float, lift_gain: float, G: float, C_L0_sq: float,
                     four_r: float, F: float, wake: float, q0: float, out: NDArray) -> None:
    """Write the coefficient vector of :func:`slow_rhs` (layout :data:`SLOW_HEAD`) into ``out``
    from the physical coefficients (``m``, ``d``, ``κ_eff``, ``f_L b1`` …, see
    :class:`SlowFlowCoefficients`)."""
    out[0] = omega_s - omega_y
    out[1] = damping / (2.0 * modal_mass)
    out[2] = 3.0 * kappa_eff / (2.0 * omega_y * modal_mass)
    out[3] = lift_gain / (2.0 * omega_y * modal_mass)
    out[4] = 0.5 * omega_s * G
    out[5] = C_L0_sq
    out[6] = four_r
    out[7] = 0.5 * omega_y * F
    out[8] = wake
    out[9] = 0.5 * q0


# --- The structural mode of a ROM parameter vector, for retuned absorbers --------------------
#
# With unit cable amplitude the suspended masses move by φ_p = k_p Y_p/(k_p − α2p ω²), and the
# frequency equation of the (n+1)-DOF structure is, in λ = ω²,
#     f(λ) = K − M λ − Σ_p k_p Y_p² λ/(λ_p − λ) = 0,       λ_p = k_p/α2p,
# with f' = −M − Σ k_p Y_p² λ_p/(λ_p − λ)² < 0: between consecutive distinct poles λ_p (and
# below the first, above the last) f falls from +∞ to −∞, so each interval holds exactly one
# mode that moves the cable. A mode is therefore followed through any retuning by the index of
# its interval (its "branch"), never lost to a neighbour.


@numba.njit(cache=True)
def _distinct_poles(p: NDArray, out: NDArray) -> int:
    """Sorted distinct poles ``λ_p`` of absorbers that couple to the mode; returns their count."""
    n = (p.shape[0] - HEAD) // 5
    count = 0
    for j in range(n):
        base = HEAD + 5 * j
        if p[base + 2] > 0.0 and p[base] != 0.0:
            lam = p[base + 2] * p[base + 1]
            duplicate = False
            for i in range(count):
                if abs(out[i] - lam) <= 1e-12 * lam:
                    duplicate = True
            if not duplicate:
                i = count
                while i > 0 and out[i - 1] > lam:
                    out[i] = out[i - 1]
                    i -= 1
                out[i] = lam
                count += 1
    return count


@numba.njit(cache=True)
def _frequency_function(p: NDArray, lam: float) -> tuple[float, float]:
    n = (p.shape[0] - HEAD) // 5
    mass = 1.0 / p[0]
    f = p[2] - mass * lam
    df = -mass
    for j in range(n):
        base = HEAD + 5 * j
        k = p[base + 2]
        if k > 0.0:
            pole = k * p[base + 1]
            weight = k * p[base] * p[base]
            inverse = 1.0 / (pole - lam)
            f -= weight * lam * inverse
            df -= weight * pole * inverse * inverse
    return f, df


@numba.njit(cache=True)
def structural_branch(p: NDArray, omega: float) -> int:
    """Index of the mode whose frequency is ``omega``: the number of distinct absorber poles
    ``sqrt(k_p/α2p)`` below it (see :func:`branch_frequency`)."""
    poles = np.empty((p.shape[0] - HEAD) // 5)
    count = _distinct_poles(p, poles)
    branch = 0
    for i in range(count):
        if poles[i] < omega * omega:
            branch += 1
    return branch


@numba.njit(cache=True)
def branch_frequency(p: NDArray, branch: int, guess: float) -> float:
    """Frequency ``ω_y`` of the structural mode on ``branch`` of ROM parameters ``p``.

    Safeguarded Newton iteration on the frequency equation (comment above) inside the mode's
    interval between absorber poles, started from ``guess`` (the previous frequency, when the
    absorbers are being retuned). Agrees with :func:`structural_mode` (an eigensolver) to
    round-off; returns ``nan`` if ``branch`` does not exist.
    """
    poles = np.empty((p.shape[0] - HEAD) // 5)
    count = _distinct_poles(p, poles)
    if branch < 0 or branch > count:
        return np.nan
    lo = 0.0 if branch == 0 else poles[branch - 1]
    if branch < count:
        hi = poles[branch]
    else:
        hi = max(2.0 * lo, 2.0 * p[2] * p[0], 2.0 * guess * guess, 1e-300)
        while _frequency_function(p, hi)[0] > 0.0:
            lo = hi
            hi *= 2.0
    lam = guess * guess
    if not lo < lam < hi:
        lam = 0.5 * (lo + hi)
    for _ in range(200):
        f, df = _frequency_function(p, lam)
        step = f / df
        if abs(step) <= 1e-9 * lam:  # the error after this step is O(step²): round-off. (Tested
            lam -= step              # before the bracket, on whose end the root may land.)
            break
        if f > 0.0:
            lo = lam
        else:
            hi = lam
        new = lam - step
        if not lo < new < hi:
            new = 0.5 * (lo + hi)
        if abs(new - lam) <= 1e-15 * lam or hi - lo <= 1e-15 * hi:
            lam = new
            break
        lam = new
    return np.sqrt(lam)


@numba.njit(cache=True)
def absorber_amplitude(p: NDArray, j: int, omega: float) -> float:
    """``φ_j = k_j Y_j/(k_j − α2j ω²)``: suspended mass ``j``'s amplitude per unit cable
    amplitude in the structural mode at ``omega`` of ROM parameters ``p`` (0 if ``k_j = 0``)."""
    base = HEAD + 5 * j
    k = p[base + 2]
    if k == 0.0:
        return 0.0
    return k * p[base + 1] * p[base] / (k * p[base + 1] - omega * omega)


@numba.njit(cache=True)
def absorber_amplitudes(p: NDArray, omega: float) -> NDArray:
    """:func:`absorber_amplitude` of every absorber, shape ``(n,)``."""
    n = (p.shape[0] - HEAD) // 5
    out = np.empty(n)
    for j in range(n):
        out[j] = absorber_amplitude(p, j, omega)
    return out


@numba.njit(cache=True)
def modal_sums(p: NDArray, omega: float) -> tuple[float, float, float]:
    """Modal mass ``m = M + Σ α2p φ_p²``, absorber damping ``Σ c_p (Y_p − φ_p)²`` and
    ``κ_eff = κ + Σ γ_p (Y_p − φ_p)⁴`` of the structural mode at ``omega`` of ROM parameters
    ``p`` (``φ_p = k_p Y_p/(k_p − α2p ω²)``)."""
    n = (p.shape[0] - HEAD) // 5
    mass = 1.0 / p[0]
    damping = 0.0
    kappa = p[3]
    for j in range(n):
        base = HEAD + 5 * j
        phi = absorber_amplitude(p, j, omega)
        rel = p[base] - phi
        mass += phi * phi / p[base + 1]
        damping += p[base + 4] * rel * rel
        kappa += p[base + 3] * rel * rel * rel * rel
    return mass, damping, kappa


@numba.njit(cache=True)
def slow_vector_from_rom(p: NDArray, omega_y: float, q0: float, out: NDArray) -> None:
    """The slow-flow coefficient vector of ROM parameters ``p`` about its mode at ``omega_y``
    (what :func:`slow_flow_coefficients` gives, as a compiled kernel for the environments)."""
    mass, absorber_damping, kappa_eff = modal_sums(p, omega_y)
    pack_slow_vector(omega_y, p[5], mass, p[1] + absorber_damping, kappa_eff, p[4], p[6], p[7],
                     p[8], p[9], p[10], q0, out)


@numba.njit(cache=True)
def slow_rhs(z: NDArray, k: NDArray, out: NDArray) -> None:
    """Rotating-frame slow flow ``z' = f(z)``, ``z = (Re Ã, Im Ã, Re B, Im B)``, into ``out``.

    ``Ã' = (−iΔ − D + i k2 |Ã|²) Ã − i c B`` and ``B' = k4 (C_L0² − 4r |B|²) B + k7 Ã``
    (``B = q0/2`` fixed with sinusoidal lift). No singularity at ``a = 0``.
    """
    ar, ai = z[0], z[1]
    if k[8] > 0.0:
        br, bi = z[2], z[3]
    else:
        br, bi = k[9], 0.0
    a2 = ar * ar + ai * ai
    rot = -k[0] + k[2] * a2  # imaginary part of the factor multiplying Ã
    out[0] = -k[1] * ar - rot * ai + k[3] * bi
    out[1] = -k[1] * ai + rot * ar - k[3] * br
    if k[8] > 0.0:
        gain = k[4] * (k[5] - k[6] * (br * br + bi * bi))
        out[2] = gain * br + k[7] * ar
        out[3] = gain * bi + k[7] * ai
    else:
        out[2] = 0.0
        out[3] = 0.0


@numba.njit(cache=True)
def wake_frame_rhs(z: NDArray, k: NDArray, out: NDArray) -> None:
    """The slow flow in the frame of the wake's phase: ``z = (Re u, Im u, b)`` with
    ``b = |B| > 0`` and ``u = Ã e^{−i arg B}``.

    The common phase is factored out, so steady states are fixed points (adaptive steps grow
    without bound near them) and ``a = 0`` is regular; ``b = 0`` is not (use
    :func:`slow_rhs` there). With ``φ' = k7 Im u / b``:
    ``u' = (−iΔ − D + i k2 |u|² − iφ') u − i c b``, ``b' = k4 (C_L0² − 4r b²) b + k7 Re u``.
    Wake model only.
    """
    ur, ui, b = z[0], z[1], z[2]
    phase_rate = k[7] * ui / b
    rot = -k[0] + k[2] * (ur * ur + ui * ui) - phase_rate
    out[0] = -k[1] * ur - rot * ui
    out[1] = -k[1] * ui + rot * ur - k[3] * b
    out[2] = k[4] * (k[5] - k[6] * b * b) * b + k[7] * ur


def rotating_rhs(z: ArrayLike, co: SlowFlowCoefficients) -> NDArray[np.float64]:
    """:func:`slow_rhs` for states of shape ``(..., 4)`` (``a = 2|Ã|``, ``q = 2|B|``)."""
    z = np.asarray(z, dtype=float)
    flat = np.ascontiguousarray(z.reshape(-1, 4))
    out = np.empty_like(flat)
    k = co.vector
    for i in range(len(flat)):
        slow_rhs(flat[i], k, out[i])
    return out.reshape(z.shape)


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
