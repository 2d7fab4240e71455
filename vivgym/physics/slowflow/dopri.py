"""Dormand–Prince 5(4) with step control for the slow flow (explicit; rotating or wake frame)."""

from __future__ import annotations

import math

import numba
import numpy as np
from numpy.typing import NDArray

from vivgym.physics.slowflow.equations import slow_rhs, wake_frame_rhs

__all__ = ["dopri"]


# Dormand–Prince 5(4) tableau
_C = np.array([0.0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0, 1.0])


_A = np.array([
    [0, 0, 0, 0, 0, 0],
    [1 / 5, 0, 0, 0, 0, 0],
    [3 / 40, 9 / 40, 0, 0, 0, 0],
    [44 / 45, -56 / 15, 32 / 9, 0, 0, 0],
    [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729, 0, 0],
    [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656, 0],
    [35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84],
])


_B5 = np.array([35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84, 0])


_B4 = np.array([5179 / 57600, 0, 7571 / 16695, 393 / 640, -92097 / 339200, 187 / 2100, 1 / 40])


@numba.njit(cache=True, inline="always")
def _rhs(z: NDArray, k: NDArray, out: NDArray, wake_frame: bool) -> None:
    if wake_frame:
        wake_frame_rhs(z, k, out)
    else:
        slow_rhs(z, k, out)


@numba.njit(cache=True)
def _dopri(z0: NDArray, k: NDArray, t_end: float, rtol: float, atol: float, first: float,
           max_step: float, a: NDArray, b5: NDArray, b4: NDArray, times: NDArray,
           states: NDArray, wake_frame: bool) -> int:
    """Integrate to ``t_end``; record accepted steps (up to the arrays' length); return their
    number, or −1 if the step underflowed."""
    n = z0.shape[0]
    stages = np.empty((7, n))
    z = z0.copy()
    trial = np.empty(n)
    t = 0.0
    h_ctrl = first
    count = 0
    times[0] = 0.0
    states[0, :n] = z
    _rhs(z, k, stages[0], wake_frame)
    capacity = times.shape[0]
    while t < t_end:
        h = min(h_ctrl, max_step)
        last = t + h >= t_end
        if last:  # land exactly on t_end (no sliver of a step left over)
            h = t_end - t
        for s in range(1, 7):
            for i in range(n):
                acc = 0.0
                for j in range(s):
                    acc += a[s, j] * stages[j, i]
                trial[i] = z[i] + h * acc
            _rhs(trial, k, stages[s], wake_frame)
        err = 0.0
        for i in range(n):
            high = 0.0
            low = 0.0
            for j in range(7):
                high += b5[j] * stages[j, i]
                low += b4[j] * stages[j, i]
            scale = atol + rtol * max(abs(z[i]), abs(trial[i]))
            e = h * (high - low) / scale
            if not abs(e) <= err:  # also takes a NaN
                err = abs(e)
        if err <= 1.0:
            t = t_end if last else t + h
            for i in range(n):
                z[i] = trial[i]  # stage 7 is evaluated at the 5th-order solution (FSAL)
                stages[0, i] = stages[6, i]
            if count + 1 < capacity:
                count += 1
                times[count] = t
                states[count, :n] = z
            else:  # keep the latest state in the last slot
                times[capacity - 1] = t
                states[capacity - 1, :n] = z
        if not math.isfinite(err):  # a non-finite trial state: give up rather than loop
            return -1
        factor = 5.0 if err == 0.0 else min(5.0, max(0.2, 0.9 * err ** -0.2))
        h_ctrl = h * factor
        if h_ctrl < 1e-12 * max(1.0, t_end) and t < t_end:
            return -1
    return min(count, capacity - 1)


def dopri(z0: NDArray, k: NDArray, t_end: float, rtol: float, atol: float, first: float,
          max_step: float, times: NDArray, states: NDArray, wake_frame: bool) -> int:
    """Dormand–Prince 5(4) from ``z0`` (slow-flow vector ``k``) to ``t_end``, in the wake's frame
    if ``wake_frame`` (state ``(Re u, Im u, b)``) else the rotating frame (``(Re Ã, Im Ã, Re B,
    Im B)``); the accepted steps are recorded in ``times``, ``states``. Returns the index of the
    last record, or −1 on step-size underflow."""
    return _dopri(z0, k, t_end, rtol, atol, first, max_step, _A, _B5, _B4, times, states,
                  wake_frame)
