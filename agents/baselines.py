"""Baseline policies with the stable-baselines3 ``predict`` interface.

Every policy answers ``predict(obs, state=None, episode_start=None, deterministic=True)`` with
``(action, state)``, so one evaluator serves baselines and trained agents. Baselines that use
the model (``bind``) read the environment's plant (:class:`vivgym.envs.engine.Engine`) — the
privileged information a model-based reference is allowed — and plan through the engine's own
phases (:meth:`~vivgym.envs.engine.Engine.planning_batch`).

- :class:`FixedPolicy` — a constant target setting: *fixed nominal* (the absorbers as designed)
  or *best fixed* (:func:`best_fixed_setting`);
- :class:`OracleAdaptive` — at each decision, among the settings the actuator can reach, the
  one whose slow flow, started from the current state at the measured shedding frequency,
  settles to the smallest cable amplitude (so the branch the hysteretic system would really
  reach decides, not the smallest steady state that exists);
- :class:`RandomPolicy` — uniform random actions.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import scipy.optimize
from numpy.typing import NDArray

from vivgym.envs.engine import Engine

__all__ = [
    "FixedCost",
    "FixedPolicy",
    "OracleAdaptive",
    "RandomPolicy",
    "best_fixed_setting",
    "fixed_setting_cost",
    "grid_check",
    "shared_grid",
]


class _Policy:
    name = ""
    needs_engine = False

    def bind(self, engine: Engine) -> None:
        """Give a model-based policy the plant it acts on (no-op for the others)."""

    def predict(self, observation: NDArray, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[NDArray, Any]:
        raise NotImplementedError


@dataclass
class FixedPolicy(_Policy):
    """Always the same target ``setting`` (action coordinates, in ``[−1, 1]``)."""

    setting: NDArray
    name: str = "fixed"

    def predict(self, observation: NDArray, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[NDArray, Any]:
        obs = np.asarray(observation)
        action = np.asarray(self.setting, dtype=np.float32)
        if obs.ndim == 2:
            action = np.tile(action, (len(obs), 1))
        return action, state


@dataclass
class RandomPolicy(_Policy):
    """Uniform random actions from a seeded generator."""

    size: int
    seed: int = 0
    name: str = "random"
    rng: np.random.Generator = field(init=False)

    def __post_init__(self) -> None:
        self.rng = np.random.default_rng(self.seed)

    def predict(self, observation: NDArray, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[NDArray, Any]:
        obs = np.asarray(observation)
        shape = (len(obs), self.size) if obs.ndim == 2 else (self.size,)
        return self.rng.uniform(-1.0, 1.0, shape).astype(np.float32), state


@dataclass
class OracleAdaptive(_Policy):
    """Model-based adaptive reference (module docstring).

    At each decision every candidate target on a grid over the whole setting range is judged by
    simulating the slow flow from the current state at the measured shedding frequency along
    the path the actuator would take to it (``rate_limit`` per decision, integrated decision
    by decision), then for ``horizon`` more; the target whose settled cable amplitude is
    smallest wins (near-ties: the nearest, see ``tolerance``). "Smallest" is the time-mean
    of the amplitude over path and window (sampled at each path decision and at ``samples``
    points of the window), so that a slow transient counts against a setting. The action is
    that target; the actuator's rate limit applies as for any policy. Candidates move every
    absorber alike.

    Parameters
    ----------
    horizon : float
        Settling time ``τ`` after the path (default 40 decisions of ``T = 50``).
    frequency_points, damping_points : int
        Candidate grid: frequency settings × damping settings over ``[−1, 1]``.
    samples : int
        Amplitude samples over the settling window.
    tolerance, floor : float
        Candidates whose mean amplitude (over ``a_ref``) is within ``tolerance`` of the best,
        or below ``floor``, count as equally good; the nearest to the current settings wins.
    """

    horizon: float = 2000.0
    frequency_points: int = 17
    damping_points: int = 3
    tolerance: float = 0.05
    floor: float = 0.005
    samples: int = 8
    name: str = "oracle adaptive"
    needs_engine = True
    engine: Engine | None = field(default=None, repr=False)

    def bind(self, engine: Engine) -> None:
        self.engine = engine
        self.targets = shared_grid(self.frequency_points, self.damping_points,
                                   engine.mapping.action_size)

    def predict(self, observation: NDArray, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[NDArray, Any]:
        """The target of every copy of the bound engine (a single environment's ``(m,)``,
        a vector environment's ``(B, m)``): all copies are planned in one batch."""
        if self.engine is None:
            raise RuntimeError("OracleAdaptive: call bind(env.unwrapped.engine) first")
        e = self.engine
        targets = self.targets
        n, B = len(targets), e.batch
        plan = e.planning_batch(n)  # each copy's state, at its measured shedding frequency
        current = e.settings_of(slice(None))
        r = e.config.actuation.rate_limit
        reach = np.abs(targets[None, :, :] - current[:, None, :]).max(axis=(1, 2))
        moves = np.ceil(reach / r - 1e-12).astype(int)  # decisions to every target, per copy
        T = e.config.decision_interval
        cost = np.zeros((B, n))  # ∫ |Ã| dτ along the path and the settling window
        every = np.tile(targets, (B, 1))
        for k in range(int(moves.max(initial=0))):  # the actuator's path, decision by decision
            moving = np.repeat(moves > k, n)
            plan.move(every, np.flatnonzero(moving))
            cost += (T * plan.envelope() * moving).reshape(B, n)
        plan.hold(every)
        chunk = self.horizon / self.samples
        for _ in range(self.samples):
            plan.settle(chunk)
            cost += chunk * plan.envelope().reshape(B, n)
        scale = 2.0 * e.sensor_gain / e.amplitude_scale
        settled = plan.relative_amplitude().reshape(B, n)
        mean = scale * cost / (moves[:, None] * T + self.horizon)
        mean[~plan.ok().reshape(B, n)] = np.inf
        # Equivalent candidates (within `tolerance` of the best, or all below `floor`): keep
        # the one nearest to the current settings, so that measurement noise does not make
        # the actuator chase differences nobody could measure.
        score = np.maximum(mean, self.floor)
        equivalent = score <= (1.0 + self.tolerance) * score.min(axis=1, keepdims=True)
        distance = np.sum((targets[None, :, :] - current[:, None, :]) ** 2, axis=2)
        best = np.argmin(np.where(equivalent, distance, np.inf), axis=1)
        rows = np.arange(B)
        self.last_choice = {"target": targets[best], "settled": settled[rows, best],
                            "mean": mean[rows, best]}
        action = targets[best].astype(np.float32)
        return (action if np.asarray(observation).ndim == 2 else action[0]), state


def shared_grid(frequency_points: int, damping_points: int, size: int) -> NDArray:
    """Settings (shape ``(F·C, size)``) on a grid over ``[−1, 1]²`` with every absorber alike:
    ``(s_f, s_c)`` repeated per absorber, frequency-major."""
    pairs = itertools.product(np.linspace(-1.0, 1.0, frequency_points),
                              np.linspace(-1.0, 1.0, damping_points))
    return np.array([np.tile(pair, size // 2) for pair in pairs])


class FixedCost:
    """Expected cost of fixed target settings: the mean over seeded episodes of the
    episode-mean sensor amplitude over ``a_ref``, on one vector environment (one copy per
    seed) reset with the same seeds for every setting (common random numbers)."""

    def __init__(self, env_id: str, seeds: NDArray,
                 env_kwargs: dict[str, Any] | None = None) -> None:
        import gymnasium as gym

        self.seeds = [int(s) for s in seeds]
        self.vec = gym.make_vec(env_id, num_envs=len(self.seeds),
                                vectorization_mode="vector_entry_point", **(env_kwargs or {}))
        self.engine = self.vec.unwrapped.engine

    def __call__(self, setting: NDArray) -> float:
        self.vec.reset(seed=self.seeds)
        action = np.tile(np.asarray(setting, dtype=np.float32), (len(self.seeds), 1))
        steps = self.engine.config.episode_steps
        total = np.zeros(len(self.seeds))
        for _ in range(steps):
            *_, info = self.vec.step(action)
            total += info["amplitude"]
        return float(np.mean(total / steps) / self.engine.amplitude_scale)


def fixed_setting_cost(env_id: str, setting: NDArray, *, seeds: NDArray,
                       env_kwargs: dict[str, Any] | None = None) -> float:
    """One :class:`FixedCost` evaluation."""
    return FixedCost(env_id, seeds, env_kwargs)(setting)


def best_fixed_setting(env_id: str, *, seeds: NDArray, env_kwargs: dict[str, Any] | None = None,
                       grid: int = 9, budget: int = 120) -> dict[str, Any]:
    """The fixed setting of least expected cost, on the slow flow.

    Optimiser: a grid over the shared settings (``grid`` frequency × 5 damping values, every
    absorber alike), then Nelder–Mead over the full per-absorber setting from the grid's best
    point, with at most ``budget`` cost evaluations; settings are kept inside ``[−1, 1]`` by
    the ``clip`` of the candidate (the cost of a clipped point is that of its clip).
    """
    fixed = FixedCost(env_id, seeds, env_kwargs)
    m = fixed.engine.mapping.action_size
    evaluations: list[tuple[NDArray, float]] = []

    def cost(x: NDArray) -> float:
        s = np.clip(np.asarray(x, dtype=float), -1.0, 1.0)
        value = fixed(s)
        evaluations.append((s, value))
        return value

    best_s, best_v = None, np.inf
    for s in shared_grid(grid, 5, m):
        v = cost(s)
        if v < best_v:
            best_s, best_v = s, v
    remaining = max(budget - len(evaluations), 0)
    if remaining:
        simplex = [best_s] + [np.clip(best_s + 0.25 * np.eye(m)[i] * (1 if best_s[i] <= 0.75
                                                                     else -1), -1, 1)
                              for i in range(m)]
        scipy.optimize.minimize(cost, best_s, method="Nelder-Mead",
                                options={"maxfev": remaining, "initial_simplex": simplex,
                                         "xatol": 1e-3, "fatol": 1e-5})
    setting, value = min(evaluations, key=lambda sv: sv[1])
    return {"setting": setting, "cost": value, "evaluations": len(evaluations),
            "optimiser": f"grid {grid}x5 (shared) + Nelder-Mead (per absorber), "
                         f"budget {budget} evaluations"}


def grid_check(env_id: str, best: NDArray, *, seeds: NDArray,
               env_kwargs: dict[str, Any] | None = None, points: int = 11
               ) -> dict[str, Any]:
    """Is ``best`` really best? A shared-setting grid (``points`` frequency × ``points``
    damping values) on the same episodes; returns the grid's best and its cost ratio."""
    fixed = FixedCost(env_id, seeds, env_kwargs)
    best_cost = fixed(best)
    rows = [(s, fixed(s)) for s in shared_grid(points, points, len(best))]
    grid_s, grid_v = min(rows, key=lambda sv: sv[1])
    return {"best_cost": best_cost, "grid_setting": grid_s, "grid_cost": grid_v,
            "grid_points": len(rows), "improvement": 1.0 - grid_v / best_cost}
