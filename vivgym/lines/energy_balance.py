"""The energy-balance estimate of aeolian vibration (the industry's steady power budget).

At the shedding frequency ``f = St U / D`` the conductor vibrates at the amplitude ``y``
(antinode, zero to peak) where the wind's power equals the dissipated power, per metre of span:

- wind power ``P_w = f³ D⁴ fnc(y/D)`` [W/m], with the CIGRE reduced power curve
  ``fnc(x) = −99.73 x³ + 101.62 x² + 0.1627 x + 0.2256`` (``x = y/D``; CIGRE SC22 WG11,
  *Modelling of aeolian vibration of single conductors*, Electra 1989; the cubic fit as RTE's
  open tool writes it);
- conductor self-damping by a power law ``P_d = k y^l f^m / T^n`` [W/m; ``y`` in m, ``f`` in Hz,
  ``T`` in kN], Noiseux's exponents ``l = 2.44, m = 5.63, n = 2.76`` (D. U. Noiseux,
  "Similarity laws of the internal damping of stranded cables in transverse vibrations",
  IEEE Trans. Power Delivery 7(3), 1992) and ``k = D[mm]/sqrt(m[kg/m]·RTS[kN])`` by default.

- each damper's dissipation ``½ ω X² Im S(ω)`` (:func:`vivgym.lines.dampers.damper_power`,
  ``S`` its dynamic stiffness), spread over the span (``/L``), with its clamp moving
  (:func:`clamp_motion`) either ``X = y |sin k x_d|`` on the undisturbed standing wave of
  wavenumber ``k = 2π f sqrt(m/H)`` (``"standing_wave"``, the usual form), or as the wave
  reflected by the damper makes it (``"wave_impedance"``): with the conductor a taut string,
  ``W = a sin kx`` between the fixed end and the damper and ``B e^{ik(x−x_d)} +
  C e^{−ik(x−x_d)}`` beyond, continuity and the force jump ``H[W'] = S X`` give
  ``B, C = X (1 ∓ iq)/2``, ``q = S/Z₀ + cot k x_d``, ``Z₀ = ω sqrt(Hm)`` the conductor's
  wave impedance, and the antinode ``y = |B| + |C|``::

      X = 2y / (|1 − iq| + |1 + iq|)

  ``S → 0`` gives back ``y |sin k x_d|``; a branch at resonance, ``|S| ≫ Z₀``, pins the
  clamp (``X ≈ y Z₀/|S|``; docs/lines.md §4, §10). A damper on a node of the wave
  (``sin k x_d = 0``) does not move either way.

The root is bracketed on ``0 < y ≤ 1.05 D``, where ``fnc`` has fallen below zero, and found
by bisection (:func:`bracketed_root`).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

from vivgym.lines.config import Line
from vivgym.lines.dampers import Damper, damper_power, dynamic_stiffness
from vivgym.lines.modes import shedding_frequency
from vivgym.lines.stress import bending_amplitude, clamp_stress, poffenberger_swart

__all__ = ["CIGRE_FNC", "CLAMP_MOTIONS", "bracketed_root", "clamp_motion", "dampers_power",
           "energy_balance", "reduced_wind_power", "self_damping_power", "wind_power"]

CIGRE_FNC = (-99.73, 101.62, 0.1627, 0.2256)
"""Coefficients of ``x³, x², x, 1`` of the CIGRE reduced power curve ``fnc(x)``."""


def reduced_wind_power(x: float) -> float:
    """``fnc(x)``, ``x = y/D``."""
    a, b, c, d = CIGRE_FNC
    return ((a * x + b) * x + c) * x + d


def wind_power(line: Line, y: float, frequency: float) -> float:
    """``P_w = f³ D⁴ fnc(y/D)`` [W/m]."""
    return frequency**3 * line.diameter**4 * reduced_wind_power(y / line.diameter)


def self_damping_power(line: Line, y: float, frequency: float) -> float:
    """``P_d = k y^l f^m / T^n`` [W/m]."""
    k, l_, m, n = line.self_damping
    return k * y**l_ * frequency**m / (line.tension * 1e-3) ** n


CLAMP_MOTIONS = ("standing_wave", "wave_impedance")
"""How :func:`clamp_motion` moves a damper's clamp (module docstring)."""


def clamp_motion(line: Line, damper: Damper, y: float, frequency: float,
                 clamp: str = "standing_wave") -> float:
    """The clamp's amplitude ``X`` [m] of ``damper`` when the span vibrates at antinode
    amplitude ``y`` [m] and ``frequency`` [Hz] (module docstring for ``clamp``)."""
    if clamp not in CLAMP_MOTIONS:
        raise ValueError(f"clamp: must be one of {', '.join(CLAMP_MOTIONS)}, got {clamp!r}")
    omega = 2.0 * math.pi * frequency
    k = omega * math.sqrt(line.mass / line.tension)
    sine = math.sin(k * damper.position)
    if clamp == "standing_wave" or sine == 0.0:
        return y * abs(sine)
    q = dynamic_stiffness(damper, frequency) / (omega * math.sqrt(line.tension * line.mass))
    q += math.cos(k * damper.position) / sine
    return 2.0 * y / (abs(1.0 - 1j * q) + abs(1.0 + 1j * q))


def dampers_power(line: Line, y: float, frequency: float, clamp: str = "standing_wave"
                  ) -> float:
    """The dampers' dissipation per metre of span [W/m] at antinode amplitude ``y``."""
    return sum(damper_power(d, frequency, clamp_motion(line, d, y, frequency, clamp))
               for d in line.dampers) / line.span


def energy_balance(line: Line, wind_speed: float | None = None,
                   clamp: str = "standing_wave") -> dict[str, Any]:
    """The steady amplitude where the wind's power and the dissipation (self-damping and
    dampers, their clamps moving as ``clamp`` says: :func:`clamp_motion`) balance, with its
    bending.

    Returns
    -------
    dict
        ``y_max_m`` (antinode, zero to peak), ``frequency_hz`` (``St U/D``), ``yb_m`` (peak
        to peak at 89 mm from a clamp), ``stress_pa`` (Poffenberger–Swart, ``None`` without the
        outer wires' diameter), ``wind_power_w_per_m`` at the balance.
    """
    f = shedding_frequency(line, wind_speed)

    def residual(y: float) -> float:
        return (wind_power(line, y, f) - self_damping_power(line, y, f)
                - dampers_power(line, y, f, clamp))

    top = 1.05 * line.diameter
    tiny = 1e-9 * line.diameter
    if residual(top) >= 0.0:
        raise ValueError("energy balance: no root below 1.05 D (the wind outruns damping)")
    y = bracketed_root(residual, tiny, top)
    yb = bending_amplitude(y, f, line.tension, line.mass, line.ei)
    stress = None
    if line.wire_diameter is not None:
        stress = poffenberger_swart(yb, line.tension, line.ei, line.wire_diameter,
                                    line.wire_modulus)
    return {"y_max_m": y, "frequency_hz": f, "yb_m": yb, "stress_pa": stress,
            "wind_power_w_per_m": wind_power(line, y, f), "clamp": clamp,
            "clamp_stress_pa": None if line.wire_diameter is None else clamp_stress(
                y, f, line.mass, line.ei, line.wire_diameter, line.wire_modulus)}


def bracketed_root(residual: Callable[[float], float], low: float, high: float,
                   rtol: float = 1e-13) -> float:
    """A root of ``residual`` between ``low`` and ``high`` (``0 < low < high``), where it
    falls from positive to negative, by bisection to ``rtol`` of the root (or to the
    resolution of floats).

    About 55 evaluations for the balance's bracket, 0.2 ms on a bare span and 1–1.5 ms with a
    damper, against most of a second to import ``scipy.optimize``, which every command that
    solves a balance, and every worker of a sweep, would otherwise pay. Raises
    ``ValueError`` when the ends do not bracket a fall through zero, or when the residual is
    NaN on the way.
    """
    if not 0.0 < low < high:
        raise ValueError(f"bracket: need 0 < low < high, got {low!r}, {high!r}")
    if not (residual(low) > 0.0 > residual(high)):
        raise ValueError(f"bracket: the residual must fall through zero on [{low!r}, "
                         f"{high!r}]")
    while high - low > rtol * low:
        middle = 0.5 * (low + high)
        if middle in (low, high):
            break
        value = residual(middle)
        if value != value:
            raise ValueError(f"bracket: the residual is NaN at {middle!r}")
        if value > 0.0:
            low = middle
        else:
            high = middle
    return 0.5 * (low + high)
