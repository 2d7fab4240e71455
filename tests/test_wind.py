"""Wind scenarios: exact processes, statistics, seeding, validation."""

from __future__ import annotations

import numpy as np
import pytest

from vivgym.errors import ConfigError
from vivgym.wind import WindScenario, sample_wind


def rng(seed: int = 0) -> np.random.Generator:
    return np.random.default_rng(seed)


def test_constant_and_ramp_are_exact() -> None:
    t = np.linspace(0.0, 20.0, 21)
    np.testing.assert_array_equal(sample_wind(WindScenario("constant", speed=0.9), t, rng()),
                                  0.9)
    ramp = sample_wind(WindScenario("ramp", speed=1.0, end_speed=1.2, ramp_time=10.0), t, rng())
    np.testing.assert_allclose(ramp[:11], np.linspace(1.0, 1.2, 11), rtol=1e-14)
    np.testing.assert_allclose(ramp[11:], 1.2, rtol=1e-14)


def test_ou_drift_has_the_stated_statistics() -> None:
    """log(u/speed) is stationary OU: std `std`, autocorrelation e^{-lag/T}."""
    scenario = WindScenario("ou", speed=1.1, std=0.05, correlation_time=20.0)
    t = np.arange(0.0, 200000.0, 5.0)
    x = np.log(sample_wind(scenario, t, rng(1)) / 1.1)
    assert x.std() == pytest.approx(0.05, rel=0.03)
    lag = 4  # 20 time units = one correlation time
    corr = np.corrcoef(x[:-lag], x[lag:])[0, 1]
    assert corr == pytest.approx(np.exp(-1.0), abs=0.02)


def test_gusts_step_at_the_poisson_rate_and_hold() -> None:
    scenario = WindScenario("gusts", speed=1.0, gust_rate=0.01, gust_std=0.1)
    t = np.arange(0.0, 100000.0, 1.0)
    u = sample_wind(scenario, t, rng(2))
    steps = np.count_nonzero(np.diff(u))
    assert steps == pytest.approx(0.01 * 100000, rel=0.1)
    assert u[0] == 1.0 and np.all(u > 0)


def test_same_seed_same_history_and_different_seeds_differ() -> None:
    scenario = WindScenario("ou", std=0.1, correlation_time=5.0)
    t = np.arange(0.0, 100.0, 0.5)
    np.testing.assert_array_equal(sample_wind(scenario, t, rng(7)),
                                  sample_wind(scenario, t, rng(7)))
    assert not np.array_equal(sample_wind(scenario, t, rng(7)), sample_wind(scenario, t, rng(8)))


def test_replay_interpolates_and_refuses_to_extrapolate() -> None:
    scenario = WindScenario("replay", series_time=(0.0, 10.0, 20.0),
                            series_speed=(1.0, 1.2, 0.8))
    np.testing.assert_allclose(sample_wind(scenario, [0.0, 5.0, 15.0, 20.0], rng()),
                               [1.0, 1.1, 1.0, 0.8])
    with pytest.raises(ValueError, match="covers"):
        sample_wind(scenario, [0.0, 25.0], rng())


@pytest.mark.parametrize(("kwargs", "key"), [
    ({"kind": "breeze"}, "wind.kind"),
    ({"speed": 0.0}, "wind.speed"),
    ({"kind": "ou", "std": -0.1}, "wind.std"),
    ({"correlation_time": float("nan")}, "wind.correlation_time"),
    ({"kind": "replay", "series_time": (0.0,), "series_speed": (1.0,)}, "wind.series_time"),
    ({"kind": "replay", "series_time": (0.0, 1.0), "series_speed": (1.0, -1.0)},
     "wind.series_speed"),
])
def test_bad_scenarios_name_the_key(kwargs: dict, key: str) -> None:
    with pytest.raises(ConfigError, match=key.replace(".", r"\.")):
        WindScenario(**kwargs)
