"""Compiled kernels of the environments, built from the physics kernels.

One ROM parameter vector per copy (layout :data:`vivgym.physics.rom.HEAD`, fields ``P_*`` and
``A_*``) is the single description of the plant: the ROM integrates it, and the slow flow takes
its coefficients from it (:func:`~vivgym.physics.slowflow.slow_vector_from_rom`) about the
structural mode followed by branch (:func:`~vivgym.physics.slowflow.branch_frequency`).

A decision is five phases, each written once here as an inline function over copies ``rows``
(see :mod:`vivgym.envs.actuation` and :mod:`vivgym.envs.spaces` for their statement):

1. :func:`_actuate` — the actuator moves the settings towards/along the action;
2. :func:`_configure` — settings → ``k_p``, ``c_p``; wind ``u_k`` → ``ω̄_s`` and the flow terms;
   both into the copy's ROM parameter vector;
3. integrate over ``T`` — the slow flow here (:func:`_integrate_slow`), the ROM in
   :class:`~vivgym.physics.integrators.LawsonBatch`;
4. :func:`_measure` — the sensor amplitude (:func:`sensor_amplitude`);
5. :func:`_score` — reward terms, reward and termination.

The fused slow-flow decision (:func:`slow_decision`) composes them over a task's copies; the
ROM path (:func:`prepare`, then :func:`score`) and the oracle's planning batch
(:class:`~vivgym.envs.engine.PlanningBatch`: :func:`actuate`, :func:`configure`,
:func:`slow_settle`) call the same functions. The batch functions loop over copies, serially
(single environments) or over threads (vector environments), so both step alike: to round-off,
as numba compiles the serial and the parallel loop separately and the last bit of a Newton
root (the structural frequency) can differ between them.

Kernels take the engine's named state (:mod:`vivgym.envs.layout`: ``Plant``, ``Design``,
``Tables``, ``SlowState``, ``Outputs``) as plain tuples of its arrays (``tuple(plant)``) and
read the fields by the index constants defined there (``plant[PLANT_STEPS]``): numba's
dispatcher types plain tuples in C but named tuples in Python (about 0.4 µs per array and
call, a third of a single environment's step), and a named tuple rebuilt inside a kernel costs
reference counting at every field read in a loop (20× on the vector observation). The
scalars of :class:`~vivgym.envs.layout.DecisionParams` travel packed in one ``setup`` vector
(indices ``S_*``, defined in :mod:`vivgym.envs.layout` only).
"""

from __future__ import annotations

import math

import numba
import numpy as np
from numpy.typing import NDArray

from vivgym.envs.layout import (
    DESIGN_BASE,
    DESIGN_C_UNIT,
    DESIGN_K_NOMINAL,
    NO_MODE,
    NOT_FINITE,
    OK,
    OUT_AMPLITUDE,
    OUT_REWARD,
    OUT_TERMINATED,
    OUT_TERMS,
    PLANT_C,
    PLANT_CHANGE,
    PLANT_K,
    PLANT_OMEGA_S,
    PLANT_OMEGA_Y,
    PLANT_PARAMS,
    PLANT_SETTINGS,
    PLANT_STATUS,
    PLANT_STEPS,
    S_AREF,
    S_ATOL,
    S_BRANCH,
    S_CMAX,
    S_CMIN,
    S_DELTA,
    S_ETD,
    S_FRANGE,
    S_INCREMENT,
    S_LIFT,
    S_LIFT_SCALES,
    S_LIMIT,
    S_NOISE,
    S_OMEGA_REF,
    S_RATE,
    S_RTOL,
    S_SENSOR_GAIN,
    S_SHARED,
    S_STALL,
    S_STEP_PHASE,
    S_STRUCTURAL,
    S_T,
    S_W_AMPLITUDE,
    S_W_EFFORT,
    SLOW_H,
    SLOW_Z,
    TABLE_NOISE,
    TABLE_WIND,
    TERM_AMPLITUDE,
    TERM_EFFORT,
    UNDERFLOW,
    Z_B,
    Z_IM,
    Z_RE,
    Design,
    Outputs,
    Plant,
    SlowState,
    Tables,
)
from vivgym.physics.rom import (
    A_C,
    A_K,
    ABSORBER_STRIDE,
    HEAD,
    P_DAMPING,
    P_LIFT,
    P_OMEGA_S,
    flow_damping,
)
from vivgym.physics.slowflow import (
    SLOW_HEAD,
    advance_etd_batch,
    advance_wake_frame,
    branch_frequency,
    settle_tail,
    slow_vector_from_rom,
)

__all__ = [
    "NOT_FINITE",
    "NO_MODE",
    "OK",
    "UNDERFLOW",
    "absorber_settings",
    "action_fault",
    "actuate",
    "chunk_size",
    "configure",
    "measured_frequencies",
    "move_settings",
    "observe_sensors",
    "prepare",
    "put_histories",
    "readings",
    "report",
    "score",
    "sensor_amplitude",
    "sensor_amplitudes",
    "slow_decision",
    "slow_decision_parallel",
    "slow_measure",
    "slow_settle",
    "slow_settle_parallel",
    "track_frequencies",
    "wind_due",
]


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
    params[i, P_DAMPING] = damping
    params[i, P_LIFT] = lift
    params[i, P_OMEGA_S] = omega_s
    for p in range(k.shape[1]):
        params[i, HEAD + ABSORBER_STRIDE * p + A_K] = k[i, p]
        params[i, HEAD + ABSORBER_STRIDE * p + A_C] = c[i, p]


@numba.njit(cache=True, inline="always")
def _measured(wind: float, noise: float, setup: NDArray) -> float:
    """``ω_meas/ω_ref``: the wind ``u`` of the next interval with relative sensor noise
    ``frequency_noise · N(0, 1)`` (``noise`` is the standard normal draw)."""
    return wind * (1.0 + setup[S_NOISE] * noise)


@numba.njit(cache=True, inline="always")
def sensor_amplitude(gain: float, re: float, im: float) -> float:
    """Sensor amplitude ``|Y'(ξ_s)| a = gain · 2|Ã|`` of the slow-flow cable amplitude
    ``Ã = re + i im`` (``a = 2|Ã|``, ``gain = |Y'(ξ_s)|``): the one formula of every slow-flow
    reading (decisions, warm-ups, ``amplitude_scale: auto``, the oracle's candidates)."""
    return gain * 2.0 * math.hypot(re, im)


@numba.njit(cache=True)
def sensor_amplitudes(gain: float, re: NDArray, im: NDArray, out: NDArray) -> None:
    """:func:`sensor_amplitude` of each entry of ``re``, ``im`` into ``out``."""
    for j in range(out.shape[0]):
        out[j] = sensor_amplitude(gain, re[j], im[j])


@numba.njit(cache=True)
def measured_frequencies(tables: Tables, plant: Plant, setup: NDArray, out: NDArray) -> None:
    """``ω_meas/ω_ref`` of every copy (what the frequency sensor reads) into ``out``."""
    for i in range(out.shape[0]):
        n = plant[PLANT_STEPS][i]
        out[i] = _measured(tables[TABLE_WIND][n, i], tables[TABLE_NOISE][n, i], setup)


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
def _score_arrays(amplitude: NDArray, change: NDArray, status: NDArray, terms: NDArray,
                  reward: NDArray, terminated: NDArray, setup: NDArray, i: int) -> None:
    """Reward terms, reward and termination of copy ``i`` (arrays)."""
    effort = 0.0
    for j in range(change.shape[1]):
        effort += change[i, j] * change[i, j]
    term_a, term_e, over = _reward_terms(amplitude[i], effort / change.shape[1],
                                         status[i] == OK, setup)
    terms[i, TERM_AMPLITUDE] = term_a
    terms[i, TERM_EFFORT] = term_e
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
        elif not (math.isfinite(y[Z_RE]) and math.isfinite(y[Z_IM])
                  and math.isfinite(y[Z_B])):
            status[i] = NOT_FINITE
        else:
            z[i, Z_RE], z[i, Z_IM], z[i, Z_B] = y[Z_RE], y[Z_IM], y[Z_B]
            h[i] = h_next


# --- the phases of a decision, over copies ``rows`` --------------------------------------------
#
# Each phase takes the named state (plain tuples) once and loops over its copies: passing
# tuples to an inlined function per copy would reference-count every array of every tuple
# for every copy. Copies are independent, so phase-major order (every copy's phase 1, then
# every copy's phase 2, …) does each copy's arithmetic exactly as copy-major order would.


@numba.njit(cache=True, inline="always")
def _actuate(plant: Plant, action: NDArray, setup: NDArray, rows: NDArray) -> None:
    """Phase 1: the actuator moves the settings of copies ``rows`` by their actions (and
    records the change)."""
    settings, change = plant[PLANT_SETTINGS], plant[PLANT_CHANGE]
    for i in rows:
        _move(settings, action, change, setup, i)


@numba.njit(cache=True, inline="always")
def _configure(plant: Plant, design: Design, tables: Tables, setup: NDArray,
               rows: NDArray) -> None:
    """Phase 2: the absorbers (``k_p``, ``c_p``) of copies ``rows`` from their settings and
    their flow from the wind of their current decision (``ω̄_s = u ω_ref``), into their ROM
    parameters."""
    settings, k, c = plant[PLANT_SETTINGS], plant[PLANT_K], plant[PLANT_C]
    params, omega_s, steps = plant[PLANT_PARAMS], plant[PLANT_OMEGA_S], plant[PLANT_STEPS]
    base, k_nominal, c_unit = design[DESIGN_BASE], design[DESIGN_K_NOMINAL], design[DESIGN_C_UNIT]
    wind = tables[TABLE_WIND]
    for i in rows:
        _absorbers(settings, k_nominal, c_unit, k, c, setup, i)
        u = wind[steps[i], i]
        omega_s[i] = u * setup[S_OMEGA_REF]
        _flow(params, base, k, c, omega_s[i], u, setup, i)


@numba.njit(cache=True, inline="always")
def _coefficients(plant: Plant, setup: NDArray, rows: NDArray, out: NDArray) -> None:
    """Structural frequency and slow-flow coefficients (``out[m]`` for ``rows[m]``) of copies
    ``rows``, before they integrate the slow flow; status ``OK`` or ``NO_MODE``."""
    params, omega_y, status = plant[PLANT_PARAMS], plant[PLANT_OMEGA_Y], plant[PLANT_STATUS]
    for m in range(rows.shape[0]):
        _slow_coefficients(params, omega_y, status, setup, out[m], rows[m])


@numba.njit(cache=True, inline="always")
def _measure(slow: SlowState, outputs: Outputs, setup: NDArray, rows: NDArray) -> None:
    """Phase 4 (slow flow): the sensor amplitude of copies ``rows`` from their slow state."""
    z, amplitude = slow[SLOW_Z], outputs[OUT_AMPLITUDE]
    for i in rows:
        amplitude[i] = sensor_amplitude(setup[S_SENSOR_GAIN], z[i, Z_RE], z[i, Z_IM])


@numba.njit(cache=True, inline="always")
def _score(plant: Plant, outputs: Outputs, setup: NDArray, rows: NDArray) -> None:
    """Phase 5: reward terms, reward and termination of copies ``rows``."""
    amplitude, terms = outputs[OUT_AMPLITUDE], outputs[OUT_TERMS]
    reward, terminated = outputs[OUT_REWARD], outputs[OUT_TERMINATED]
    change, status = plant[PLANT_CHANGE], plant[PLANT_STATUS]
    for i in rows:
        _score_arrays(amplitude, change, status, terms, reward, terminated, setup, i)


@numba.njit(cache=True, inline="always")
def _settle_rows(plant: Plant, slow: SlowState, rows: NDArray, duration: float,
                 setup: NDArray) -> None:
    """Structural frequency, slow-flow coefficients and integration over ``duration`` of
    copies ``rows`` (warm-ups, planning), gathered into local arrays and written back."""
    count = rows.shape[0]
    slow_k = np.empty((count, SLOW_HEAD))
    _coefficients(plant, setup, rows, slow_k)
    z, h, status = slow[SLOW_Z], slow[SLOW_H], plant[PLANT_STATUS]
    y = np.empty((count, 3))
    hh = np.empty(count)
    st = np.empty(count, dtype=np.int64)
    for m in range(count):
        i = rows[m]
        st[m] = status[i]
        y[m] = z[i]
        hh[m] = h[i]
    _integrate_slow(y, hh, slow_k, st, duration, setup)
    for m in range(count):
        i = rows[m]
        z[i] = y[m]
        h[i] = hh[m]
        status[i] = st[m]


@numba.njit(cache=True, inline="always")
def _slow_decisions(plant: Plant, design: Design, tables: Tables, slow: SlowState,
                    outputs: Outputs, action: NDArray, setup: NDArray, lo: int,
                    hi: int) -> None:
    """A decision of copies ``lo … hi−1``, the five phases fused: actuate, configure (and the
    slow-flow coefficients), integrate over ``T`` side by side, measure, score."""
    rows = np.arange(lo, hi)
    slow_k = np.empty((hi - lo, SLOW_HEAD))
    _actuate(plant, action, setup, rows)
    _configure(plant, design, tables, setup, rows)
    _coefficients(plant, setup, rows, slow_k)
    _integrate_slow(slow[SLOW_Z][lo:hi], slow[SLOW_H][lo:hi], slow_k, plant[PLANT_STATUS][lo:hi],
                    setup[S_T], setup)
    _measure(slow, outputs, setup, rows)
    steps = plant[PLANT_STEPS]
    for i in rows:
        steps[i] += 1
    _score(plant, outputs, setup, rows)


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
def absorber_settings(settings: NDArray, k_nominal: NDArray, c_unit: NDArray, k: NDArray,
                      c: NDArray, setup: NDArray) -> None:
    """``k``, ``c`` (shape ``(B, n)``) of settings (shape ``(B, m)``)."""
    for i in range(settings.shape[0]):
        _absorbers(settings, k_nominal, c_unit, k, c, setup, i)


@numba.njit(cache=True)
def move_settings(settings: NDArray, action: NDArray, change: NDArray, setup: NDArray) -> None:
    """The actuator's rate-limited move of every row of ``settings``, in place."""
    for i in range(settings.shape[0]):
        _move(settings, action, change, setup, i)


@numba.njit(cache=True)
def actuate(plant: Plant, action: NDArray, setup: NDArray) -> None:
    """Phase 1 of every copy: the actuator's move of the settings by ``action`` ``(B, m)``."""
    _actuate(plant, action, setup, np.arange(plant[PLANT_SETTINGS].shape[0]))


@numba.njit(cache=True)
def configure(plant: Plant, design: Design, tables: Tables, rows: NDArray,
              setup: NDArray) -> None:
    """Phase 2 of copies ``rows``: absorbers and flow from their settings and current wind."""
    _configure(plant, design, tables, setup, rows)


@numba.njit(cache=True)
def prepare(plant: Plant, design: Design, tables: Tables, action: NDArray,
            setup: NDArray) -> None:
    """Phases 1 and 2 of every copy (the ROM's decision before its integration)."""
    rows = np.arange(plant[PLANT_SETTINGS].shape[0])
    _actuate(plant, action, setup, rows)
    _configure(plant, design, tables, setup, rows)


@numba.njit(cache=True)
def slow_measure(slow: SlowState, outputs: Outputs, rows: NDArray, setup: NDArray) -> None:
    """Phase 4 of copies ``rows`` on their slow state (after a warm-up)."""
    _measure(slow, outputs, setup, rows)


@numba.njit(cache=True, inline="always")
def _observe(plant: Plant, outputs: Outputs, tables: Tables, obs: NDArray, setup: NDArray,
             lo: int, hi: int) -> None:
    """Sensor observations of copies ``lo … hi−1`` into ``obs[i − lo]`` (its first ``2 + m``
    columns): the readings, then the settings."""
    amplitude, settings, steps = outputs[OUT_AMPLITUDE], plant[PLANT_SETTINGS], plant[PLANT_STEPS]
    wind, noise = tables[TABLE_WIND], tables[TABLE_NOISE]
    for i in range(lo, hi):
        n = steps[i]
        relative, frequency = _sensor_readings(amplitude[i], wind[n, i], noise[n, i], setup)
        obs[i - lo, 0] = relative
        obs[i - lo, 1] = frequency
        for j in range(settings.shape[1]):
            obs[i - lo, 2 + j] = settings[i, j]


@numba.njit(cache=True, inline="always")
def _readings(plant: Plant, outputs: Outputs, i: int, out: NDArray) -> None:
    """Copy ``i``'s ``(A, ω̄_s, ω_y, amplitude term, effort term, status, reward, terminated,
    decisions)`` into ``out``."""
    out[0] = outputs[OUT_AMPLITUDE][i]
    out[1] = plant[PLANT_OMEGA_S][i]
    out[2] = plant[PLANT_OMEGA_Y][i]
    out[3] = outputs[OUT_TERMS][i, TERM_AMPLITUDE]
    out[4] = outputs[OUT_TERMS][i, TERM_EFFORT]
    out[5] = plant[PLANT_STATUS][i]
    out[6] = outputs[OUT_REWARD][i]
    out[7] = 1.0 if outputs[OUT_TERMINATED][i] else 0.0
    out[8] = plant[PLANT_STEPS][i]


@numba.njit(cache=True)
def observe_sensors(plant: Plant, outputs: Outputs, tables: Tables, obs: NDArray,
                    setup: NDArray) -> None:
    """Sensor observations of every copy into ``obs`` (its first ``2 + m`` columns)."""
    _observe(plant, outputs, tables, obs, setup, 0, outputs[OUT_AMPLITUDE].shape[0])


@numba.njit(cache=True)
def readings(plant: Plant, outputs: Outputs, i: int, out: NDArray) -> None:
    """Copy ``i``'s readings (:func:`_readings`) into ``out`` (9 entries)."""
    _readings(plant, outputs, i, out)


@numba.njit(cache=True)
def report(plant: Plant, outputs: Outputs, tables: Tables, setup: NDArray, i: int,
           obs: NDArray, out: NDArray) -> None:
    """Copy ``i``'s sensor observation (into ``obs[0]``) and readings (into ``out``): what a
    single environment returns after a step, in one call."""
    _observe(plant, outputs, tables, obs, setup, i, i + 1)
    _readings(plant, outputs, i, out)


@numba.njit(cache=True)
def score(plant: Plant, outputs: Outputs, setup: NDArray) -> None:
    """Phase 5 of every copy: reward terms, rewards and terminations."""
    _score(plant, outputs, setup, np.arange(outputs[OUT_AMPLITUDE].shape[0]))


@numba.njit(cache=True)
def slow_settle(plant: Plant, slow: SlowState, rows: NDArray, duration: float,
                setup: NDArray) -> None:
    """Advance the slow state of copies ``rows`` by ``duration`` at their current parameters
    (warm-up, planning)."""
    _settle_rows(plant, slow, rows, duration, setup)


@numba.njit(cache=True, parallel=True)
def slow_settle_parallel(plant: Plant, slow: SlowState, rows: NDArray, duration: float,
                         setup: NDArray, size: int) -> None:
    """:func:`slow_settle` with the copies spread over threads, ``size`` per task
    (:func:`chunk_size`)."""
    count = rows.shape[0]
    for task in numba.prange((count + size - 1) // size):
        lo = task * size
        _settle_rows(plant, slow, rows[lo:min(count, lo + size)], duration, setup)


@numba.njit(cache=True)
def track_frequencies(plant: Plant, rows: NDArray, setup: NDArray) -> None:
    """Update the structural frequency of copies ``rows`` on the followed branch in place
    (``nan`` if lost)."""
    branch = int(setup[S_BRANCH])
    params, omega_y = plant[PLANT_PARAMS], plant[PLANT_OMEGA_Y]
    for i in rows:
        omega_y[i] = branch_frequency(params[i], branch, omega_y[i])


@numba.njit(cache=True)
def slow_decision(plant: Plant, design: Design, tables: Tables, slow: SlowState,
                  outputs: Outputs, action: NDArray, setup: NDArray) -> None:
    """One whole decision of every copy on the slow flow (serial)."""
    _slow_decisions(plant, design, tables, slow, outputs, action, setup, 0,
                    slow[SLOW_Z].shape[0])


@numba.njit(cache=True, parallel=True)
def slow_decision_parallel(plant: Plant, design: Design, tables: Tables, slow: SlowState,
                           outputs: Outputs, action: NDArray, setup: NDArray,
                           size: int) -> None:
    """:func:`slow_decision` with the copies spread over threads, ``size`` per task
    (:func:`chunk_size`)."""
    batch = slow[SLOW_Z].shape[0]
    for task in numba.prange((batch + size - 1) // size):
        lo = task * size
        _slow_decisions(plant, design, tables, slow, outputs, action, setup, lo,
                        min(batch, lo + size))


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
