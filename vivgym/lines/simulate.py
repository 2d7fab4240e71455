"""Steady aeolian vibration of a real line by the multi-mode slow flow or the ROM.

Both start from the same seed: the cable at rest and a small wake, ``1 %`` of the free
Van der Pol amplitude in every mode of the band with a common phase, so that no mode is
favoured; the modes' own growth decides which wins. A sweep passes each steady state on to the
next wind speed (the hysteresis of a slowly changing wind).

Physical outputs (SI): the antinode amplitude ``y_max`` (zero to peak, the largest ``|W(x)|``
of the steady vibration over the span), the response frequency, the dominant mode (largest
modal amplitude), and the bending amplitude and stress at the clamp of
:mod:`vivgym.lines.stress` at that amplitude and frequency.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from vivgym.lines.config import Line
from vivgym.lines.model import LineModel, equivalent_damping_ratio, line_model
from vivgym.lines.stress import bending_amplitude, poffenberger_swart
from vivgym.physics.multimode.lawson import MultiModeLawson
from vivgym.physics.multimode.slowflow import SteadyState, slow_flow_model, steady_state

__all__ = ["BACKENDS", "LineResponse", "rom_response", "simulate_line", "slowflow_response"]

BACKENDS = ("slowflow", "rom")
SEED = 0.01
"""Initial wake amplitude in every mode, as a fraction of the free Van der Pol amplitude."""


@dataclass(frozen=True)
class LineResponse:
    """A steady response in model units and SI.

    Attributes
    ----------
    model : LineModel
        The model it belongs to.
    y : ndarray, shape (K,), complex
        Modal cable amplitudes ``A_j`` (``y_j = A_j e^{iωt} + c.c.``; for the ROM, the
        complex amplitudes fitted over the last window).
    b : ndarray, shape (K,), complex
        Wake amplitudes ``B_j`` (same convention).
    frequency_hz : float
        Response frequency.
    steady : bool
        Whether a steady state was reached.
    """

    model: LineModel
    y: NDArray[np.complex128]
    b: NDArray[np.complex128]
    frequency_hz: float
    steady: bool
    y_max_m: float

    @property
    def dominant_mode(self) -> int:
        """The mode number with the largest modal amplitude."""
        return int(self.model.basis.modes[int(np.argmax(np.abs(self.y)))])

    def summary(self) -> dict[str, Any]:
        """The JSON of ``vivgym line simulate`` (SI units)."""
        line = self.model.line
        yb = bending_amplitude(self.y_max_m, self.frequency_hz, line.tension, line.mass,
                               line.ei)
        stress = (None if line.wire_diameter is None else
                  poffenberger_swart(yb, line.tension, line.ei, line.wire_diameter,
                                     line.wire_modulus))
        return {"y_max_m": self.y_max_m, "y_max_over_d": self.y_max_m / line.diameter,
                "frequency_hz": self.frequency_hz, "dominant_mode": self.dominant_mode,
                "yb_m": yb, "stress_pa": stress, "steady": bool(self.steady),
                "wind_speed_m_s": self.model.wind_speed,
                "modes": self.model.basis.modes.tolist(),
                "modal_antinode_m": (2.0 * math.sqrt(2.0) * np.abs(self.y)
                                     * line.diameter).tolist(),
                "damping_ratio": self.model.damping_ratio}


def _antinode(model: LineModel, amplitudes: NDArray[np.complex128]) -> float:
    """``max_ξ 2|Σ_j Y_j(ξ) A_j|`` times ``D`` [m]: the largest amplitude of the standing
    vibration with complex cable amplitudes ``A_j`` (basis coordinates)."""
    top = int(model.basis.modes[-1])
    xi = np.linspace(0.0, 1.0, 64 * top + 1)
    shape = model.basis.displacement(xi, amplitudes.real) + 1j * model.basis.displacement(
        xi, amplitudes.imag)
    return float(2.0 * np.max(np.abs(shape)) * model.line.diameter)


def _seed(model: LineModel) -> tuple[NDArray, NDArray]:
    p = model.params
    K = p.modes
    free = p.C_L0 * math.sqrt(1.0 / np.max(np.einsum("iiii->i", p.quartic)))
    return np.zeros(K, dtype=complex), np.full(K, 0.5 * SEED * free, dtype=complex)


def slowflow_response(model: LineModel, start: tuple[NDArray, NDArray] | None = None
                      ) -> tuple[LineResponse, SteadyState]:
    """The steady state of the slow flow from ``start`` (``(A, B)`` in the model's modal
    coordinates; default :data:`SEED`)."""
    flow = slow_flow_model(model.params, _model_omegas(model))
    a0, b0 = _seed(model) if start is None else start
    state = steady_state(flow, a0, b0)
    cable = flow.cable @ state.a
    response = LineResponse(model=model, y=cable, b=state.b,
                            frequency_hz=model.to_hz(model.params.omega_s + state.nu),
                            steady=state.steady, y_max_m=_antinode(model, cable))
    return response, state


def _model_omegas(model: LineModel) -> NDArray[np.float64]:
    """The basis frequencies in the model's time unit."""
    t0 = model.time_unit * 2.0 * math.pi
    return model.frequencies_hz * t0


def rom_response(model: LineModel, start: NDArray | None = None, *, periods: float | None = None,
                 window: float = 40.0, steps_per_period: int = 24) -> tuple[LineResponse,
                                                                             NDArray]:
    """The ROM integrated from ``start`` (state vector; default :data:`SEED`) for ``periods``
    shedding periods (default 40 decay times of the band), with amplitudes fitted over the
    last ``window`` periods. Steady when the amplitude of the last window is within 0.5 % of
    the window before."""
    p = model.params
    K, n = p.modes, p.n_absorbers
    x0 = np.zeros(4 * K + 2 * n)
    if start is None:
        _, b0 = _seed(model)
        x0[2 * K:4 * K:2] = 2.0 * b0.real
    else:
        x0[:] = start
    batch = MultiModeLawson(p.vector, K, n, steps_per_period)
    if periods is None:
        decay = float(np.min(np.diag(p.damping) / np.diag(p.mass))) * 0.5
        periods = 40.0 / decay / (2.0 * math.pi / p.omega_s)
    per_window = round(window * steps_per_period)
    total = max(int(periods * steps_per_period) - 2 * per_window, 0)
    x, _ = batch.advance(x0[None], total)
    x, records = batch.advance(x, 2 * per_window, stride=1)
    records = records[0]
    h = batch.h[0]
    times = h * np.arange(1, len(records) + 1)
    omega = _dominant_frequency(records[per_window:, 0:2 * K:2], h)
    late = _complex_amplitudes(records[per_window:, 0:2 * K:2], times[per_window:], omega)
    early = _complex_amplitudes(records[:per_window, 0:2 * K:2], times[:per_window], omega)
    wake = _complex_amplitudes(records[per_window:, 2 * K:4 * K:2], times[per_window:], omega)
    y_late, y_early = _antinode(model, late), _antinode(model, early)
    steady = abs(y_late - y_early) <= 5e-3 * max(y_late, 1e-30)
    return LineResponse(model=model, y=late, b=wake, frequency_hz=model.to_hz(omega),
                        steady=steady, y_max_m=y_late), x[0]


def _dominant_frequency(y: NDArray, h: float) -> float:
    """Mean angular frequency of the largest modal coordinate from its upward zero
    crossings (linear interpolation)."""
    j = int(np.argmax(np.max(np.abs(y), axis=0)))
    s = y[:, j]
    up = np.flatnonzero((s[:-1] < 0.0) & (s[1:] >= 0.0))
    if len(up) < 2:
        return float("nan")
    t = (up + s[up] / (s[up] - s[up + 1])) * h
    return 2.0 * math.pi * (len(t) - 1) / (t[-1] - t[0])


def _complex_amplitudes(y: NDArray, t: NDArray, omega: float) -> NDArray[np.complex128]:
    """Least-squares ``A_j`` with ``y_j(t) ≈ A_j e^{iωt} + c.c.`` over the samples."""
    design = np.stack([np.cos(omega * t), -np.sin(omega * t)], axis=1)
    coef, *_ = np.linalg.lstsq(design, y, rcond=None)
    return 0.5 * (coef[0] + 1j * coef[1])


def simulate_line(line: Line, wind_speed: float | None = None, modes: int = 7,
                  backend: str = "slowflow") -> dict[str, Any]:
    """``vivgym line simulate``: the steady vibration of ``line`` at ``wind_speed`` on
    ``modes`` modes around lock-in, by ``backend`` (module docstring).

    Without ``self_damping.ratio`` the damping ratio is the power law's at the slow flow's
    amplitude (fixed point to 0.5 %); the ROM then runs with that ratio.
    """
    if backend not in BACKENDS:
        raise ValueError(f"backend: must be one of {', '.join(BACKENDS)}, got {backend!r}")
    model = line_model(line, wind_speed, modes)
    response, _ = slowflow_response(model)
    if line.damping_ratio is None:
        for _ in range(30):
            zeta = equivalent_damping_ratio(line, max(response.y_max_m, 1e-6 * line.diameter),
                                            response.frequency_hz)
            model = replace(line_model(line, wind_speed, modes, damping_ratio=zeta))
            previous = response.y_max_m
            response, _ = slowflow_response(model)
            if abs(response.y_max_m - previous) <= 5e-3 * max(previous, 1e-30):
                break
    if backend == "rom":
        response, _ = rom_response(model)
    return response.summary()
