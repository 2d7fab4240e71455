"""Relative periodic orbits of the multi-mode slow flow (``vivgym/physics/multimode/orbit.py``):
two modes beating, found by Newton on the period map, checked with the adaptive integrator."""

from __future__ import annotations

import numpy as np
import pytest

from vivgym.lines import load_line
from vivgym.lines.model import band_modes, line_model
from vivgym.lines.simulate import _seed, first_damping_ratio, line_slow_flow
from vivgym.physics.multimode.orbit import beat, floquet, relative_periodic_orbit
from vivgym.physics.multimode.steady import settle, steady_state


@pytest.fixture(scope="module")
def beating():
    """Bare Drake at 300 m and 1 m/s, its damping ratio fixed: modes 2 and 3 of the band
    beat. The flow, the seed with every mode alike and the state 8 decay times on from it
    (at 6, Newton gives up: still too far from the orbit)."""
    line = load_line("drake_300m")
    model = line_model(line, 1.0, 7, damping_ratio=first_damping_ratio(line, 1.0),
                       numbers=band_modes(line, 1.0, 7))
    flow = line_slow_flow(model)
    seed = np.concatenate(_seed(model, others=1.0))
    z, _ = settle(flow, seed, 8.0 / flow.slowest_decay_rate)
    return flow, seed, z


@pytest.fixture(scope="module")
def orbit(beating):
    flow, _, z = beating
    guess = beat(flow, z)
    assert guess is not None
    found = relative_periodic_orbit(flow, z, *guess)
    assert found is not None
    return found


def test_the_orbit_comes_back_turned_after_a_period(beating, orbit) -> None:
    # the adaptive integrator at a tight tolerance: z(T) = e^{iθ} z(0), and the two modes
    # beat at the period (θ/T is the rate of the larger, T the beat of the two)
    flow, _, _ = beating
    end, _ = settle(flow, orbit.z, orbit.period, rtol=1e-10)
    gap = np.max(np.abs(end * np.exp(-1j * orbit.turn) - orbit.z))
    assert gap <= 1e-5 * np.max(np.abs(orbit.z))
    K = flow.modes
    assert set(np.argsort(orbit.peak[:K])[-2:]) == {2, 3}
    assert 150.0 < orbit.period < 300.0  # 2π over the two modes' detunings apart (0.03)


def test_the_flow_stays_on_the_stable_orbit_and_returns_to_it(beating, orbit) -> None:
    # the adaptive flow from the orbit ends on its peaks after ten decay times; from the
    # orbit with its second mode 5 % up, it comes back (the slow multipliers, about 0.998 a
    # period, are the cable's damping)
    flow, _, _ = beating
    K = flow.modes
    assert orbit.stable
    assert 0.99 < np.max(np.abs(orbit.multipliers)) < 1.0

    def gap(z0, decays):
        z, h = settle(flow, z0, decays / flow.slowest_decay_rate, rtol=1e-7)
        peak = np.zeros(len(z))
        settle(flow, z, 3.0 * orbit.period, h, peak, rtol=1e-7)
        return np.max(np.abs(peak[:K] - orbit.peak[:K])) / np.max(orbit.peak[:K])

    assert gap(orbit.z, 10.0) <= 1e-4
    pushed = orbit.z.copy()
    pushed[3] *= 1.05
    assert gap(pushed, 10.0) < 0.3 * gap(pushed, 0.5)


def test_steady_state_from_the_seed_ends_on_the_orbit(beating, orbit) -> None:
    # the window test alone stops about 1 % above it, the smaller modes still decaying
    flow, seed, _ = beating
    state = steady_state(flow, seed)
    assert state.steady and not state.coherent
    K = flow.modes
    assert np.max(np.abs(np.abs(state.a) - orbit.peak[:K])) <= 1e-6 * np.max(orbit.peak[:K])
    assert state.time < 12.0 / flow.slowest_decay_rate  # not the 20 decay times of windows


def test_an_orbit_is_followed_to_a_nearby_damping(beating, orbit) -> None:
    # Newton from the orbit at ζ, on its derivative, to the orbit at 1.01 ζ: periodic, lower
    # and stable there too
    flow, _, _ = beating
    line = load_line("drake_300m")
    model = line_model(line, 1.0, 7, damping_ratio=1.01 * first_damping_ratio(line, 1.0),
                       numbers=band_modes(line, 1.0, 7))
    damper = line_slow_flow(model)
    nearby = relative_periodic_orbit(damper, orbit.z, orbit.period, orbit.turn,
                                     derivative=orbit.derivative)
    assert nearby is not None
    end, _ = settle(damper, nearby.z, nearby.period, rtol=1e-10)
    gap = np.max(np.abs(end * np.exp(-1j * nearby.turn) - nearby.z))
    assert gap <= 1e-5 * np.max(np.abs(nearby.z))
    K = flow.modes
    assert np.max(nearby.peak[:K]) < np.max(orbit.peak[:K])
    assert floquet(damper, nearby).stable


def test_a_single_frequency_state_does_not_beat() -> None:
    line = load_line("drake_300m")
    model = line_model(line, 5.0, 3, damping_ratio=6e-4)
    flow = line_slow_flow(model)
    state = steady_state(flow, np.concatenate(_seed(model)))
    assert state.coherent
    assert beat(flow, np.concatenate([state.a, state.b])) is None
    one = line_slow_flow(line_model(line, 5.0, 1, damping_ratio=6e-4))
    assert beat(one, np.array([0.1, 0.2], dtype=complex)) is None


def test_the_fixed_step_march_takes_whole_steps(beating) -> None:
    # rtol 0: duration/h steps of h, none rejected and none cut to a sliver (after six steps
    # of 0.1, 0.1 + 9e-17 is left); 7 steps of 0.1 at once are 7 single steps
    from vivgym.physics.multimode.steady import _integrate

    flow, _, z = beating
    args = flow.arrays()
    peak = np.zeros(len(z))
    whole, last = _integrate(z.copy(), args, 7 * 0.1, 0.1, 0.0, peak)
    assert abs(last - 0.1) < 1e-12
    single, highest = z.copy(), np.zeros(len(z))  # the peaks are met at the steps
    for _ in range(7):
        single, step = _integrate(single, args, 0.1, 0.1, 0.0, np.zeros(len(z)))
        assert step == 0.1
        highest = np.maximum(highest, np.abs(single))
    assert np.max(np.abs(whole - single)) <= 1e-15 * np.max(np.abs(z))
    assert np.max(np.abs(peak - highest)) <= 1e-15 * np.max(np.abs(z))
    with pytest.raises(ValueError, match="rtol"):
        settle(flow, z, 1.0, rtol=0.0)
