"""The batched plant behind every environment: B copies of conductor, absorbers and wind.

A single environment is an engine of one copy and a vector environment an engine of ``N``
copies; both call the same methods, hence the same compiled kernels, so that copy ``i`` of a
vector environment and a single environment with the same seed step alike (to round-off).

Per decision ``k`` (interval ``[kT, (k+1)T)``) of copy ``i``:

1. the action moves the settings (:class:`~vivgym.envs.actuation.ActionMapping`), giving
   ``k_p``, ``c_p``;
2. the wind ``u_k`` sets ``ω̄_s = u_k ω_ref`` (and the lift ``∝ u_k²`` if configured); the
   structure's frequency ``ω_y`` follows the settings (mode tracked by branch), so the
   detuning ``ω̄_s − ω_y`` moves with both;
3. the backend integrates over ``T``: the slow flow (Rosenbrock, wake frame) or the ROM
   (Lawson, ``steps_per_period`` steps per shedding period);
4. the sensor amplitude ``|Y(ξ_s)| a`` is read at the end of the interval (slow flow: the
   envelope ``a = 2|Ã|``; ROM: the mean of ``sqrt(y² + (ẏ/ω̄_s)²)`` over the last shedding
   period).

These are the phases of :mod:`vivgym.envs.kernels` (actuate, configure, integrate, measure,
score), written once and shared by both backends, single and vector environments, the
evaluator and the oracle (:meth:`Engine.planning_batch`). All randomness of an episode (wind
history, sensor noise, initial phase) is drawn at reset from the copy's generator.

The engine's state is named (:mod:`vivgym.envs.layout`): :attr:`Engine.decision` (frozen
scalars, packed once for the kernels), :attr:`Engine.design`, :attr:`Engine.plant`,
:attr:`Engine.slow`, :attr:`Engine.outputs`, :attr:`Engine.tables`. Environments, rendering and
agents read it only through the engine's methods (:meth:`Engine.observation`,
:meth:`Engine.info`, :meth:`Engine.rewards`, :meth:`Engine.settings_of`, …).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import NDArray

from vivgym.envs import kernels
from vivgym.envs.actuation import ActionMapping
from vivgym.envs.config import EnvConfig
from vivgym.envs.layout import (
    FAILURES,
    NO_MODE,
    NOT_FINITE,
    OK,
    TERM_AMPLITUDE,
    TERM_EFFORT,
    WAKE_OBSERVATION_MAX,
    Z_B,
    Z_IM,
    Z_RE,
    DecisionParams,
    Design,
    Outputs,
    Plant,
    SlowState,
    Tables,
    amplitudes_polar,
    decision_params,
    wake_amplitudes,
    wake_from_polar,
    wake_polar,
)
from vivgym.physics.basis import modal_basis
from vivgym.physics.rom import (
    X_ABSORBERS,
    X_DY,
    X_Y,
    LawsonBatch,
    rom_parameters,
    state_size,
)
from vivgym.physics.slowflow import absorber_amplitudes, structural_branch
from vivgym.physics.states import complex_amplitudes, rom_state
from vivgym.wind import sample_wind, sample_winds

__all__ = ["BACKENDS", "Engine", "PlanningBatch", "RomEngine", "SlowFlowEngine", "make_engine"]

BACKENDS = ("rom", "slowflow")

_FAILURE_TEXT = np.array([FAILURES.get(code, "") for code in range(max(FAILURES) + 1)])
"""``info["failure"]`` by status code."""


class Engine:
    """``B`` copies of the plant (base class; see :class:`SlowFlowEngine`, :class:`RomEngine`).

    Parameters
    ----------
    config : EnvConfig
        The environment definition.
    batch : int
        Number of copies ``B``.
    parallel : bool
        Spread copies over threads (vector environments).

    Attributes
    ----------
    decision : DecisionParams
        The decision's scalars (packed once into the kernels' ``setup`` vector).
    design : Design
        Nominal ROM vector and absorbers (constant).
    plant, slow, outputs, tables : Plant, SlowState, Outputs, Tables
        Per-copy state, slow-flow state (the ROM's warm-up), results of the last decision and
        episode tables (:mod:`vivgym.envs.layout`). Read them through the methods below; the
        arrays are the kernels' and change in place.
    """

    backend = ""

    def __init__(self, config: EnvConfig, batch: int = 1, *, parallel: bool = False) -> None:
        if batch < 1:
            raise ValueError(f"batch: must be >= 1, got {batch}")
        self.config = cfg = config
        system = cfg.system
        self.basis = modal_basis(system)
        self.omega_nominal = float(self.basis.omega)
        rom0 = rom_parameters(system, self.basis, self.omega_nominal)
        base = rom0.vector
        self.structural_damping = rom0.damping - rom0.stall_gain / rom0.omega_s
        self.stall_gain = rom0.stall_gain
        self.lift_gain = rom0.lift_gain
        self.branch = int(structural_branch(base, self.omega_nominal))
        self.omega_ref = float(system.shedding_frequency(self.omega_nominal, cfg.detuning))
        self.epsilon = system.scaling.epsilon if system.scaling.starred else 1.0
        self.sensor_gain = abs(float(self.basis.shape.derivative(cfg.sensor.position)))
        self.free_wake = rom0.C_L0 / math.sqrt(rom0.wake_ratio)  # q of the uncoupled wake
        self.mapping = mapping = ActionMapping.for_system(system, cfg.actuation)
        self.n_absorbers = mapping.n_absorbers
        self.batch = batch
        self.parallel = parallel
        self.nominal_settings = mapping.nominal_settings()
        self.design = Design(base, mapping.k_nominal, mapping.c_unit)
        self.plant = self._nominal_plant(batch)
        self.slow = SlowState.at_rest(batch, self.free_wake)
        self.outputs = Outputs.empty(batch)
        self.tables = Tables.steady(cfg.episode_steps + 1, batch)
        self._all = np.arange(batch)
        self._full = cfg.observation == "full"
        self._obs_size = 2 + mapping.action_size + (4 if self._full else 0)
        self._flatten()
        decision = decision_params(cfg, structural=self.structural_damping,
                                   stall_gain=self.stall_gain, lift_gain=self.lift_gain,
                                   omega_ref=self.omega_ref, branch=self.branch,
                                   sensor_gain=self.sensor_gain)
        self._use(decision)
        if cfg.amplitude_scale != "auto":
            self.amplitude_scale = float(cfg.amplitude_scale)
        else:
            self.amplitude_scale = self._auto_scale()
        self._use(decision.with_scale(self.amplitude_scale))

    # --- configuration ---------------------------------------------------------------------

    def _use(self, decision: DecisionParams) -> None:
        self.decision = decision
        self._setup = decision.vector()

    def _flatten(self) -> None:
        """The named state as plain tuples of the same arrays, for the kernels (numba types
        plain tuples in C, named ones in Python: :mod:`vivgym.envs.kernels`)."""
        self._kp, self._kd, self._kt = tuple(self.plant), tuple(self.design), tuple(self.tables)
        self._ks, self._ko = tuple(self.slow), tuple(self.outputs)

    def _nominal_plant(self, batch: int) -> Plant:
        m = self.mapping
        return Plant.nominal(batch, self.nominal_settings, m.k_nominal, m.c_nominal,
                             self.design.base, self.omega_nominal, self.omega_ref)

    def _auto_scale(self) -> float:
        """Steady sensor amplitude of the nominal system at the reference wind (slow flow)."""
        rows = np.zeros(1, dtype=np.int64)
        plant = self._nominal_plant(1)
        kernels.configure(tuple(plant), self._kd, tuple(Tables.steady(1, 1)), rows,
                          self._setup)
        slow = SlowState.at_rest(1, self.free_wake)
        self._settle(plant, slow, rows, max(self.config.warmup_time, 20000.0))
        scale = kernels.sensor_amplitude(self.sensor_gain, slow.z[0, Z_RE], slow.z[0, Z_IM])
        if plant.status[0] != OK or not scale > 1e-12:
            raise ValueError("amplitude_scale: 'auto' finds no vibration of the nominal system "
                             "at the reference wind; give a number")
        return scale

    def _settle(self, plant: Plant, slow: SlowState, rows: NDArray, duration: float) -> None:
        """Slow-flow states of copies ``rows`` after ``duration`` from rest with the free wake
        (and their structural frequencies and status), in place."""
        slow.z[rows] = 0.0
        slow.z[rows, Z_B] = 0.5 * self.free_wake
        slow.h[rows] = 1.0
        kp, ks = tuple(plant), tuple(slow)
        if duration > 0.0:
            if self.parallel:
                kernels.slow_settle_parallel(kp, ks, rows, duration, self._setup,
                                             kernels.chunk_size(len(rows)))
            else:
                kernels.slow_settle(kp, ks, rows, duration, self._setup)
        else:
            plant.status[rows] = OK
            kernels.track_frequencies(kp, rows, self._setup)

    def _extend_wind(self, i: int, rng: np.random.Generator) -> None:
        """Continue copy ``i``'s wind (and noise) by another episode length."""
        cfg = self.config
        n = cfg.episode_steps
        t = self.tables
        start = t.filled[i]
        if start + n > t.wind.shape[0]:
            grow = ((0, n), (0, 0))
            t = self.tables = t._replace(wind=np.pad(t.wind, grow, constant_values=1.0),
                                         noise=np.pad(t.noise, grow))
            self._flatten()
        times = cfg.decision_interval * np.arange(start - 1, start + n)
        last = math.log(t.wind[start - 1, i] / cfg.wind.speed)
        t.wind[start:start + n, i] = sample_wind(cfg.wind, times, rng, initial=last)[1:]
        t.noise[start:start + n, i] = rng.standard_normal(n)
        t.filled[i] = start + n

    # --- episodes ----------------------------------------------------------------------------

    def reset(self, rows: NDArray, rngs: list[np.random.Generator]) -> None:
        """Start new episodes on ``rows`` (indices), drawing from ``rngs[i]`` for row ``i``."""
        cfg = self.config
        horizon = cfg.episode_steps + 1
        times = cfg.decision_interval * np.arange(horizon)
        generators = [rngs[i] for i in rows]
        rows = np.asarray(rows, dtype=np.int64)
        t, p = self.tables, self.plant
        kernels.put_histories(t.wind, sample_winds(cfg.wind, times, generators), rows)
        noise = np.empty((len(rows), horizon))
        for j, rng in enumerate(generators):  # each generator: wind, then noise, then phase
            noise[j] = rng.standard_normal(horizon)
            t.phase[rows[j]] = 2.0 * math.pi * rng.random()  # = rng.uniform(0, 2π)
        kernels.put_histories(t.noise, noise, rows)
        t.filled[rows] = horizon
        p.steps[rows] = 0
        p.settings[rows] = self.nominal_settings
        p.change[rows] = 0.0
        kernels.configure(self._kp, self._kd, self._kt, rows, self._setup)
        p.omega_y[rows] = self.omega_nominal
        self._warm_start(rows)

    def step(self, actions: NDArray, rngs: list[np.random.Generator],
             active: NDArray | None = None) -> None:
        """Apply validated actions ``(B, m)`` to every copy and advance one decision.

        Results are read by :meth:`observation`, :meth:`rewards`, :meth:`info`,
        :meth:`report` (a failed copy keeps its last finite state). ``active`` (bool, ``(B,)``)
        marks the copies whose episode goes on; the others are about to be reset and draw
        nothing from their generator.
        """
        if kernels.wind_due(self.plant.steps, self.tables.filled):
            extend = self.plant.steps + 1 >= self.tables.filled
            if active is not None:
                extend &= active
            for i in np.flatnonzero(extend):
                self._extend_wind(int(i), rngs[i])
        self._decide(actions)

    # --- readings ------------------------------------------------------------------------------

    def observation(self) -> NDArray[np.float32]:
        """Observations of every copy, shape ``(B, obs_dim)`` (layout:
        :mod:`vivgym.envs.spaces`)."""
        obs = np.empty((self.batch, self._obs_size), dtype=np.float32)
        kernels.observe_sensors(self._kp, self._ko, self._kt, obs, self._setup)
        if self._full:
            self._observe_slow(obs, slice(None))
        return obs

    def _observe_slow(self, obs: NDArray, rows: slice | NDArray) -> None:
        """The ``full`` observation's slow-state columns of copies ``rows`` into ``obs``."""
        p = self.plant
        m = self.mapping.action_size
        _, q, gamma = self.slow_state()
        q, gamma = q[rows], gamma[rows]
        detuning = (p.omega_s[rows] - p.omega_y[rows]) / (
            2.0 * self.omega_ref * self.config.sensor.frequency_range)
        obs[:, 2 + m] = np.clip(q / self.free_wake, 0.0, WAKE_OBSERVATION_MAX)
        obs[:, 3 + m] = np.cos(gamma)
        obs[:, 4 + m] = np.sin(gamma)
        obs[:, 5 + m] = np.clip(np.nan_to_num(detuning), -1.0, 1.0)

    def rewards(self) -> tuple[dict[str, NDArray], NDArray, NDArray]:
        """Copies of every copy's reward terms (``amplitude``, ``effort``), rewards and
        terminations after a step (:mod:`vivgym.envs.spaces`)."""
        o = self.outputs
        terms = {"amplitude": o.terms[:, TERM_AMPLITUDE].copy(),
                 "effort": o.terms[:, TERM_EFFORT].copy()}
        return terms, o.reward.copy(), o.terminated.copy()

    def report(self, i: int, terms: bool = True
               ) -> tuple[NDArray[np.float32], float, bool, int, dict[str, Any]]:
        """What a single environment returns of copy ``i``: ``(observation, reward,
        terminated, decisions, info)`` (:meth:`observation`, :meth:`rewards`,
        :meth:`decisions`, :meth:`info`), read in one kernel call."""
        obs = np.empty((1, self._obs_size), dtype=np.float32)
        values = np.empty(9)
        kernels.report(self._kp, self._ko, self._kt, self._setup, i, obs, values)
        if self._full:
            self._observe_slow(obs, np.array([i]))
        amplitude, omega_s, omega_y, term_a, term_e, status, reward, over, steps = \
            values.tolist()
        info = self._info(amplitude, omega_s, omega_y, self.plant.k[i].copy(),
                          self.plant.c[i].copy(), FAILURES.get(int(status), ""),
                          (term_a, term_e) if terms else None)
        return obs[0], reward, over > 0.0, int(steps), info

    def info(self, rows: int | NDArray | None = None, terms: bool = False) -> dict[str, Any]:
        """The ``info`` of copy ``rows`` (an int: Python scalars, as a single environment
        returns it) or of copies ``rows`` (indices, or ``None`` for all: arrays, as a vector
        environment returns it); the same keys and formulas either way.

        Keys: ``amplitude`` (sensor amplitude ``A``), ``wind_speed`` ``u``,
        ``shedding_frequency`` ``ω̄_s``, ``structure_frequency`` ``ω_y``, ``detuning``
        ``(ω̄_s − ω_y)/ε²``, ``stiffness`` ``k_p`` and ``damping`` ``c_p`` (shape ``(n,)`` per
        copy), ``failure`` (``""`` or why the integration failed) and, if ``terms``,
        ``reward_terms`` (``amplitude``, ``effort``).
        """
        p, o = self.plant, self.outputs
        if isinstance(rows, (int, np.integer)):
            values = np.empty(9)
            kernels.readings(self._kp, self._ko, int(rows), values)
            amplitude, omega_s, omega_y, term_a, term_e, status = values.tolist()[:6]
            return self._info(amplitude, omega_s, omega_y, p.k[rows].copy(), p.c[rows].copy(),
                              FAILURES.get(int(status), ""),
                              (term_a, term_e) if terms else None)
        at = slice(None) if rows is None else np.asarray(rows, dtype=np.int64)
        amplitude, omega_s, omega_y = o.amplitude[at], p.omega_s[at], p.omega_y[at]
        k, c = p.k[at], p.c[at]
        if rows is None:
            amplitude, omega_s, omega_y = amplitude.copy(), omega_s.copy(), omega_y.copy()
            k, c = k.copy(), c.copy()
        status = p.status[at]
        failure = np.zeros(len(status), dtype=_FAILURE_TEXT.dtype)  # "" (no failure)
        failed = np.flatnonzero(status)
        failure[failed] = _FAILURE_TEXT[status[failed]]
        return self._info(amplitude, omega_s, omega_y, k, c, failure,
                          (o.terms[at, TERM_AMPLITUDE], o.terms[at, TERM_EFFORT]) if terms
                          else None)

    def _info(self, amplitude: Any, omega_s: Any, omega_y: Any, k: NDArray, c: NDArray,
              failure: Any, terms: tuple[Any, Any] | None) -> dict[str, Any]:
        """The ``info`` dict of readings (scalars of one copy, or arrays of several)."""
        info: dict[str, Any] = {
            "amplitude": amplitude,
            "wind_speed": omega_s / self.omega_ref,
            "shedding_frequency": omega_s,
            "structure_frequency": omega_y,
            "detuning": (omega_s - omega_y) / self.epsilon ** 2,
            "stiffness": k,
            "damping": c,
            "failure": failure,
        }
        if terms is not None:
            info["reward_terms"] = {"amplitude": terms[0], "effort": terms[1]}
        return info

    def settings_of(self, rows: int | NDArray) -> NDArray:
        """A copy of the current settings of copy (or copies) ``rows``."""
        return self.plant.settings[rows].copy()

    def effort_of(self, rows: int | NDArray) -> float | NDArray:
        """``Σ_j Δs_j²``: the squared change of the settings of copy (or copies) ``rows`` in
        the last decision."""
        value = np.sum(self.plant.change[rows] ** 2, axis=-1)
        return float(value) if np.ndim(value) == 0 else value

    def decisions(self) -> NDArray[np.int64]:
        """Decisions taken by each copy in its episode (a copy)."""
        return self.plant.steps.copy()

    def measured_frequency(self) -> NDArray:
        """Noisy reading of the shedding frequency of each copy's next interval."""
        out = np.empty(self.batch)
        kernels.measured_frequencies(self._kt, self._kp, self._setup, out)
        return self.omega_ref * out

    def detuning(self) -> NDArray:
        """``σ = (ω̄_s − ω_y)/ε²`` of the last interval (paper units)."""
        return (self.plant.omega_s - self.plant.omega_y) / self.epsilon ** 2

    def slow_state(self) -> tuple[NDArray, NDArray, NDArray]:
        """``(a, q, Γ)`` of each copy: modal cable amplitude, wake amplitude, phase of the
        wake ahead of the cable."""
        raise NotImplementedError

    def planning_batch(self, count: int, rows: int | NDArray | None = None) -> PlanningBatch:
        """``count`` candidates of each copy in ``rows`` (an index, indices, or ``None`` for
        every copy), started from the copy's current slow state (:meth:`slow_state`, either
        backend) and settings in a steady wind at its measured shedding frequency
        (model-based planning, :class:`PlanningBatch`). Candidate ``c`` of the ``r``-th copy
        is row ``r·count + c``."""
        rows = self._all if rows is None else np.atleast_1d(np.asarray(rows, dtype=np.int64))
        u = self.measured_frequency()[rows] / self.omega_ref
        a, q, gamma = self.slow_state()
        z = np.array([wake_from_polar(a[i], q[i], gamma[i]) for i in rows]).reshape(-1, 3)
        w = self.plant.omega_y[rows]
        w = np.where(np.isfinite(w), w, self.omega_nominal)
        return PlanningBatch(self, count, u, z, w, self.plant.settings[rows])

    # backend hooks
    def _warm_start(self, rows: NDArray) -> None:
        raise NotImplementedError

    def _decide(self, actions: NDArray) -> None:
        raise NotImplementedError

    def cable_snapshot(self, i: int) -> tuple[float, NDArray]:
        """``(y, v)``: modal cable displacement and absorber displacements of copy ``i`` now
        (for rendering)."""
        raise NotImplementedError

    def _phi(self, i: int) -> NDArray:
        """Copy ``i``'s suspended-mass amplitudes in its current structural mode."""
        return absorber_amplitudes(self.plant.params[i], self.plant.omega_y[i])


class PlanningBatch:
    """Candidates of copies' plants on the slow flow, driven through the engine's phases
    (:mod:`vivgym.envs.kernels`), each copy's in its own steady wind (made by
    :meth:`Engine.planning_batch`).

    Parameters
    ----------
    engine : Engine
        The plant (its design and decision parameters).
    count : int
        Number of candidates ``n`` of each copy.
    u : ndarray, shape (R,)
        Wind speed of each copy (``ω̄_s = u ω_ref``).
    z : ndarray, shape (R, 3)
        Starting slow state ``(Re u, Im u, b)`` of each copy.
    omega_y : ndarray, shape (R,)
        Starting structural frequency of each copy.
    settings : ndarray, shape (R, m)
        Starting settings of each copy.
    """

    def __init__(self, engine: Engine, count: int, u: NDArray, z: NDArray, omega_y: NDArray,
                 settings: NDArray) -> None:
        m = engine.mapping
        self._design = engine.design
        self._setup = engine._setup
        self._relative_gain = engine.sensor_gain / engine.amplitude_scale
        self.interval = engine.config.decision_interval
        self.count = count
        total = len(u) * count
        self.rows = np.arange(total)
        self.plant = Plant.nominal(total, settings[0], m.k_nominal, m.c_nominal,
                                   engine.design.base, 0.0, engine.omega_ref)
        self.plant.settings[:] = np.repeat(settings, count, axis=0)
        self.plant.omega_y[:] = np.repeat(omega_y, count)
        self.tables = Tables.steady(1, total)
        self.tables.wind[:] = np.repeat(u, count)[None, :]
        self.slow = SlowState(np.repeat(z, count, axis=0), np.full(total, 1.0))
        self._kp, self._kd = tuple(self.plant), tuple(self._design)
        self._kt, self._ks = tuple(self.tables), tuple(self.slow)

    def move(self, targets: NDArray, rows: NDArray | None = None) -> None:
        """One decision towards ``targets`` ``(n, m)``: actuate, configure, integrate ``T``
        (the candidates ``rows`` only, default all; the others must be at their targets)."""
        rows = self.rows if rows is None else rows
        kernels.actuate(self._kp, targets, self._setup)
        kernels.configure(self._kp, self._kd, self._kt, rows, self._setup)
        kernels.slow_settle(self._kp, self._ks, rows, self.interval, self._setup)

    def hold(self, settings: NDArray) -> None:
        """Put the candidates at ``settings`` ``(n, m)`` (configure, no integration)."""
        self.plant.settings[:] = settings
        kernels.configure(self._kp, self._kd, self._kt, self.rows, self._setup)

    def settle(self, duration: float) -> None:
        """Integrate every candidate over ``duration`` at its current parameters."""
        kernels.slow_settle(self._kp, self._ks, self.rows, duration, self._setup)

    def envelope(self) -> NDArray:
        """``|Ã|`` of each candidate (half its modal cable amplitude)."""
        z = self.slow.z
        return np.hypot(z[:, Z_RE], z[:, Z_IM])

    def relative_amplitude(self) -> NDArray:
        """Sensor amplitude over ``a_ref`` of each candidate."""
        z = self.slow.z
        out = np.empty(len(z))
        kernels.sensor_amplitudes(self._relative_gain, z[:, Z_RE], z[:, Z_IM], out)
        return out

    def ok(self) -> NDArray[np.bool_]:
        """Candidates whose integration has not failed."""
        return self.plant.status == OK


class SlowFlowEngine(Engine):
    """The slow flow (paper Eq. 33) in the wake's frame: state ``(Re u, Im u, b)``."""

    backend = "slowflow"

    def _warm_start(self, rows: NDArray) -> None:
        self._settle(self.plant, self.slow, rows, self.config.warmup_time)
        kernels.slow_measure(self._ks, self._ko, rows, self._setup)

    def _decide(self, actions: NDArray) -> None:
        state = (self._kp, self._kd, self._kt, self._ks, self._ko, actions, self._setup)
        if self.parallel:
            kernels.slow_decision_parallel(*state, kernels.chunk_size(self.batch))
        else:
            kernels.slow_decision(*state)

    def slow_state(self) -> tuple[NDArray, NDArray, NDArray]:
        return wake_polar(self.slow.z)

    def cable_snapshot(self, i: int) -> tuple[float, NDArray]:
        t = self.plant.steps[i] * self.config.decision_interval
        A, _ = wake_amplitudes(self.slow.z[i:i + 1],
                               self.plant.omega_s[i] * t + self.tables.phase[i])
        y = 2.0 * float(A[0].real)
        return y, self._phi(i) * y


class RomEngine(Engine):
    """The Galerkin ROM (paper Eq. 38), Lawson-integrated; state ``(y, ẏ, q, q̇, v, v̇, …)``."""

    backend = "rom"

    def __init__(self, config: EnvConfig, batch: int = 1, *, parallel: bool = False) -> None:
        super().__init__(config, batch, parallel=parallel)
        self.x = np.zeros((batch, state_size(self.n_absorbers)))
        spp = config.integrator.steps_per_period
        precision = config.integrator.precision if batch > 1 else "float64"
        self.lawson = LawsonBatch(self.plant.params.copy(), spp, precision)
        self.steps_per_period = spp
        # One step count for every copy and wind (so that a copy steps identically alone or in
        # a batch): spp steps per period up to the frequency sensor's upper limit.
        top = self.omega_ref * (1.0 + config.sensor.frequency_range)
        self.n_steps = max(math.ceil(config.decision_interval * top * spp / (2 * math.pi)),
                           spp + 1)

    def _warm_start(self, rows: NDArray) -> None:
        p = self.plant
        self._settle(p, self.slow, rows, self.config.warmup_time)
        a, b = wake_amplitudes(self.slow.z[rows], self.tables.phase[rows])
        phi = np.stack([self._phi(int(i)) for i in rows]) if len(rows) else \
            np.zeros((0, self.n_absorbers))
        self.x[rows] = rom_state(a, b, phi, p.omega_y[rows], p.omega_s[rows])
        amplitude = np.empty(len(rows))
        kernels.sensor_amplitudes(self.sensor_gain, a.real, a.imag, amplitude)
        self.outputs.amplitude[rows] = amplitude

    def _decide(self, actions: NDArray) -> None:
        p, o = self.plant, self.outputs
        kernels.prepare(self._kp, self._kd, self._kt, actions, self._setup)
        spp = self.steps_per_period
        T = self.config.decision_interval
        self.lawson.set_params(p.params, h=T / self.n_steps)
        x, _ = self.lawson.advance(self.x, self.n_steps - spp)
        x, records = self.lawson.advance(x, spp, stride=1)
        # measure: the mean envelope sqrt(y² + (ẏ/ω̄_s)²) over the last shedding period
        envelope = np.sqrt(records[:, :, X_Y] ** 2
                           + (records[:, :, X_DY] / p.omega_s[:, None]) ** 2).mean(axis=1)
        kernels.track_frequencies(self._kp, self._all, self._setup)
        ok = np.all(np.isfinite(x), axis=1) & np.isfinite(envelope)
        p.status[:] = np.where(ok, OK, NOT_FINITE)
        p.status[~np.isfinite(p.omega_y)] = NO_MODE
        self.x = np.where(ok[:, None], x, self.x)
        o.amplitude[:] = np.where(ok, self.sensor_gain * envelope, o.amplitude)
        p.steps[:] += 1
        kernels.score(self._kp, self._ko, self._setup)

    def slow_state(self) -> tuple[NDArray, NDArray, NDArray]:
        return amplitudes_polar(*complex_amplitudes(self.x, self.plant.omega_y,
                                                    self.plant.omega_s))

    def cable_snapshot(self, i: int) -> tuple[float, NDArray]:
        return float(self.x[i, X_Y]), self.x[i, X_ABSORBERS::2].copy()


def make_engine(backend: str, config: EnvConfig, batch: int = 1, *,
                parallel: bool = False) -> Engine:
    """The engine of ``backend`` (``"rom"`` or ``"slowflow"``)."""
    if backend == "rom":
        return RomEngine(config, batch, parallel=parallel)
    if backend == "slowflow":
        return SlowFlowEngine(config, batch, parallel=parallel)
    raise ValueError(f"backend: must be one of {', '.join(BACKENDS)}, got {backend!r}")
