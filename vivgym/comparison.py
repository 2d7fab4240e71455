"""Slow flow against the ROM from the same initial state (the paper's Figs. 2–4)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from vivgym.params import System
from vivgym.physics.basis import modal_basis
from vivgym.physics.rom import rom_parameters
from vivgym.physics.slowflow import (
    SlowFlowCoefficients,
    integrate_slow_flow,
    slow_flow_coefficients,
)
from vivgym.physics.states import complex_amplitudes
from vivgym.simulation import SimulationResult, initial_state, simulate_steady

__all__ = ["Comparison", "compare", "rom_to_slow_state", "slow_flow_frequency"]


def rom_to_slow_state(x: NDArray, co: SlowFlowCoefficients) -> NDArray:
    """Complex amplitudes of a ROM state at ``τ = 0``: ``Ã = (y − i ẏ/ω_y)/2``,
    ``B = (q − i q̇/ω̄_s)/2`` (``y = A e^{iω_y τ} + c.c.``)."""
    A, B = complex_amplitudes(x, co.omega_y, co.omega_s)
    return np.array([A.real, A.imag, B.real, B.imag])


def slow_flow_frequency(z: NDArray, co: SlowFlowCoefficients) -> float:
    """Response frequency ``ω̄_s + Im(B'/B)`` of a slow-flow state (the wake's phase rate,
    with its second-order term ``w(q)`` when the coefficients carry it)."""
    A = z[0] + 1j * z[1]
    B = z[2] + 1j * z[3]
    if not co.wake or B == 0:
        return co.omega_s
    return float(co.omega_s + (0.5 * co.omega_y * co.F * A / B).imag
                 + co.wake_frequency(2.0 * abs(B)))


@dataclass(frozen=True)
class Comparison:
    """ROM and slow flow over the same time span from the same initial state.

    ``*_relative_difference`` are (slow flow − ROM)/ROM of the final steady values.
    """

    rom: SimulationResult
    slow_time: NDArray
    slow_a: NDArray
    slow_q: NDArray
    slow_amplitude_y: float
    slow_amplitude_q: float
    slow_frequency: float
    y_midspan: float

    def summary(self) -> dict[str, object]:
        """JSON-ready numbers."""
        rom = self.rom
        return {
            "sigma": rom.sigma,
            "omega_y": rom.omega_y,
            "omega_s": rom.omega_s,
            "duration": rom.duration,
            "rom": {"amplitude_y": rom.amplitude_y, "amplitude_q": rom.amplitude_q,
                    "amplitude_midspan": rom.amplitude_midspan, "frequency": rom.frequency,
                    "steady": rom.steady},
            "slow_flow": {"amplitude_y": self.slow_amplitude_y,
                          "amplitude_q": self.slow_amplitude_q,
                          "amplitude_midspan": abs(self.y_midspan) * self.slow_amplitude_y,
                          "frequency": self.slow_frequency},
            "relative_difference": {
                "amplitude_y": self.slow_amplitude_y / rom.amplitude_y - 1.0,
                "amplitude_q": self.slow_amplitude_q / rom.amplitude_q - 1.0,
                "frequency": self.slow_frequency / rom.frequency - 1.0,
            },
        }


def compare(system: System, sigma: float, *, duration: float | None = None) -> Comparison:
    """Run the ROM to steady state (or for ``duration``) and the slow flow over the same span.

    Both start from :func:`vivgym.simulation.initial_state`.
    """
    basis = modal_basis(system)
    omega_s = system.shedding_frequency(basis.omega, sigma)
    params = rom_parameters(system, basis, omega_s)
    co = slow_flow_coefficients(params, basis.omega, q0=system.physical().lift.q0)
    x0 = initial_state(system, basis)
    rom = simulate_steady(system, sigma, duration=duration, basis=basis, params=params, x0=x0)
    times, states = integrate_slow_flow(rom_to_slow_state(x0, co), co, rom.duration,
                                        rtol=1e-9, atol=1e-13, max_records=200_000)
    a = 2.0 * np.hypot(states[:, 0], states[:, 1])
    q = 2.0 * np.hypot(states[:, 2], states[:, 3])
    return Comparison(rom=rom, slow_time=times, slow_a=a, slow_q=q,
                      slow_amplitude_y=float(a[-1]), slow_amplitude_q=float(q[-1]),
                      slow_frequency=slow_flow_frequency(states[-1], co),
                      y_midspan=basis.y_midspan)
