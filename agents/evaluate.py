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

__all__ = ["EpisodeRecord", "PolicyResult", "evaluate_policy", "interval"]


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
        Has ``predict(obs, deterministic=True) -> (action, state)``; if it has
        ``needs_engine`` true, ``bind(engine)`` is called after each reset.
    env_id : str
        Registered ID (either backend).
    seeds : list of int
        Episode seeds (the wind histories); the same list for every policy.
    env_kwargs : dict, optional
        Keyword changes of the environment configuration.
    progress : callable, optional
        Called after each episode with no arguments (progress display).
    """
    import vivgym  # noqa: F401  (registers the IDs)

    result = PolicyResult(getattr(policy, "name", type(policy).__name__), env_id)
    env = gym.make(env_id, **(env_kwargs or {}))
    engine = env.unwrapped.engine
    scale = engine.amplitude_scale
    for seed in seeds:
        obs, info = env.reset(seed=int(seed))
        if getattr(policy, "needs_engine", False):
            policy.bind(engine)
        amplitude, wind, detuning, settings = [], [], [], []
        effort, terminated, state = 0.0, False, None
        start = True
        while True:
            action, state = policy.predict(obs, state=state, episode_start=np.array([start]),
                                           deterministic=True)
            start = False
            obs, _, terminated, truncated, info = env.step(np.asarray(action, dtype=np.float32))
            effort += engine.effort_of(0)
            amplitude.append(info["amplitude"] / scale)
            wind.append(info["wind_speed"])
            detuning.append(info["detuning"])
            settings.append(engine.settings_of(0))
            if terminated or truncated:
                break
        result.episodes.append(EpisodeRecord(int(seed), np.array(amplitude), np.array(wind),
                                             np.array(detuning), np.array(settings), effort,
                                             bool(terminated)))
        if progress is not None:
            progress()
    env.close()
    return result
