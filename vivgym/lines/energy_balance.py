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
  ``S`` its dynamic stiffness) with its clamp moving ``X = y |sin k x_d|`` on the standing
  wave of wavenumber ``k = 2π f sqrt(m/H)``, spread over the span (``/L``).

The root is bracketed on ``0 < y ≤ 1.05 D``, where ``fnc`` has fallen below zero.
"""

from __future__ import annotations

import math
from typing import Any

import scipy.optimize

from vivgym.lines.config import Line
from vivgym.lines.dampers import damper_power
from vivgym.lines.modes import shedding_frequency
from vivgym.lines.stress import bending_amplitude, clamp_stress, poffenberger_swart

__all__ = ["CIGRE_FNC", "dampers_power", "energy_balance", "reduced_wind_power",
           "self_damping_power", "wind_power"]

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


def dampers_power(line: Line, y: float, frequency: float) -> float:
    """The dampers' dissipation per metre of span [W/m] at antinode amplitude ``y``."""
    k = 2.0 * math.pi * frequency * math.sqrt(line.mass / line.tension)
    return sum(damper_power(d, frequency, y * abs(math.sin(k * d.position)))
               for d in line.dampers) / line.span


def energy_balance(line: Line, wind_speed: float | None = None) -> dict[str, Any]:
    """The steady amplitude where the wind's power and the dissipation (self-damping and
    dampers) balance, with its bending.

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
                - dampers_power(line, y, f))

    top = 1.05 * line.diameter
    tiny = 1e-9 * line.diameter
    if residual(top) >= 0.0:
        raise ValueError("energy balance: no root below 1.05 D (the wind outruns damping)")
    y = scipy.optimize.brentq(residual, tiny, top, xtol=1e-15, rtol=1e-13)
    yb = bending_amplitude(y, f, line.tension, line.mass, line.ei)
    stress = None
    if line.wire_diameter is not None:
        stress = poffenberger_swart(yb, line.tension, line.ei, line.wire_diameter,
                                    line.wire_modulus)
    return {"y_max_m": y, "frequency_hz": f, "yb_m": yb, "stress_pa": stress,
            "wind_power_w_per_m": wind_power(line, y, f),
            "clamp_stress_pa": None if line.wire_diameter is None else clamp_stress(
                y, f, line.mass, line.ei, line.wire_diameter, line.wire_modulus)}
