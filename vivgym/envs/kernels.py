"""Compiled kernels of the environments, built from the physics kernels.

One ROM parameter vector per copy (layout :data:`vivgym.physics.rom.HEAD`) is the single
description of the plant: the ROM integrates it, and the slow flow takes its coefficients from
it (:func:`~vivgym.physics.slowflow.slow_vector_from_rom`) about the structural mode followed
by branch (:func:`~vivgym.physics.slowflow.branch_frequency`).

Every equation of a decision (actuator, absorber settings, flow, sensor, reward; see
:mod:`vivgym.envs.actuation` and :mod:`vivgym.envs.spaces` for their statement) is written once
here as a per-copy function; the batch functions loop over copies, serially (single
environments) or over threads (vector environments), so both step alike: to round-off, as numba
compiles the serial and the parallel loop separately and the last bit of a Newton root (the
structural frequency) can differ between them. Scalars travel
in one ``setup`` vector (indices ``S_*``) to keep calls cheap.
"""

from __future__ import annotations

import math

import numba
import numpy as np
from numpy.typing import NDArray

from vivgym.physics.rom import HEAD, flow_damping
from vivgym.physics.slowflow import (
    SLOW_HEAD,
    advance_etd_batch,
    advance_wake_frame,
    branch_frequency,
    settle_tail,
    slow_vector_from_rom,
)

__all__ = [
    "OK",
    "SETUP_SIZE",
    "absorber_settings",
    "chunk_size",
    "configure",
    "measured_frequencies",
    "move_settings",
    "observe_sensors",
    "put_histories",
    "score",
    "settings_step",
    "slow_decision",
    "slow_decision_parallel",
    "slow_settle",
    "slow_settle_parallel",
    "track_frequencies",
]

OK, UNDERFLOW, NOT_FINITE, NO_MODE = 0, 1, 2, 3
"""Status codes of a copy after a kernel call."""

# setup vector layout
(S_RATE, S_INCREMENT, S_DELTA, S_CMIN, S_CMAX, S_SHARED, S_STRUCTURAL, S_STALL, S_LIFT,
 S_LIFT_SCALES, S_OMEGA_REF, S_T, S_RTOL, S_ATOL, S_BRANCH, S_SENSOR_GAIN, S_AREF, S_LIMIT,
 S_FRANGE, S_NOISE, S_W_AMPLITUDE, S_W_EFFORT, S_ETD, S_STEP_PHASE) = range(24)
SETUP_SIZE = 24


@numba.njit(cache=True, inline="always")
def _moved(s: float, a: float, setup: NDArray) -> float:
    """Actuator: one normalised setting ``s`` after action ``a`` (rate-limited move towards
    the target ``a``, or increment ``r a`` against the end stops)."""
    r = setup[S_RATE]
    if setup[S_INCREMENT] > 0.0:
        return min(1.0, max(-1.0, s + r * a))
    return s + min(r, max(-r, a - s))


@numba.njit(cache=True, inline="always")
def _stiffness(k_nominal: float, s_f: float, setup: NDArray) -> float:
    """``k_p = k_nom (1 + δ s_f)²``."""
    stretch = 1.0 + setup[S_DELTA] * s_f
    return k_nominal * stretch * stretch


@numba.njit(cache=True, inline="always")
def _damping(c_unit: float, s_c: float, setup: NDArray) -> float:
    """``c_p = c_unit (c_min + (c_max − c_min)(s_c + 1)/2)``."""
    return c_unit * (setup[S_CMIN] + (setup[S_CMAX] - setup[S_CMIN]) * 0.5 * (s_c + 1.0))


@numba.njit(cache=True, inline="always")
def _pair(setup: NDArray, p: int) -> int:
    """Column of absorber ``p``'s frequency setting (its damping setting is the next)."""
    return 0 if setup[S_SHARED] > 0.0 else 2 * p


@numba.njit(cache=True, inline="always")
def _move(settings: NDArray, action: NDArray, change: NDArray, setup: NDArray, i: int) -> None:
    """Actuator: rate-limited move of copy ``i``'s settings towards/along its action."""
    for j in range(settings.shape[1]):
        s = settings[i, j]
        new = _moved(s, action[i, j], setup)
        change[i, j] = new - s
        settings[i, j] = new


@numba.njit(cache=True, inline="always")
def _absorbers(settings: NDArray, k_nominal: NDArray, c_unit: NDArray, k: NDArray, c: NDArray,
               setup: NDArray, i: int) -> None:
    """Settings → ``k_p``, ``c_p`` of copy ``i``."""
    for p in range(k.shape[1]):
        pair = _pair(setup, p)
        k[i, p] = _stiffness(k_nominal[p], settings[i, pair], setup)
        c[i, p] = _damping(c_unit[p], settings[i, pair + 1], setup)


@numba.njit(cache=True, inline="always")
def _flow_terms(omega_s: float, u: float, setup: NDArray) -> tuple[float, float]:
    """Damping and lift gain of the flow at speed ``u`` (stall damping ``∝ scale/ω̄_s``, lift
    ``∝ scale``, ``scale = u²`` if the lift scales with speed, else 1)."""
    scale = u * u if setup[S_LIFT_SCALES] > 0.0 else 1.0
    return (flow_damping(setup[S_STRUCTURAL], setup[S_STALL] * scale, omega_s),
            setup[S_LIFT] * scale)


@numba.njit(cache=True, inline="always")
def _flow(params: NDArray, base: NDArray, k: NDArray, c: NDArray, omega_s: float,
          u: float, setup: NDArray, i: int) -> None:
    """Copy ``i``'s ROM parameters: ``base`` with its absorbers and the flow at speed ``u``."""
    damping, lift = _flow_terms(omega_s, u, setup)
    for j in range(params.shape[1]):
        params[i, j] = base[j]
    params[i, 1] = damping
    params[i, 4] = lift
    params[i, 5] = omega_s
    for p in range(k.shape[1]):
        params[i, HEAD + 5 * p + 2] = k[i, p]
        params[i, HEAD + 5 * p + 4] = c[i, p]


@numba.njit(cache=True, inline="always")
def _measured(wind: float, noise: float, setup: NDArray) -> float:
    """``ω_meas/ω_ref``: the wind ``u`` of the next interval with relative sensor noise
    ``frequency_noise · N(0, 1)`` (``noise`` is the standard normal draw)."""
    return wind * (1.0 + setup[S_NOISE] * noise)


@numba.njit(cache=True)
def measured_frequencies(wind: NDArray, noise: NDArray, steps: NDArray, setup: NDArray,
                         out: NDArray) -> None:
    """``ω_meas/ω_ref`` of every copy (what the frequency sensor reads) into ``out``."""
    for i in range(out.shape[0]):
        n = steps[i]
        out[i] = _measured(wind[n, i], noise[n, i], setup)


@numba.njit(cache=True, inline="always")
def _sensor_readings(amplitude: float, wind: float, noise: float, setup: NDArray
                     ) -> tuple[float, float]:
    """The first two observations: ``A/a_ref`` (≤ limit) and the measured frequency of the
    next interval, ``(ω_meas/ω_ref − 1)/frequency_range`` in ``[−1, 1]``."""
    relative = min(setup[S_LIMIT], max(0.0, amplitude / setup[S_AREF]))
    measured = _measured(wind, noise, setup)
    return relative, min(1.0, max(-1.0, (measured - 1.0) / setup[S_FRANGE]))


@numba.njit(cache=True, inline="always")
def _reward_terms(amplitude: float, effort: float, ok: bool, setup: NDArray
                  ) -> tuple[float, float, bool]:
    """``(−w_a A/a_ref, −w_e mean(Δs²), terminated)`` from the amplitude and the mean squared
    change of the settings; on failure or overflow (which terminate) the amplitude is charged
    at the limit."""
    relative = amplitude / setup[S_AREF]
    over = relative > setup[S_LIMIT] or not ok
    if over:
        relative = setup[S_LIMIT]
    return -setup[S_W_AMPLITUDE] * relative, -setup[S_W_EFFORT] * effort, over


@numba.njit(cache=True, inline="always")
def _score(amplitude: NDArray, change: NDArray, status: NDArray, terms: NDArray,
           reward: NDArray, terminated: NDArray, setup: NDArray, i: int) -> None:
    """Reward terms, reward and termination of copy ``i``."""
    effort = 0.0
    for j in range(change.shape[1]):
        effort += change[i, j] * change[i, j]
    term_a, term_e, over = _reward_terms(amplitude[i], effort / change.shape[1],
                                         status[i] == OK, setup)
    terms[i, 0] = term_a
    terms[i, 1] = term_e
    reward[i] = term_a + term_e
    terminated[i] = over


@numba.njit(cache=True, inline="always")
def _slow_coefficients(params: NDArray, omega_y: NDArray, status: NDArray, setup: NDArray,
                       out: NDArray, i: int) -> None:
    """Copy ``i``'s structural frequency (followed by branch) and slow-flow coefficients
    (into ``out``); status ``OK``, or ``NO_MODE`` if the mode is lost."""
    w = branch_frequency(params[i], int(setup[S_BRANCH]), omega_y[i])
    if not math.isfinite(w) or w <= 0.0:
        status[i] = NO_MODE
        return
    omega_y[i] = w
    slow_vector_from_rom(params[i], w, 0.0, out)
    status[i] = OK


@numba.njit(cache=True, inline="always")
def _integrate_slow(z: NDArray, h: NDArray, slow_k: NDArray, status: NDArray, duration: float,
                    setup: NDArray) -> None:
    """Advance the slow states ``z`` (rows of status ``OK``) by ``duration``: ETDRK4 in
    pieces of at most ``10 T``, the copies side by side (:func:`advance_etd_batch`), each
    copy finished by its linearised flow once it has settled close to a stable steady state
    (:func:`settle_tail`, warm-ups); or the Rosenbrock method copy by copy. A failed copy
    keeps its last finite state."""
    live = np.flatnonzero(status == OK)
    if setup[S_ETD] > 0.0:
        pieces = max(1, math.ceil(duration / (10.0 * setup[S_T]) - 1e-9))
        taken = np.empty(z.shape[0], dtype=np.int64)
        going = np.ones(z.shape[0], dtype=np.bool_)
        for piece in range(pieces):
            advance_etd_batch(z, slow_k, live, duration / pieces, setup[S_STEP_PHASE], taken)
            remaining = duration * (pieces - 1 - piece) / pieces
            for i in live:
                if taken[i] < 0:
                    status[i] = NOT_FINITE
                    going[i] = False
                elif remaining > 0.0 and settle_tail(z[i], slow_k[i], remaining):
                    going[i] = False  # settled: the rest by the linearised flow
            live = live[going[live]]
        return
    for i in live:
        y = z[i].copy()
        h_next = advance_wake_frame(y, slow_k[i], duration, setup[S_RTOL], setup[S_ATOL],
                                    h[i])
        if h_next < 0.0:
            status[i] = UNDERFLOW
        elif not (math.isfinite(y[0]) and math.isfinite(y[1]) and math.isfinite(y[2])):
            status[i] = NOT_FINITE
        else:
            z[i, 0], z[i, 1], z[i, 2] = y[0], y[1], y[2]
            h[i] = h_next


@numba.njit(cache=True, inline="always")
def _settle_rows(z: NDArray, h: NDArray, params: NDArray, omega_y: NDArray, rows: NDArray,
                 duration: float, status: NDArray, setup: NDArray) -> None:
    """Warm-up of copies ``rows``, gathered into local arrays and written back."""
    count = rows.shape[0]
    slow_k = np.empty((count, SLOW_HEAD))
    y = np.empty((count, 3))
    hh = np.empty(count)
    st = np.empty(count, dtype=np.int64)
    for m in range(count):
        i = rows[m]
        _slow_coefficients(params, omega_y, status, setup, slow_k[m], i)
        st[m] = status[i]
        y[m] = z[i]
        hh[m] = h[i]
    _integrate_slow(y, hh, slow_k, st, duration, setup)
    for m in range(count):
        i = rows[m]
        z[i] = y[m]
        h[i] = hh[m]
        status[i] = st[m]


# --- batch entry points ------------------------------------------------------------------------

_CHUNK_MIN, _CHUNK_MAX = 32, 256
"""Copies per task of the parallel kernels: long tasks, so that the integrator's lanes are
filled with copies of similar step counts (``advance_etd_batch`` sorts within a task), but
at least one task per thread."""


def chunk_size(count: int) -> int:
    """Copies per task of a parallel kernel over ``count`` copies, for numba's current number
    of threads (:data:`_CHUNK_MIN`, :data:`_CHUNK_MAX`)."""
    per_thread = -(-count // numba.get_num_threads())
    return max(_CHUNK_MIN, min(_CHUNK_MAX, per_thread))


@numba.njit(cache=True)
def settings_step(settings: NDArray, action: NDArray, change: NDArray, k_nominal: NDArray,
                  c_unit: NDArray, k: NDArray, c: NDArray, setup: NDArray) -> None:
    """Move every copy's settings by its action and recompute ``k``, ``c``."""
    for i in range(settings.shape[0]):
        _move(settings, action, change, setup, i)
        _absorbers(settings, k_nominal, c_unit, k, c, setup, i)


@numba.njit(cache=True)
def absorber_settings(settings: NDArray, k_nominal: NDArray, c_unit: NDArray, k: NDArray,
                      c: NDArray, setup: NDArray) -> None:
    """``k``, ``c`` (shape ``(B, n)``) of settings (shape ``(B, m)``)."""
    for i in range(settings.shape[0]):
        _absorbers(settings, k_nominal, c_unit, k, c, setup, i)


@numba.njit(cache=True)
def move_settings(settings: NDArray, action: NDArray, change: NDArray, setup: NDArray) -> None:
    """The actuator's rate-limited move of every copy's settings, in place."""
    for i in range(settings.shape[0]):
        _move(settings, action, change, setup, i)


@numba.njit(cache=True)
def configure(params: NDArray, base: NDArray, settings: NDArray, k_nominal: NDArray,
              c_unit: NDArray, k: NDArray, c: NDArray, wind: NDArray, steps: NDArray,
              omega_s: NDArray, rows: NDArray, setup: NDArray) -> None:
    """Absorbers and flow of copies ``rows`` from their settings and current wind."""
    for i in rows:
        _absorbers(settings, k_nominal, c_unit, k, c, setup, i)
        u = wind[steps[i], i]
        omega_s[i] = u * setup[S_OMEGA_REF]
        _flow(params, base, k, c, omega_s[i], u, setup, i)


@numba.njit(cache=True)
def observe_sensors(amplitude: NDArray, settings: NDArray, wind: NDArray, noise: NDArray,
                    steps: NDArray, obs: NDArray, setup: NDArray) -> None:
    """Sensor observations of every copy into ``obs`` (its first ``2 + m`` columns): the
    readings, then the settings."""
    for i in range(amplitude.shape[0]):
        n = steps[i]
        relative, frequency = _sensor_readings(amplitude[i], wind[n, i], noise[n, i], setup)
        obs[i, 0] = relative
        obs[i, 1] = frequency
        for j in range(settings.shape[1]):
            obs[i, 2 + j] = settings[i, j]


@numba.njit(cache=True)
def score(amplitude: NDArray, change: NDArray, status: NDArray, terms: NDArray,
          reward: NDArray, terminated: NDArray, setup: NDArray) -> None:
    """Reward terms, rewards and terminations of every copy."""
    for i in range(amplitude.shape[0]):
        _score(amplitude, change, status, terms, reward, terminated, setup, i)


@numba.njit(cache=True)
def slow_settle(z: NDArray, h: NDArray, params: NDArray, omega_y: NDArray, rows: NDArray,
                duration: float, status: NDArray, setup: NDArray) -> None:
    """Advance the slow state of copies ``rows`` by ``duration`` (warm-up)."""
    _settle_rows(z, h, params, omega_y, rows, duration, status, setup)


@numba.njit(cache=True, parallel=True)
def slow_settle_parallel(z: NDArray, h: NDArray, params: NDArray, omega_y: NDArray,
                         rows: NDArray, duration: float, status: NDArray, setup: NDArray,
                         size: int) -> None:
    """:func:`slow_settle` with the copies spread over threads, ``size`` per task
    (:func:`chunk_size`)."""
    count = rows.shape[0]
    for task in numba.prange((count + size - 1) // size):
        lo = task * size
        _settle_rows(z, h, params, omega_y, rows[lo:min(count, lo + size)], duration,
                     status, setup)


@numba.njit(cache=True)
def track_frequencies(params: NDArray, branch: int, omega_y: NDArray) -> None:
    """Update each copy's structural frequency on ``branch`` in place (``nan`` if lost)."""
    for i in range(params.shape[0]):
        omega_y[i] = branch_frequency(params[i], branch, omega_y[i])


@numba.njit(cache=True, inline="always")
def _slow_decisions(settings: NDArray, action: NDArray, change: NDArray, k_nominal: NDArray,
                    c_unit: NDArray, k: NDArray, c: NDArray, params: NDArray, base: NDArray,
                    wind: NDArray, noise: NDArray, steps: NDArray, omega_s: NDArray,
                    omega_y: NDArray, z: NDArray, h: NDArray, amplitude: NDArray,
                    status: NDArray, terms: NDArray, reward: NDArray,
                    terminated: NDArray, setup: NDArray, lo: int, hi: int) -> None:
    """A decision of copies ``lo … hi−1``: actuator, absorbers, flow, integration over ``T``,
    sensor amplitude, reward."""
    slow_k = np.empty((hi - lo, SLOW_HEAD))
    for i in range(lo, hi):
        _move(settings, action, change, setup, i)
        _absorbers(settings, k_nominal, c_unit, k, c, setup, i)
        u = wind[steps[i], i]
        omega_s[i] = u * setup[S_OMEGA_REF]
        _flow(params, base, k, c, omega_s[i], u, setup, i)
        _slow_coefficients(params, omega_y, status, setup, slow_k[i - lo], i)
    _integrate_slow(z[lo:hi], h[lo:hi], slow_k, status[lo:hi], setup[S_T], setup)
    for i in range(lo, hi):
        amplitude[i] = setup[S_SENSOR_GAIN] * 2.0 * math.hypot(z[i, 0], z[i, 1])
        steps[i] += 1
        _score(amplitude, change, status, terms, reward, terminated, setup, i)


@numba.njit(cache=True)
def slow_decision(settings: NDArray, action: NDArray, change: NDArray, k_nominal: NDArray,
                  c_unit: NDArray, k: NDArray, c: NDArray, params: NDArray, base: NDArray,
                  wind: NDArray, noise: NDArray, steps: NDArray, omega_s: NDArray,
                  omega_y: NDArray, z: NDArray, h: NDArray, amplitude: NDArray,
                  status: NDArray, terms: NDArray, reward: NDArray,
                  terminated: NDArray, setup: NDArray) -> None:
    """One whole decision of every copy on the slow flow (serial)."""
    _slow_decisions(settings, action, change, k_nominal, c_unit, k, c, params, base, wind,
                    noise, steps, omega_s, omega_y, z, h, amplitude, status, terms, reward,
                    terminated, setup, 0, z.shape[0])


@numba.njit(cache=True, parallel=True)
def slow_decision_parallel(settings: NDArray, action: NDArray, change: NDArray,
                           k_nominal: NDArray, c_unit: NDArray, k: NDArray, c: NDArray,
                           params: NDArray, base: NDArray, wind: NDArray, noise: NDArray,
                           steps: NDArray, omega_s: NDArray, omega_y: NDArray, z: NDArray,
                           h: NDArray, amplitude: NDArray, status: NDArray,
                           terms: NDArray, reward: NDArray, terminated: NDArray,
                           setup: NDArray, size: int) -> None:
    """:func:`slow_decision` with the copies spread over threads, ``size`` per task
    (:func:`chunk_size`)."""
    batch = z.shape[0]
    for task in numba.prange((batch + size - 1) // size):
        lo = task * size
        _slow_decisions(settings, action, change, k_nominal, c_unit, k, c, params, base,
                        wind, noise, steps, omega_s, omega_y, z, h, amplitude, status, terms,
                        reward, terminated, setup, lo, min(batch, lo + size))


@numba.njit(cache=True)
def action_fault(action: NDArray) -> int:
    """0 if every entry is finite and in ``[−1, 1]`` (1e-6 slack for float32 round-off),
    1 if one is not finite, 2 if one is out of range."""
    flat = action.ravel()
    for j in range(flat.shape[0]):
        v = flat[j]
        if not math.isfinite(v):
            return 1
        if abs(v) > 1.0 + 1e-6:
            return 2
    return 0


@numba.njit(cache=True)
def readings(amplitude: NDArray, omega_s: NDArray, omega_y: NDArray, terms: NDArray,
             status: NDArray, i: int, out: NDArray) -> None:
    """Copy ``i``'s ``(A, ω̄_s, ω_y, amplitude term, effort term, status)`` into ``out``."""
    out[0] = amplitude[i]
    out[1] = omega_s[i]
    out[2] = omega_y[i]
    out[3] = terms[i, 0]
    out[4] = terms[i, 1]
    out[5] = status[i]


@numba.njit(cache=True)
def put_histories(table: NDArray, histories: NDArray, rows: NDArray) -> None:
    """Write history ``j`` (row ``j`` of ``histories``, shape ``(len(rows), m)``) into column
    ``rows[j]`` of the (decision, copy) ``table``, from its first decision on."""
    for n in range(histories.shape[1]):
        for j in range(rows.shape[0]):
            table[n, rows[j]] = histories[j, n]


@numba.njit(cache=True)
def wind_due(steps: NDArray, filled: NDArray) -> bool:
    """Whether some copy needs more wind history before its next decision."""
    for i in range(steps.shape[0]):  # noqa: SIM110 (a loop numba compiles)
        if steps[i] + 1 >= filled[i]:
            return True
    return False
