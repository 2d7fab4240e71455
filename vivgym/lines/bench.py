"""``vivgym bench multimode``: the multi-mode model's speed against today's single-mode ROM,
measured in one run (ratios are what counts on a noisy machine)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from vivgym.bench import _best_of as _best
from vivgym.bench import _best_of_each
from vivgym.physics.multimode.equations import MultiModeParameters
from vivgym.physics.multimode.lawson import MultiModeLawson
from vivgym.physics.rom import DEFAULT_STEPS_PER_PERIOD, LawsonBatch
from vivgym.resources import CONFIG_ROOT

__all__ = ["bench_multimode"]


def bench_multimode(*, batch_size: int = 256, periods: float = 200.0, modes: int = 7,
                    repeats: int = 3) -> dict[str, Any]:
    """Shedding periods per second of (a) today's single-mode Lawson ROM (paper Fig. 8, one
    absorber pair, batch float64) and (b) the ``modes``-mode ROM of Drake at 300 m and 3 m/s
    without damper (exact zeros skipped) and with its Stockbridge damper, batch float64:
    matched on the sine band (:func:`~vivgym.lines.simulate.rom_model`, what ``line
    simulate --backend rom`` runs; dense matrices, the sine basis's wake sum) and with its
    branches on undamped coupled modes (dense, the wake tensor too), the four timed in turn
    over ``repeats`` rounds (the best of each), and (c) wall times of
    the ``modes``-mode slow flow's steady states at 5 m/s (power-law damping ratio fixed at
    its converged value): every stable single-frequency
    state by Newton from each mode's free wake
    (:func:`~vivgym.physics.multimode.steady.single_mode_states`), the state at 5.05 m/s by
    Newton from the one at 5 m/s (a sweep's step), and the state reached from the seed of
    :mod:`vivgym.lines.simulate` (integrated until Newton from the trajectory finds a
    stable state near it)."""
    from vivgym.bench import BENCH_CONFIG
    from vivgym.config import load_parameter_set
    from vivgym.lines.config import load_line
    from vivgym.lines.model import line_model
    from vivgym.lines.simulate import line_slow_flow, rom_model, slowflow_response
    from vivgym.physics.basis import modal_basis
    from vivgym.physics.multimode.steady import single_mode_states
    from vivgym.physics.rom import rom_parameters
    from vivgym.simulation import initial_state

    system = load_parameter_set(BENCH_CONFIG).system
    basis = modal_basis(system)
    single = np.stack([rom_parameters(system, basis, basis.omega * (1 + 0.01 * s)).vector
                       for s in np.linspace(-1, 1, batch_size)])
    one = LawsonBatch(single, DEFAULT_STEPS_PER_PERIOD)
    x1 = np.repeat(initial_state(system, basis)[None], batch_size, axis=0)
    steps = int(periods * DEFAULT_STEPS_PER_PERIOD)
    one.advance(x1, 10)
    bare, damped = (load_line(CONFIG_ROOT / "lines" / f"{name}.yaml")
                    for name in ("drake_300m", "drake_300m_damper"))
    runs = [lambda: one.advance(x1, steps)] + [
        _multimode_run(model.params, batch_size, steps) for model in (
            line_model(bare, 3.0, modes, damping_ratio=2.5e-4),
            rom_model(line_model(damped, 3.0, modes, damping_ratio=2.5e-4, condensed=True)),
            line_model(damped, 3.0, modes, damping_ratio=2.5e-4))]
    t_one, t_many, t_damper, t_coupled = _best_of_each(runs, repeats)
    line = bare
    steady_model = line_model(line, 5.0, modes, damping_ratio=6.7e-4)
    _, state = slowflow_response(steady_model)
    t_steady = _best(lambda: slowflow_response(steady_model), repeats)
    flow = line_slow_flow(steady_model)
    stable = len(single_mode_states(flow))
    t_states = _best(lambda: single_mode_states(flow), repeats)
    # along a sweep: the next wind's state by Newton from this one
    next_model = line_model(line, 5.05, modes, damping_ratio=6.7e-4,
                            numbers=steady_model.basis.modes)
    start = np.concatenate([state.a, state.b])
    t_follow = _best(lambda: slowflow_response(next_model, start, follow=True), repeats)
    rate_one = batch_size * periods / t_one
    rate_many = batch_size * periods / t_many
    rate_damper = batch_size * periods / t_damper
    rate_coupled = batch_size * periods / t_coupled
    return {"batch_size": batch_size, "modes": modes,
            "single_mode_periods_per_s": rate_one, "multimode_periods_per_s": rate_many,
            "ratio": rate_many / rate_one, "target_ratio": 1.0 / modes,
            "multimode_damper_periods_per_s": rate_damper,
            "ratio_damper": rate_damper / rate_one,
            "multimode_coupled_damper_periods_per_s": rate_coupled,
            "ratio_coupled_damper": rate_coupled / rate_one,
            "slowflow_steady_s": t_steady, "slowflow_follow_s": t_follow,
            "slowflow_states_s": t_states, "slowflow_stable_states": stable}


def _multimode_run(p: MultiModeParameters, batch_size: int, steps: int
                   ) -> Callable[[], object]:
    """``steps`` Lawson steps of the ROM ``p`` (``batch_size`` copies, wake seeded at 1e-3),
    compiled and warmed up, to be timed."""
    modes = p.modes
    many = MultiModeLawson(np.repeat(p.vector[None], batch_size, axis=0), modes,
                           p.n_absorbers, DEFAULT_STEPS_PER_PERIOD)
    xm = np.zeros((batch_size, many.dimension))
    xm[:, 2 * modes:4 * modes:2] = 1e-3
    many.advance(xm, 10)
    return lambda: many.advance(xm, steps)
