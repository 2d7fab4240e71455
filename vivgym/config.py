"""Loading and validating YAML parameter sets (``configs/paper/figN.yaml`` and user files).

A parameter file looks like::

    name: fig8
    title: Linear against nonlinear absorber
    scaling: {epsilon: 0.01, starred: true}
    cable: {s: 2, lam: 0.9988, mu: 0.2, f_L: 2000, alpha: 0.01}
    wake: {G: 0.3763, C_L0: 28, F: 125.34}
    absorbers:
      - {xi: 0.1, alpha1: 0.01, alpha2: 0.2, k: pi**4/2.5, gamma: 0, c: 30}
      - {xi: 0.9, alpha1: 0.01, alpha2: 0.2, k: pi**4/2.5, gamma: 0, c: 30}
    sweep: {parameter: absorbers.gamma, values: [0, pi**4/5, pi**4/2.5]}

Numbers may be arithmetic strings of numbers, ``pi`` and ``e`` (see
:mod:`vivgym.expressions`). Unknown keys, missing keys and out-of-range values raise
:class:`~vivgym.errors.ConfigError` naming the key.
"""

from __future__ import annotations

import contextlib
import dataclasses
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from vivgym.errors import ConfigError
from vivgym.expressions import evaluate_number
from vivgym.params import Absorber, Cable, Lift, Scaling, System, Wake
from vivgym.resources import resolve_config_path
from vivgym.validation import check_keys, check_mapping
from vivgym.yamlio import load_yaml

__all__ = [
    "Panel",
    "ParameterSet",
    "Sweep",
    "load_parameter_set",
    "parameter_set_from_dict",
    "system_from_dict",
    "with_override",
]

_CABLE_KEYS = ("s", "lam", "mu", "f_L", "alpha")
_WAKE_KEYS = ("G", "C_L0", "F")
_ABSORBER_REQUIRED = ("xi", "alpha1", "alpha2", "k")
_ABSORBER_OPTIONAL = ("gamma", "c")
_SYSTEM_KEYS = ("scaling", "cable", "wake", "absorbers", "lift", "mode")
_META_KEYS = ("name", "title", "caption", "notes", "sigma", "sigma_range", "sweep", "panels")


@dataclass(frozen=True)
class Sweep:
    """A swept parameter: the dotted ``parameter`` path takes each of ``values`` in turn.

    ``parameter`` is ``"cable.<field>"``, ``"wake.<field>"``, ``"lift.q0"``, ``"lift.model"``,
    ``"mode"``, ``"absorbers.<field>"`` (a number sets every absorber, a list sets each in
    order) or ``"absorbers[i].<field>"``.
    """

    parameter: str
    values: tuple[Any, ...]
    labels: tuple[str, ...] = ()


@dataclass(frozen=True)
class Panel:
    """A named variant of a parameter set (a panel of a paper figure)."""

    label: str
    overrides: tuple[tuple[str, Any], ...] = ()
    sweep: Sweep | None = None
    sigma: tuple[float, ...] = ()


@dataclass(frozen=True)
class ParameterSet:
    """A validated parameter file: the base :class:`System` and what the figure varies."""

    name: str
    system: System
    title: str = ""
    caption: str = ""
    notes: str = ""
    sigma: tuple[float, ...] = ()
    sigma_range: tuple[float, float] | None = None
    sweep: Sweep | None = None
    panels: tuple[Panel, ...] = ()
    source: str = ""

    def variants(self) -> list[tuple[str, System]]:
        """Every (label, system) the figure draws: panels × sweep values, or the base set."""
        out: list[tuple[str, System]] = []
        panels = self.panels or (Panel(label="", sweep=self.sweep),)
        for panel in panels:
            base = self.system
            for path, value in panel.overrides:
                base = with_override(base, path, value, key=f"panels[{panel.label}].set.{path}")
            sweep = panel.sweep if panel.sweep is not None else self.sweep
            if sweep is None:
                out.append((panel.label, base))
                continue
            for i, value in enumerate(sweep.values):
                label = sweep.labels[i] if sweep.labels else f"{sweep.parameter} = {value}"
                if panel.label:
                    label = f"{panel.label}: {label}"
                out.append((label, with_override(base, sweep.parameter, value,
                                                 key=f"sweep.values[{i}]")))
        return out


def _numbers(data: Mapping[str, Any], key: str, names: Sequence[str]) -> dict[str, float]:
    return {n: evaluate_number(data[n], f"{key}.{n}") for n in names if n in data}


def system_from_dict(data: Mapping[str, Any]) -> System:
    """Build a validated :class:`System` from the system part of a parameter file.

    Parameters
    ----------
    data : Mapping
        Keys ``cable``, ``wake`` (required), ``absorbers``, ``scaling``, ``lift``, ``mode``.

    Raises
    ------
    ConfigError
        On unknown or missing keys and invalid values, naming the key.
    """
    data = check_mapping(data, "<root>")
    check_keys(data, "", ("cable", "wake"), ("absorbers", "scaling", "lift", "mode"))
    cable = check_mapping(data["cable"], "cable")
    check_keys(cable, "cable", _CABLE_KEYS)
    wake = check_mapping(data["wake"], "wake")
    check_keys(wake, "wake", _WAKE_KEYS)

    scaling_data = check_mapping(data.get("scaling", {}), "scaling")
    check_keys(scaling_data, "scaling", (), ("epsilon", "starred"))
    scaling_kwargs: dict[str, Any] = _numbers(scaling_data, "scaling", ("epsilon",))
    if "starred" in scaling_data:
        scaling_kwargs["starred"] = scaling_data["starred"]

    absorbers_data = data.get("absorbers", []) or []
    if not isinstance(absorbers_data, Sequence) or isinstance(absorbers_data, str):
        raise ConfigError("absorbers: expected a list of absorbers")
    absorbers = []
    for p, item in enumerate(absorbers_data):
        key = f"absorbers[{p}]"
        item = check_mapping(item, key)
        check_keys(item, key, _ABSORBER_REQUIRED, _ABSORBER_OPTIONAL)
        values = _numbers(item, key, _ABSORBER_REQUIRED + _ABSORBER_OPTIONAL)
        try:
            absorbers.append(Absorber(**values))
        except ConfigError as exc:
            raise ConfigError(str(exc).replace("absorber.", f"{key}.", 1)) from None

    lift_data = check_mapping(data.get("lift", {}), "lift")
    check_keys(lift_data, "lift", (), ("model", "q0"))
    lift_kwargs: dict[str, Any] = _numbers(lift_data, "lift", ("q0",))
    if "model" in lift_data:
        lift_kwargs["model"] = lift_data["model"]

    mode = data.get("mode", 1)
    return System(
        cable=Cable(**_numbers(cable, "cable", _CABLE_KEYS)),
        wake=Wake(**_numbers(wake, "wake", _WAKE_KEYS)),
        absorbers=tuple(absorbers),
        scaling=Scaling(**scaling_kwargs),
        lift=Lift(**lift_kwargs),
        mode=mode,
    )


_ABSORBER_PATH = re.compile(r"^absorbers(?:\[(\d+)\])?\.(\w+)$")


def with_override(system: System, path: str, value: Any, *, key: str | None = None) -> System:
    """Return ``system`` with the parameter at dotted ``path`` set to ``value``.

    Parameters
    ----------
    system : System
        The base set (unchanged).
    path : str
        ``"cable.s"``, ``"wake.G"``, ``"lift.q0"``, ``"lift.model"``, ``"scaling.epsilon"``,
        ``"mode"``, ``"absorbers.gamma"`` (all absorbers; a list value sets each in order) or
        ``"absorbers[1].k"``.
    value : number, str or list
        New value(s); arithmetic strings are evaluated (except for ``"lift.model"``, which
        takes ``"wake"`` or ``"sinusoidal"``).
    key : str, optional
        Name used in error messages (defaults to ``path``).
    """
    key = key or path
    if path == "mode":
        number = evaluate_number(value, key)
        if number != int(number):
            raise ConfigError(f"{key}: mode must be an integer, got {value!r}")
        try:
            return dataclasses.replace(system, mode=int(number))
        except ConfigError as exc:
            raise ConfigError(f"{key}: {exc}") from None
    if path == "lift.model":  # the one non-numeric override (paper Fig. 7: wake vs sinusoid)
        try:
            return dataclasses.replace(system, lift=dataclasses.replace(system.lift, model=value))
        except ConfigError as exc:
            raise ConfigError(f"{key}: {exc}") from None
    match = _ABSORBER_PATH.match(path)
    if match:
        index, name = match.group(1), match.group(2)
        if name not in _ABSORBER_REQUIRED + _ABSORBER_OPTIONAL:
            raise ConfigError(f"{key}: unknown absorber field {name!r}")
        absorbers = list(system.absorbers)
        if index is not None:
            p = int(index)
            if p >= len(absorbers):
                raise ConfigError(f"{key}: there are only {len(absorbers)} absorbers")
            targets = {p: value}
        elif isinstance(value, Sequence) and not isinstance(value, str):
            if len(value) != len(absorbers):
                raise ConfigError(f"{key}: expected {len(absorbers)} values, got {len(value)}")
            targets = dict(enumerate(value))
        else:
            targets = dict.fromkeys(range(len(absorbers)), value)
        for p, v in targets.items():
            number = evaluate_number(v, key)
            try:
                absorbers[p] = dataclasses.replace(absorbers[p], **{name: number})
            except ConfigError as exc:
                message = str(exc).replace("absorber.", f"absorbers[{p}].", 1)
                raise ConfigError(f"{key}: {message}") from None
        try:  # the System re-checks the ordering of the positions
            return dataclasses.replace(system, absorbers=tuple(absorbers))
        except ConfigError as exc:
            raise ConfigError(f"{key}: {exc}") from None
    group, _, name = path.partition(".")
    allowed = {"cable": _CABLE_KEYS, "wake": _WAKE_KEYS, "lift": ("q0",),
               "scaling": ("epsilon",)}
    if group not in allowed or name not in allowed[group]:
        raise ConfigError(f"{key}: unknown parameter path {path!r}")
    number = evaluate_number(value, key)
    try:
        part = dataclasses.replace(getattr(system, group), **{name: number})
    except ConfigError as exc:
        raise ConfigError(f"{key}: {exc}") from None
    return dataclasses.replace(system, **{group: part})


def _sigma_list(value: object, key: str) -> tuple[float, ...]:
    if isinstance(value, Sequence) and not isinstance(value, str):
        return tuple(evaluate_number(v, f"{key}[{i}]") for i, v in enumerate(value))
    return (evaluate_number(value, key),)


def _sweep(data: object, key: str, system: System) -> Sweep:
    data = check_mapping(data, key)
    check_keys(data, key, ("parameter", "values"), ("labels",))
    values = data["values"]
    if not isinstance(values, Sequence) or isinstance(values, str) or not values:
        raise ConfigError(f"{key}.values: expected a non-empty list")
    labels = data.get("labels", [])
    if labels and len(labels) != len(values):
        raise ConfigError(f"{key}.labels: expected {len(values)} labels, got {len(labels)}")
    sweep = Sweep(parameter=str(data["parameter"]), values=tuple(values),
                  labels=tuple(str(x) for x in labels))
    for i, value in enumerate(sweep.values):  # validate every value now, not at use
        with_override(system, sweep.parameter, value, key=f"{key}.values[{i}]")
    return sweep


def parameter_set_from_dict(data: Mapping[str, Any], *, source: str = "") -> ParameterSet:
    """Validate a whole parameter file (system, sweeps, panels, detunings).

    Raises
    ------
    ConfigError
        Naming the first offending key.
    """
    data = check_mapping(data, "<root>")
    check_keys(data, "", ("cable", "wake"), tuple(set(_SYSTEM_KEYS) | set(_META_KEYS)))
    system = system_from_dict({k: v for k, v in data.items() if k in _SYSTEM_KEYS})
    sweep = _sweep(data["sweep"], "sweep", system) if "sweep" in data else None
    sigma = _sigma_list(data["sigma"], "sigma") if "sigma" in data else ()
    sigma_range = None
    if "sigma_range" in data:
        pair = _sigma_list(data["sigma_range"], "sigma_range")
        if len(pair) != 2 or not pair[0] < pair[1]:
            raise ConfigError("sigma_range: expected [min, max] with min < max")
        sigma_range = (pair[0], pair[1])
    panels = []
    for i, item in enumerate(data.get("panels", []) or []):
        key = f"panels[{i}]"
        item = check_mapping(item, key)
        check_keys(item, key, ("label",), ("set", "sweep", "sigma"))
        overrides = tuple(check_mapping(item.get("set", {}), f"{key}.set").items())
        base = system
        for path, value in overrides:
            base = with_override(base, path, value, key=f"{key}.set.{path}")
        panels.append(Panel(
            label=str(item["label"]),
            overrides=overrides,
            sweep=_sweep(item["sweep"], f"{key}.sweep", base) if "sweep" in item else None,
            sigma=_sigma_list(item["sigma"], f"{key}.sigma") if "sigma" in item else (),
        ))
    return ParameterSet(
        name=str(data.get("name", Path(source).stem if source else "")),
        system=system,
        title=str(data.get("title", "")),
        caption=str(data.get("caption", "")),
        notes=str(data.get("notes", "")),
        sigma=sigma,
        sigma_range=sigma_range,
        sweep=sweep,
        panels=tuple(panels),
        source=source,
    )


def load_parameter_set(path: str | Path) -> ParameterSet:
    """Read and validate a YAML parameter file.

    Parameters
    ----------
    path : str or Path
        The YAML file, or the name of a shipped parameter set (``"paper/fig8"``; see
        :func:`vivgym.resources.resolve_config_path`).

    Raises
    ------
    ConfigError
        If the file is missing, is not valid YAML, or fails validation (the message names
        the file and the key).
    """
    path = Path(path)
    if not path.is_file():
        with contextlib.suppress(ConfigError):  # if not found: reported below, as given
            path = resolve_config_path(path, "paper")
    data = load_yaml(path)
    try:
        return parameter_set_from_dict(data if data is not None else {}, source=str(path))
    except ConfigError as exc:
        raise ConfigError(f"{path}: {exc}") from None
