"""Time responses of the slow flow: :func:`integrate_slow_flow` chooses the frame and the method
(Rosenbrock in the wake's frame, else Dormand–Prince in the rotating frame) and records the
accepted steps.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from vivgym.physics.slowflow.coefficients import SlowFlowCoefficients
from vivgym.physics.slowflow.dopri import dopri
from vivgym.physics.slowflow.rosenbrock import rosenbrock

__all__ = [
    "integrate_slow_flow",
]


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
        count = rosenbrock(start, co.vector, float(t_end), float(rtol), float(atol), first,
                            cap, times, states)
    else:
        count = dopri(start, co.vector, float(t_end), float(rtol), float(atol), first, cap,
                      times, states, wake_frame)
    if count < 0:
        raise FloatingPointError("slow flow: step size underflow")
    states = states[:count + 1].copy()
    if wake_frame:
        states[:, 3] = 0.0  # Im B in the wake's frame
    return times[:count + 1].copy(), states
