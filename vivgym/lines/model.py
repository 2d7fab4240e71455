"""A real line as the multi-mode model: the dimensionless parameters, the wake, the damping.

The conductor obeys, per unit length (``W`` in m, ``x`` along the span, ``t`` in s)::

    m Ẅ + c Ẇ + EI W'''' − H W'' − (EA/2L)(∫₀ᴸ W'² dx) W'' = ½ρU²D C_L − ρUD (C_D/2) Ẇ
                                                             − Σ dampers' forces δ(x − x_p)

with the lift coefficient ``C_L = Q(x, t)`` of a Van der Pol wake (Facchinetti, de Langre &
Biolley 2004, in the paper's form with ``G C_L0² = ε``)::

    Q̈ − Ω_s G (C_L0² − 4Q²) Q̇ + Ω_s² Q = A_c Ẅ/D        (acceleration coupling, default)
                                       or Ω_s F̄ Ẇ/D      (the paper's velocity coupling)

``Ω_s = 2π St U/(D(1 − ε²/16))``: the wake's linear frequency, set so that its free limit
cycle, ``1 − ε²/16`` slower, sheds at the Strouhal frequency
(:func:`free_wake_frequency_ratio`). With ``w = W/D``, ``ξ = x/L`` and ``τ = t/T₀``,
``T₀ = L² sqrt(m/EI)``, dividing by ``m D/T₀²`` gives the paper's dimensionless model
(docs/lines.md §7) with

    s = L sqrt(H/(2EI)),   λ = EA D²/EI,   f_L = ρU²L⁴/(2EI),   ᾱ = π St C_D/(1 − ε²/16),
    μ̄ = ζ ω̄_n,   G = ε/C_L0²,   A_c = C_L0 A/2,   ω̄_s = Ω_s T₀,

and the dampers' branches as its absorbers (:func:`vivgym.lines.dampers.model_absorbers`):
in the basis of exact coupled modes, or (``condensed``, what a line with dampers runs) as
point impedances on the bare cable's sine band with the modes outside it eliminated at the
response frequency (:mod:`vivgym.physics.multimode.condensation`; the ROM takes them there
as a matched mass, spring and dashpot, :func:`vivgym.lines.simulate.rom_model`).
``λ = EA D²/EI`` replaces the paper's ``λ = 1 − 2s²r²/L²`` (which assumes a homogeneous
rod, ``EA r² = EI``). Time is then rescaled to the lock-in mode, ``τ' = ω̄_n τ``, so that every
frequency of the band is near 1 (:meth:`MultiModeParameters.in_time_unit`).

Self-damping enters as a modal viscous ratio ``ζ``: the line's ``self_damping.ratio`` when
given, else the power law's equivalent ratio at the amplitude reached,
``ζ = 2 P_d(y, f)/(m ω³ y²)`` (``P_d`` the Noiseux power per metre of
:mod:`vivgym.lines.energy_balance`, ``¼ c ω² y²`` the span-averaged viscous power), found by a
fixed point on the slow flow's amplitude.

Wake defaults and sources: ``C_L0 = 0.3``, ``ε = 0.3`` and ``A = 12`` are Facchinetti et al.
(2004, J. Fluids Struct. 19:123–140), who fitted them to lock-in data; their fluid damping
``γ Ω_s ρ D²``, ``γ = C_D/(4π St)``, is the term ``(C_D/2) ρ U D`` above (the paper's stall
term, ``ᾱ = π St C_D``). With their ``C_D = 2`` the lock-in amplitude of a single-mode span
stays below 0.26 D at any damping, a fifth of Griffin's curve; ``C_D = 0.7`` is calibrated
so that the model follows the curve within a factor 2 from ``S_G = 0.01`` to 7
(:mod:`vivgym.lines.griffin`, docs/lines.md §9). The velocity form's ``F̄ = 0.2`` is the one
value whose peaks stay inside the lock-in band; larger ones pull the peak to ever lower
``ω_n/Ω_s`` (docs/lines.md §9), which is why the acceleration form is the default.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from numpy.typing import NDArray

from vivgym.lines.config import Line
from vivgym.lines.dampers import model_absorbers
from vivgym.lines.modes import (
    line_frequencies,
    shedding_frequency,
    tension_parameter,
    time_scale,
)
from vivgym.params import Absorber
from vivgym.physics.modes import natural_frequencies
from vivgym.physics.multimode.basis import MultiModeBasis, multimode_basis
from vivgym.physics.multimode.equations import MultiModeParameters, multimode_parameters
from vivgym.physics.multimode.slowflow import free_wake_phase_rate

__all__ = ["LineModel", "band_modes", "equivalent_damping_ratio", "free_wake_frequency_ratio",
           "line_model"]


@dataclass(frozen=True)
class LineModel:
    """The multi-mode model of a line at one wind speed.

    Attributes
    ----------
    line : Line
        The span.
    wind_speed : float
        ``U`` [m/s].
    basis : MultiModeBasis
        The ``K`` coupled modes around lock-in.
    params : MultiModeParameters
        The ROM, time in units of ``1/ω̄_ref`` (``ω̄_ref``: the reference mode's frequency).
    time_unit : float
        Seconds per unit of the model's time, ``T₀/ω̄_ref``.
    damping_ratio : float
        Modal self-damping ratio ``ζ`` used.
    absorbers : tuple of Absorber
        The dampers' branches in model form (time unit ``T₀``).
    damper_frequency : float, tuple of float, or None
        Where a condensed model's dampers and the modes outside its band are evaluated, in
        the model's time unit (``None``: the wake's ``ω̄_s``; a relative equilibrium then
        moves it to its own frequency), or one frequency per band mode (a multi-frequency
        state: column ``j`` of the dampers' term at the frequency mode ``j`` vibrates at).
    matched : bool
        ``params`` is the ROM of a condensed model: the band with the dampers' condensed
        term as a mass, spring and dashpot at ``damper_frequency``
        (:func:`~vivgym.physics.multimode.condensation.matched_rom_parameters`).

    A model is *condensed* when its basis is the bare cable's sine band and its absorbers
    are left out of ``params``: its slow flow takes them as point impedances, the modes
    outside the band eliminated at the shedding frequency
    (:mod:`vivgym.physics.multimode.condensation`), and its ROM as the mass, spring and
    dashpot that match them there (``matched``). With ``condensed=False``
    (:func:`line_model`) the branches are in the basis of undamped coupled modes instead.
    """

    line: Line
    wind_speed: float
    basis: MultiModeBasis
    params: MultiModeParameters
    time_unit: float
    damping_ratio: float
    absorbers: tuple[Absorber, ...]
    damper_frequency: float | tuple[float, ...] | None = None
    matched: bool = False

    @property
    def condensed(self) -> bool:
        """The dampers are point impedances on a sine band, not in the basis."""
        return bool(self.absorbers) and self.params.n_absorbers == 0

    @property
    def unit(self) -> float:
        """``ω̄_ref``: the model's time unit is ``T₀/ω̄_ref``."""
        return time_scale(self.line) / self.time_unit

    @cached_property
    def line_modes(self) -> NDArray[np.int64]:
        """The basis modes' numbers among the line's own modes, dampers included (those of
        ``vivgym line modes`` and ``line lockin``): the basis numbers, or for a condensed
        model the line's modes nearest each sine mode's frequency."""
        if not self.condensed:
            return self.basis.modes
        line_hz = line_frequencies(self.line, int(self.basis.modes[-1])
                                   + 2 * len(self.absorbers) + 2)
        nearest = np.abs(line_hz[None, :] - self.frequencies_hz[:, None]).argmin(axis=1)
        return (nearest + 1).astype(np.int64)

    @property
    def frequencies_hz(self) -> NDArray[np.float64]:
        """The basis modes' natural frequencies [Hz]."""
        return self.basis.omegas / (2.0 * math.pi * time_scale(self.line))

    def with_damping_ratio(self, zeta: float) -> LineModel:
        """The same model with self-damping ratio ``zeta``: only ``D`` changes, by
        ``2(ζ' − ζ) B`` (``μ̄ = ζ`` in the lock-in mode's time unit); the basis is kept."""
        p = self.params
        damping = p.damping + 2.0 * (zeta - self.damping_ratio) * p.overlap
        return dataclasses.replace(self, params=dataclasses.replace(p, damping=damping),
                                   damping_ratio=float(zeta))

    @property
    def damper_omega(self) -> float | NDArray[np.float64]:
        """``damper_frequency`` (an array for one per mode), else the wake's ``ω̄_s`` (the
        slow flow's expansion frequency)."""
        if self.damper_frequency is None:
            return self.params.omega_s
        if isinstance(self.damper_frequency, tuple):
            return np.array(self.damper_frequency)
        return self.damper_frequency

    def with_damper_frequency(self, omega: float | NDArray) -> LineModel:
        """The same model with its condensed dampers evaluated at ``omega`` (model units), or
        for each band mode at its entry of ``omega`` (shape ``(K,)``); not for a
        ``matched`` one, whose ``params`` carry them at one frequency."""
        if self.matched:
            raise ValueError("model: a matched ROM carries its dampers at one frequency; "
                             "build it again with vivgym.lines.simulate.rom_model")
        if np.ndim(omega) == 0:
            return dataclasses.replace(self, damper_frequency=float(omega))
        omega = np.asarray(omega, dtype=float)
        if omega.shape != (self.params.modes,):
            raise ValueError(f"omega: one frequency per band mode ({self.params.modes}), got "
                             f"shape {omega.shape}")
        return dataclasses.replace(self, damper_frequency=tuple(omega.tolist()))

    def to_hz(self, omega: float) -> float:
        """A frequency of the model's time unit in Hz."""
        return float(omega) / (2.0 * math.pi * self.time_unit)


def free_wake_frequency_ratio(epsilon: float) -> float:
    """``1 − ε²/16``: the frequency of the free wake's limit cycle over its linear frequency
    ``Ω`` (the Van der Pol oscillator ``q̈ − εΩ(1 − 4q²/C_L0²)q̇ + Ω²q = 0`` to second
    order in ``ε``; the slow flow's wake phase rate ``w = −Ω ε²/16``). The Strouhal
    frequency ``St U/D`` is the frequency of the shedding observed, i.e. of the limit cycle,
    so the model's ``Ω`` is ``2π St U/D`` over this ratio (0.56 % above it at ``ε = 0.3``,
    more than the spacing of the modes above 110 on a 300 m Drake span)."""
    return 1.0 + free_wake_phase_rate(1.0, epsilon)


def band_modes(line: Line, wind_speed: float, count: int, *, dampers: bool = True
               ) -> NDArray[np.int64]:
    """The ``count`` coupled modes whose frequencies lie nearest ``St U/D``, ascending (of
    the bare cable without ``dampers``)."""
    if not 1 <= count <= 15:
        raise ValueError(f"modes: must be in [1, 15], got {count}")
    f_s = shedding_frequency(line, wind_speed)
    c = math.sqrt(line.tension / line.mass)
    absorbers = (model_absorbers(line.dampers, line.span, line.mass, line.ei) if dampers
                 else ())
    top = math.ceil(2.0 * line.span * f_s / c) + count + 2 + 2 * len(absorbers)
    f = natural_frequencies(tension_parameter(line), absorbers, top) / (
        2.0 * math.pi * time_scale(line))
    order = np.argsort(np.abs(f - f_s), kind="stable")[:count]
    return np.sort(order + 1)


def equivalent_damping_ratio(line: Line, amplitude: float, frequency: float) -> float:
    """``ζ = 2 P_d/(m ω³ y²)``: the viscous ratio that dissipates the power law's ``P_d`` at
    antinode amplitude ``amplitude`` [m] and ``frequency`` [Hz]."""
    from vivgym.lines.energy_balance import self_damping_power

    omega = 2.0 * math.pi * frequency
    power = self_damping_power(line, amplitude, frequency)
    return 2.0 * power / (line.mass * omega**3 * amplitude**2)


def line_model(line: Line, wind_speed: float | None = None, modes: int = 7,
               damping_ratio: float | None = None, numbers: NDArray | None = None, *,
               condensed: bool = False) -> LineModel:
    """The multi-mode model of ``line`` at ``wind_speed`` on the ``modes`` coupled modes
    nearest the shedding frequency (module docstring), or on the mode ``numbers`` given.

    ``damping_ratio`` overrides the line's (``None``: the line's ``self_damping.ratio``, else
    ``1e-3``, a starting value for the power-law fixed point). ``condensed``: the bare
    cable's sine modes instead, the dampers kept as point impedances for the slow flow
    (:attr:`LineModel.condensed`; ``numbers`` are then sine mode numbers).
    """
    u = line.wind_speed if wind_speed is None else float(wind_speed)
    absorbers = model_absorbers(line.dampers, line.span, line.mass, line.ei)
    in_basis = () if condensed else absorbers
    numbers = (band_modes(line, u, modes, dampers=not condensed) if numbers is None
               else np.asarray(numbers))
    basis = multimode_basis(tension_parameter(line), in_basis, numbers)
    t0 = time_scale(line)
    f_s = shedding_frequency(line, u)
    ratio = free_wake_frequency_ratio(line.van_der_pol)
    omega_s = 2.0 * math.pi * f_s * t0 / ratio
    reference = float(basis.omegas[np.argmin(np.abs(basis.omegas - omega_s * ratio))])
    zeta = (damping_ratio if damping_ratio is not None else
            line.damping_ratio if line.damping_ratio is not None else 1e-3)
    C_L0 = line.lift_coefficient
    acceleration = line.coupling == "acceleration"
    params = multimode_parameters(
        basis, s=tension_parameter(line), lam=line.ea * line.diameter**2 / line.ei,
        mu=zeta * reference, f_L=line.air_density * u**2 * line.span**4 / (2.0 * line.ei),
        # ᾱ/ω̄_s is the drag (C_D/2)ρUD whatever the wake's Ω: ᾱ = π St C_D at Ω = Ω_s
        alpha=math.pi * line.strouhal * line.drag_coefficient / ratio, omega_s=omega_s,
        G=line.van_der_pol / C_L0**2, C_L0=C_L0,
        F=0.0 if acceleration else line.velocity_coupling,
        A=0.5 * C_L0 * line.acceleration_coupling if acceleration else 0.0,
        alpha1=[a.alpha1 for a in in_basis], alpha2=[a.alpha2 for a in in_basis],
        k=[a.k for a in in_basis], gamma=[a.gamma for a in in_basis],
        c=[a.c for a in in_basis])
    return LineModel(line=line, wind_speed=u, basis=basis,
                     params=params.in_time_unit(1.0 / reference), time_unit=t0 / reference,
                     damping_ratio=float(zeta), absorbers=absorbers)
