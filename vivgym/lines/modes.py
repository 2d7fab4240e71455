"""Natural frequencies of a real span in Hz, and the mode the wind locks in.

The conductor is the paper's pinned tensioned beam, ``EI W'''' − H W'' + m Ẅ = 0`` on
``0 < x < L``. With ``ξ = x/L`` and ``τ = t/T₀``, ``T₀ = L² sqrt(m/EI)``, it is the
dimensionless ``Y'''' − 2s² Y'' − ω² Y = 0`` of :mod:`vivgym.physics.modes` with the tension
parameter ``s = L sqrt(H/(2 EI))``, so the frequencies in Hz are ``f = ω/(2π T₀)``: those of
the exact mode solver, the one the paper's model uses. Dampers (:mod:`vivgym.lines.dampers`)
enter as the model's absorbers. Without them the frequencies are the closed form
``f_n = n/(2L) sqrt(H/m) sqrt(1 + n²π² EI/(H L²))`` (tested to 1e-9).
Derivation and sources: ``docs/lines.md``.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import NDArray

from vivgym.lines.config import Line
from vivgym.lines.dampers import model_absorbers
from vivgym.physics.modes import natural_frequencies

__all__ = ["MAX_MODES", "line_frequencies", "lock_in", "shedding_frequency",
           "taut_beam_frequency", "tension_parameter", "time_scale"]

MAX_MODES = 1000
"""Most modes a call computes."""


def tension_parameter(line: Line) -> float:
    """``s = L sqrt(H/(2 EI))`` [-]."""
    return line.span * math.sqrt(line.tension / (2.0 * line.ei))


def time_scale(line: Line) -> float:
    """``T₀ = L² sqrt(m/EI)`` [s]: dimensionless time ``τ = t/T₀``."""
    return line.span**2 * math.sqrt(line.mass / line.ei)


def taut_beam_frequency(line: Line, n: int | NDArray) -> NDArray[np.float64]:
    """The closed form ``f_n = n/(2L) sqrt(H/m) sqrt(1 + n²π² EI/(H L²))`` [Hz]."""
    n = np.asarray(n, dtype=float)
    L, H = line.span, line.tension
    return n / (2.0 * L) * np.sqrt(H / line.mass) * np.sqrt(
        1.0 + n**2 * math.pi**2 * line.ei / (H * L**2))


def line_frequencies(line: Line, count: int) -> NDArray[np.float64]:
    """The lowest ``count`` natural frequencies [Hz], ascending, by the exact mode solver,
    with the line's dampers (each branch one absorber: :mod:`vivgym.lines.dampers`)."""
    if not 1 <= count <= MAX_MODES:
        raise ValueError(f"count: must be in [1, {MAX_MODES}], got {count}")
    absorbers = model_absorbers(line.dampers, line.span, line.mass, line.ei)
    omega = natural_frequencies(tension_parameter(line), absorbers, count)
    return omega / (2.0 * math.pi * time_scale(line))


def shedding_frequency(line: Line, wind_speed: float | None = None) -> float:
    """``f_s = St U / D`` [Hz] (``U``: the line's wind unless given)."""
    u = line.wind_speed if wind_speed is None else wind_speed
    return line.strouhal * u / line.diameter


def lock_in(line: Line, wind_speed: float | None = None, band: float = 0.05
            ) -> dict[str, Any]:
    """The mode nearest to the shedding frequency, and every mode within ``band`` of it.

    Parameters
    ----------
    line : Line
        The span.
    wind_speed : float, optional
        ``U`` [m/s] (default: the line's).
    band : float
        Relative half-width: modes with ``|f_n/f_s − 1| ≤ band`` are listed.

    Returns
    -------
    dict
        ``mode`` (1-based), ``frequency_hz``, ``shedding_hz``, ``band`` (list of ``{mode,
        frequency_hz}``).
    """
    f_s = shedding_frequency(line, wind_speed)
    # the taut-string estimate n ≈ 2L f_s / c bounds the mode from above (EI only raises f_n)
    c = math.sqrt(line.tension / line.mass)
    top = math.ceil(2.0 * line.span * f_s * (1.0 + band) / c) + 2
    if top > MAX_MODES:
        raise ValueError(f"wind: the shedding frequency {f_s:.4g} Hz lies beyond mode "
                         f"{MAX_MODES} of this span")
    f = line_frequencies(line, top)
    nearest = int(np.argmin(np.abs(f - f_s)))
    within = np.flatnonzero(np.abs(f / f_s - 1.0) <= band)
    return {"mode": nearest + 1, "frequency_hz": float(f[nearest]), "shedding_hz": f_s,
            "band": [{"mode": int(i) + 1, "frequency_hz": float(f[i])} for i in within]}
