"""The lock-in amplitude of a single-mode span against the Skop–Griffin parameter.

Griffin's fit to the peak amplitudes of vortex-induced vibration, as Blevins gives it
(*Flow-Induced Vibration*, 2nd ed., 1990, §3; Skop & Griffin 1973 for the parameter)::

    A_max/D = 1.29 γ / (1 + 0.43 S_G)^3.35,    S_G = 2π St² δ_r,   δ_r = 2m (2πζ)/(ρD²)

so ``S_G = 8π² St² m ζ/(ρD²) = ζ/μ_r`` with ``μ_r = ρD²/(8π² St² m)``, and the mode factor
``γ = max|Y| (∫Y²/∫Y⁴)^{1/2} = 2/√3 ≈ 1.155`` for a sine mode. ``ζ`` is the structural
damping ratio; the fluid damping stays inside the model (as Facchinetti et al. 2004 compare).

The model's peak: one mode of the line (no dampers), its damping ratio set to ``S_G μ_r``,
the wind raised through lock-in (``ω_n/Ω_s`` from 1.3 to 0.7) with the slow flow following
its branch (:mod:`vivgym.lines.continuation`'s rule), the largest antinode amplitude kept.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from numpy.typing import NDArray

from vivgym.lines.config import Line
from vivgym.lines.model import line_model
from vivgym.lines.modes import taut_beam_frequency
from vivgym.lines.simulate import slowflow_response

__all__ = ["GRIFFIN", "griffin_amplitude", "mass_damping_unit", "peak_amplitude"]

GRIFFIN = (1.29, 0.43, 3.35)
"""Griffin's fit ``A/D = a γ/(1 + b S_G)^c`` (Blevins 1990)."""

SINE_MODE_FACTOR = 2.0 / math.sqrt(3.0)
"""``γ`` of a sine mode."""


def griffin_amplitude(s_g: NDArray | float, gamma: float = SINE_MODE_FACTOR) -> NDArray:
    """Griffin's ``A_max/D`` at Skop–Griffin parameter ``s_g``."""
    a, b, c = GRIFFIN
    return a * gamma / (1.0 + b * np.asarray(s_g, dtype=float)) ** c


def mass_damping_unit(line: Line) -> float:
    """``μ_r = ρD²/(8π² St² m)``: ``S_G = ζ/μ_r``."""
    return line.air_density * line.diameter**2 / (
        8.0 * math.pi**2 * line.strouhal**2 * line.mass)


def peak_amplitude(line: Line, s_g: float, mode: int = 97,
                   ratios: NDArray | None = None) -> float:
    """The model's largest ``y_max/D`` of mode ``mode`` alone over a rising wind
    (``ω_n/Ω_s`` = ``ratios``, default 1.3 → 0.7 in 121 steps) at ``S_G = s_g``."""
    line = dataclasses.replace(line, dampers=())
    ratios = np.linspace(1.3, 0.7, 121) if ratios is None else np.asarray(ratios)
    f_n = float(taut_beam_frequency(line, mode))
    zeta = s_g * mass_damping_unit(line)
    state = None
    peak = 0.0
    for r in ratios:
        wind = f_n / r * line.diameter / line.strouhal
        model = line_model(line, wind, 1, damping_ratio=zeta, numbers=np.array([mode]))
        response, steady = slowflow_response(model, state, follow=state is not None)
        state = np.concatenate([steady.a, steady.b])
        peak = max(peak, response.y_max_m / line.diameter)
    return peak
