"""Exact linear modes: closed forms, an independent Rayleigh–Ritz model, jump conditions."""

from __future__ import annotations

import numpy as np
import pytest

from tests.reference.rayleigh_ritz import extrapolated_frequencies
from vivgym.params import Absorber
from vivgym.physics.beam import bare_count, bare_frequency, wavenumbers
from vivgym.physics.green import receptance
from vivgym.physics.modes import (
    absorber_impedance,
    frequency_count,
    mode_shape,
    natural_frequencies,
)

PI4 = np.pi ** 4


def _pair(k: float, alpha1: float = 0.01, alpha2: float = 0.2) -> tuple[Absorber, ...]:
    return (Absorber(0.1, alpha1, alpha2, k), Absorber(0.9, alpha1, alpha2, k))


@pytest.mark.parametrize("s", [0.0, 2.0, 2000.0])
def test_bare_beam_matches_closed_form(s: float) -> None:
    j = np.arange(1, 151)
    exact = j * np.pi * np.sqrt(j ** 2 * np.pi ** 2 + 2 * s ** 2)
    np.testing.assert_allclose(natural_frequencies(s, (), 150), exact, rtol=1e-13)
    np.testing.assert_allclose(bare_frequency(j, s), exact, rtol=1e-15)


def test_wavenumbers_satisfy_the_dispersion_relation() -> None:
    omega = np.array([1e-3, 1.0, 13.3, 4.4e6])
    for s in (0.0, 2.0, 5000.0):
        a, b = wavenumbers(omega, s)
        np.testing.assert_allclose(a * b, omega, rtol=1e-14)
        # difference of two large numbers: the error is a few ulps of b²
        np.testing.assert_array_less(np.abs(b * b - a * a - 2 * s * s), 1e-15 * b * b + 1e-300)


def test_receptance_matches_its_modal_expansion() -> None:
    s, omega = 2.0, 30.0
    x = np.array([0.1, 0.37, 0.9])
    j = np.arange(1, 200001)[:, None, None]
    lam = bare_frequency(j, s) ** 2
    series = np.sum(2 * np.sin(j * np.pi * x[None, :, None]) * np.sin(j * np.pi * x[None, None, :])
                    / (lam - omega ** 2), axis=0)
    np.testing.assert_allclose(receptance(omega, s, x, x)[0], series, rtol=1e-8, atol=1e-12)


CASES = [
    pytest.param(2.0, _pair(PI4 / 2.5), id="fig8-pair"),
    pytest.param(2.0, _pair(2 * PI4), id="fig3-pair"),
    pytest.param(0.0, (Absorber(0.37, 0.05, 0.3, 150.0),), id="single-s0"),
    pytest.param(50.0, _pair(PI4), id="tension-50"),
    pytest.param(2.0, _pair(0.0), id="energy-sink"),
]


@pytest.mark.parametrize(("s", "absorbers"), CASES)
def test_frequencies_match_independent_rayleigh_ritz(s: float, absorbers: tuple) -> None:
    count = 12
    ours = natural_frequencies(s, absorbers, count)
    reference = extrapolated_frequencies(s, [a.__dict__ for a in absorbers], count)
    np.testing.assert_allclose(ours, reference, rtol=1e-6)


def test_no_root_lost_when_absorber_is_tuned_to_a_bare_mode() -> None:
    """Ψ_p has its pole exactly at the bare first frequency: the mode splits in two."""
    s = 2.0
    alpha2 = 0.2
    k = alpha2 * float(bare_frequency(1, s)) ** 2
    absorbers = (Absorber(0.5, 0.0, alpha2, k),)
    ours = natural_frequencies(s, absorbers, 6)
    reference = extrapolated_frequencies(s, [a.__dict__ for a in absorbers], 6)
    np.testing.assert_allclose(ours, reference, rtol=1e-6)
    assert ours[0] < bare_frequency(1, s) < ours[1]


def test_count_is_monotone_and_steps_by_one_at_each_root() -> None:
    absorbers = _pair(PI4 / 2.5)
    roots = natural_frequencies(2.0, absorbers, 20)
    grid = np.sort(np.concatenate([np.linspace(0.1, roots[-1] * 1.001, 4000),
                                   roots * (1 - 1e-9), roots * (1 + 1e-9)]))
    count = frequency_count(grid, 2.0, absorbers)
    assert np.all(np.diff(count) >= 0)
    np.testing.assert_array_equal(frequency_count(roots * (1 + 1e-9), 2.0, absorbers),
                                  np.arange(1, 21))
    np.testing.assert_array_equal(frequency_count(roots * (1 - 1e-9), 2.0, absorbers),
                                  np.arange(0, 20))


def test_high_tension_high_modes_do_not_overflow() -> None:
    absorbers = _pair(PI4)
    omega = natural_frequencies(5000.0, absorbers, 200)
    assert np.all(np.isfinite(omega)) and np.all(np.diff(omega) > 0)
    # inertia bound: each absorber shifts the count of modes below ω by at most two
    assert abs(int(bare_count(omega[-1] * (1 + 1e-12), 5000.0)) - 200) <= 2 * len(absorbers)
    shape = mode_shape(omega[-1], 5000.0, absorbers)
    x, w = shape.quadrature()
    assert np.all(np.isfinite(shape(x)))
    assert np.sum(w * shape(x) ** 2) == pytest.approx(1.0, rel=1e-10)
    assert shape.residual < 1e-10


def test_mode_at_a_node_of_every_absorber_is_the_bare_mode() -> None:
    """With absorbers at 0.1 and 0.9, bare mode 10 has nodes at both: it is a coupled mode."""
    absorbers = _pair(PI4)
    omega = natural_frequencies(2.0, absorbers, 12)
    hit = np.argmin(np.abs(omega - bare_frequency(10, 2.0)))
    assert omega[hit] == pytest.approx(float(bare_frequency(10, 2.0)), rel=1e-12)
    shape = mode_shape(omega[hit], 2.0, absorbers)
    xi = np.linspace(0, 1, 501)
    np.testing.assert_allclose(shape(xi), np.sqrt(2) * np.sin(10 * np.pi * xi), atol=1e-7)


@pytest.mark.parametrize(("s", "absorbers"), CASES[:4])
def test_mode_shapes_satisfy_boundary_and_jump_conditions(s: float, absorbers: tuple) -> None:
    for omega in natural_frequencies(s, absorbers, 4):
        shape = mode_shape(omega, s, absorbers)
        scale = max(1.0, shape.b ** 3)
        for end in (0.0, 1.0):
            assert abs(shape(end)) < 1e-10
            assert abs(shape.derivative(end, 2)) < 1e-9 * max(1.0, shape.b ** 2)
        z = absorber_impedance(omega, absorbers)[0]
        for p, absorber in enumerate(absorbers):
            left, right = absorber.xi - 1e-12, absorber.xi
            for m in range(3):
                assert shape.derivative(left, m) == pytest.approx(
                    shape.derivative(right, m), abs=1e-7 * max(1.0, shape.b ** m))
            jump = shape.derivative(left, 3) - shape.derivative(right, 3)
            assert jump == pytest.approx(z[p] * shape(right), abs=1e-7 * scale)
        x, w = shape.quadrature()
        assert np.sum(w * shape(x) ** 2) == pytest.approx(1.0, rel=1e-12)
