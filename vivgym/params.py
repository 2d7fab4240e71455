"""Typed, frozen parameter objects of the conductor–absorber–wake model.

All quantities are the paper's nondimensional ones (Eq. 8). A parameter set is either in
*physical* (unstarred) form, or in the *starred* form of the paper's Eq. 13, where the small
parameters are written as ``f_L = ε² f_L*``, ``μ̄ = ε² μ̄*``, ``c_p = ε² c_p*``, ``F̄ = ε² F*`` and
``C_L0 = ε C_L0*``. :meth:`System.physical` converts a starred set to physical values; every
physics kernel works on physical values.

Every constructor validates its arguments and raises :class:`vivgym.errors.ConfigError` with
the name of the offending field.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import Literal

from vivgym.errors import ConfigError, shown
from vivgym.validation import check_number

__all__ = ["MAX_MODE", "MAX_S", "Absorber", "Cable", "Lift", "Scaling", "System", "Wake"]

MAX_S = 1.0e4
"""Largest tension parameter ``s`` accepted. The mode solver was measured accurate far beyond
it (bare-cable frequencies within 3e-16 relative, finite mode integrals, up to ``s = 1e6``);
real conductors have ``s`` of a few hundred at most, so ``1e4`` keeps a margin on both sides
while refusing values (``1e300``) whose frequencies overflow."""

MAX_MODE = 20
"""Highest coupled mode the reduced models accept: the single-mode Galerkin ROM is meant for
the lowest modes (the paper uses 1; the tests go to 4), and a shedding period shrinks as
``1/mode²``, so the simulated cost of a fixed time grows with ``mode²``."""


def _number(value: float, key: str, **bounds: float | bool) -> None:
    """A field must hold a finite number within ``bounds`` (:func:`check_number`)."""
    check_number(value, key, expressions=False, **bounds)


@dataclass(frozen=True)
class Cable:
    """The conductor: a tensioned, simply supported beam with mid-plane stretching.

    Parameters
    ----------
    s : float
        Tension parameter ``s = sqrt(T L² / (2 EI))`` [-], in ``[0, 1e4]`` (:data:`MAX_S`).
    lam : float
        Mid-plane stretching coefficient ``λ = 1 − 2 s² r²/L²`` [-], ``λ ≥ 0``.
    mu : float
        Distributed viscous damping ``μ̄`` [-] (starred or physical, see :class:`Scaling`).
    f_L : float
        Lift amplitude ``f_L = L⁴ ρ_f V_f² D / (2 EI r)`` [-] (starred or physical).
    alpha : float
        Stall parameter ``ᾱ = α r`` [-]; not rescaled by ``ε``.
    """

    s: float
    lam: float
    mu: float
    f_L: float
    alpha: float

    def __post_init__(self) -> None:
        _number(self.s, "cable.s", low=0.0, high=MAX_S)
        _number(self.lam, "cable.lam", low=0.0)
        _number(self.mu, "cable.mu", low=0.0)
        _number(self.f_L, "cable.f_L", low=0.0)
        _number(self.alpha, "cable.alpha", low=0.0)


@dataclass(frozen=True)
class Wake:
    """The Van der Pol wake oscillator ``Q̈ − ω̄_s G (C_L0² − 4Q²) Q̇ + ω̄_s² Q = ω̄_s F̄ ẇ``.

    Parameters
    ----------
    G : float
        Van der Pol coefficient [-], ``G ≥ 0``.
    C_L0 : float
        Lift coefficient of the stationary cylinder [-] (physical ``C_L0 = ε C_L0*``).
    F : float
        Coupling of the cable velocity into the wake ``F̄ = F r`` [-] (starred or physical).
    """

    G: float
    C_L0: float
    F: float

    def __post_init__(self) -> None:
        _number(self.G, "wake.G", low=0.0)
        _number(self.C_L0, "wake.C_L0", low=0.0)
        _number(self.F, "wake.F", low=0.0)


@dataclass(frozen=True)
class Absorber:
    """A Stockbridge damper as a mass–spring–damper–mass (paper Fig. 1).

    The relative displacement is ``r = w(ξ_p) − v_p`` and the absorber force on the suspended
    mass is ``R = k r + γ r³ + c ṙ``; the cable feels ``−R`` at ``ξ_p``.

    Parameters
    ----------
    xi : float
        Position ``ξ_p = x_sp / L`` [-], in the open interval (0, 1).
    alpha1 : float
        In-span (clamp) mass ``α1p = M_cp/(mL)`` [-], ``≥ 0``.
    alpha2 : float
        Suspended mass ``α2p = M_dp/(mL)`` [-], ``> 0``.
    k : float
        Linear stiffness ``k_p = K_p L³/EI`` [-], ``≥ 0`` (``k = 0`` is a nonlinear energy
        sink).
    gamma : float
        Cubic stiffness ``γ_p = q_p L³ r²/EI`` [-], ``≥ 0``.
    c : float
        Dashpot ``c_p`` [-], ``≥ 0`` (starred or physical).
    """

    xi: float
    alpha1: float
    alpha2: float
    k: float
    gamma: float = 0.0
    c: float = 0.0

    def __post_init__(self) -> None:
        self.validate("absorber")

    def validate(self, key: str) -> None:
        """Check every field, naming it as ``{key}.{field}`` in errors."""
        _number(self.xi, f"{key}.xi", low=0.0, low_open=True, high=1.0, high_open=True)
        _number(self.alpha1, f"{key}.alpha1", low=0.0)
        _number(self.alpha2, f"{key}.alpha2", low=0.0, low_open=True)
        _number(self.k, f"{key}.k", low=0.0)
        _number(self.gamma, f"{key}.gamma", low=0.0)
        _number(self.c, f"{key}.c", low=0.0)

    @property
    def frequency(self) -> float:
        """Own (blocked-clamp) frequency ``sqrt(k_p/α2p)`` of the absorber [-]."""
        return math.sqrt(self.k / self.alpha2)


@dataclass(frozen=True)
class Scaling:
    """The bookkeeping parameter ``ε`` of the multiple-scales analysis (paper Eq. 13).

    Parameters
    ----------
    epsilon : float
        ``ε`` in (0, 1). Sets the shedding frequency ``ω̄_s = ω_y + ε² σ`` and, when
        ``starred``, the physical size of the small parameters.
    starred : bool
        Whether ``cable.mu``, ``cable.f_L``, ``absorbers[*].c``, ``wake.F``, ``wake.C_L0``
        (and ``lift.q0``) hold starred values.
    """

    epsilon: float = 0.01
    starred: bool = False

    def __post_init__(self) -> None:
        _number(self.epsilon, "scaling.epsilon", low=0.0, low_open=True, high=1.0,
               high_open=True)
        if not isinstance(self.starred, bool):
            raise ConfigError(f"scaling.starred: expected true or false, got {self.starred!r}")


@dataclass(frozen=True)
class Lift:
    """Lift model: the Van der Pol wake (``"wake"``) or a given harmonic (``"sinusoidal"``).

    Parameters
    ----------
    model : {"wake", "sinusoidal"}
        ``"sinusoidal"`` replaces the wake variable by ``q(τ) = q0 cos ω̄_s τ`` (paper Fig. 7).
    q0 : float
        Amplitude of the harmonic wake variable (scaled like ``C_L0``), used only with
        ``"sinusoidal"``.
    """

    model: Literal["wake", "sinusoidal"] = "wake"
    q0: float = 0.0

    def __post_init__(self) -> None:
        if self.model not in ("wake", "sinusoidal"):
            raise ConfigError(f"lift.model: must be 'wake' or 'sinusoidal', got {self.model!r}")
        _number(self.q0, "lift.q0", low=0.0)


@dataclass(frozen=True)
class System:
    """A complete parameter set: cable, wake, absorbers, lift model and scaling.

    Parameters
    ----------
    cable, wake : Cable, Wake
        Structural and fluid parameters.
    absorbers : tuple of Absorber
        Ordered by strictly increasing position ``xi``; may be empty.
    scaling : Scaling
        ``ε`` and whether the small parameters are starred.
    lift : Lift
        Lift model.
    mode : int
        Which coupled linear mode (1 = lowest nonzero frequency) the reduced models use, in
        ``[1, 20]`` (:data:`MAX_MODE`).
    """

    cable: Cable
    wake: Wake
    absorbers: tuple[Absorber, ...] = ()
    scaling: Scaling = field(default_factory=Scaling)
    lift: Lift = field(default_factory=Lift)
    mode: int = 1

    def __post_init__(self) -> None:
        object.__setattr__(self, "absorbers", tuple(self.absorbers))
        for p, absorber in enumerate(self.absorbers):
            if not isinstance(absorber, Absorber):
                raise ConfigError(f"absorbers[{p}]: expected an Absorber, got {absorber!r}")
            absorber.validate(f"absorbers[{p}]")
        for p in range(1, len(self.absorbers)):
            if not self.absorbers[p].xi > self.absorbers[p - 1].xi:
                raise ConfigError(
                    f"absorbers[{p}].xi: positions must be strictly increasing, got "
                    f"{self.absorbers[p].xi!r} after {self.absorbers[p - 1].xi!r}"
                )
        if isinstance(self.mode, bool) or not isinstance(self.mode, int) \
                or not 1 <= self.mode <= MAX_MODE:
            raise ConfigError(f"mode: must be an integer in [1, {MAX_MODE}], got "
                              f"{shown(self.mode)}")

    @property
    def n_absorbers(self) -> int:
        """Number of absorbers ``n``."""
        return len(self.absorbers)

    def physical(self) -> System:
        """Return the same system with physical (unstarred) values.

        Applies ``f_L = ε² f_L*``, ``μ̄ = ε² μ̄*``, ``c_p = ε² c_p*``, ``F̄ = ε² F*``,
        ``C_L0 = ε C_L0*`` and ``q0 = ε q0*`` when the set is starred; returns ``self``
        otherwise.
        """
        if not self.scaling.starred:
            return self
        eps = self.scaling.epsilon
        e2 = eps * eps
        return dataclasses.replace(
            self,
            cable=dataclasses.replace(self.cable, mu=e2 * self.cable.mu,
                                      f_L=e2 * self.cable.f_L),
            wake=dataclasses.replace(self.wake, F=e2 * self.wake.F, C_L0=eps * self.wake.C_L0),
            absorbers=tuple(dataclasses.replace(a, c=e2 * a.c) for a in self.absorbers),
            lift=dataclasses.replace(self.lift, q0=eps * self.lift.q0),
            scaling=dataclasses.replace(self.scaling, starred=False),
        )

    def shedding_frequency(self, omega_y: float, sigma: float) -> float:
        """Shedding frequency ``ω̄_s = ω_y + ε² σ`` for detuning ``σ`` (paper Eq. 24)."""
        return omega_y + self.scaling.epsilon ** 2 * sigma
