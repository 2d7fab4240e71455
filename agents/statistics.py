"""Aggregate statistics over training seeds, in the manner of Agarwal et al. (2021).

"Deep reinforcement learning at the edge of the statistical precipice" (NeurIPS 2021)
recommends, for a handful of training runs, the interquartile mean (IQM) of all run × task
scores, a stratified bootstrap confidence interval for it, and the probability of improvement.
Here a *run* is a training seed and a *task* an evaluation episode (one seeded wind history,
the same for every policy), and a *score* is an episode-mean sensor amplitude over ``a_ref``:
lower is better.

Implemented with scipy instead of the ``rliable`` package: the stratified bootstrap is
``scipy.stats.bootstrap`` with one sample per task (scipy resamples each sample on its own,
which is exactly resampling the runs within each task), and the IQM is
``scipy.stats.trim_mean(·, 0.25)``, both as ``rliable`` defines them; scipy is already a
dependency, while ``rliable`` would add ``arch``, ``seaborn`` and ``absl`` for three formulas.
"""

from __future__ import annotations

import numpy as np
import scipy.stats
from numpy.typing import ArrayLike, NDArray

__all__ = ["iqm", "iqm_interval", "probability_of_improvement"]


def _scores(scores: ArrayLike) -> NDArray[np.float64]:
    a = np.asarray(scores, dtype=float)
    if a.ndim != 2 or a.shape[0] < 1 or a.shape[1] < 1:
        raise ValueError(f"scores: expected a (runs, tasks) array, got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError("scores: every score must be finite")
    return a


def iqm(scores: ArrayLike) -> float:
    """Interquartile mean of every score: the mean of the middle 50 % (25 % trimmed from each
    end) of the ``(runs, tasks)`` array, flattened."""
    return float(scipy.stats.trim_mean(_scores(scores).ravel(), 0.25))


def _pooled_iqm(*samples: NDArray, axis: int = -1) -> NDArray:
    return scipy.stats.trim_mean(np.concatenate(samples, axis=axis), 0.25, axis=axis)


def iqm_interval(scores: ArrayLike, *, level: float = 0.95, resamples: int = 2000,
                 seed: int = 0) -> tuple[float, float]:
    """Stratified bootstrap interval of the IQM: runs resampled with replacement within each
    task (percentile method, ``resamples`` draws, seeded).

    Parameters
    ----------
    scores : array_like, shape (runs, tasks)
        Score of run ``i`` on task ``j``.
    level : float
        Confidence level of the two-sided interval.
    resamples : int
        Bootstrap draws.
    seed : int
        Seed of the resampling.

    Returns
    -------
    (low, high) : tuple of float
        With a single run the interval is that run's IQM twice (nothing to resample).
    """
    a = _scores(scores)
    if a.shape[0] == 1:
        value = iqm(a)
        return value, value
    result = scipy.stats.bootstrap(tuple(a.T), _pooled_iqm, vectorized=True, method="percentile",
                                   confidence_level=level, n_resamples=resamples,
                                   rng=np.random.default_rng(seed))
    return float(result.confidence_interval.low), float(result.confidence_interval.high)


def probability_of_improvement(scores: ArrayLike, reference: ArrayLike) -> float:
    """Probability that a run of ``scores`` beats (is *lower* than) a run of ``reference`` on
    a task, averaged over tasks: per task the Mann–Whitney statistic ``P(X < Y) + ½ P(X = Y)``
    over every pair of runs.

    Parameters
    ----------
    scores, reference : array_like, shape (runs, tasks)
        The two policies' scores on the same tasks (any numbers of runs; a deterministic
        baseline has one run).
    """
    x, y = _scores(scores), _scores(reference)
    if x.shape[1] != y.shape[1]:
        raise ValueError(f"scores, reference: need the same tasks, got {x.shape[1]} and "
                         f"{y.shape[1]}")
    below = (x[:, None, :] < y[None, :, :]).mean(axis=(0, 1))
    tied = (x[:, None, :] == y[None, :, :]).mean(axis=(0, 1))
    return float(np.mean(below + 0.5 * tied))
