"""Benchmarks of the integrators, measured in one run so that ratios are meaningful."""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from vivgym.config import load_parameter_set, with_override
from vivgym.physics.basis import modal_basis
from vivgym.physics.rom import (
    DEFAULT_STEPS_PER_PERIOD,
    LawsonBatch,
    integrate_reference,
    rom_parameters,
)
from vivgym.resources import CONFIG_ROOT
from vivgym.simulation import initial_state

__all__ = ["BENCH_CONFIG", "bench_env", "bench_rom", "bench_slowflow", "profile_vector_env"]

BENCH_CONFIG = CONFIG_ROOT / "paper" / "fig8.yaml"
"""The benchmark's parameter set: paper Fig. 8 with nonlinear absorbers (γ = k)."""


def _best_of(fn: Callable[[], object], repeats: int) -> float:
    """The best wall time of ``fn`` over ``repeats`` runs."""
    return _best_of_each([fn], repeats)[0]


def _best_of_each(fns: Sequence[Callable[[], object]], repeats: int) -> list[float]:
    """The best wall time of each of ``fns`` over ``repeats`` rounds that run them in turn:
    a machine whose speed drifts during the run slows them all alike, so their ratios hold
    better than with each timed in a block of its own."""
    best = [np.inf] * len(fns)
    for _ in range(repeats):
        for i, fn in enumerate(fns):
            start = time.perf_counter()
            fn()
            best[i] = min(best[i], time.perf_counter() - start)
    return [float(b) for b in best]


def bench_rom(*, naive_periods: float = 100.0, single_periods: float = 20000.0,
              batch_size: int = 256, batch_periods: float = 2000.0, repeats: int = 3,
              config: Path = BENCH_CONFIG) -> dict[str, float | int | str]:
    """Simulated shedding periods per wall-clock second of three ways to integrate the ROM.

    (a) ``solve_ivp(RK45, rtol=1e-6)`` (other arguments at their defaults) on
    :func:`vivgym.physics.rom.rhs`; (b) the Lawson integrator on one trajectory (float64);
    (c) the Lawson integrator on ``batch_size`` trajectories with different detunings
    σ ∈ [−200, 200], in float32 (the batch/vector-environment setting) and, for reference, in
    float64. All start from the same small state, after one untimed warm-up call (JIT
    compilation); each figure is the best of ``repeats``. The default step (20 per period)
    keeps the steady amplitude within 0.1 % of DOP853 at rtol 1e-10 in both precisions
    (``tests/test_rom.py``).
    """
    parameter_set = load_parameter_set(config)
    system = with_override(parameter_set.system, "absorbers.gamma", "pi**4/2.5")
    basis = modal_basis(system)
    sigmas = np.linspace(-200.0, 200.0, batch_size)
    params = np.stack([rom_parameters(system, basis,
                                      system.shedding_frequency(basis.omega, s)).vector
                       for s in sigmas])
    centre = rom_parameters(system, basis, basis.omega).vector
    x0 = initial_state(system, basis)
    period = 2.0 * np.pi / basis.omega

    def naive() -> None:
        integrate_reference(centre, x0, (0.0, naive_periods * period), method="RK45",
                            rtol=1e-6, atol=1e-6)  # solve_ivp's default atol

    single = LawsonBatch(centre, DEFAULT_STEPS_PER_PERIOD)
    single_steps = int(single_periods * DEFAULT_STEPS_PER_PERIOD)
    batch = LawsonBatch(params, DEFAULT_STEPS_PER_PERIOD, precision="float32")
    batch64 = LawsonBatch(params, DEFAULT_STEPS_PER_PERIOD)
    batch_x0 = np.repeat(x0[None, :], batch_size, axis=0)
    batch_steps = int(batch_periods * DEFAULT_STEPS_PER_PERIOD)
    single.advance(x0[None, :], 10)
    batch.advance(batch_x0, 10)
    batch64.advance(batch_x0, 10)

    t_naive = _best_of(naive, repeats)
    t_single = _best_of(lambda: single.advance(x0[None, :], single_steps), repeats)
    t_batch = _best_of(lambda: batch.advance(batch_x0, batch_steps), repeats)
    t_batch64 = _best_of(lambda: batch64.advance(batch_x0, batch_steps), repeats)
    naive_rate = naive_periods / t_naive
    single_rate = single_steps / DEFAULT_STEPS_PER_PERIOD / t_single
    batch_rate = batch_size * batch_steps / DEFAULT_STEPS_PER_PERIOD / t_batch
    batch64_rate = batch_size * batch_steps / DEFAULT_STEPS_PER_PERIOD / t_batch64
    return {
        "config": str(config),
        "steps_per_period": DEFAULT_STEPS_PER_PERIOD,
        "batch_size": batch_size,
        "batch_precision": "float32",
        "naive_periods_per_s": naive_rate,
        "single_periods_per_s": single_rate,
        "batch_periods_per_s": batch_rate,
        "batch_float64_periods_per_s": batch64_rate,
        "single_speedup": single_rate / naive_rate,
        "batch_speedup": batch_rate / naive_rate,
        "batch_float64_speedup": batch64_rate / naive_rate,
    }


def bench_slowflow(*, span: float = 20000.0, frc_points: int = 2000, repeats: int = 3,
                   rtol: float = 1e-6, config: Path = BENCH_CONFIG
                   ) -> dict[str, float | int | str]:
    """The slow flow against the fast ROM integrator over the same span of time, and the time
    to trace a frequency-response curve with stability.

    Both integrations start from the same small state (``initial_state``) at σ = 0 of the
    benchmark set; the slow flow runs with the default (Rosenbrock) method at ``rtol``. Its
    accuracy is reported against a Dormand–Prince run at ``rtol = 1e-11``: the largest relative
    error of the cable amplitude ``a(τ)`` over the span (at the benchmark run's steps) and at
    its end. The curve spans σ ∈ [−300, 300].
    """
    from vivgym.comparison import rom_to_slow_state
    from vivgym.physics.slowflow import (
        frequency_response,
        integrate_slow_flow,
        slow_flow_coefficients,
    )

    parameter_set = load_parameter_set(config)
    system = with_override(parameter_set.system, "absorbers.gamma", "pi**4/2.5")
    basis = modal_basis(system)
    params = rom_parameters(system, basis, basis.omega)
    co = slow_flow_coefficients(params, basis.omega)
    x0 = initial_state(system, basis)
    rom = LawsonBatch(params.vector)
    steps = int(span / rom.h[0])
    rom.advance(x0[None, :], 10)
    z0 = rom_to_slow_state(x0, co)
    integrate_slow_flow(z0, co, 10.0)
    eps2 = system.scaling.epsilon ** 2
    frequency_response(co, (-300 * eps2, 300 * eps2), points=50)

    t_rom = _best_of(lambda: rom.advance(x0[None, :], steps), repeats)
    # a call lasts ~0.1 ms: take the best of many so that one scheduler hiccup cannot decide
    t_slow = _best_of(lambda: integrate_slow_flow(z0, co, span, rtol=rtol), 50 * repeats)
    curve = frequency_response(co, (-300 * eps2, 300 * eps2), points=frc_points)
    t_frc = _best_of(lambda: frequency_response(co, (-300 * eps2, 300 * eps2),
                                                points=frc_points), repeats)
    times, states = integrate_slow_flow(z0, co, span, rtol=rtol)
    ref_t, ref_z = integrate_slow_flow(z0, co, span, rtol=1e-11, atol=1e-15, method="dopri")
    a = np.hypot(states[:, 0], states[:, 1])
    a_ref = np.interp(times, ref_t, np.hypot(ref_z[:, 0], ref_z[:, 1]))
    peak = float(np.max(a_ref))
    return {
        "config": str(config),
        "span": span,
        "rom_seconds": t_rom,
        "slow_flow_seconds": t_slow,
        "slow_flow_speedup": t_rom / t_slow,
        "slow_flow_steps": int(len(states) - 1),
        "slow_flow_rtol": rtol,
        "slow_flow_max_error": float(np.max(np.abs(a - a_ref)) / peak),
        "slow_flow_final_error": float(abs(a[-1] / a_ref[-1] - 1.0)),
        "frc_points": len(curve.a),
        "frc_seconds": t_frc,
    }


def _steps_per_second(env, actions: np.ndarray, seconds: float) -> float:
    """Steps per second of a single env over pre-drawn ``actions`` (cycled), resetting at
    episode ends; best of three windows of ``seconds / 3``."""
    env.reset(seed=0)
    for a in actions[:50]:  # warm-up (JIT, first-step checks)
        _, _, terminated, truncated, _ = env.step(a)
        if terminated or truncated:
            env.reset()
    best = 0.0
    for _ in range(3):
        count, start = 0, time.perf_counter()
        while time.perf_counter() - start < seconds / 3:
            for a in actions:
                _, _, terminated, truncated, _ = env.step(a)
                if terminated or truncated:
                    env.reset()
            count += len(actions)
        best = max(best, count / (time.perf_counter() - start))
    return best


def _vector_steps_per_second(vec, actions: np.ndarray, seconds: float) -> float:
    """Env-steps per second of a vector env (copies × steps), best of three windows."""
    vec.reset(seed=0)
    vec.step(actions[0])
    best = 0.0
    for _ in range(3):
        count, start = 0, time.perf_counter()
        while time.perf_counter() - start < seconds / 3 or count == 0:
            for a in actions:
                vec.step(a)
                count += 1
        best = max(best, count * vec.num_envs / (time.perf_counter() - start))
    return best


def bench_env(*, seconds: float = 6.0, copies: int = 1024, rom_copies: int = 256,
              seed: int = 0) -> dict[str, float | int | str]:
    """Throughput of the environments against CartPole-v1, all in one run.

    CartPole-v1 and both single envs are made with ``gym.make`` (default wrappers) and driven
    with pre-drawn uniform random actions; the vector envs are made with ``gym.make_vec(...,
    vectorization_mode="vector_entry_point")``, with random actions for every copy (so every
    copy is retuned every decision, the costly case for the integrators). Each figure is the
    best of three windows.
    """
    import gymnasium as gym

    import vivgym

    rom_id, slow_id = vivgym.ENV_IDS
    rng = np.random.default_rng(seed)
    cartpole = gym.make("CartPole-v1")
    cart_actions = rng.integers(0, 2, 2000)
    cart = _steps_per_second(cartpole, cart_actions, seconds)
    slow = gym.make(slow_id)
    m = slow.action_space.shape[0]
    actions = rng.uniform(-1.0, 1.0, (2000, m)).astype(np.float32)
    slow_single = _steps_per_second(slow, actions, seconds)
    rom = gym.make(rom_id)
    rom_single = _steps_per_second(rom, actions[:200], seconds)
    vector_actions = rng.uniform(-1.0, 1.0, (20, copies, m)).astype(np.float32)
    slow_vec = gym.make_vec(slow_id, num_envs=copies, vectorization_mode="vector_entry_point")
    slow_vector = _vector_steps_per_second(slow_vec, vector_actions, seconds)
    rom_vec = gym.make_vec(rom_id, num_envs=rom_copies,
                           vectorization_mode="vector_entry_point")
    rom_vector = _vector_steps_per_second(rom_vec, vector_actions[:2, :rom_copies], seconds)
    engine = rom.unwrapped.engine
    periods = engine.config.decision_interval * engine.omega_ref / (2.0 * np.pi)
    return {
        "cartpole_steps_per_s": cart,
        "slow_single_steps_per_s": slow_single,
        "slow_single_vs_cartpole": slow_single / cart,
        "rom_single_steps_per_s": rom_single,
        "copies": copies,
        "slow_vector_steps_per_s": slow_vector,
        "rom_copies": rom_copies,
        "rom_vector_steps_per_s": rom_vector,
        "rom_vector_periods_per_s": rom_vector * periods,
        "periods_per_decision": periods,
        "rom_precision": engine.config.integrator.precision,
    }


def profile_vector_env(copies: int = 1024, seed: int = 0) -> dict[str, float | int]:
    """Where the time of a slow-flow vector env step goes, per step with random actions for
    every copy (one run, best of several repeats of each part).

    ``decisions_ms``: the engine's decision of every copy (``Engine.step``); ``step_ms``: a
    whole ``VectorEnv.step`` without resets, ``python_ms`` the difference; ``reset_ms``:
    resetting every copy (wind and noise draws, warm-up), and ``reset_per_step_ms`` that cost
    spread over an episode (``episode_steps + 1`` steps: the copies reset together at the
    ``NEXT_STEP`` autoreset).
    """
    import gymnasium as gym

    import vivgym

    vec = gym.make_vec(vivgym.ENV_IDS[1], num_envs=copies,
                       vectorization_mode="vector_entry_point")
    engine = vec.engine
    rng = np.random.default_rng(seed)
    actions = rng.uniform(-1.0, 1.0, (20, copies, engine.mapping.action_size))
    actions32 = actions.astype(np.float32)
    vec.reset(seed=seed)
    for a in actions32[:5]:  # compile, and leave the warm-up state
        vec.step(a)
    rows = np.arange(copies)

    def decisions() -> None:
        for a in actions:
            engine.step(a, vec._rngs)

    def steps() -> None:
        for a in actions32:
            vec.step(a)

    decide = _best_of(decisions, 7) / len(actions)
    reset = _best_of(lambda: engine.reset(rows, vec._rngs), 5)
    engine.reset(rows, vec._rngs)
    step = _best_of(steps, 7) / len(actions)
    per_episode = engine.config.episode_steps + 1
    return {
        "copies": copies,
        "decisions_ms": 1e3 * decide,
        "step_ms": 1e3 * step,
        "python_ms": 1e3 * (step - decide),
        "reset_ms": 1e3 * reset,
        "reset_per_step_ms": 1e3 * reset / per_episode,
        "estimated_env_steps_per_s": copies / (step + reset / per_episode),
    }
