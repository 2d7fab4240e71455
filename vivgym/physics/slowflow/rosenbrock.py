"""Shampine's A-stable fourth-order Rosenbrock method for the slow flow in the wake's frame
(analytic Jacobian): its step is not limited by the wake amplitude's fast relaxation, so it grows
large as the state settles.
"""

from __future__ import annotations

import math

import numba
import numpy as np
from numpy.typing import NDArray

from vivgym.physics.linalg import solve3
from vivgym.physics.slowflow.equations import wake_frame_jacobian, wake_frame_rhs

__all__ = [
    "advance_wake_frame",
    "rosenbrock",
]


# Shampine's fourth-order Rosenbrock method with third-order embedding (A-stable), in the form
# (I/(γh) − J) g_i = f(y + Σ a_ij g_j) + Σ (c_ij/h) g_j,  y⁺ = y + Σ b_i g_i,  err = Σ e_i g_i.
_ROS_GAMMA = 0.5


_ROS_A21, _ROS_A31, _ROS_A32 = 2.0, 48.0 / 25.0, 6.0 / 25.0


_ROS_C21, _ROS_C31, _ROS_C32 = -8.0, 372.0 / 25.0, 12.0 / 5.0


_ROS_C41, _ROS_C42, _ROS_C43 = -112.0 / 125.0, -54.0 / 125.0, -2.0 / 5.0


_ROS_B = (19.0 / 9.0, 0.5, 25.0 / 108.0, 125.0 / 108.0)


_ROS_E = (17.0 / 54.0, 7.0 / 36.0, 0.0, 125.0 / 108.0)


@numba.njit(cache=True)
def rosenbrock(z0: NDArray, k: NDArray, t_end: float, rtol: float, atol: float,
                first: float, max_step: float, times: NDArray, states: NDArray) -> int:
    """Adaptive Rosenbrock integration of the wake-frame slow flow (A-stable: near a stable
    steady state the step grows without a stability limit). Same contract as
    :func:`vivgym.physics.slowflow.dopri.dopri`."""
    y = z0.copy()
    count, _ = _rosenbrock_span(y, k, t_end, rtol, atol, first, max_step, times, states)
    return count


@numba.njit(cache=True)
def advance_wake_frame(y: NDArray, k: NDArray, duration: float, rtol: float, atol: float,
                       first: float) -> float:
    """Advance a wake-frame slow-flow state ``y = (Re u, Im u, b)`` in place by ``duration``.

    The compiled entry point of the environments (no records). ``first`` is the initial step
    (pass back the returned value to warm-start the next call). Returns the step the
    controller proposes next, or −1 if the step underflowed (``y`` is then left where the
    integration stopped).
    """
    times = np.empty(2)
    states = np.empty((2, 4))
    count, h_next = _rosenbrock_span(y, k, duration, rtol, atol, min(first, duration),
                                     duration, times, states)
    return -1.0 if count < 0 else h_next


@numba.njit(cache=True)
def _rosenbrock_span(y: NDArray, k: NDArray, t_end: float, rtol: float, atol: float,
                     first: float, max_step: float, times: NDArray,
                     states: NDArray) -> tuple[int, float]:
    """The Rosenbrock loop on ``y`` in place; returns (recorded count or −1, next step)."""
    f0 = np.empty(3)
    fs = np.empty(3)
    work = np.empty(3)
    g = np.empty((4, 3))
    ys = np.empty(3)
    y_new = np.empty(3)
    jac = np.empty((3, 3))
    m = np.empty((3, 3))
    t = 0.0
    h_ctrl = first
    count = 0
    times[0] = 0.0
    states[0, :3] = y
    capacity = times.shape[0]
    b1, b2, b3, b4 = _ROS_B
    e1, e2, e3, e4 = _ROS_E
    wake_frame_rhs(y, k, f0)
    wake_frame_jacobian(y, k, jac)
    proposal = first
    while t < t_end:
        h = min(h_ctrl, max_step)
        proposal = max(proposal, h) if t + h >= t_end else h
        last = t + h >= t_end
        if last:  # land exactly on t_end (no sliver of a step left over)
            h = t_end - t
        for i in range(3):
            for j in range(3):
                m[i, j] = -jac[i, j]
            m[i, i] += 1.0 / (_ROS_GAMMA * h)
        solve3(m, f0, g[0])
        for i in range(3):
            ys[i] = y[i] + _ROS_A21 * g[0, i]
        wake_frame_rhs(ys, k, fs)
        for i in range(3):
            work[i] = fs[i] + _ROS_C21 * g[0, i] / h
        solve3(m, work, g[1])
        for i in range(3):
            ys[i] = y[i] + _ROS_A31 * g[0, i] + _ROS_A32 * g[1, i]
        wake_frame_rhs(ys, k, fs)
        for i in range(3):
            work[i] = fs[i] + (_ROS_C31 * g[0, i] + _ROS_C32 * g[1, i]) / h
        solve3(m, work, g[2])
        for i in range(3):
            work[i] = fs[i] + (_ROS_C41 * g[0, i] + _ROS_C42 * g[1, i]
                               + _ROS_C43 * g[2, i]) / h
        solve3(m, work, g[3])
        err = 0.0
        for i in range(3):
            y_new[i] = y[i] + b1 * g[0, i] + b2 * g[1, i] + b3 * g[2, i] + b4 * g[3, i]
            e = e1 * g[0, i] + e2 * g[1, i] + e3 * g[2, i] + e4 * g[3, i]
            scale = atol + rtol * max(abs(y[i]), abs(y_new[i]))
            ratio = abs(e) / scale
            if not ratio <= err:  # also takes a NaN
                err = ratio
        if err <= 1.0 and y_new[2] > 0.0:
            t = t_end if last else t + h
            for i in range(3):
                y[i] = y_new[i]
            wake_frame_rhs(y, k, f0)
            wake_frame_jacobian(y, k, jac)
            if count + 1 < capacity:
                count += 1
                times[count] = t
                states[count, :3] = y
            else:
                times[capacity - 1] = t
                states[capacity - 1, :3] = y
        factor = 4.0 if err == 0.0 else min(4.0, max(0.2, 0.9 * err ** -0.25))
        if y_new[2] <= 0.0:
            factor = 0.25
        if not math.isfinite(err):  # a non-finite trial state: give up rather than loop
            return -1, first
        h_ctrl = h * factor
        if h_ctrl < 1e-12 * max(1.0, t_end) and t < t_end:
            return -1, h_ctrl
    # a step cut short to land on t_end says nothing about the step the state allows
    return min(count, capacity - 1), max(h_ctrl, proposal if err <= 1.0 else h_ctrl)
