"""Wind scenarios: the flow speed relative to a reference, ``u(τ) = V(τ)/V_ref``.

By the Strouhal law the shedding frequency follows the wind, ``ω̄_s(τ) = ω_ref u(τ)``, so a
scenario is a positive, dimensionless speed history. Stochastic scenarios act on ``log u``, so
that the speed stays positive without clipping:

- ``constant``: ``u = speed``;
- ``ramp``: linear from ``speed`` at ``τ = 0`` to ``end_speed`` at ``τ = ramp_time``, constant
  after;
- ``ou``: ``log(u/speed)`` is an Ornstein–Uhlenbeck process with stationary standard deviation
  ``std`` and correlation time ``correlation_time`` (sampled exactly at the given times);
- ``gusts``: at Poisson times of rate ``gust_rate`` the speed steps to ``speed · exp(N(0,
  gust_std²))`` and holds;
- ``replay``: linear interpolation of a user series ``(series_time, series_speed)``; times
  outside the series are an error, not an extrapolation.

Every draw comes from the ``numpy.random.Generator`` passed in (the environment's
``np_random``), so a seed fixes the whole history.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numba
import numpy as np
from numpy.typing import ArrayLike, NDArray

from vivgym.errors import ConfigError
from vivgym.validation import check_number

__all__ = ["MAX_GUST_RATE", "MAX_LOG_STD", "MAX_SERIES", "MAX_SPEED", "MAX_TIME", "WIND_KINDS",
           "WindScenario", "sample_wind", "sample_winds"]

WIND_KINDS = ("constant", "ramp", "ou", "gusts", "replay")


MAX_SPEED = 10.0
"""Largest speed (relative to the reference wind): the shedding frequency, and with it the
detuning the integrators must follow, grows with it."""
MAX_LOG_STD = 2.0
"""Largest standard deviation of ``log u`` (``e²`` ≈ 7.4 times the median at one sigma)."""
MAX_TIME = 1e9
"""Largest time constant (``ramp_time``, ``correlation_time``) in ``τ``."""
MAX_GUST_RATE = 1.0
"""Largest gust rate per unit ``τ`` (a decision lasts tens of ``τ``)."""
MAX_SERIES = 100_000
"""Most points of a replayed series."""


def _positive(value: float, key: str, *, allow_zero: bool = False,
              high: float | None = None) -> None:
    """``wind.<key>`` must be finite, positive (or zero, if allowed) and at most ``high``."""
    check_number(value, f"wind.{key}", 0.0, high, low_open=not allow_zero, expressions=False)


@dataclass(frozen=True)
class WindScenario:
    """A wind-speed scenario (see the module docstring for each ``kind``).

    Parameters
    ----------
    kind : {"constant", "ramp", "ou", "gusts", "replay"}
        The process.
    speed : float
        ``u`` at the start (constant, ramp) or the median speed (ou, gusts); in
        ``(0, MAX_SPEED]`` (relative to the reference wind).
    end_speed, ramp_time : float
        Ramp target (``(0, MAX_SPEED]``) and duration ``τ`` (``(0, MAX_TIME]``).
    std, correlation_time : float
        Stationary standard deviation of ``log u`` (``[0, MAX_LOG_STD]``) and correlation time
        ``τ`` of the Ornstein–Uhlenbeck drift (``(0, MAX_TIME]``).
    gust_rate, gust_std : float
        Mean number of gust steps per unit ``τ`` (``[0, MAX_GUST_RATE]``) and standard
        deviation of ``log u`` after a step (``[0, MAX_LOG_STD]``).
    series_time, series_speed : tuple of float
        The replayed series: strictly increasing times and positive speeds.
    """

    kind: str = "constant"
    speed: float = 1.0
    end_speed: float = 1.0
    ramp_time: float = 1.0
    std: float = 0.0
    correlation_time: float = 1.0
    gust_rate: float = 0.0
    gust_std: float = 0.0
    series_time: tuple[float, ...] = ()
    series_speed: tuple[float, ...] = ()

    def __post_init__(self) -> None:
        if self.kind not in WIND_KINDS:
            raise ConfigError(f"wind.kind: must be one of {', '.join(WIND_KINDS)}, "
                              f"got {self.kind!r}")
        _positive(self.speed, "speed", high=MAX_SPEED)
        _positive(self.end_speed, "end_speed", high=MAX_SPEED)
        _positive(self.ramp_time, "ramp_time", high=MAX_TIME)
        _positive(self.std, "std", allow_zero=True, high=MAX_LOG_STD)
        _positive(self.correlation_time, "correlation_time", high=MAX_TIME)
        _positive(self.gust_rate, "gust_rate", allow_zero=True, high=MAX_GUST_RATE)
        _positive(self.gust_std, "gust_std", allow_zero=True, high=MAX_LOG_STD)
        if len(self.series_time) > MAX_SERIES or len(self.series_speed) > MAX_SERIES:
            raise ConfigError(f"wind.series_time/series_speed: at most {MAX_SERIES} points, "
                              f"got {max(len(self.series_time), len(self.series_speed))}")
        object.__setattr__(self, "series_time", tuple(float(t) for t in self.series_time))
        object.__setattr__(self, "series_speed", tuple(float(v) for v in self.series_speed))
        if self.kind == "replay":
            t = np.array(self.series_time)
            v = np.array(self.series_speed)
            if len(t) < 2 or len(t) != len(v):
                raise ConfigError("wind.series_time/series_speed: need two or more (time, "
                                  f"speed) pairs of equal length, got {len(t)} and {len(v)}")
            if not np.all(np.isfinite(t)) or np.any(np.diff(t) <= 0.0):
                raise ConfigError("wind.series_time: must be finite and strictly increasing")
            if not np.all(np.isfinite(v)) or np.any(v <= 0.0) or np.any(v > MAX_SPEED):
                raise ConfigError(f"wind.series_speed: every speed must be in (0, {MAX_SPEED:g}]")


@numba.njit(cache=True)
def _ar1(x0: NDArray, decay: NDArray, kicks: NDArray, out: NDArray) -> None:
    """Row ``j``: ``x_0 = x0_j``, ``x_i = decay_{i-1} x_{i-1} + kicks_{j,i-1}`` (exact OU
    transitions), into ``out`` (shape ``(J, m)``)."""
    for j in range(out.shape[0]):
        x = x0[j]
        out[j, 0] = x
        for i in range(decay.shape[0]):
            x = x * decay[i] + kicks[j, i]
            out[j, i + 1] = x


def _checked_times(times: ArrayLike) -> NDArray[np.float64]:
    t = np.asarray(times, dtype=float)
    if t.ndim != 1 or len(t) == 0 or not np.all(np.isfinite(t)) or np.any(np.diff(t) < 0.0):
        raise ValueError("times: expected a non-empty, finite, non-decreasing 1-D array")
    return t


def sample_wind(scenario: WindScenario, times: ArrayLike, rng: np.random.Generator, *,
                initial: float | None = None) -> NDArray[np.float64]:
    """The relative wind speed ``u`` at ``times`` (non-decreasing, ``τ ≥ 0``).

    Parameters
    ----------
    scenario : WindScenario
        The process.
    times : array_like, shape (m,)
        Sample times ``τ``.
    rng : numpy.random.Generator
        Source of every random draw.
    initial : float, optional
        Continue a history: ``log(u/speed)`` at ``times[0]`` (``ou`` and ``gusts``; default a
        fresh start, stationary for ``ou`` and at ``speed`` for ``gusts``).

    Returns
    -------
    ndarray, shape (m,)
        Positive speeds.
    """
    return sample_winds(scenario, times, [rng], initial=None if initial is None
                        else [initial])[0]


def sample_winds(scenario: WindScenario, times: ArrayLike, rngs: Sequence[np.random.Generator],
                 *, initial: Sequence[float] | None = None) -> NDArray[np.float64]:
    """:func:`sample_wind` for several histories at the same ``times``, history ``j`` drawn
    from ``rngs[j]`` (the draws and results are those of ``sample_wind`` with that generator).

    Returns
    -------
    ndarray, shape (len(rngs), m)
    """
    t = _checked_times(times)
    s = scenario
    out = np.empty((len(rngs), len(t)))
    if initial is not None and len(initial) != len(rngs):
        raise ValueError(f"initial: expected {len(rngs)} values, got {len(initial)}")
    if s.kind == "constant":
        out[:] = s.speed
    elif s.kind == "ramp":
        out[:] = s.speed + (s.end_speed - s.speed) * np.clip(t / s.ramp_time, 0.0, 1.0)
    elif s.kind == "ou":
        decay = np.exp(-np.diff(t) / s.correlation_time)
        spread = s.std * np.sqrt(1.0 - decay ** 2)
        # per history: the stationary start (drawn even when continuing), then the kicks
        draws = np.empty((len(rngs), len(t)))
        for j, rng in enumerate(rngs):
            draws[j] = rng.standard_normal(len(t))
        x0 = s.std * draws[:, 0] if initial is None else np.asarray(initial, dtype=float)
        _ar1(x0, decay, spread * draws[:, 1:], out)
        np.exp(out, out=out)
        out *= s.speed
    elif s.kind == "gusts":
        dt = np.diff(t)
        for j, rng in enumerate(rngs):
            counts = rng.poisson(s.gust_rate * dt)
            levels = s.gust_std * rng.standard_normal(len(t))  # the level after a step at i
            x = out[j]
            x[0] = 0.0 if initial is None else float(initial[j])
            for i in range(1, len(t)):
                x[i] = levels[i] if counts[i - 1] > 0 else x[i - 1]
        np.exp(out, out=out)
        out *= s.speed
    else:  # replay
        st = np.array(s.series_time)
        if t[0] < st[0] or t[-1] > st[-1]:
            raise ValueError(f"times: the replayed series covers [{st[0]:g}, {st[-1]:g}], "
                             f"asked for [{t[0]:g}, {t[-1]:g}]")
        out[:] = np.interp(t, st, np.array(s.series_speed))
    return out
