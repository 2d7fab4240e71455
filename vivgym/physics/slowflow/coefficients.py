"""Coefficients of the method-of-multiple-scales slow flow (paper Eq. 33, physics.md §4).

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
from vivgym.physics.rom.equations import (
    A_C,
    A_GAMMA,
    A_INV_ALPHA2,
    A_K,
    A_Y,
    ABSORBER_STRIDE,
    P_CL0_SQ,
    P_DAMPING,
    P_F,
    P_G,
    P_INV_MASS,
    P_KAPPA,
    P_LIFT,
    P_OMEGA_S,
    P_WAKE,
    P_WAKE_RATIO,
)
from vivgym.physics.slowflow.structure import structural_mode

__all__ = [
    "K_BACKBONE",
    "K_CL0_SQ",
    "K_COUPLING",
    "K_DECAY",
    "K_DETUNING",
    "K_FEEDBACK",
    "K_FOUR_R",
    "K_Q0_HALF",
    "K_W0",
    "K_W2",
    "K_W4",
    "K_WAKE",
    "K_WAKE_GAIN",
    "SLOW_HEAD",
    "WAKE_FORMS",
    "SlowFlowCoefficients",
    "absorber_amplitude",
    "absorber_amplitudes",
    "modal_sums",
    "pack_slow_vector",
    "slow_flow_coefficients",
    "slow_vector_from_rom",
]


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
    second_order_wake : bool
        Add the wake's second-order Van der Pol frequency term ``i w(|B|) B`` to the wake
        equation (docs/model.md §7b, :meth:`wake_frequency`); false gives the first-order
        averaged flow of the module docstring.
    wake_form : str
        Form of ``w`` (:data:`WAKE_FORMS`): ``"limit_cycle"`` (default), ``"steady"`` or
        ``"free"``.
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
    second_order_wake: bool = True
    wake_form: str = "limit_cycle"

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
                         4.0 * self.wake_ratio, self.F, 1.0 if self.wake else 0.0, self.q0,
                         self._wake_code, out)
        return out

    @property
    def _wake_code(self) -> float:
        if not self.second_order_wake:
            return 0.0
        try:
            return WAKE_FORMS[self.wake_form]
        except KeyError:
            raise ValueError(f"wake_form: must be one of {sorted(WAKE_FORMS)}, got "
                             f"{self.wake_form!r}") from None

    @property
    def first_order(self) -> SlowFlowCoefficients:
        """The same coefficients with the second-order wake frequency term switched off."""
        return dataclasses.replace(self, second_order_wake=False)

    def wake_frequency(self, q: ArrayLike, omega_s: ArrayLike | None = None
                       ) -> NDArray[np.float64]:
        """``w(q)``: the wake's second-order Van der Pol phase rate at wake amplitude
        ``q = 2|B|`` in the form :attr:`wake_form` (:data:`WAKE_FORMS`; all give
        ``−ω̄_s (G C_L0²)²/16`` on the free limit cycle ``q² = C_L0²/r``); zero when
        :attr:`second_order_wake` is off or with sinusoidal lift. ``omega_s`` overrides
        ``ω̄_s`` (it may be an array). See docs/model.md §7b."""
        q2 = np.asarray(q, dtype=float) ** 2
        code = self._wake_code
        if code == 0.0 or not self.wake:
            return np.zeros_like(q2)
        ws = self.omega_s if omega_s is None else np.asarray(omega_s, dtype=float)
        e2 = ws * (self.G * self.C_L0 ** 2) ** 2
        s = self.wake_ratio * q2 / self.C_L0 ** 2
        if code == 1.0:
            return -e2 / 16.0 + 0.0 * s
        if code == 2.0:
            return -e2 * s * s / 16.0
        return -e2 * (0.125 - 0.5 * s + 7.0 * s * s / 16.0)

    def wake_gain(self, q: ArrayLike) -> NDArray[np.float64]:
        """``g(q) = (ω̄_s G/2)(C_L0² − r q²)``: net growth rate of the wake amplitude."""
        q = np.asarray(q, dtype=float)
        return 0.5 * self.omega_s * self.G * (self.C_L0 ** 2 - self.wake_ratio * q * q)


def slow_flow_coefficients(params: RomParameters, omega_y: float, q0: float = 0.0, *,
                           second_order_wake: bool = True) -> SlowFlowCoefficients:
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
    second_order_wake : bool
        Include the wake's second-order Van der Pol frequency term (default).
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
        second_order_wake=bool(second_order_wake),
    )


SLOW_HEAD = 13
"""Length of the slow-flow coefficient vector: 0 Δ, 1 D = d/2m, 2 3κ_eff/(2ω_y m), 3 c,
4 ω̄_s G/2, 5 C_L0², 6 4r, 7 ω_y F̄/2, 8 wake on (1/0), 9 q0/2, and the wake's second-order
phase rate ``w(b) = k10 + k11 b² + k12 b⁴`` (``b = |B|``): 10 −ω̄_s G² C_L0⁴/8,
11 2 ω̄_s G² r C_L0², 12 −7 ω̄_s G² r² for the free-transient form; the steady form has only
12 = −ω̄_s G² r², the default limit-cycle form only 10 = −ω̄_s (G C_L0²)²/16; all three are 0
in the first-order flow
(:data:`WAKE_FORMS`, docs/model.md §7b)."""
(K_DETUNING, K_DECAY, K_BACKBONE, K_COUPLING, K_WAKE_GAIN, K_CL0_SQ, K_FOUR_R, K_FEEDBACK,
 K_WAKE, K_Q0_HALF, K_W0, K_W2, K_W4) = range(SLOW_HEAD)
"""Names of the slow-flow coefficient vector's entries (in the order above; ``K_W0``, ``K_W2``,
``K_W4``: the wake's second-order phase rate ``w(b) = k10 + k11 b² + k12 b⁴``)."""

WAKE_FORMS = {"limit_cycle": 1.0, "steady": 2.0, "free": 3.0}
"""Forms of the wake's second-order phase rate ``w`` (code passed to
:func:`pack_slow_vector`), with ``s = r q²/C_L0²`` (1 on the free limit cycle) and
``ε = G C_L0²``: ``limit_cycle`` ``w = −ω̄_s ε²/16``; ``steady`` ``w = −ω̄_s ε² s²/16`` (exact to
second order at relative equilibria, up to ``O(ν/ω̄_s)``); ``free`` Nayfeh's
``w = −ω̄_s ε² (1/8 − s/2 + 7s²/16)`` (free transients of the uncoupled wake)."""


@numba.njit(cache=True)
def pack_slow_vector(omega_y: float, omega_s: float, modal_mass: float, damping: float,
                     kappa_eff: float, lift_gain: float, G: float, C_L0_sq: float,
                     four_r: float, F: float, wake: float, q0: float, second_order: float,
                     out: NDArray) -> None:
    """Write the coefficient vector of :func:`slow_rhs` (layout :data:`SLOW_HEAD`) into ``out``
    from the physical coefficients (``m``, ``d``, ``κ_eff``, ``f_L b1`` …, see
    :class:`SlowFlowCoefficients`); ``second_order`` selects the wake's second-order
    frequency term (entries 10–12): 0 none (first-order flow), 1 the limit-cycle shift (the
    default), 2 the steady form, 3 the free-transient form (:data:`WAKE_FORMS`)."""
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
    # the wake's second-order phase rate w(b) = k10 + k11 b² + k12 b⁴ (docs/model.md §7b)
    e2w = omega_s * G * G * wake  # ω̄_s G², times C_L0⁴ (1/16 − …) below
    out[10] = 0.0
    out[11] = 0.0
    out[12] = 0.0
    if second_order == 1.0:  # limit cycle: −ω̄_s (G C_L0²)²/16
        out[10] = -e2w * C_L0_sq * C_L0_sq / 16.0
    elif second_order == 2.0:  # steady (relative equilibria): −ω̄_s ε² s²/16 = −ω̄_s G² r² b⁴
        out[12] = -e2w * four_r * four_r / 16.0
    elif second_order == 3.0:  # free transient (Nayfeh): −ω̄_s ε² (1/8 − s/2 + 7 s²/16)
        out[10] = -e2w * C_L0_sq * C_L0_sq / 8.0
        out[11] = 0.5 * e2w * four_r * C_L0_sq
        out[12] = -7.0 / 16.0 * e2w * four_r * four_r


@numba.njit(cache=True)
def absorber_amplitude(p: NDArray, j: int, omega: float) -> float:
    """``φ_j = k_j Y_j/(k_j − α2j ω²)``: suspended mass ``j``'s amplitude per unit cable
    amplitude in the structural mode at ``omega`` of ROM parameters ``p`` (0 if ``k_j = 0``)."""
    base = HEAD + ABSORBER_STRIDE * j
    k = p[base + A_K]
    if k == 0.0:
        return 0.0
    return k * p[base + A_INV_ALPHA2] * p[base + A_Y] / (k * p[base + A_INV_ALPHA2] - omega * omega)


@numba.njit(cache=True)
def absorber_amplitudes(p: NDArray, omega: float) -> NDArray:
    """:func:`absorber_amplitude` of every absorber, shape ``(n,)``."""
    n = (p.shape[0] - HEAD) // ABSORBER_STRIDE
    out = np.empty(n)
    for j in range(n):
        out[j] = absorber_amplitude(p, j, omega)
    return out


@numba.njit(cache=True)
def modal_sums(p: NDArray, omega: float) -> tuple[float, float, float]:
    """Modal mass ``m = M + Σ α2p φ_p²``, absorber damping ``Σ c_p (Y_p − φ_p)²`` and
    ``κ_eff = κ + Σ γ_p (Y_p − φ_p)⁴`` of the structural mode at ``omega`` of ROM parameters
    ``p`` (``φ_p = k_p Y_p/(k_p − α2p ω²)``)."""
    n = (p.shape[0] - HEAD) // ABSORBER_STRIDE
    mass = 1.0 / p[P_INV_MASS]
    damping = 0.0
    kappa = p[P_KAPPA]
    for j in range(n):
        base = HEAD + ABSORBER_STRIDE * j
        phi = absorber_amplitude(p, j, omega)
        rel = p[base + A_Y] - phi
        mass += phi * phi / p[base + A_INV_ALPHA2]
        damping += p[base + A_C] * rel * rel
        kappa += p[base + A_GAMMA] * rel * rel * rel * rel
    return mass, damping, kappa


@numba.njit(cache=True)
def slow_vector_from_rom(p: NDArray, omega_y: float, q0: float, out: NDArray,
                         second_order: float = 1.0) -> None:
    """The slow-flow coefficient vector of ROM parameters ``p`` about its mode at ``omega_y``
    (what :func:`slow_flow_coefficients` gives, as a compiled kernel for the environments;
    ``second_order``: the code of :func:`pack_slow_vector`, 1 the limit-cycle wake form as
    :class:`SlowFlowCoefficients` by default, 0 the first-order flow)."""
    mass, absorber_damping, kappa_eff = modal_sums(p, omega_y)
    pack_slow_vector(omega_y, p[P_OMEGA_S], mass, p[P_DAMPING] + absorber_damping, kappa_eff,
                     p[P_LIFT], p[P_G], p[P_CL0_SQ], p[P_WAKE_RATIO], p[P_F], p[P_WAKE], q0,
                     second_order, out)
