"""Adaptive integration of the slow flow: Dormand–Prince 5(4) compiled with numba.

The slow flow evolves on the slow time scale, so its steps are limited only by its own rates
(wake growth, decay, detuning); near a steady state the error estimate vanishes and the step
grows to ``max_step``. The coefficients are those of :func:`vivgym.physics.slowflow.slow_rhs`.
"""

from __future__ import annotations

import numba
import numpy as np
from numpy.typing import ArrayLike, NDArray

from vivgym.physics.slowflow import SlowFlowCoefficients, slow_rhs, wake_frame_rhs

__all__ = ["integrate_slow_flow"]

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
    h = first
    count = 0
    times[0] = 0.0
    states[0] = z
    _rhs(z, k, stages[0], wake_frame)
    capacity = times.shape[0]
    while t < t_end:
        h = min(h, t_end - t, max_step)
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
            err = max(err, abs(e))
        if err <= 1.0:
            t += h
            for i in range(n):
                z[i] = trial[i]  # stage 7 is evaluated at the 5th-order solution (FSAL)
                stages[0, i] = stages[6, i]
            if count + 1 < capacity:
                count += 1
                times[count] = t
                states[count] = z
            else:  # keep the latest state in the last slot
                times[capacity - 1] = t
                states[capacity - 1] = z
        factor = 5.0 if err == 0.0 else min(5.0, max(0.2, 0.9 * err ** -0.2))
        h *= factor
        if h < 1e-12 * max(1.0, t_end):
            return -1
    return min(count, capacity - 1)


def integrate_slow_flow(z0: ArrayLike, co: SlowFlowCoefficients, t_end: float, *,
                        rtol: float = 1e-8, atol: float = 1e-12, max_step: float | None = None,
                        max_records: int = 100_000) -> tuple[NDArray, NDArray]:
    """Integrate the slow flow from ``z0`` over ``[0, t_end]``.

    With the wake model and a nonzero wake, the integration runs in the frame of the wake's
    phase (:func:`~vivgym.physics.slowflow.wake_frame_rhs`), where steady states are fixed
    points and the adaptive step grows large near them; otherwise in the rotating frame.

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
    if z0.shape != (4,) or not np.all(np.isfinite(z0)):
        raise ValueError(f"z0: expected 4 finite numbers, got {z0!r}")
    wake_frame = bool(co.wake and np.hypot(z0[2], z0[3]) > 0.0)
    if wake_frame:
        turn = np.exp(-1j * np.arctan2(z0[3], z0[2]))
        u = (z0[0] + 1j * z0[1]) * turn
        start = np.array([u.real, u.imag, np.hypot(z0[2], z0[3])])
    else:
        start = z0
    times = np.empty(max_records)
    states = np.empty((max_records, len(start)))
    count = _dopri(start, co.vector, float(t_end), float(rtol), float(atol),
                   min(1e-2, 0.01 * t_end), float(max_step or t_end), _A, _B5, _B4, times,
                   states, wake_frame)
    if count < 0:
        raise FloatingPointError("slow flow: step size underflow")
    times, states = times[:count + 1].copy(), states[:count + 1]
    if wake_frame:
        states = np.column_stack([states, np.zeros(len(states))])
    return times, states.copy()
