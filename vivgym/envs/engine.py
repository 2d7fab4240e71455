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

All randomness of an episode (wind history, sensor noise, initial phase) is drawn at reset
from the copy's generator.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from vivgym.envs import kernels
from vivgym.envs.actuation import ActionMapping
from vivgym.envs.config import EnvConfig
from vivgym.physics.basis import modal_basis
from vivgym.physics.rom import LawsonBatch, rom_parameters, state_size
from vivgym.physics.slowflow import absorber_amplitudes, structural_branch
from vivgym.physics.states import complex_amplitudes, rom_state
from vivgym.wind import sample_wind, sample_winds

__all__ = ["BACKENDS", "Engine", "RomEngine", "SlowFlowEngine", "make_engine"]

BACKENDS = ("rom", "slowflow")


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
        self.base = rom0.vector
        self.structural_damping = rom0.damping - rom0.stall_gain / rom0.omega_s
        self.stall_gain = rom0.stall_gain
        self.lift_gain = rom0.lift_gain
        self.branch = int(structural_branch(self.base, self.omega_nominal))
        self.omega_ref = float(system.shedding_frequency(self.omega_nominal, cfg.detuning))
        self.epsilon = system.scaling.epsilon if system.scaling.starred else 1.0
        self.sensor_gain = abs(float(self.basis.shape.derivative(cfg.sensor.position)))
        self.free_wake = rom0.C_L0 / math.sqrt(rom0.wake_ratio)  # q of the uncoupled wake
        self.mapping = ActionMapping.for_system(system, cfg.actuation)
        self.n_absorbers = self.mapping.n_absorbers
        self.batch = batch
        self.parallel = parallel
        self.nominal_settings = self.mapping.nominal_settings()
        m = self.mapping.action_size
        self.settings = np.tile(self.nominal_settings, (batch, 1))
        self.k = np.tile(self.mapping.k_nominal, (batch, 1))
        self.c = np.tile(self.mapping.c_nominal, (batch, 1))
        self.params = np.tile(self.base, (batch, 1))
        self.omega_y = np.full(batch, self.omega_nominal)
        self.omega_s = np.full(batch, self.omega_ref)
        self.steps = np.zeros(batch, dtype=np.int64)
        horizon = cfg.episode_steps + 1
        # (decision, copy): the copies' readings of one decision lie together in memory
        self.wind = np.ones((horizon, batch))
        self.noise = np.zeros((horizon, batch))
        self.filled = np.full(batch, horizon)
        self.phase = np.zeros(batch)
        self.amplitude = np.zeros(batch)
        self.status = np.zeros(batch, dtype=np.int64)
        self._h = np.full(batch, 1.0)
        self.change = np.zeros((batch, m))
        self.terms = np.zeros((batch, 2))
        self.reward = np.zeros(batch)
        self.terminated = np.zeros(batch, dtype=np.bool_)
        setup = self.mapping.setup
        setup[kernels.S_STRUCTURAL] = self.structural_damping
        setup[kernels.S_STALL] = self.stall_gain
        setup[kernels.S_LIFT] = self.lift_gain
        setup[kernels.S_LIFT_SCALES] = 1.0 if cfg.lift_scales_with_speed else 0.0
        setup[kernels.S_OMEGA_REF] = self.omega_ref
        setup[kernels.S_T] = cfg.decision_interval
        setup[kernels.S_RTOL] = cfg.integrator.rtol
        setup[kernels.S_ATOL] = cfg.integrator.atol
        setup[kernels.S_ETD] = 1.0 if cfg.integrator.method == "etd" else 0.0
        setup[kernels.S_STEP_PHASE] = cfg.integrator.step_phase
        setup[kernels.S_BRANCH] = self.branch
        setup[kernels.S_SENSOR_GAIN] = self.sensor_gain
        setup[kernels.S_AREF] = 1.0
        setup[kernels.S_LIMIT] = cfg.amplitude_limit
        setup[kernels.S_FRANGE] = cfg.sensor.frequency_range
        setup[kernels.S_NOISE] = cfg.sensor.frequency_noise
        setup[kernels.S_W_AMPLITUDE] = cfg.reward.amplitude
        setup[kernels.S_W_EFFORT] = cfg.reward.effort
        self.setup = setup
        self.amplitude_scale = (float(cfg.amplitude_scale) if cfg.amplitude_scale != "auto"
                                else self._auto_scale())
        self.setup[kernels.S_AREF] = self.amplitude_scale

    # --- configuration ---------------------------------------------------------------------

    def _auto_scale(self) -> float:
        """Steady sensor amplitude of the nominal system at the reference wind (slow flow)."""
        params = self.base[None, :].copy()
        rows = np.zeros(1, dtype=np.int64)
        k, c = np.empty((1, self.n_absorbers)), np.empty((1, self.n_absorbers))
        kernels.configure(params, self.base, self.nominal_settings[None, :],
                          self.mapping.k_nominal, self.mapping.c_unit, k, c, np.ones((1, 1)),
                          np.zeros(1, dtype=np.int64), np.empty(1), rows, self.setup)
        z, _, status = self._settle(params, np.array([self.omega_nominal]),
                                    max(self.config.warmup_time, 20000.0))
        scale = self.sensor_gain * 2.0 * math.hypot(z[0, 0], z[0, 1])
        if status[0] != kernels.OK or not scale > 1e-12:
            raise ValueError("amplitude_scale: 'auto' finds no vibration of the nominal system "
                             "at the reference wind; give a number")
        return scale

    def _configure(self, rows: NDArray) -> None:
        """Absorbers and flow of copies ``rows`` from their settings and current wind."""
        kernels.configure(self.params, self.base, self.settings, self.mapping.k_nominal,
                          self.mapping.c_unit, self.k, self.c, self.wind, self.steps,
                          self.omega_s, np.asarray(rows, dtype=np.int64), self.setup)

    def _settle(self, params: NDArray, omega_y: NDArray, duration: float
                ) -> tuple[NDArray, NDArray, NDArray]:
        """Slow-flow states after ``duration`` from rest with the free wake."""
        z = np.zeros((len(params), 3))
        z[:, 2] = 0.5 * self.free_wake
        h = np.full(len(params), 1.0)
        status = np.zeros(len(params), dtype=np.int64)
        if duration > 0.0:
            rows = np.arange(len(params))
            if self.parallel:
                kernels.slow_settle_parallel(z, h, params, omega_y, rows, duration, status,
                                             self.setup, kernels.chunk_size(len(rows)))
            else:
                kernels.slow_settle(z, h, params, omega_y, rows, duration, status, self.setup)
        else:
            kernels.track_frequencies(params, self.branch, omega_y)
        return z, h, status

    def _extend_wind(self, i: int, rng: np.random.Generator) -> None:
        """Continue copy ``i``'s wind (and noise) by another episode length."""
        cfg = self.config
        n = cfg.episode_steps
        start = self.filled[i]
        if start + n > self.wind.shape[0]:
            grow = ((0, n), (0, 0))
            self.wind = np.pad(self.wind, grow, constant_values=1.0)
            self.noise = np.pad(self.noise, grow)
        times = cfg.decision_interval * np.arange(start - 1, start + n)
        last = math.log(self.wind[start - 1, i] / cfg.wind.speed)
        self.wind[start:start + n, i] = sample_wind(cfg.wind, times, rng, initial=last)[1:]
        self.noise[start:start + n, i] = rng.standard_normal(n)
        self.filled[i] = start + n

    # --- episodes ----------------------------------------------------------------------------

    def reset(self, rows: NDArray, rngs: list[np.random.Generator]) -> None:
        """Start new episodes on ``rows`` (indices), drawing from ``rngs[i]`` for row ``i``."""
        cfg = self.config
        horizon = cfg.episode_steps + 1
        times = cfg.decision_interval * np.arange(horizon)
        generators = [rngs[i] for i in rows]
        rows = np.asarray(rows, dtype=np.int64)
        kernels.put_histories(self.wind, sample_winds(cfg.wind, times, generators), rows)
        noise = np.empty((len(rows), horizon))
        for j, rng in enumerate(generators):  # each generator: wind, then noise, then phase
            noise[j] = rng.standard_normal(horizon)
            self.phase[rows[j]] = 2.0 * math.pi * rng.random()  # = rng.uniform(0, 2π)
        kernels.put_histories(self.noise, noise, rows)
        self.filled[rows] = horizon
        self.steps[rows] = 0
        self.settings[rows] = self.nominal_settings
        self.change[rows] = 0.0
        self._configure(rows)
        self.omega_y[rows] = self.omega_nominal
        self._warm_start(rows)

    def step(self, actions: NDArray, rngs: list[np.random.Generator],
             active: NDArray | None = None) -> None:
        """Apply validated actions ``(B, m)`` to every copy and advance one decision.

        Results are left in :attr:`amplitude`, :attr:`change` (how far each setting moved),
        :attr:`terms` (amplitude and effort reward terms), :attr:`reward`,
        :attr:`terminated` and :attr:`status` (a failed copy keeps its last finite state).
        ``active`` (bool, ``(B,)``) marks the copies whose episode goes on; the others are
        about to be reset and draw nothing from their generator.
        """
        if kernels.wind_due(self.steps, self.filled):
            extend = self.steps + 1 >= self.filled
            if active is not None:
                extend &= active
            for i in np.flatnonzero(extend):
                self._extend_wind(int(i), rngs[i])
        self._decide(actions)

    # --- readings ------------------------------------------------------------------------------

    def measured_frequency(self) -> NDArray:
        """Noisy reading of the shedding frequency of each copy's next interval."""
        out = np.empty(self.batch)
        kernels.measured_frequencies(self.wind, self.noise, self.steps, self.setup, out)
        return self.omega_ref * out

    def detuning(self) -> NDArray:
        """``σ = (ω̄_s − ω_y)/ε²`` of the last interval (paper units)."""
        return (self.omega_s - self.omega_y) / self.epsilon ** 2

    def slow_state(self) -> tuple[NDArray, NDArray, NDArray]:
        """``(a, q, Γ)`` of each copy: modal cable amplitude, wake amplitude, phase of the
        wake ahead of the cable."""
        raise NotImplementedError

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
        return absorber_amplitudes(self.params[i], self.omega_y[i])


class SlowFlowEngine(Engine):
    """The slow flow (paper Eq. 33) in the wake's frame: state ``(Re u, Im u, b)``."""

    backend = "slowflow"

    def __init__(self, config: EnvConfig, batch: int = 1, *, parallel: bool = False) -> None:
        super().__init__(config, batch, parallel=parallel)
        self.z = np.zeros((batch, 3))
        self.z[:, 2] = 0.5 * self.free_wake

    def _warm_start(self, rows: NDArray) -> None:
        omega = self.omega_y[rows]
        z, h, status = self._settle(self.params[rows], omega, self.config.warmup_time)
        self.z[rows], self._h[rows], self.status[rows] = z, h, status
        self.omega_y[rows] = omega
        self.amplitude[rows] = self.sensor_gain * 2.0 * np.hypot(z[:, 0], z[:, 1])

    def _decide(self, actions: NDArray) -> None:
        arrays = (self.settings, actions, self.change, self.mapping.k_nominal,
                  self.mapping.c_unit, self.k, self.c, self.params, self.base, self.wind,
                  self.noise, self.steps, self.omega_s, self.omega_y, self.z, self._h,
                  self.amplitude, self.status, self.terms, self.reward, self.terminated,
                  self.setup)
        if self.parallel:
            kernels.slow_decision_parallel(*arrays, kernels.chunk_size(self.batch))
        else:
            kernels.slow_decision(*arrays)

    def slow_state(self) -> tuple[NDArray, NDArray, NDArray]:
        a = 2.0 * np.hypot(self.z[:, 0], self.z[:, 1])
        return a, 2.0 * self.z[:, 2], -np.arctan2(self.z[:, 1], self.z[:, 0])

    def cable_snapshot(self, i: int) -> tuple[float, NDArray]:
        t = self.steps[i] * self.config.decision_interval
        A = complex(self.z[i, 0], self.z[i, 1]) * np.exp(1j * (self.omega_s[i] * t
                                                                + self.phase[i]))
        y = 2.0 * A.real
        return y, self._phi(i) * y

class RomEngine(Engine):
    """The Galerkin ROM (paper Eq. 38), Lawson-integrated; state ``(y, ẏ, q, q̇, v, v̇, …)``."""

    backend = "rom"

    def __init__(self, config: EnvConfig, batch: int = 1, *, parallel: bool = False) -> None:
        super().__init__(config, batch, parallel=parallel)
        self.x = np.zeros((batch, state_size(self.n_absorbers)))
        spp = config.integrator.steps_per_period
        precision = config.integrator.precision if batch > 1 else "float64"
        self.lawson = LawsonBatch(self.params.copy(), spp, precision)
        self.steps_per_period = spp
        # One step count for every copy and wind (so that a copy steps identically alone or in
        # a batch): spp steps per period up to the frequency sensor's upper limit.
        top = self.omega_ref * (1.0 + config.sensor.frequency_range)
        self.n_steps = max(math.ceil(config.decision_interval * top * spp / (2 * math.pi)),
                           spp + 1)

    def _warm_start(self, rows: NDArray) -> None:
        omega = self.omega_y[rows]
        z, _, status = self._settle(self.params[rows], omega, self.config.warmup_time)
        self.omega_y[rows] = omega
        self.status[rows] = status
        turn = np.exp(1j * self.phase[rows])
        a = (z[:, 0] + 1j * z[:, 1]) * turn
        b = z[:, 2] * turn
        phi = np.stack([self._phi(int(i)) for i in rows]) if len(rows) else \
            np.zeros((0, self.n_absorbers))
        self.x[rows] = rom_state(a, b, phi, omega, self.omega_s[rows])
        self.amplitude[rows] = self.sensor_gain * 2.0 * np.abs(a)

    def _decide(self, actions: NDArray) -> None:
        kernels.settings_step(self.settings, actions, self.change, self.mapping.k_nominal,
                              self.mapping.c_unit, self.k, self.c, self.setup)
        self._configure(np.arange(self.batch))
        spp = self.steps_per_period
        T = self.config.decision_interval
        self.lawson.set_params(self.params, h=T / self.n_steps)
        x, _ = self.lawson.advance(self.x, self.n_steps - spp)
        x, records = self.lawson.advance(x, spp, stride=1)
        envelope = np.sqrt(records[:, :, 0] ** 2
                           + (records[:, :, 1] / self.omega_s[:, None]) ** 2).mean(axis=1)
        kernels.track_frequencies(self.params, self.branch, self.omega_y)
        ok = np.all(np.isfinite(x), axis=1) & np.isfinite(envelope)
        self.status = np.where(ok, kernels.OK, kernels.NOT_FINITE).astype(np.int64)
        self.status[~np.isfinite(self.omega_y)] = kernels.NO_MODE
        self.x = np.where(ok[:, None], x, self.x)
        self.amplitude = np.where(ok, self.sensor_gain * envelope, self.amplitude)
        self.steps += 1
        kernels.score(self.amplitude, self.change, self.status, self.terms, self.reward,
                      self.terminated, self.setup)

    def slow_state(self) -> tuple[NDArray, NDArray, NDArray]:
        A, B = complex_amplitudes(self.x, self.omega_y, self.omega_s)
        return 2.0 * np.abs(A), 2.0 * np.abs(B), np.angle(B) - np.angle(A)

    def cable_snapshot(self, i: int) -> tuple[float, NDArray]:
        return float(self.x[i, 0]), self.x[i, 4::2].copy()


def make_engine(backend: str, config: EnvConfig, batch: int = 1, *,
                parallel: bool = False) -> Engine:
    """The engine of ``backend`` (``"rom"`` or ``"slowflow"``)."""
    if backend == "rom":
        return RomEngine(config, batch, parallel=parallel)
    if backend == "slowflow":
        return SlowFlowEngine(config, batch, parallel=parallel)
    raise ValueError(f"backend: must be one of {', '.join(BACKENDS)}, got {backend!r}")
