"""The environments' slow-flow integrator (ETDRK4, vivgym.physics.slowflow.etd) against independent
references: the φ functions from a matrix exponential, the closed-form linear response, the
method's order, and DOP853 on decisions of the default environment."""

from __future__ import annotations

import math
from types import SimpleNamespace

import gymnasium as gym
import numpy as np
import pytest
import scipy.linalg

import vivgym
from vivgym.physics.slowflow import (
    SLOW_HEAD,
    integrate_slow_flow,
    settle_tail,
    slow_rhs,
    slow_vector_from_rom,
)
from vivgym.physics.slowflow.etd import (
    DEFAULT_STEP_PHASE,
    LANES,
    WAKE_STEP,
    advance_etd,
    advance_etd_batch,
    etd_coefficients,
    etd_run,
    etd_step_count,
    remainders,
)

SLOW = vivgym.ENV_IDS[1]


def _phi_by_expm(z: complex) -> tuple[complex, complex, complex, complex]:
    """``(e^z, φ1, φ2, φ3)`` from the exponential of the augmented matrix (Saad's trick)."""
    m = np.zeros((4, 4), dtype=complex)
    m[0, 0] = z
    m[0, 1] = m[1, 2] = m[2, 3] = 1.0
    e = scipy.linalg.expm(m)
    return e[0, 0], e[0, 1], e[0, 2], e[0, 3]


@pytest.mark.parametrize("z", [0j, 1e-9 - 1e-7j, -0.003 - 0.2j, -0.01 - 0.26j, -0.01 - 0.49j,
                               -0.01 - 0.51j, -0.05 - 3.0j, -0.4 - 0.2j, -2.0 + 0j,
                               -0.3 - 25.0j])
def test_etd_coefficients_match_the_augmented_matrix_exponential(z: complex) -> None:
    ez, p1, p2, p3 = _phi_by_expm(z)
    _, q1, _, _ = _phi_by_expm(0.5 * z)
    expected = [ez, np.exp(0.5 * z), q1, p1 - 3 * p2 + 4 * p3, p2 - 2 * p3, 4 * p3 - p2]
    got = etd_coefficients(z)
    for g, e in zip(got, expected, strict=True):
        assert abs(g - e) <= 1e-12 * max(abs(e), 1e-3)


def test_the_remainders_are_the_slow_flow_less_its_linear_part() -> None:
    """ETDRK4's split must be the slow flow's own equations: (−D − iΔ)Ã + N_A and N_B equal
    slow_rhs at random states."""
    _, vectors, _ = _decision_problems(3)
    rng = np.random.default_rng(1)
    out = np.empty(4)
    for k in vectors:
        for _ in range(20):
            z = rng.normal(0.0, [0.05, 0.05, 0.1, 0.1])
            slow_rhs(z, k, out)
            n_ar, n_ai, n_br, n_bi = remainders(z[0], z[1], z[2], z[3], k[2], k[3], k[4],
                                                 k[5], k[6], k[7], k[10], k[11], k[12])
            linear = complex(-k[1], -k[0]) * complex(z[0], z[1])
            np.testing.assert_allclose([linear.real + n_ar, linear.imag + n_ai, n_br, n_bi],
                                       out, rtol=1e-12, atol=1e-18)


def _linear_vector(delta: float, decay: float, c: float) -> np.ndarray:
    """Coefficients with the Duffing term, the wake's dynamics and its coupling off: ``B`` is
    constant and ``Ã' = (−D − iΔ) Ã − i c B`` is linear."""
    k = np.zeros(SLOW_HEAD)
    k[0], k[1], k[3] = delta, decay, c
    k[8] = 1.0  # wake model on, with k4 = k7 = 0: B' = 0
    return k


def test_the_beat_of_a_linear_cable_is_exact_in_two_steps() -> None:
    delta, decay, c, b = 0.9, 0.002, 0.004, 0.11
    k = _linear_vector(delta, decay, c)
    a0 = complex(0.03, -0.01)
    T = 50.0  # about 7 turns of the beat
    ar, ai, br, bi = etd_run(a0.real, a0.imag, b, 0.0, k, T, 2)
    L = complex(-decay, -delta)
    exact = np.exp(L * T) * a0 + (np.exp(L * T) - 1.0) / L * (-1j * c * b)
    assert complex(ar, ai) == pytest.approx(exact, abs=1e-15)
    assert (br, bi) == (b, 0.0)


def _decision_problems(count: int, seed: int = 0) -> tuple[list[np.ndarray], list[np.ndarray],
                                                           float]:
    """Start states and coefficient vectors of ``count`` random-action decisions of the
    default slow-flow environment, and the factor from ``|u|`` to ``A/a_ref``."""
    env = gym.make(SLOW).unwrapped
    env.reset(seed=seed)
    env.action_space.seed(seed)
    engine = env.engine
    states, vectors = [], []
    for _ in range(count):
        states.append(engine.slow.z[0].copy())
        env.step(env.action_space.sample())
        k = np.empty(SLOW_HEAD)
        slow_vector_from_rom(engine.plant.params[0], engine.plant.omega_y[0], 0.0, k)
        vectors.append(k)
    return states, vectors, 2.0 * engine.sensor_gain / engine.amplitude_scale


def _reference(z0: np.ndarray, k: np.ndarray, T: float) -> np.ndarray:
    """Dormand–Prince 5(4) at rtol 1e-11 (the Rosenbrock method's partner)."""
    co = SimpleNamespace(vector=k, wake=True)  # what integrate_slow_flow reads
    _, states = integrate_slow_flow([z0[0], z0[1], z0[2], 0.0], co, T, rtol=1e-11,
                                    atol=1e-14, method="dopri")
    return states[-1, :3]


def test_fourth_order_convergence_on_a_nonlinear_decision() -> None:
    states, vectors, _ = _decision_problems(3)
    z0, k = states[2], vectors[2]
    ref = etd_run(z0[0], z0[1], z0[2], 0.0, k, 50.0, 1024)
    errors = []
    for n in (32, 64):
        got = etd_run(z0[0], z0[1], z0[2], 0.0, k, 50.0, n)
        errors.append(math.hypot(got[0] - ref[0], got[1] - ref[1]))
    assert 10.0 < errors[0] / errors[1] < 24.0  # 2⁴ = 16


@pytest.mark.parametrize(("step_phase", "mean_error", "max_error", "steps"),
                         [(DEFAULT_STEP_PHASE, 1.5e-4, 2e-3, (10, 25)),
                          (0.5, 1.5e-5, 1.5e-4, (20, 40))])
def test_step_rule_is_accurate_on_random_decisions(step_phase: float, mean_error: float,
                                                   max_error: float,
                                                   steps: tuple[int, int]) -> None:
    """Against DOP853 at rtol 1e-11 over 120 random-action decisions of the default env:
    amplitude error in units of a_ref, wake amplitude, and the mean number of steps."""
    states, vectors, scale = _decision_problems(120)
    errors, counts = [], []
    for z0, k in zip(states, vectors, strict=True):
        y = z0.copy()
        counts.append(advance_etd(y, k, 50.0, step_phase))
        ref = _reference(z0, k, 50.0)
        errors.append(scale * 2.0 * math.hypot(y[0] - ref[0], y[1] - ref[1]))
        assert y[2] == pytest.approx(ref[2], rel=2e-3)
    errors = np.array(errors)
    assert errors.mean() < mean_error
    assert errors.max() < max_error
    assert steps[0] < np.mean(counts) < steps[1]


def test_batched_lanes_equal_single_runs_bit_for_bit() -> None:
    """advance_etd_batch steps states side by side (sorted, LANES at a time, vectorized):
    each must end exactly where advance_etd takes it alone, whichever rows are batched."""
    states, vectors, _ = _decision_problems(3 * LANES + 5, seed=2)  # full lanes, a remainder
    y0, k = np.array(states), np.array(vectors)
    alone = y0.copy()
    counts = np.array([advance_etd(alone[i], k[i], 50.0, DEFAULT_STEP_PHASE)
                       for i in range(len(alone))])
    assert counts.min() > 0 and len(set(counts)) > 5  # lanes of unequal lengths
    for rows in (np.arange(len(y0)), np.arange(len(y0))[::-3]):
        y, taken = y0.copy(), np.full(len(y0), -7)
        advance_etd_batch(y, k, rows, 50.0, DEFAULT_STEP_PHASE, taken)
        np.testing.assert_array_equal(y[rows], alone[rows])
        np.testing.assert_array_equal(taken[rows], counts[rows])
        others = np.setdiff1d(np.arange(len(y0)), rows)
        np.testing.assert_array_equal(y[others], y0[others])  # untouched


def test_step_count_follows_the_detuning_and_the_wake() -> None:
    k = _linear_vector(0.6, 0.002, 0.004)
    assert etd_step_count(0.0, 0.0, 0.1, 0.0, k, 50.0, 0.75) == math.ceil(50 * 0.6 / 0.75)
    k[4], k[5], k[6] = 2.0, 0.08, 6.0  # wake relaxation 2 k4 C_L0² = 0.32 at its free level
    k[0] = 0.0
    b_free = math.sqrt(k[5] / k[6])
    assert etd_step_count(0.0, 0.0, b_free, 0.0, k, 50.0, 0.75) == math.ceil(
        50 * 0.32 / WAKE_STEP)


def test_a_blow_up_is_reported_and_leaves_the_state() -> None:
    _, vectors, _ = _decision_problems(1)
    k = vectors[0].copy()
    k[2] = -1e12  # a wildly softening cable
    y = np.array([1e3, 0.0, 0.1])
    before = y.copy()
    assert advance_etd(y, k, 50.0, DEFAULT_STEP_PHASE) == -1
    np.testing.assert_array_equal(y, before)
    y = np.array([np.nan, 0.0, 0.1])
    assert advance_etd(y, vectors[0], 50.0, DEFAULT_STEP_PHASE) == -1


def test_the_linearised_tail_of_a_warm_up_matches_a_tight_integration() -> None:
    """Warm-ups (5000 from rest, nominal absorbers) at twelve seeded winds: finished by the
    linearised flow once settled (settle_tail, which applies in most of them), they agree
    with Dormand–Prince at rtol 1e-11 to 2e-5 of the cable amplitude."""
    env = gym.make(SLOW).unwrapped
    engine = env.engine
    applied = 0
    for seed in range(12):
        env.reset(seed=seed)
        k = np.empty(SLOW_HEAD)
        slow_vector_from_rom(engine.plant.params[0], engine.plant.omega_y[0], 0.0, k)
        start = np.array([0.0, 0.0, 0.5 * engine.free_wake])
        ref = _reference(start, k, 5000.0)
        y = start.copy()
        tail = False
        for piece in range(10):
            assert advance_etd(y, k, 500.0, DEFAULT_STEP_PHASE) > 0
            if piece < 9 and settle_tail(y, k, 500.0 * (9 - piece)):
                tail = True
                break
        a_ref = math.hypot(ref[0], ref[1])
        error = math.hypot(y[0] - ref[0], y[1] - ref[1]) / a_ref
        # settled copies: the tail is exact to its quadratic remainder; the others (slowly
        # settling near lock-in) carry ETDRK4's error over 5000 (measured up to 2.2e-4)
        assert error < (2e-5 if tail else 5e-4)
        assert y[2] == pytest.approx(ref[2], rel=1e-5)
        applied += tail
    assert applied >= 9


def test_no_tail_away_from_a_steady_state() -> None:
    _, vectors, _ = _decision_problems(1)
    y = np.array([0.0, 0.0, 0.05])  # from rest, far from the steady state
    before = y.copy()
    assert not settle_tail(y, vectors[0], 1000.0)
    np.testing.assert_array_equal(y, before)
