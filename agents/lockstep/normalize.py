"""Running observation normalisation, one set of statistics per training seed.

The same estimator as stable-baselines3's ``VecNormalize(norm_obs=True)``: a running mean and
variance (parallel update of Chan et al., count started at ``1e-4``), observations mapped to
``clip((x − μ)/sqrt(σ² + 1e-8), −10, 10)``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

__all__ = ["RunningNorm"]


class RunningNorm:
    """Per-seed running mean and variance of ``d``-dimensional observations.

    Parameters
    ----------
    seeds : int
        Number of seeds ``S``.
    size : int
        Observation dimension ``d``.
    clip : float
        Bound of the normalised observation.
    """

    epsilon = 1e-8

    def __init__(self, seeds: int, size: int, clip: float = 10.0) -> None:
        self.mean = np.zeros((seeds, size))
        self.var = np.ones((seeds, size))
        self.count = np.full(seeds, 1e-4)
        self.clip = clip

    def update(self, x: NDArray) -> None:
        """Fold a batch ``(S, B, d)`` into each seed's statistics."""
        x = np.asarray(x, dtype=float)
        n = x.shape[1]
        mean, var = x.mean(axis=1), x.var(axis=1)
        delta = mean - self.mean
        total = self.count + n
        self.mean = self.mean + delta * (n / total)[:, None]
        m2 = (self.var * self.count[:, None] + var * n
              + delta**2 * (self.count * n / total)[:, None])
        self.var = m2 / total[:, None]
        self.count = total

    def __call__(self, x: NDArray) -> NDArray[np.float32]:
        """Normalised ``(S, B, d)`` observations (float32)."""
        z = (np.asarray(x, dtype=float) - self.mean[:, None]) / np.sqrt(self.var[:, None]
                                                                        + self.epsilon)
        return np.clip(z, -self.clip, self.clip).astype(np.float32)

    def state(self, s: int) -> dict[str, list]:
        """Seed ``s``'s statistics, for saving."""
        return {"mean": self.mean[s].tolist(), "var": self.var[s].tolist(),
                "count": float(self.count[s]), "clip": self.clip}

    @classmethod
    def stack(cls, states: list[dict[str, list]]) -> RunningNorm:
        """Statistics of several saved seeds (:meth:`state`), in order."""
        norm = cls(len(states), len(states[0]["mean"]), states[0]["clip"])
        norm.mean = np.array([s["mean"] for s in states], dtype=float)
        norm.var = np.array([s["var"] for s in states], dtype=float)
        norm.count = np.array([s["count"] for s in states], dtype=float)
        return norm
