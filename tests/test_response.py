"""Amplitude and frequency measurement from coarse samples."""

from __future__ import annotations

import numpy as np
import pytest

from vivgym.physics.response import extrema, oscillation_amplitude, zero_crossing_frequency


@pytest.mark.parametrize("samples_per_period", [12, 20, 40])
def test_coarsely_sampled_sinusoid_is_measured_exactly(samples_per_period: int) -> None:
    omega, amplitude, phase, offset = 11.7, 0.37, 0.3, 0.05
    t = np.arange(0, 30 * 2 * np.pi / omega, 2 * np.pi / omega / samples_per_period)
    u = offset + amplitude * np.cos(omega * t + phase)
    du = -amplitude * omega * np.sin(omega * t + phase)
    ddu = -amplitude * omega ** 2 * np.cos(omega * t + phase)
    # the sampled range misses the peaks by up to 1 − cos(π/12) ≈ 3.4 %
    assert oscillation_amplitude(t, u, du, ddu) == pytest.approx(amplitude, rel=1e-6)
    assert zero_crossing_frequency(t, u, du, ddu) == pytest.approx(omega, rel=1e-9)
    maxima, minima = extrema(t, u, du, ddu)
    np.testing.assert_allclose(maxima, offset + amplitude, rtol=1e-6)
    np.testing.assert_allclose(minima, offset - amplitude, rtol=1e-5)


def test_harmonics_do_not_bias_the_fundamental_frequency() -> None:
    omega = 3.0
    t = np.arange(0, 50 * 2 * np.pi / omega, 2 * np.pi / omega / 20)
    u = np.cos(omega * t) + 0.05 * np.cos(3 * omega * t)
    du = -omega * np.sin(omega * t) - 0.15 * omega * np.sin(3 * omega * t)
    ddu = -omega ** 2 * np.cos(omega * t) - 0.45 * omega ** 2 * np.cos(3 * omega * t)
    assert zero_crossing_frequency(t, u, du, ddu) == pytest.approx(omega, rel=1e-8)
    assert oscillation_amplitude(t, u, du, ddu) == pytest.approx(1.05, rel=1e-5)


def test_no_oscillation_gives_nan_frequency() -> None:
    t = np.linspace(0, 1, 50)
    assert np.isnan(zero_crossing_frequency(t, t, np.ones_like(t), np.zeros_like(t)))
