"""Named state of the engine: the decision's parameters and the per-copy arrays.

The one module that defines how the compiled kernels (:mod:`vivgym.envs.kernels`) receive
their data, in the spirit of gymnax's ``EnvParams``/``EnvState``:

- :class:`DecisionParams` — the frozen scalars of a decision (actuator, flow, integrator,
  sensor, limits, reward weights), built once by :func:`decision_params` and packed by
  :meth:`DecisionParams.vector` into the kernels' ``setup`` vector, whose indices ``S_*`` are
  defined here and nowhere else;
- :class:`Design` — the constant arrays of the plant (nominal ROM vector, absorbers);
- :class:`Plant` — per-copy plant state (settings, absorbers, ROM parameters, frequencies,
  decision count, status);
- :class:`SlowState` — the slow-flow state ``z = (Re u, Im u, b)`` and step size ``h``;
- :class:`Outputs` — per-copy results of a decision (sensor amplitude, reward terms, reward,
  termination);
- :class:`Tables` — the episode tables drawn at reset (wind, sensor noise, their length,
  initial phase);
- the wake-frame conversions of the slow state (:func:`wake_polar`, :func:`wake_from_polar`,
  :func:`wake_amplitudes`, :func:`amplitudes_polar`).

The named tuples hold arrays only; the kernels take them as plain tuples of the same arrays
and read their fields by the index constants below (``PLANT_*``, ``DESIGN_*``, ``SLOW_*``,
``OUT_*``, ``TABLE_*``, derived from the classes' fields), which numba passes at the cost of
positional arrays.
The ROM parameter vector's layout (``HEAD``, ``P_*``, ``A_*``) is defined in
:mod:`vivgym.physics.rom`, the slow-flow coefficient vector's (``SLOW_HEAD``, ``K_*``) in
:mod:`vivgym.physics.slowflow`.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from vivgym.envs.config import Actuation, EnvConfig

__all__ = [
    "OK",
    "SETUP_SIZE",
    "TERM_AMPLITUDE",
    "TERM_EFFORT",
    "WAKE_OBSERVATION_MAX",
    "Z_B",
    "Z_IM",
    "Z_RE",
    "DecisionParams",
    "Design",
    "Outputs",
    "Plant",
    "SlowState",
    "Tables",
    "actuator_vector",
    "amplitudes_polar",
    "decision_params",
    "wake_amplitudes",
    "wake_from_polar",
    "wake_polar",
]

OK, UNDERFLOW, NOT_FINITE, NO_MODE = 0, 1, 2, 3
"""Status codes of a copy after a kernel call."""

FAILURES = {UNDERFLOW: "slow-flow step underflow", NOT_FINITE: "non-finite state",
            NO_MODE: "structural mode lost"}
"""``info["failure"]`` of each failing status (``""`` for :data:`OK`)."""

Z_RE, Z_IM, Z_B = 0, 1, 2
"""Columns of :attr:`SlowState.z`: ``Re u``, ``Im u`` (cable), ``b`` (wake)."""

TERM_AMPLITUDE, TERM_EFFORT = 0, 1
"""Columns of :attr:`Outputs.terms`."""

WAKE_OBSERVATION_MAX = 10.0
"""Upper bound of the ``full`` observation's ``q/q_free``."""

# The kernels' setup vector (packed by DecisionParams.vector, the only writer).
(S_RATE, S_INCREMENT, S_DELTA, S_CMIN, S_CMAX, S_SHARED, S_STRUCTURAL, S_STALL, S_LIFT,
 S_LIFT_SCALES, S_OMEGA_REF, S_T, S_RTOL, S_ATOL, S_BRANCH, S_SENSOR_GAIN, S_AREF, S_LIMIT,
 S_FRANGE, S_NOISE, S_W_AMPLITUDE, S_W_EFFORT, S_ETD, S_STEP_PHASE) = range(24)
SETUP_SIZE = 24


def actuator_vector(actuation: Actuation, out: NDArray | None = None) -> NDArray[np.float64]:
    """The actuator entries of a ``setup`` vector (``out``, or zeros elsewhere): rate ``r``,
    mode, ``δ``, ``c_min``, ``c_max``, shared."""
    if out is None:
        out = np.zeros(SETUP_SIZE)
    out[S_RATE] = actuation.rate_limit
    out[S_INCREMENT] = 1.0 if actuation.mode == "increment" else 0.0
    out[S_DELTA] = actuation.frequency_range
    out[S_CMIN] = actuation.damping_min
    out[S_CMAX] = actuation.damping_max
    out[S_SHARED] = 1.0 if actuation.shared else 0.0
    return out


@dataclass(frozen=True)
class DecisionParams:
    """The scalars of a decision, fixed for the life of an engine (paper units).

    Attributes
    ----------
    actuation : Actuation
        Rate limit ``r``, mode, ``δ``, ``[c_min, c_max]``, shared settings.
    structural, stall_gain, lift_gain : float
        ``2μ̄ b1``, ``2 f_L ᾱ b1`` and ``f_L b1`` of the nominal ROM: the flow terms at speed
        ``u`` are ``d = structural + stall_gain s/ω̄_s`` and ``f_L b1 = lift_gain s``,
        ``s = u²`` if ``lift_scales`` else 1.
    lift_scales : bool
        Lift (and stall damping) ``∝ u²``.
    omega_ref : float
        Reference shedding frequency ``ω_ref`` (``ω̄_s = u ω_ref``).
    interval : float
        Decision interval ``T``.
    rtol, atol : float
        Rosenbrock tolerances.
    etd : bool
        ETDRK4 (``True``) or Rosenbrock slow-flow integrator.
    step_phase : float
        ETDRK4 step size in beat phase.
    branch : int
        Structural branch followed (:func:`~vivgym.physics.slowflow.branch_frequency`).
    sensor_gain : float
        ``|Y'(ξ_s)|``: sensor amplitude per modal amplitude.
    amplitude_scale : float
        ``a_ref``.
    amplitude_limit : float
        Termination threshold of ``A/a_ref``.
    frequency_range, frequency_noise : float
        Relative range and noise of the frequency sensor.
    w_amplitude, w_effort : float
        Reward weights.
    """

    actuation: Actuation
    structural: float
    stall_gain: float
    lift_gain: float
    lift_scales: bool
    omega_ref: float
    interval: float
    rtol: float
    atol: float
    etd: bool
    step_phase: float
    branch: int
    sensor_gain: float
    amplitude_scale: float
    amplitude_limit: float
    frequency_range: float
    frequency_noise: float
    w_amplitude: float
    w_effort: float

    def vector(self) -> NDArray[np.float64]:
        """The kernels' ``setup`` vector (indices ``S_*`` of this module)."""
        out = actuator_vector(self.actuation)
        out[S_STRUCTURAL] = self.structural
        out[S_STALL] = self.stall_gain
        out[S_LIFT] = self.lift_gain
        out[S_LIFT_SCALES] = 1.0 if self.lift_scales else 0.0
        out[S_OMEGA_REF] = self.omega_ref
        out[S_T] = self.interval
        out[S_RTOL] = self.rtol
        out[S_ATOL] = self.atol
        out[S_ETD] = 1.0 if self.etd else 0.0
        out[S_STEP_PHASE] = self.step_phase
        out[S_BRANCH] = self.branch
        out[S_SENSOR_GAIN] = self.sensor_gain
        out[S_AREF] = self.amplitude_scale
        out[S_LIMIT] = self.amplitude_limit
        out[S_FRANGE] = self.frequency_range
        out[S_NOISE] = self.frequency_noise
        out[S_W_AMPLITUDE] = self.w_amplitude
        out[S_W_EFFORT] = self.w_effort
        return out

    def with_scale(self, amplitude_scale: float) -> DecisionParams:
        """The same parameters with ``a_ref = amplitude_scale``."""
        return dataclasses.replace(self, amplitude_scale=float(amplitude_scale))


def decision_params(config: EnvConfig, *, structural: float, stall_gain: float,
                    lift_gain: float, omega_ref: float, branch: int, sensor_gain: float,
                    amplitude_scale: float = 1.0) -> DecisionParams:
    """The :class:`DecisionParams` of a configuration and its nominal plant (the engine's
    constructor passes the plant's numbers; ``amplitude_scale`` may follow by
    :meth:`DecisionParams.with_scale` once ``"auto"`` is computed, which reads no ``a_ref``)."""
    integrator = config.integrator
    return DecisionParams(
        actuation=config.actuation, structural=float(structural),
        stall_gain=float(stall_gain), lift_gain=float(lift_gain),
        lift_scales=bool(config.lift_scales_with_speed), omega_ref=float(omega_ref),
        interval=float(config.decision_interval), rtol=float(integrator.rtol),
        atol=float(integrator.atol), etd=integrator.method == "etd",
        step_phase=float(integrator.step_phase), branch=int(branch),
        sensor_gain=float(sensor_gain), amplitude_scale=float(amplitude_scale),
        amplitude_limit=float(config.amplitude_limit),
        frequency_range=float(config.sensor.frequency_range),
        frequency_noise=float(config.sensor.frequency_noise),
        w_amplitude=float(config.reward.amplitude), w_effort=float(config.reward.effort))


class Design(NamedTuple):
    """Constant arrays of the plant, shared by every copy."""

    base: NDArray  #: (P,) nominal ROM parameter vector (layout :data:`~vivgym.physics.rom.HEAD`)
    k_nominal: NDArray  #: (n,) nominal absorber stiffness
    c_unit: NDArray  #: (n,) the damping that ``c_min``, ``c_max`` multiply


class Plant(NamedTuple):
    """Per-copy plant state of ``B`` copies (``m`` settings, ``n`` absorbers)."""

    settings: NDArray  #: (B, m) normalised settings
    change: NDArray  #: (B, m) how far the last decision moved them
    k: NDArray  #: (B, n) absorber stiffness ``k_p``
    c: NDArray  #: (B, n) absorber damping ``c_p``
    params: NDArray  #: (B, P) ROM parameter vector of the current interval
    omega_s: NDArray  #: (B,) shedding frequency ``ω̄_s`` of the current interval
    omega_y: NDArray  #: (B,) structural frequency ``ω_y`` (``nan`` if the mode is lost)
    steps: NDArray  #: (B,) int64, decisions taken in the episode
    status: NDArray  #: (B,) int64, status code (:data:`OK` …)

    @classmethod
    def nominal(cls, batch: int, settings: NDArray, k: NDArray, c: NDArray, base: NDArray,
                omega_y: float, omega_s: float) -> Plant:
        """``batch`` copies of one state (rows tiled), at rest in the episode."""
        return cls(np.tile(settings, (batch, 1)), np.zeros((batch, settings.shape[-1])),
                   np.tile(k, (batch, 1)), np.tile(c, (batch, 1)), np.tile(base, (batch, 1)),
                   np.full(batch, omega_s), np.full(batch, omega_y),
                   np.zeros(batch, dtype=np.int64), np.zeros(batch, dtype=np.int64))


class SlowState(NamedTuple):
    """Slow-flow state of ``B`` copies in the wake's frame."""

    z: NDArray  #: (B, 3) ``(Re u, Im u, b)``: cable amplitude ``u = Ã``, wake amplitude ``b``
    h: NDArray  #: (B,) next Rosenbrock step size

    @classmethod
    def at_rest(cls, batch: int, free_wake: float) -> SlowState:
        """Cable at rest, the wake at the uncoupled amplitude ``q_free = 2b``."""
        z = np.zeros((batch, 3))
        z[:, Z_B] = 0.5 * free_wake
        return cls(z, np.full(batch, 1.0))


class Outputs(NamedTuple):
    """Results of the last decision of ``B`` copies."""

    amplitude: NDArray  #: (B,) sensor amplitude ``A``
    terms: NDArray  #: (B, 2) reward terms (columns :data:`TERM_AMPLITUDE`, :data:`TERM_EFFORT`)
    reward: NDArray  #: (B,)
    terminated: NDArray  #: (B,) bool

    @classmethod
    def empty(cls, batch: int) -> Outputs:
        return cls(np.zeros(batch), np.zeros((batch, 2)), np.zeros(batch),
                   np.zeros(batch, dtype=np.bool_))


class Tables(NamedTuple):
    """Episode tables of ``B`` copies, (decision, copy) so that one decision's readings of all
    copies lie together in memory."""

    wind: NDArray  #: (H, B) wind speed ``u_k`` of each decision
    noise: NDArray  #: (H, B) standard normal draws of the frequency sensor
    filled: NDArray  #: (B,) int64, decisions of history drawn
    phase: NDArray  #: (B,) initial phase (ROM start, rendering)

    @classmethod
    def steady(cls, horizon: int, batch: int, u: float = 1.0) -> Tables:
        """Constant wind ``u``, no noise."""
        return cls(np.full((horizon, batch), float(u)), np.zeros((horizon, batch)),
                   np.full(batch, horizon, dtype=np.int64), np.zeros(batch))


# --- field indices of the named state, for the kernels ----------------------------------------
#
# The engine passes its named tuples to the kernels as plain tuples of the same arrays (numba's
# dispatcher types plain tuples in C, named tuples in Python at about 0.4 µs per array and call;
# and fields read from a named tuple built inside a kernel cost reference counting in every
# loop iteration). The kernels read their fields by these indices, derived from the classes.

(PLANT_SETTINGS, PLANT_CHANGE, PLANT_K, PLANT_C, PLANT_PARAMS, PLANT_OMEGA_S, PLANT_OMEGA_Y,
 PLANT_STEPS, PLANT_STATUS) = (Plant._fields.index(f) for f in (
    "settings", "change", "k", "c", "params", "omega_s", "omega_y", "steps", "status"))
DESIGN_BASE, DESIGN_K_NOMINAL, DESIGN_C_UNIT = (Design._fields.index(f) for f in (
    "base", "k_nominal", "c_unit"))
SLOW_Z, SLOW_H = (SlowState._fields.index(f) for f in ("z", "h"))
OUT_AMPLITUDE, OUT_TERMS, OUT_REWARD, OUT_TERMINATED = (Outputs._fields.index(f) for f in (
    "amplitude", "terms", "reward", "terminated"))
TABLE_WIND, TABLE_NOISE, TABLE_FILLED, TABLE_PHASE = (Tables._fields.index(f) for f in (
    "wind", "noise", "filled", "phase"))

# --- the wake frame: slow state (Re u, Im u, b) <-> (a, q, Γ) and complex amplitudes ------------


def wake_polar(z: NDArray) -> tuple[NDArray, NDArray, NDArray]:
    """``(a, q, Γ)`` of slow states ``z`` ``(B, 3)``: cable amplitude ``a = 2|u|``, wake
    amplitude ``q = 2b``, phase of the wake ahead of the cable ``Γ = −arg u``."""
    return (2.0 * np.hypot(z[:, Z_RE], z[:, Z_IM]), 2.0 * z[:, Z_B],
            -np.arctan2(z[:, Z_IM], z[:, Z_RE]))


def wake_from_polar(a: float, q: float, gamma: float) -> NDArray[np.float64]:
    """The slow state ``(Re u, Im u, b)`` of one ``(a, q, Γ)`` (inverse of :func:`wake_polar`:
    ``u = (a/2) e^{−iΓ}``, ``b = q/2``)."""
    u = 0.5 * a * complex(math.cos(-gamma), math.sin(-gamma))
    return np.array([u.real, u.imag, 0.5 * q])


def wake_amplitudes(z: NDArray, angle: NDArray | float
                    ) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]:
    """Complex amplitudes ``(A, B)`` of slow states ``z`` ``(B, 3)`` whose wake frame has
    turned by ``angle`` (rad): ``A = u e^{i angle}``, ``B = b e^{i angle}``."""
    turn = np.exp(1j * np.asarray(angle))
    return (z[:, Z_RE] + 1j * z[:, Z_IM]) * turn, z[:, Z_B] * turn


def amplitudes_polar(a: NDArray, b: NDArray) -> tuple[NDArray, NDArray, NDArray]:
    """``(a, q, Γ)`` of complex amplitudes ``A``, ``B``: ``2|A|``, ``2|B|``, ``arg B − arg A``."""
    return 2.0 * np.abs(a), 2.0 * np.abs(b), np.angle(b) - np.angle(a)
