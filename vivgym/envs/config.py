"""Validated configuration of the conductor environments (``configs/envs/*.yaml``).

A configuration is a nested mapping; every key is checked at the boundary, and an unknown key
or an out-of-range value raises :class:`~vivgym.errors.ConfigError` naming the dotted key
(``env.actuation.rate_limit: must be in (0, 2], got 3``). Environment keyword arguments are
merged over the file (nested mappings key by key), so that ``gym.make(id, wind={"std": 0.05})``
changes one key of the wind and keeps the rest.
"""

from __future__ import annotations

import copy
from collections.abc import Mapping
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from vivgym.config import load_parameter_set, with_override
from vivgym.errors import ConfigError
from vivgym.expressions import evaluate_number
from vivgym.params import System
from vivgym.physics.slowflow.etd import DEFAULT_STEP_PHASE, MAX_STEP_PHASE
from vivgym.resources import DEFAULT_ENV_CONFIG, resolve_config_path
from vivgym.validation import (
    check_choice,
    check_flag,
    check_int,
    check_keys,
    check_mapping,
    check_number,
    with_defaults,
)
from vivgym.wind import WindScenario
from vivgym.yamlio import load_yaml

__all__ = [
    "LIMITS",
    "Actuation",
    "EnvConfig",
    "IntegratorSettings",
    "RewardWeights",
    "Sensor",
    "load_env_config",
]

LIMITS: dict[str, tuple[float, float]] = {
    "decision_interval": (1.0, 1.0e4),
    "warmup_time": (0.0, 1.0e5),
    "episode_steps": (1, 100_000),
    "amplitude_limit": (1.0, 1.0e3),
    "reward.amplitude": (0.0, 1.0e6),
    "reward.effort": (0.0, 1.0e6),
    "integrator.steps_per_period": (8, 1000),
}
"""Bounds of the keys whose cost grows with their value, and of the reward weights.

``decision_interval`` at least 1 (about two shedding periods: an amplitude needs one), at
most 1e4 (200 times the default; a ROM decision then spans about 2·10⁴ periods);
``warmup_time`` at most 1e5 (20 times the default); ``episode_steps`` at most 1e5 (the wind of
an episode is drawn in advance, one value per decision); ``integrator.steps_per_period`` in
``[8, 1000]``. Rewards are always finite: the amplitude term is charged at most at
``amplitude_limit`` (≤ 1e3) and ``mean(Δs²) ≤ 4`` (settings in ``[−1, 1]``), so
``|reward| ≤ amplitude·amplitude_limit + 4·effort ≤ 1e9 + 4e6`` with both weights ≤ 1e6."""


def _bounded(data: Mapping[str, Any], name: str, key: str, default: float,
             **bounds: bool) -> float:
    low, high = LIMITS[name]
    leaf = name.rpartition(".")[2]
    return check_number(data.get(leaf, default), f"{key}.{leaf}", low, high, **bounds)


@dataclass(frozen=True)
class Actuation:
    """How actions retune the absorbers (see :mod:`vivgym.envs.actuation`).

    Attributes
    ----------
    shared : bool
        One (frequency, damping) pair drives every absorber, instead of one pair each.
    mode : {"setting", "increment"}
        ``setting``: the action is the target setting, approached at most ``rate_limit`` per
        decision; ``increment``: the action times ``rate_limit`` is added to the setting.
    frequency_range : float
        Relative range ``δ`` of each absorber's own frequency ``sqrt(k_p/α2p)`` about nominal:
        ``k_p = k_p,nom (1 + δ s)²`` for a setting ``s ∈ [−1, 1]``; in ``(0, 0.9]``.
    damping_min, damping_max : float
        Range of ``c_p`` as multiples of the nominal ``c_p`` (``0 ≤ min < max``).
    rate_limit : float
        Largest change of a normalised setting per decision, in ``(0, 2]``.
    """

    shared: bool = False
    mode: str = "setting"
    frequency_range: float = 0.15
    damping_min: float = 0.0
    damping_max: float = 3.0
    rate_limit: float = 0.25

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], key: str) -> Actuation:
        d = with_defaults(cls, data, key)
        out = cls(
            shared=check_flag(d["shared"], f"{key}.shared"),
            mode=check_choice(d["mode"], f"{key}.mode", ("setting", "increment")),
            frequency_range=check_number(d["frequency_range"], f"{key}.frequency_range", 0.0, 0.9,
                                    low_open=True),
            damping_min=check_number(d["damping_min"], f"{key}.damping_min", 0.0),
            damping_max=check_number(d["damping_max"], f"{key}.damping_max", 0.0, low_open=True),
            rate_limit=check_number(d["rate_limit"], f"{key}.rate_limit", 0.0, 2.0, low_open=True),
        )
        if out.damping_min >= out.damping_max:
            raise ConfigError(f"{key}.damping_min: must be below damping_max "
                              f"({out.damping_max:g}), got {out.damping_min:g}")
        return out


@dataclass(frozen=True)
class Sensor:
    """The sensor package.

    Attributes
    ----------
    position : float
        ``ξ`` of the displacement sensor, in ``(0, 1)``.
    frequency_noise : float
        Relative standard deviation of the measured shedding frequency (``≥ 0``).
    frequency_range : float
        Half-range of the frequency sensor, relative to the reference shedding frequency: the
        observation is ``(ω_meas/ω_ref − 1)/frequency_range``, saturating at ``±1``.
    """

    position: float = 0.5
    frequency_noise: float = 5e-4
    frequency_range: float = 0.1

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], key: str) -> Sensor:
        d = with_defaults(cls, data, key)
        return cls(
            position=check_number(d["position"], f"{key}.position", 0.0, 1.0, low_open=True,
                             high_open=True),
            frequency_noise=check_number(d["frequency_noise"], f"{key}.frequency_noise", 0.0),
            frequency_range=check_number(d["frequency_range"], f"{key}.frequency_range", 0.0, 1.0,
                                    low_open=True),
        )


@dataclass(frozen=True)
class RewardWeights:
    """Weights of the reward terms (``reward = −amplitude·a/a_ref − effort·mean(Δs²)``),
    each in ``[0, 1e6]`` so that every reward is finite (see :data:`LIMITS`)."""

    amplitude: float = 1.0
    effort: float = 0.05

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], key: str) -> RewardWeights:
        d = with_defaults(cls, data, key)
        return cls(amplitude=_bounded(d, "reward.amplitude", key, 1.0),
                   effort=_bounded(d, "reward.effort", key, 0.05))


@dataclass(frozen=True)
class IntegratorSettings:
    """Numerical settings of the two backends.

    Attributes
    ----------
    method : {"etd", "rosenbrock"}
        The slow flow's integrator between decisions: ETDRK4 with the beat of the cable exact
        (:mod:`vivgym.physics.slowflow.etd`, fast) or the adaptive A-stable Rosenbrock method
        (:func:`~vivgym.physics.slowflow.advance_wake_frame`, error-controlled).
    step_phase : float
        ETDRK4: largest turn (rad) of the flow's fastest turning rate per step, in ``(0, 2]``.
    rtol, atol : float
        Tolerances of the Rosenbrock method.
    steps_per_period : int
        Lawson steps per shedding period of the ROM, in ``[8, 1000]``.
    precision : {"float64", "float32"}
        Arithmetic of the ROM's vector environment.
    """

    method: str = "etd"
    step_phase: float = DEFAULT_STEP_PHASE
    rtol: float = 1e-6
    atol: float = 1e-9
    steps_per_period: int = 20
    precision: str = "float64"

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], key: str) -> IntegratorSettings:
        d = with_defaults(cls, data, key)
        spp = check_int(d["steps_per_period"], f"{key}.steps_per_period",
                        *LIMITS["integrator.steps_per_period"])
        return cls(method=check_choice(d["method"], f"{key}.method", ("etd", "rosenbrock")),
                   step_phase=check_number(d["step_phase"], f"{key}.step_phase", 0.0,
                                           MAX_STEP_PHASE, low_open=True),
                   rtol=check_number(d["rtol"], f"{key}.rtol", 1e-13, 1e-2),
                   atol=check_number(d["atol"], f"{key}.atol", 1e-16, 1e-2),
                   steps_per_period=spp,
                   precision=check_choice(d["precision"], f"{key}.precision",
                                     ("float64", "float32")))


_WIND_KEYS = tuple(WindScenario.__dataclass_fields__)


def _wind(data: Mapping[str, Any], key: str) -> WindScenario:
    check_keys(data, key, optional=_WIND_KEYS)
    values: dict[str, Any] = {}
    for name, value in data.items():
        if name == "kind":
            values[name] = value
        elif name in ("series_time", "series_speed"):
            if not isinstance(value, list | tuple):
                raise ConfigError(f"{key}.{name}: expected a list of numbers")
            values[name] = tuple(evaluate_number(v, f"{key}.{name}[{i}]")
                                 for i, v in enumerate(value))
        else:
            values[name] = evaluate_number(value, f"{key}.{name}")
    try:
        return WindScenario(**values)
    except ConfigError as exc:
        raise ConfigError(f"{key}{str(exc)[len('wind'):]}") from None


_TOP_KEYS = ("parameters", "overrides", "detuning", "decision_interval", "warmup_time",
             "episode_steps", "observation", "amplitude_scale", "amplitude_limit",
             "lift_scales_with_speed", "sensor", "actuation", "reward", "wind", "integrator",
             "description")


@dataclass(frozen=True)
class EnvConfig:
    """Everything that defines a conductor environment.

    Attributes
    ----------
    system : System
        The conductor–absorber–wake parameter set (starred values as in the paper).
    parameters : str
        Where ``system`` came from (a file under ``configs/``), with ``overrides`` applied.
    overrides : dict
        Dotted parameter overrides applied to the set (``{"absorbers.gamma": 10}``).
    detuning : float
        ``σ0``: the reference shedding frequency is ``ω_ref = ω_y + ε² σ0`` (``ω_y``: the
        nominal structure's frequency); the wind speed ``u`` scales it, ``ω̄_s = u ω_ref``.
    decision_interval : float
        Time ``T`` (nondimensional ``τ``) between decisions, in ``[1, 1e4]``.
    warmup_time : float
        Time the nominal system vibrates at the initial wind before the first decision
        (in ``[0, 1e5]``): episodes start from the vibration the fixed absorber lets develop.
    episode_steps : int
        Decisions per episode (the registered ``max_episode_steps``), in ``[1, 1e5]``.
    observation : {"sensor", "full"}
        Sensor readings only, or with the slow state ``(a, q, Γ)`` and the true detuning.
    amplitude_scale : float or "auto"
        ``a_ref``, the physical sensor amplitude that normalises observations and rewards;
        ``auto``: the nominal system's steady amplitude at the reference wind.
    amplitude_limit : float
        Physical limit, in multiples of ``a_ref``, in ``(1, 1e3]``: the episode terminates when
        the sensor amplitude exceeds it.
    lift_scales_with_speed : bool
        Scale the lift (``f_L``, hence the lift and stall terms) with ``u²``.
    sensor, actuation, reward, integrator : dataclasses
        See :class:`Sensor`, :class:`Actuation`, :class:`RewardWeights`,
        :class:`IntegratorSettings`.
    wind : WindScenario
        The wind-speed process ``u(τ)`` (:mod:`vivgym.wind`).
    description : str
        Free text.
    """

    system: System
    parameters: str = "paper/fig8"
    overrides: dict[str, Any] = field(default_factory=dict)
    detuning: float = 0.0
    decision_interval: float = 50.0
    warmup_time: float = 5000.0
    episode_steps: int = 200
    observation: str = "sensor"
    amplitude_scale: float | str = "auto"
    amplitude_limit: float = 10.0
    lift_scales_with_speed: bool = False
    sensor: Sensor = field(default_factory=Sensor)
    actuation: Actuation = field(default_factory=Actuation)
    reward: RewardWeights = field(default_factory=RewardWeights)
    wind: WindScenario = field(default_factory=WindScenario)
    integrator: IntegratorSettings = field(default_factory=IntegratorSettings)
    description: str = ""

    def to_dict(self) -> dict[str, Any]:
        """The resolved configuration as plain YAML-ready data (``system`` as a file name)."""
        out: dict[str, Any] = {}
        for name in _TOP_KEYS:
            value = getattr(self, name)
            if isinstance(value, WindScenario):
                value = {k: (list(v) if isinstance(v, tuple) else v)
                         for k, v in asdict(value).items()}
            elif hasattr(value, "__dataclass_fields__"):
                value = asdict(value)
            out[name] = copy.deepcopy(value)
        return out

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], *, key: str = "env") -> EnvConfig:
        """Validate a configuration mapping (see the module docstring)."""
        data = check_mapping(data, key)
        check_keys(data, key, optional=_TOP_KEYS)
        parameters = str(data.get("parameters", "paper/fig8"))
        system = load_parameter_set(resolve_config_path(parameters, "paper")).system
        overrides = dict(check_mapping(data.get("overrides", {}) or {}, f"{key}.overrides"))
        for path, value in overrides.items():
            system = with_override(system, str(path), value, key=f"{key}.overrides.{path}")
        if system.lift.model != "wake":
            raise ConfigError(f"{key}.parameters: the environments need the wake-oscillator "
                              f"lift (lift.model: wake), got {system.lift.model!r}")
        if not system.absorbers:
            raise ConfigError(f"{key}.parameters: the environments need at least one absorber")
        steps = check_int(data.get("episode_steps", 200), f"{key}.episode_steps",
                          *LIMITS["episode_steps"])
        scale = data.get("amplitude_scale", "auto")
        if scale != "auto":
            scale = check_number(scale, f"{key}.amplitude_scale", 0.0, low_open=True)
        return cls(
            system=system,
            parameters=parameters,
            overrides=overrides,
            detuning=check_number(data.get("detuning", 0.0), f"{key}.detuning"),
            decision_interval=_bounded(data, "decision_interval", key, 50.0),
            warmup_time=_bounded(data, "warmup_time", key, 5000.0),
            episode_steps=steps,
            observation=check_choice(data.get("observation", "sensor"), f"{key}.observation",
                                ("sensor", "full")),
            amplitude_scale=scale,
            amplitude_limit=_bounded(data, "amplitude_limit", key, 10.0, low_open=True),
            lift_scales_with_speed=check_flag(data.get("lift_scales_with_speed", False),
                                         f"{key}.lift_scales_with_speed"),
            sensor=Sensor.from_dict(check_mapping(data.get("sensor", {}), f"{key}.sensor"),
                                    f"{key}.sensor"),
            actuation=Actuation.from_dict(check_mapping(data.get("actuation", {}),
                                                   f"{key}.actuation"), f"{key}.actuation"),
            reward=RewardWeights.from_dict(check_mapping(data.get("reward", {}), f"{key}.reward"),
                                           f"{key}.reward"),
            wind=_wind(check_mapping(data.get("wind", {}), f"{key}.wind"), f"{key}.wind"),
            integrator=IntegratorSettings.from_dict(
                check_mapping(data.get("integrator", {}), f"{key}.integrator"),
                f"{key}.integrator"),
            description=str(data.get("description", "")),
        )


def _merge(base: Mapping[str, Any], changes: Mapping[str, Any]) -> dict[str, Any]:
    out = dict(base)
    for name, value in changes.items():
        if isinstance(value, Mapping) and isinstance(out.get(name), Mapping) \
                and name != "overrides":
            out[name] = _merge(out[name], value)
        else:
            out[name] = value
    return out


def load_env_config(config: str | Path | Mapping[str, Any] | EnvConfig | None = None,
                    **changes: Any) -> EnvConfig:
    """Build an :class:`EnvConfig` from a file, a mapping or nothing, plus keyword changes.

    Parameters
    ----------
    config : str, Path, mapping, EnvConfig or None
        A YAML file (a path, or a name under ``configs/envs/``), a mapping, an existing
        config, or ``None`` for :data:`vivgym.resources.DEFAULT_ENV_CONFIG`.
    **changes
        Top-level keys merged over the file (nested mappings merge key by key).
    """
    if isinstance(config, EnvConfig):
        if not changes:
            return config
        config = config.to_dict()
    if config is None or isinstance(config, str | Path):
        path = DEFAULT_ENV_CONFIG if config is None else resolve_config_path(config, "envs")
        data = _read_env_file(path)
        try:
            return EnvConfig.from_dict(_merge(data, changes))
        except ConfigError as exc:
            raise ConfigError(f"{path}: {exc}") from None
    return EnvConfig.from_dict(_merge(check_mapping(config, "env"), changes))


def _read_env_file(path: Path, seen: tuple[Path, ...] = ()) -> dict[str, Any]:
    """A file's mapping, with ``extends: NAME`` resolved (the named file's keys, merged
    under this file's)."""
    if path in seen:
        raise ConfigError(f"{path}: extends: circular ({' -> '.join(map(str, seen))})")
    data = dict(check_mapping(load_yaml(path) or {}, str(path)))
    base = data.pop("extends", None)
    if base is None:
        return data
    return _merge(_read_env_file(resolve_config_path(str(base), "envs"), (*seen, path)), data)
