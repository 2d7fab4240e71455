"""Aggregates over training seeds against closed forms and scipy's own tests."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.stats

from vivgym.agents.statistics import iqm, iqm_interval, probability_of_improvement


def test_iqm_is_the_mean_of_the_middle_half() -> None:
    scores = np.arange(1.0, 9.0).reshape(2, 4)  # 1..8: middle half 3, 4, 5, 6
    assert iqm(scores) == pytest.approx(4.5)
    outliers = np.array([[0.1, 0.2, 0.3, 0.4], [0.5, 0.6, 0.7, 100.0]])
    assert iqm(outliers) == pytest.approx(np.mean([0.3, 0.4, 0.5, 0.6]))


def test_interval_covers_the_iqm_and_shrinks_with_more_runs() -> None:
    rng = np.random.default_rng(1)
    few = rng.normal(1.0, 0.2, (5, 10))
    many = rng.normal(1.0, 0.2, (80, 10))
    lo, hi = iqm_interval(few)
    assert lo < iqm(few) < hi
    lo2, hi2 = iqm_interval(many)
    assert lo2 < iqm(many) < hi2
    assert hi2 - lo2 < 0.5 * (hi - lo)  # ~1/sqrt(16) as wide
    assert iqm_interval(few) == iqm_interval(few)  # seeded


def test_stratified_bootstrap_keeps_each_task_in_every_resample() -> None:
    """Runs are resampled within tasks: if every run agrees on every task, there is nothing to
    resample, whatever the spread between tasks."""
    tasks = np.linspace(0.1, 5.0, 8)
    scores = np.tile(tasks, (6, 1))
    lo, hi = iqm_interval(scores)
    assert lo == pytest.approx(iqm(scores)) and hi == pytest.approx(iqm(scores))


def test_probability_of_improvement_is_the_mann_whitney_statistic() -> None:
    rng = np.random.default_rng(2)
    x, y = rng.normal(0.9, 0.1, (5, 7)), rng.normal(1.0, 0.1, (3, 7))
    per_task = [scipy.stats.mannwhitneyu(y[:, j], x[:, j]).statistic / (5 * 3)
                for j in range(7)]  # U of y over x = #(x < y) + ½ #ties
    assert probability_of_improvement(x, y) == pytest.approx(np.mean(per_task))
    assert probability_of_improvement(x - 10, y) == 1.0
    assert probability_of_improvement(y, y) == pytest.approx(0.5)
    with pytest.raises(ValueError, match="same tasks"):
        probability_of_improvement(x, y[:, :3])
