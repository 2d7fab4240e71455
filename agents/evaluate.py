"""One evaluator for every policy: the same seeded wind episodes on either backend.

Per episode it records, per decision, the sensor amplitude ``A/a_ref``, the wind speed ``u``,
the detuning and the settings; per policy it reports the episode-mean and the peak amplitude
(mean and 95 % t-interval over episodes) and the retuning effort (sum over the episode of the
squared setting changes), and keeps the first episode's histories for plotting.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import gymnasium as gym
import numpy as np
import scipy.stats
from numpy.typing import NDArray

__all__ = ["EpisodeRecord", "PolicyResult", "evaluate_groups", "evaluate_policy", "interval"]


@dataclass
class EpisodeRecord:
    """Histories of one episode (length = decisions)."""

    seed: int
    amplitude: NDArray
    wind: NDArray
    detuning: NDArray
    settings: NDArray
    effort: float
    terminated: bool

    @property
    def mean_amplitude(self) -> float:
        return float(np.mean(self.amplitude))

    @property
    def peak_amplitude(self) -> float:
        return float(np.max(self.amplitude))


def interval(values: NDArray, level: float = 0.95) -> tuple[float, float, float]:
    """Mean and the two-sided t-interval of the mean at ``level``."""
    v = np.asarray(values, dtype=float)
    mean = float(v.mean())
    if len(v) < 2:
        return mean, mean, mean
    half = float(scipy.stats.t.ppf(0.5 + level / 2, len(v) - 1) * v.std(ddof=1) / np.sqrt(len(v)))
    return mean, mean - half, mean + half


@dataclass
class PolicyResult:
    """A policy's episodes on one backend."""

    policy: str
    env_id: str
    episodes: list[EpisodeRecord] = field(default_factory=list)

    def summary(self) -> dict[str, Any]:
        means = [e.mean_amplitude for e in self.episodes]
        peaks = [e.peak_amplitude for e in self.episodes]
        efforts = [e.effort for e in self.episodes]
        m, lo, hi = interval(means)
        p, plo, phi = interval(peaks)
        f, flo, fhi = interval(efforts)
        return {"policy": self.policy, "env_id": self.env_id, "episodes": len(self.episodes),
                "mean_amplitude": m, "mean_amplitude_ci": [lo, hi],
                "peak_amplitude": p, "peak_amplitude_ci": [plo, phi],
                "effort": f, "effort_ci": [flo, fhi],
                "terminated": int(sum(e.terminated for e in self.episodes)),
                "per_episode_mean": means}


def evaluate_policy(policy: Any, env_id: str, seeds: list[int], *,
                    env_kwargs: dict[str, Any] | None = None, progress: Any = None
                    ) -> PolicyResult:
    """Run ``policy`` (``predict`` interface; ``bind`` if model-based) for one episode per seed.

    Parameters
    ----------
    policy : object
        Has ``predict(obs, deterministic=True) -> (action, state)`` for a batch of
        observations ``(B, d)``; if it has ``needs_engine`` true, ``bind(engine)`` is called
        after each reset.
    env_id : str
        Registered ID (either backend).
    seeds : list of int
        Episode seeds (the wind histories); the same list for every policy.
    env_kwargs : dict, optional
        Keyword changes of the environment configuration.
    progress : callable, optional
        Called with the number of episodes finished.
    """
    return evaluate_groups(policy, env_id, seeds, env_kwargs=env_kwargs, progress=progress)[0]


def evaluate_groups(policy: Any, env_id: str, seeds: list[int], *, groups: int = 1,
                    names: list[str] | None = None, env_kwargs: dict[str, Any] | None = None,
                    progress: Any = None) -> list[PolicyResult]:
    """Every episode of ``groups`` policies at once, in one vector environment.

    Copy ``g·E + j`` (``E = len(seeds)``) runs episode ``seeds[j]`` for group ``g``, and is
    reset with that seed, so that it sees the wind of the single environment reset with it.
    ``policy.predict`` gets every copy's observation ``(G·E, d)`` (a group is, for example,
    one training seed of an agent: :class:`~vivgym.agents.lockstep.policy.SeedPolicies`).
    A copy's episode ends when it terminates or truncates; later steps of it are not recorded.

    Returns
    -------
    list of PolicyResult
        One per group, named ``names[g]`` (default: the policy's ``name``).
    """
    import vivgym  # noqa: F401  (registers the IDs)

    E = len(seeds)
    B = groups * E
    env = gym.make_vec(env_id, num_envs=B, vectorization_mode="vector_entry_point",
                       **(env_kwargs or {}))
    engine = env.unwrapped.engine
    scale = engine.amplitude_scale
    obs, _ = env.reset(seed=[int(s) for s in seeds] * groups)
    if getattr(policy, "needs_engine", False):
        policy.bind(engine)
    steps = engine.config.episode_steps
    amplitude, wind, detuning = (np.full((steps, B), np.nan) for _ in range(3))
    settings = np.full((steps, B, env.single_action_space.shape[0]), np.nan)
    effort = np.zeros((steps, B))
    length = np.full(B, steps)
    terminated = np.zeros(B, dtype=bool)
    running = np.ones(B, dtype=bool)
    state = None
    for t in range(steps):
        action, state = policy.predict(obs, state=state, episode_start=np.full(B, t == 0),
                                       deterministic=True)
        obs, _, term, trunc, info = env.step(np.asarray(action, dtype=np.float32))
        amplitude[t] = np.where(running, info["amplitude"] / scale, np.nan)
        wind[t], detuning[t] = info["wind_speed"], info["detuning"]
        settings[t] = engine.settings_of(slice(None))
        effort[t] = engine.effort_of(slice(None))
        ended = running & (term | trunc)
        length[ended] = t + 1
        terminated |= running & term
        running &= ~ended
        if progress is not None and ended.any():
            progress(int(ended.sum()))
        if not running.any():
            break
    env.close()
    label = names or [getattr(policy, "name", type(policy).__name__)] * groups
    results = []
    for g in range(groups):
        result = PolicyResult(label[g], env_id)
        for j, seed in enumerate(seeds):
            i, n = g * E + j, length[g * E + j]
            result.episodes.append(EpisodeRecord(int(seed), amplitude[:n, i], wind[:n, i],
                                                 detuning[:n, i], settings[:n, i],
                                                 float(effort[:n, i].sum()),
                                                 bool(terminated[i])))
        results.append(result)
    return results
