"""Adaptive integration of the slow flow, compiled with numba.

The slow flow evolves on the slow time scale. Two methods: Dormand–Prince 5(4) (explicit, any
frame) and Shampine's A-stable fourth-order Rosenbrock method (wake frame, analytic Jacobian),
whose step is not limited by the fast relaxation of the wake amplitude, so that it grows large
as the state settles. The coefficients are those of :func:`vivgym.physics.slowflow.slow_rhs`.
"""

from __future__ import annotations

import math

import numba
import numpy as np
from numpy.typing import ArrayLike, NDArray

from vivgym.physics.slowflow import SlowFlowCoefficients, slow_rhs, wake_frame_rhs

__all__ = ["advance_wake_frame", "integrate_slow_flow"]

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


def integrate_slow_flow(z0: ArrayLike, co: SlowFlowCoefficients, t_end: float, *,
                        rtol: float = 1e-8, atol: float = 1e-12, max_step: float | None = None,
                        max_records: int = 4096, method: str = "auto"
                        ) -> tuple[NDArray, NDArray]:
    """Integrate the slow flow from ``z0`` over ``[0, t_end]``.

    With the wake model and a nonzero wake, the integration runs in the frame of the wake's
    phase (:func:`~vivgym.physics.slowflow.wake_frame_rhs`), where steady states are fixed
    points, by default with an A-stable Rosenbrock method: the wake's fast relaxation to its
    saturated amplitude (rate ≈ ω̄_s G C_L0²) puts no limit on the step, which grows without
    bound as the state settles. Otherwise (sinusoidal lift, or no wake yet) it runs in the
    rotating frame with Dormand–Prince 5(4).

    Parameters
    ----------
    z0 : array_like, shape (4,)
        ``(Re Ã, Im Ã, Re B, Im B)``.
    co : SlowFlowCoefficients
        Coefficients.
    t_end : float
        Final time ``τ > 0``.
    rtol, atol : float
        Error tolerances of the embedded pair.
    max_step : float, optional
        Largest step (default: ``t_end``).
    max_records : int
        Accepted steps recorded (the last slot always holds the final state).
    method : {"auto", "rosenbrock", "dopri"}
        ``"auto"``: Rosenbrock in the wake's frame when possible, else Dormand–Prince.

    Returns
    -------
    times : ndarray, shape (m,)
        Times of the accepted steps, starting with 0.
    states : ndarray, shape (m, 4)
        ``(Re Ã, Im Ã, Re B, Im B)`` there, up to a common phase of ``Ã`` and ``B`` (the
        flow does not depend on it): amplitudes ``a = 2|Ã|``, ``q = 2|B|`` and their relative
        phase are exact.
    """
    if not t_end > 0.0:
        raise ValueError(f"t_end: must be > 0, got {t_end!r}")
    z0 = np.ascontiguousarray(z0, dtype=float)
    if z0.shape != (4,) or not math.isfinite(float(z0.sum())):
        raise ValueError(f"z0: expected 4 finite numbers, got {z0!r}")
    if method not in ("auto", "rosenbrock", "dopri"):
        raise ValueError(f"method: must be 'auto', 'rosenbrock' or 'dopri', got {method!r}")
    wake = math.hypot(z0[2], z0[3])
    wake_frame = bool(co.wake and wake > 0.0)
    if method == "rosenbrock" and not wake_frame:
        raise ValueError("method: 'rosenbrock' needs the wake model and a nonzero wake")
    if wake_frame:  # rotate by −arg B: then B = |B| is real
        cos, sin = z0[2] / wake, z0[3] / wake
        start = np.array([z0[0] * cos + z0[1] * sin, z0[1] * cos - z0[0] * sin, wake])
    else:
        start = z0
    times = np.empty(max_records)
    states = np.empty((max_records, 4))
    first, cap = min(1e-2, 0.01 * t_end), float(max_step or t_end)
    if wake_frame and method != "dopri":
        count = _rosenbrock(start, co.vector, float(t_end), float(rtol), float(atol), first,
                            cap, times, states)
    else:
        count = _dopri(start, co.vector, float(t_end), float(rtol), float(atol), first, cap,
                       _A, _B5, _B4, times, states, wake_frame)
    if count < 0:
        raise FloatingPointError("slow flow: step size underflow")
    states = states[:count + 1].copy()
    if wake_frame:
        states[:, 3] = 0.0  # Im B in the wake's frame
    return times[:count + 1].copy(), states


# Shampine's fourth-order Rosenbrock method with third-order embedding (A-stable), in the form
# (I/(γh) − J) g_i = f(y + Σ a_ij g_j) + Σ (c_ij/h) g_j,  y⁺ = y + Σ b_i g_i,  err = Σ e_i g_i.
_ROS_GAMMA = 0.5
_ROS_A21, _ROS_A31, _ROS_A32 = 2.0, 48.0 / 25.0, 6.0 / 25.0
_ROS_C21, _ROS_C31, _ROS_C32 = -8.0, 372.0 / 25.0, 12.0 / 5.0
_ROS_C41, _ROS_C42, _ROS_C43 = -112.0 / 125.0, -54.0 / 125.0, -2.0 / 5.0
_ROS_B = (19.0 / 9.0, 0.5, 25.0 / 108.0, 125.0 / 108.0)
_ROS_E = (17.0 / 54.0, 7.0 / 36.0, 0.0, 125.0 / 108.0)


@numba.njit(cache=True)
def _wake_frame_jacobian(z: NDArray, k: NDArray, jac: NDArray) -> None:
    """Analytic Jacobian of :func:`~vivgym.physics.slowflow.wake_frame_rhs`."""
    ur, ui, b = z[0], z[1], z[2]
    rot = -k[0] + k[2] * (ur * ur + ui * ui) - k[7] * ui / b
    d_ur, d_ui, d_b = 2.0 * k[2] * ur, 2.0 * k[2] * ui - k[7] / b, k[7] * ui / (b * b)
    jac[0, 0] = -k[1] - d_ur * ui
    jac[0, 1] = -rot - d_ui * ui
    jac[0, 2] = -d_b * ui
    jac[1, 0] = rot + d_ur * ur
    jac[1, 1] = -k[1] + d_ui * ur
    jac[1, 2] = d_b * ur - k[3]
    jac[2, 0] = k[7]
    jac[2, 1] = 0.0
    jac[2, 2] = k[4] * (k[5] - 3.0 * k[6] * b * b)


@numba.njit(cache=True)
def _solve3(m: NDArray, rhs: NDArray, out: NDArray) -> None:
    """``out = m⁻¹ rhs`` for a 3×3 ``m`` (Cramer's rule; ``m = I/(γh) − J`` is well
    conditioned)."""
    c00 = m[1, 1] * m[2, 2] - m[1, 2] * m[2, 1]
    c01 = m[1, 2] * m[2, 0] - m[1, 0] * m[2, 2]
    c02 = m[1, 0] * m[2, 1] - m[1, 1] * m[2, 0]
    det = m[0, 0] * c00 + m[0, 1] * c01 + m[0, 2] * c02
    c10 = m[0, 2] * m[2, 1] - m[0, 1] * m[2, 2]
    c11 = m[0, 0] * m[2, 2] - m[0, 2] * m[2, 0]
    c12 = m[0, 1] * m[2, 0] - m[0, 0] * m[2, 1]
    c20 = m[0, 1] * m[1, 2] - m[0, 2] * m[1, 1]
    c21 = m[0, 2] * m[1, 0] - m[0, 0] * m[1, 2]
    c22 = m[0, 0] * m[1, 1] - m[0, 1] * m[1, 0]
    r0, r1, r2 = rhs[0], rhs[1], rhs[2]
    out[0] = (c00 * r0 + c10 * r1 + c20 * r2) / det
    out[1] = (c01 * r0 + c11 * r1 + c21 * r2) / det
    out[2] = (c02 * r0 + c12 * r1 + c22 * r2) / det


@numba.njit(cache=True)
def _rosenbrock(z0: NDArray, k: NDArray, t_end: float, rtol: float, atol: float,
                first: float, max_step: float, times: NDArray, states: NDArray) -> int:
    """Adaptive Rosenbrock integration of the wake-frame slow flow (A-stable: near a stable
    steady state the step grows without a stability limit). Same contract as :func:`_dopri`."""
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
    _wake_frame_jacobian(y, k, jac)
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
        _solve3(m, f0, g[0])
        for i in range(3):
            ys[i] = y[i] + _ROS_A21 * g[0, i]
        wake_frame_rhs(ys, k, fs)
        for i in range(3):
            work[i] = fs[i] + _ROS_C21 * g[0, i] / h
        _solve3(m, work, g[1])
        for i in range(3):
            ys[i] = y[i] + _ROS_A31 * g[0, i] + _ROS_A32 * g[1, i]
        wake_frame_rhs(ys, k, fs)
        for i in range(3):
            work[i] = fs[i] + (_ROS_C31 * g[0, i] + _ROS_C32 * g[1, i]) / h
        _solve3(m, work, g[2])
        for i in range(3):
            work[i] = fs[i] + (_ROS_C41 * g[0, i] + _ROS_C42 * g[1, i]
                               + _ROS_C43 * g[2, i]) / h
        _solve3(m, work, g[3])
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
            _wake_frame_jacobian(y, k, jac)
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


