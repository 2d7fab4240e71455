"""Exponential time differencing (ETDRK4) of the slow flow: the environments' fast integrator.

Between two decisions the slow flow's coefficients are constant. In the rotating frame
(``Ã``, ``B``, see :mod:`vivgym.physics.slowflow`) its stiffest, fastest part is linear and
diagonal: the cable amplitude turns at the detuning and decays,
``Ã' = L Ã + N_A``, ``L = −D − iΔ``, with the small remainder
``N_A = i k2 |Ã|² Ã − i c B``; the wake obeys
``B' = N_B = (k4 (C_L0² − 4r|B|²) + i w(|B|)) B + k7 Ã`` (``w``: its second-order phase rate).
Cox and Matthews' fourth-order exponential Runge–Kutta method (ETDRK4; Kassam and Trefethen,
SIAM J. Sci. Comput. 26, 2005) integrates ``Ã`` with the exact exponential of ``L`` and ``B``
with the classical Runge–Kutta weights (the same scheme with ``L = 0``). The beat of a detuned
cable, which an ordinary integrator must follow turn by turn at its full amplitude, is then
exact; only the much smaller nonlinear and coupling terms are sampled.

Steps are equal within a call. Their number follows the fastest turning rate of the flow,
``ν = |Δ| + 3 k2 a² + 2 k7 a/b + |w(b)|`` (``a = |Ã|``, ``b = |B|``: the beat and the
amplitude-dependent turning rates), so that each step turns the state by at most
``step_phase`` radians, and the wake's local relaxation rate
``k4 max(2 C_L0², |C_L0² − 12 r b²|)``, so that its product with the step stays below
:data:`WAKE_STEP`:
``n = ⌈duration · max(ν/step_phase, relaxation/WAKE_STEP)⌉``. The rates are evaluated at both
ends; if the end state asks for more than 25 % more steps, the call is repeated from its start
with those steps.
With the default 1 rad (about six steps per turn) the error of a random-action decision of the
default scenario is about 5e-5 of the reference amplitude on average and at most about 1.2e-3, with
about 16 steps; 0.5 rad gives 6e-6 and 6e-5 with 28 (``tests/test_slow_etd.py`` measures it
against Dormand–Prince at rtol 1e-11).
"""

from __future__ import annotations

import cmath
import math

import numba
import numpy as np
from numpy.typing import NDArray

from vivgym.physics.slowflow.coefficients import (
    K_BACKBONE,
    K_CL0_SQ,
    K_DECAY,
    K_DETUNING,
    K_FEEDBACK,
    K_FOUR_R,
    K_W0,
    K_W2,
    K_W4,
    K_WAKE_GAIN,
)

__all__ = [
    "DEFAULT_STEP_PHASE",
    "LANES",
    "MAX_STEPS",
    "MAX_STEP_PHASE",
    "STEP_CONSTANTS",
    "WAKE_STEP",
    "advance_etd",
    "advance_etd_batch",
    "etd_coefficients",
    "etd_run",
    "etd_step_count",
    "remainders",
]


DEFAULT_STEP_PHASE = 1.0
"""Largest turn (rad) of the fastest slow-flow rate per step."""


MAX_STEP_PHASE = 2.0
"""Largest ``step_phase`` accepted (about three steps per turn)."""


WAKE_STEP = 1.5
"""Largest ``h ·`` (wake relaxation rate) per step: the wake amplitude is stepped with the
classical Runge–Kutta weights, whose stability limit on a decay is 2.78."""


_TAYLOR_RADIUS = 0.25
"""Below it the φ functions are summed as series (11 and 13 terms reach round-off)."""


_INVERSE_FACTORIALS = np.array([1.0 / math.factorial(j) for j in range(16)])
"""``1/j!``: Taylor coefficients of the ``φ`` functions (``φ_k(z) = Σ_j z^j/(j+k)!``)."""


_REDO_FACTOR = 1.25


MAX_STEPS = 10_000_000
"""Steps above which a call gives up (a rate this large is a blow-up, not physics)."""


@numba.njit(cache=True, inline="always")
def _horner(z: complex, first: int, terms: int) -> complex:
    """``Σ_{j<terms} z^j/(j + first)!``."""
    total = 0j
    for j in range(terms - 1, -1, -1):
        total = total * z + _INVERSE_FACTORIALS[j + first]
    return total


@numba.njit(cache=True)
def etd_coefficients(z: complex) -> tuple[complex, complex, complex, complex, complex,
                                          complex]:
    """ETDRK4 coefficients of ``z = L h``: ``(e^z, e^{z/2}, φ1(z/2), f1, f2, f3)`` with
    ``f1 = φ1 − 3φ2 + 4φ3``, ``f2 = φ2 − 2φ3``, ``f3 = 4φ3 − φ2`` (of ``z``), where
    ``φ_k(z) = Σ_j z^j/(j+k)!`` (closed forms, or the series below ``|z| = 1/4`` where they
    cancel); at ``z = 0`` they are the classical Runge–Kutta weights
    ``(1, 1, 1, 1/6, 1/6, 1/6)``."""
    ez2 = cmath.exp(0.5 * z)
    ez = ez2 * ez2
    if abs(z) >= _TAYLOR_RADIUS:
        inv = 1.0 / z
        p1 = (ez - 1.0) * inv
        p2 = (p1 - 1.0) * inv
        p3 = (p2 - 0.5) * inv
    else:
        p3 = _horner(z, 3, 11)
        p2 = 0.5 + z * p3
        p1 = 1.0 + z * p2
    q = (ez2 - 1.0) * (2.0 / z) if abs(z) >= 2.0 * _TAYLOR_RADIUS else _horner(0.5 * z, 1, 13)
    return ez, ez2, q, p1 - 3.0 * p2 + 4.0 * p3, p2 - 2.0 * p3, 4.0 * p3 - p2


@numba.njit(cache=True)
def _rates(ar: float, ai: float, br: float, bi: float, k: NDArray) -> tuple[float, float]:
    """The turning rate ``ν`` of the flow at ``(Ã, B)`` and the wake's local relaxation rate
    (module docstring)."""
    a2 = ar * ar + ai * ai
    b2 = br * br + bi * bi
    a = math.sqrt(a2)
    b = math.sqrt(b2)
    turning = (abs(k[K_DETUNING]) + 3.0 * k[K_BACKBONE] * a2
               + (2.0 * k[K_FEEDBACK] * a / b if b > 0.0 else 0.0)
               + abs(k[K_W0] + (k[K_W2] + k[K_W4] * b2) * b2))
    relaxation = k[K_WAKE_GAIN] * max(2.0 * k[K_CL0_SQ], abs(k[K_CL0_SQ] - 3.0 * k[K_FOUR_R] * b2))
    return turning, relaxation


@numba.njit(cache=True)
def etd_step_count(ar: float, ai: float, br: float, bi: float, k: NDArray, duration: float,
                   step_phase: float) -> int:
    """Equal steps for the state ``(Ã, B)`` (at least 2):
    ``n = ⌈duration · max(ν/step_phase, relaxation/WAKE_STEP)⌉``."""
    turning, relaxation = _rates(ar, ai, br, bi, k)
    steps = duration * max(turning / step_phase, relaxation / WAKE_STEP)
    if not steps < MAX_STEPS:  # also a NaN
        return MAX_STEPS
    return max(2, math.ceil(steps))


@numba.njit(cache=True, inline="always")
def remainders(ar: float, ai: float, br: float, bi: float, k2: float, c: float, g: float,
                cl: float, r4: float, k7: float, w0: float, w2: float, w4: float
                ) -> tuple[float, float, float, float]:
    """``(N_A, N_B)`` as real and imaginary parts (module docstring): the right-hand side of
    :func:`~vivgym.physics.slowflow.slow_rhs` less its linear part ``(−D − iΔ) Ã``, written
    over scalars for the step's inner loop (``tests/test_slow_etd.py`` holds the two equal).
    ``w0, w2, w4`` are the wake's second-order phase rate ``w = w0 + w2 |B|² + w4 |B|⁴``
    (``k10 … k12``)."""
    a2 = ar * ar + ai * ai
    b2 = br * br + bi * bi
    w = g * (cl - r4 * b2)
    t = w0 + (w2 + w4 * b2) * b2
    return (c * bi - k2 * a2 * ai, k2 * a2 * ar - c * br, w * br - t * bi + k7 * ar,
            w * bi + t * br + k7 * ai)


STEP_CONSTANTS = 23
"""Length of a step's constants (:func:`_step_constants`)."""


@numba.njit(cache=True, inline="always")
def _step_constants(k: NDArray, duration: float, n: int, out: NDArray, j: int) -> None:
    """Constants of ``n`` equal steps over ``duration`` with coefficients ``k``, into column
    ``j`` of ``out`` (shape ``(STEP_CONSTANTS, lanes)``): the ETDRK4 coefficients scaled by
    the step, then ``k2, c, k4, C_L0², 4r, k7``, ``h/2``, ``h/6``, ``k10, k11, k12``."""
    h = duration / n
    e, e2, q, f1, f2, f3 = etd_coefficients(complex(-k[K_DECAY], -k[K_DETUNING]) * h)
    out[0, j], out[1, j], out[2, j], out[3, j] = e.real, e.imag, e2.real, e2.imag
    out[4, j], out[5, j] = 0.5 * h * q.real, 0.5 * h * q.imag
    out[6, j], out[7, j] = h * f1.real, h * f1.imag
    out[8, j], out[9, j] = 2.0 * h * f2.real, 2.0 * h * f2.imag
    out[10, j], out[11, j] = h * f3.real, h * f3.imag
    for m in range(6):
        out[12 + m, j] = k[K_BACKBONE + m]
    out[18, j], out[19, j] = 0.5 * h, h / 6.0
    out[20, j], out[21, j], out[22, j] = k[K_W0], k[K_W2], k[K_W4]


@numba.njit(cache=True, inline="always")
def _step(ar: float, ai: float, br: float, bi: float, c: NDArray, j: int
          ) -> tuple[float, float, float, float]:
    """One ETDRK4 step of ``(Ã, B)`` with the constants in column ``j`` of ``c``."""
    er, ei, e2r, e2i, qr, qi = c[0, j], c[1, j], c[2, j], c[3, j], c[4, j], c[5, j]
    f1r, f1i, f2r, f2i, f3r, f3i = c[6, j], c[7, j], c[8, j], c[9, j], c[10, j], c[11, j]
    k2, cc, g, cl, r4, k7 = c[12, j], c[13, j], c[14, j], c[15, j], c[16, j], c[17, j]
    half, sixth = c[18, j], c[19, j]
    w0, w2, w4 = c[20, j], c[21, j], c[22, j]
    n0r, n0i, m0r, m0i = remainders(ar, ai, br, bi, k2, cc, g, cl, r4, k7, w0, w2, w4)
    xr = e2r * ar - e2i * ai
    xi = e2r * ai + e2i * ar
    s1r = xr + qr * n0r - qi * n0i
    s1i = xi + qr * n0i + qi * n0r
    t1r = br + half * m0r
    t1i = bi + half * m0i
    n1r, n1i, m1r, m1i = remainders(s1r, s1i, t1r, t1i, k2, cc, g, cl, r4, k7, w0, w2, w4)
    s2r = xr + qr * n1r - qi * n1i
    s2i = xi + qr * n1i + qi * n1r
    t2r = br + half * m1r
    t2i = bi + half * m1i
    n2r, n2i, m2r, m2i = remainders(s2r, s2i, t2r, t2i, k2, cc, g, cl, r4, k7, w0, w2, w4)
    dr = 2.0 * n2r - n0r
    di = 2.0 * n2i - n0i
    s3r = e2r * s1r - e2i * s1i + qr * dr - qi * di
    s3i = e2r * s1i + e2i * s1r + qr * di + qi * dr
    t3r = t1r + half * (2.0 * m2r - m0r)
    t3i = t1i + half * (2.0 * m2i - m0i)
    n3r, n3i, m3r, m3i = remainders(s3r, s3i, t3r, t3i, k2, cc, g, cl, r4, k7, w0, w2, w4)
    sr = n1r + n2r
    si = n1i + n2i
    new_r = (er * ar - ei * ai + f1r * n0r - f1i * n0i + f2r * sr - f2i * si
             + f3r * n3r - f3i * n3i)
    new_i = (er * ai + ei * ar + f1r * n0i + f1i * n0r + f2r * si + f2i * sr
             + f3r * n3i + f3i * n3r)
    return (new_r, new_i, br + sixth * (m0r + 2.0 * (m1r + m2r) + m3r),
            bi + sixth * (m0i + 2.0 * (m1i + m2i) + m3i))


@numba.njit(cache=True)
def etd_run(ar: float, ai: float, br: float, bi: float, k: NDArray, duration: float,
             n: int) -> tuple[float, float, float, float]:
    """``n`` equal ETDRK4 steps over ``duration`` from ``(Ã, B)``; returns the final state."""
    c = np.empty((STEP_CONSTANTS, 1))
    _step_constants(k, duration, n, c, 0)
    for _ in range(n):
        ar, ai, br, bi = _step(ar, ai, br, bi, c, 0)
    return ar, ai, br, bi


LANES = 16
"""States stepped side by side (in lockstep, each for its own number of steps). At 16 the
compiler vectorizes the lane loop of :func:`_run_lanes` (on the development machine's AMD Zen:
4 doubles wide, 4 interleaved); at 8 it leaves it scalar, and a lane-step costs about 45 ns
instead of 30. Vectorizing across lanes does the same operations on each lane (no fast-math,
no fused multiply-add), so each lane's result stays that of :func:`etd_run`, bit for bit, on
any processor."""


@numba.njit(cache=True)
def _run_lanes(state: NDArray, c: NDArray, steps: NDArray, lanes: int) -> None:
    """Step lanes ``0 … lanes−1`` of ``state`` (shape ``(4, LANES)``: ``Re Ã, Im Ã, Re B,
    Im B``) side by side, lane ``j`` for ``steps[j]`` steps. Each lane's arithmetic is that
    of :func:`etd_run`; running several at once only lets the processor do them together
(in vector registers, see :data:`LANES`)."""
    most = 0
    for j in range(lanes):
        most = max(most, steps[j])
    for s in range(most):
        for j in range(lanes):
            ar, ai, br, bi = _step(state[0, j], state[1, j], state[2, j], state[3, j], c, j)
            if s < steps[j]:
                state[0, j], state[1, j], state[2, j], state[3, j] = ar, ai, br, bi


@numba.njit(cache=True)
def advance_etd_batch(y: NDArray, k: NDArray, rows: NDArray, duration: float,
                      step_phase: float, taken: NDArray) -> None:
    """:func:`advance_etd` of the states ``y[rows]`` (wake frame, shape ``(B, 3)``) with
    coefficients ``k[rows]``, in place; ``taken[rows]`` receives each one's step count (or
    −1, its state then unchanged). The states are stepped :data:`LANES` at a time, sorted by
    their step count so that lanes run alike; results equal :func:`advance_etd`'s."""
    count = rows.shape[0]
    steps = np.empty(count, dtype=np.int64)
    for m in range(count):
        i = rows[m]
        steps[m] = etd_step_count(y[i, 0], y[i, 1], y[i, 2], 0.0, k[i], duration, step_phase)
    order = np.argsort(steps, kind="mergesort")
    state = np.empty((4, LANES))
    c = np.empty((STEP_CONSTANTS, LANES))
    lane_steps = np.empty(LANES, dtype=np.int64)
    for first in range(0, count, LANES):
        lanes = min(LANES, count - first)
        for j in range(lanes):
            m = order[first + j]
            i = rows[m]
            lane_steps[j] = steps[m] if steps[m] < MAX_STEPS else 0  # 0: given up below
            state[0, j], state[1, j], state[2, j], state[3, j] = y[i, 0], y[i, 1], y[i, 2], 0.0
            _step_constants(k[i], duration, steps[m], c, j)
        _run_lanes(state, c, lane_steps, lanes)
        for j in range(lanes):
            m = order[first + j]
            i = rows[m]
            taken[i] = _finish(y[i], k[i], duration, step_phase, steps[m], state[0, j],
                               state[1, j], state[2, j], state[3, j])


@numba.njit(cache=True)
def _finish(y: NDArray, k: NDArray, duration: float, step_phase: float, n: int, ar: float,
            ai: float, br: float, bi: float) -> int:
    """After ``n`` steps from ``y`` ended at ``(Ã, B)``: redo with more steps while the end
    state asks for more than 25 % more, then write the wake-frame state into ``y``; returns
    the steps taken in all, or −1 (``y`` unchanged)."""
    total = n
    for _ in range(8):
        if n >= MAX_STEPS or not (math.isfinite(ar) and math.isfinite(ai)
                                  and math.isfinite(br) and math.isfinite(bi)):
            return -1
        wanted = etd_step_count(ar, ai, br, bi, k, duration, step_phase)
        if wanted <= _REDO_FACTOR * n:
            b = math.hypot(br, bi)
            if not b > 0.0:
                return -1
            y[0] = (ar * br + ai * bi) / b
            y[1] = (ai * br - ar * bi) / b
            y[2] = b
            return total
        n = wanted
        ar, ai, br, bi = etd_run(y[0], y[1], y[2], 0.0, k, duration, n)
        total += n
    return -1


@numba.njit(cache=True)
def advance_etd(y: NDArray, k: NDArray, duration: float, step_phase: float) -> int:
    """Advance a wake-frame slow-flow state ``y = (Re u, Im u, b)`` in place by ``duration``.

    ``k``: the coefficient vector of :func:`~vivgym.physics.slowflow.slow_rhs` (wake model).
    The state enters the rotating frame with ``B = b`` real and returns to the wake's frame at
    the end (``u = Ã B̄/|B|``, ``b = |B|``), which the flow's phase symmetry makes exact.

    Returns
    -------
    int
        The number of steps taken, or −1 if the state became non-finite, the wake vanished
        or more than :data:`MAX_STEPS` steps were asked for (``y`` is then unchanged).
    """
    n = etd_step_count(y[0], y[1], y[2], 0.0, k, duration, step_phase)
    if n >= MAX_STEPS:
        return -1
    ar, ai, br, bi = etd_run(y[0], y[1], y[2], 0.0, k, duration, n)
    return _finish(y, k, duration, step_phase, n, ar, ai, br, bi)
