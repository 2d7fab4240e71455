"""A real line in SI units: the conductor, the span, its tension and the wind.

A line file (YAML, validated here; every key below, nothing else)::

    conductor: {catalog: drake}        # or {diameter: 0.02814, mass: 1.628, ei: 44.0,
                                       #     ea: 3.9e7, rts: 140000}; catalog keys may be
                                       #     overridden one by one, e.g. {catalog: drake, ei: 1600}
    span: 300.0                        # m
    tension: {fraction_rts: 0.20}      # or {newtons: 28000}
    wind: {speed: 3.0, strouhal: 0.2, air_density: 1.204}   # m/s, -, kg/m³
    self_damping: {k: 1.864, l: 2.44, m: 5.63, n: 2.76}    # P_d = k y^l f^m / T^n (optional)
    wake: {lift_coefficient: 0.3, van_der_pol: 0.3, coupling: acceleration,
           acceleration_coupling: 12.0, velocity_coupling: 0.2, drag_coefficient: 0.7}

The conductor block may also give ``wire_diameter`` and ``wire_modulus`` (outer wires, for the
bending stress; a catalog conductor has them, and a conductor given by its numbers takes those
of the catalog entry of the same ``D`` and ``m``,
:func:`vivgym.lines.catalog.matching_conductor`). ``self_damping``: Noiseux's (1991) exponents
by default and ``k = D[mm]/sqrt(m[kg/m]·RTS[kN])`` (:mod:`vivgym.lines.energy_balance`); an
optional ``ratio`` fixes the dynamic models' modal damping ratio instead (by default they use
the power law's equivalent viscous ratio at their own amplitude, :mod:`vivgym.lines.model`).
``wake``: the wake oscillator of the dynamic models (:mod:`vivgym.lines.model`; every key
optional, defaults above): ``C_L0``, Facchinetti's ``ε``, the coupling form and its constant,
and the drag coefficient of the fluid damping.

A catalog conductor's ``ei`` defaults to its ``EI_min`` (wires free to slip: the stiffness of
a vibrating conductor, :mod:`vivgym.lines.catalog`) and its ``ea`` to the wires' ``Σ E A``.
``dampers``: Stockbridge dampers, each a clamp mass and suspended branches
(:mod:`vivgym.lines.dampers`); they enter the modes and the energy balance.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from vivgym.errors import ConfigError
from vivgym.lines.catalog import CONDUCTORS, E_ALUMINIUM, matching_conductor
from vivgym.lines.dampers import parse_dampers
from vivgym.validation import check_keys, check_mapping, check_number
from vivgym.yamlio import load_yaml

__all__ = ["LIMITS", "MAX_TENSION_PARAMETER", "WAKE_DEFAULTS", "Line", "line_from_dict",
           "load_line"]

LIMITS: dict[str, tuple[float, float]] = {
    "conductor.diameter": (1e-3, 0.2), "conductor.mass": (0.01, 50.0),
    "conductor.ei": (1e-3, 1e7), "conductor.ea": (1e3, 1e10), "conductor.rts": (1e2, 1e8),
    "conductor.wire_diameter": (1e-4, 0.05), "conductor.wire_modulus": (1e9, 1e12),
    "self_damping.k": (0.0, 1e6), "self_damping.l": (0.5, 5.0),
    "self_damping.m": (0.5, 10.0), "self_damping.n": (0.0, 10.0),
    "span": (1.0, 5000.0), "tension.newtons": (1.0, 1e8),
    "wind.speed": (0.05, 50.0), "wind.strouhal": (0.05, 0.5), "wind.air_density": (0.5, 2.0),
    "self_damping.ratio": (0.0, 0.5), "wake.lift_coefficient": (0.01, 2.0),
    "wake.van_der_pol": (0.01, 2.0), "wake.acceleration_coupling": (0.0, 100.0),
    "wake.velocity_coupling": (0.0, 100.0), "wake.drag_coefficient": (0.0, 5.0)}
"""Bounds (inclusive) of every number of a line file, SI units; ``tension.fraction_rts`` is
in ``(0, 1)``."""

MAX_TENSION_PARAMETER = 1.0e6
"""Largest ``s = L sqrt(H/(2 EI))`` accepted (the mode solver is checked to there)."""


@dataclass(frozen=True)
class Line:
    """A conductor span in SI units.

    Attributes
    ----------
    diameter : float
        Conductor diameter ``D`` [m].
    mass : float
        Mass per length ``m`` [kg/m].
    ei : float
        Bending stiffness ``EI`` [N m²].
    ea : float
        Axial stiffness ``EA`` [N].
    rts : float
        Rated tensile strength [N].
    span : float
        Span length ``L`` [m].
    tension : float
        Horizontal tension ``H`` [N].
    wind_speed : float
        Wind speed ``U`` [m/s].
    strouhal : float
        Strouhal number ``St`` [-]: vortices shed at ``f_s = St U / D``.
    air_density : float
        ``ρ`` [kg/m³].
    conductor : str
        Catalog name, or ``""`` for a conductor given by its numbers.
    wire_diameter : float or None
        Outer wires' diameter ``d`` [m] (the bending stress needs it).
    wire_modulus : float
        Outer wires' modulus ``E`` [Pa].
    wire_source : str
        Where ``wire_diameter`` and ``wire_modulus`` come from: ``"line file"``,
        ``"catalog"`` (``conductor.catalog``), ``"matched NAME"`` (a conductor given by its
        numbers whose ``D`` and ``m`` match catalog entry ``NAME``,
        :func:`vivgym.lines.catalog.matching_conductor`) or ``""`` (none: no stress).
    self_damping : tuple
        ``(k, l, m, n)`` of the power law ``P_d = k y^l f^m / T^n`` [W/m; y in m, f in Hz,
        T in kN] (:mod:`vivgym.lines.energy_balance`).
    dampers : tuple of Damper
        Stockbridge dampers (:mod:`vivgym.lines.dampers`).
    damping_ratio : float or None
        Fixed modal damping ratio of the dynamic models (``None``: from the power law).
    lift_coefficient, van_der_pol : float
        ``C_L0`` and Facchinetti's ``ε = G C_L0²`` of the wake oscillator.
    coupling : str
        ``"acceleration"`` or ``"velocity"``: how the cable drives the wake.
    acceleration_coupling, velocity_coupling : float
        Facchinetti's ``A`` (acceleration form) and the paper-form ``F̄`` (velocity form).
    drag_coefficient : float
        ``C_D`` of the fluid damping ``C_D ρ U D/2`` per unit velocity and length (0.7:
        calibrated on Griffin's curve, :mod:`vivgym.lines.griffin`).
    """

    diameter: float
    mass: float
    ei: float
    ea: float
    rts: float
    span: float
    tension: float
    wind_speed: float = 3.0
    strouhal: float = 0.2
    air_density: float = 1.204
    conductor: str = ""
    wire_diameter: float | None = None
    wire_modulus: float = E_ALUMINIUM
    wire_source: str = ""
    self_damping: tuple[float, float, float, float] = (0.0, 2.44, 5.63, 2.76)
    dampers: tuple = ()
    damping_ratio: float | None = None
    lift_coefficient: float = 0.3
    van_der_pol: float = 0.3
    coupling: str = "acceleration"
    acceleration_coupling: float = 12.0
    velocity_coupling: float = 0.2
    drag_coefficient: float = 0.7

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def _conductor(block: object) -> dict[str, Any]:
    data = dict(check_mapping(block, "conductor"))
    numbers = ("diameter", "mass", "ei", "ea", "rts")
    wire = ("wire_diameter", "wire_modulus")
    check_keys(data, "conductor", optional=("catalog", *numbers, *wire))
    out: dict[str, Any] = {"conductor": ""}
    if "catalog" in data:
        name = str(data.pop("catalog")).lower()
        if name not in CONDUCTORS:
            raise ConfigError(f"conductor.catalog: no conductor {name!r} (have: "
                              f"{', '.join(CONDUCTORS)})")
        entry = CONDUCTORS[name]
        out.update(conductor=name, diameter=entry.diameter, mass=entry.mass,
                   ei=entry.ei_min, ea=entry.ea, rts=entry.rts, wire_diameter=entry.outer_wire,
                   wire_modulus=entry.outer_modulus, wire_source="catalog")
    missing = [k for k in numbers if k not in data and k not in out]
    if missing:
        raise ConfigError(f"conductor: missing {', '.join(missing)} (or give catalog: NAME)")
    for name in numbers:
        value = data.get(name, out.get(name))
        low, high = LIMITS[f"conductor.{name}"]
        out[name] = check_number(value, f"conductor.{name}", low, high)
    if "wire_diameter" in data:
        out["wire_source"] = "line file"
    elif not out["conductor"]:
        match = matching_conductor(out["diameter"], out["mass"])
        if match is not None:
            out.update(wire_diameter=match.outer_wire, wire_modulus=match.outer_modulus,
                       wire_source=f"matched {match.name}")
    for name in wire:
        if name in data:
            out[name] = check_number(data[name], f"conductor.{name}",
                                     *LIMITS[f"conductor.{name}"])
    return out


WAKE_DEFAULTS: dict[str, Any] = {
    "lift_coefficient": 0.3, "van_der_pol": 0.3, "coupling": "acceleration",
    "acceleration_coupling": 12.0, "velocity_coupling": 0.2, "drag_coefficient": 0.7}
"""Defaults of the line file's ``wake`` block (sources: :mod:`vivgym.lines.model`)."""


def _wake(block: object) -> dict[str, Any]:
    data = check_mapping(block, "wake")
    check_keys(data, "wake", optional=tuple(WAKE_DEFAULTS))
    out = {}
    for name, value in WAKE_DEFAULTS.items():
        if name == "coupling":
            form = data.get(name, value)
            if form not in ("acceleration", "velocity"):
                raise ConfigError(f"wake.coupling: must be 'acceleration' or 'velocity', "
                                  f"got {form!r}")
            out[name] = form
        else:
            out[name] = check_number(data.get(name, value), f"wake.{name}",
                                     *LIMITS[f"wake.{name}"])
    return out


def _self_damping(block: object, conductor: dict[str, Any]) -> tuple[float, ...]:
    """``(k, l, m, n)``; ``k`` defaults to ``D[mm]/sqrt(m[kg/m] RTS[kN])``."""
    data = dict(check_mapping(block, "self_damping"))
    data.pop("ratio", None)
    check_keys(data, "self_damping", optional=("k", "l", "m", "n"))
    k = conductor["diameter"] * 1e3 / (conductor["mass"] * conductor["rts"] * 1e-3) ** 0.5
    defaults = {"k": k, "l": 2.44, "m": 5.63, "n": 2.76}
    return tuple(check_number(data.get(name, value), f"self_damping.{name}",
                              *LIMITS[f"self_damping.{name}"])
                 for name, value in defaults.items())


def _tension(block: object, rts: float) -> float:
    data = check_mapping(block, "tension")
    check_keys(data, "tension", optional=("fraction_rts", "newtons"))
    if len(data) != 1:
        raise ConfigError("tension: give exactly one of fraction_rts, newtons")
    if "fraction_rts" in data:
        fraction = check_number(data["fraction_rts"], "tension.fraction_rts", 0.0, 1.0,
                                low_open=True, high_open=True)
        return fraction * rts
    return check_number(data["newtons"], "tension.newtons", LIMITS["tension.newtons"][0],
                        rts, high_open=True)


def line_from_dict(data: object, source: str = "line") -> Line:
    """A validated :class:`Line` from a mapping (a line file's content)."""
    try:
        data = check_mapping(data, "")
        check_keys(data, "", required=("conductor", "span", "tension"),
                   optional=("wind", "self_damping", "dampers", "wake"))
        conductor = _conductor(data["conductor"])
        span = check_number(data["span"], "span", *LIMITS["span"])
        tension = _tension(data["tension"], conductor["rts"])
        wind = dict(check_mapping(data.get("wind", {}), "wind"))
        check_keys(wind, "wind", optional=("speed", "strouhal", "air_density"))
        defaults = {"speed": 3.0, "strouhal": 0.2, "air_density": 1.204}
        values = {k: check_number(wind.get(k, v), f"wind.{k}", *LIMITS[f"wind.{k}"])
                  for k, v in defaults.items()}
        damping = _self_damping(data.get("self_damping", {}), conductor)
        ratio = check_mapping(data.get("self_damping", {}), "self_damping").get("ratio")
        if ratio is not None:
            ratio = check_number(ratio, "self_damping.ratio", *LIMITS["self_damping.ratio"],
                                 low_open=True)
        wake = _wake(data.get("wake", {}))
        dampers = parse_dampers(data.get("dampers", []), span)
        line = Line(span=span, tension=tension, wind_speed=values["speed"],
                    strouhal=values["strouhal"], air_density=values["air_density"],
                    self_damping=damping, dampers=dampers, damping_ratio=ratio, **wake,
                    **conductor)
        from vivgym.lines.modes import tension_parameter

        s = tension_parameter(line)
        if s > MAX_TENSION_PARAMETER:
            raise ConfigError(f"span, tension, conductor.ei: the tension parameter s = L "
                              f"sqrt(H/(2 EI)) = {s:.3g} exceeds {MAX_TENSION_PARAMETER:g}")
    except ConfigError as exc:
        raise ConfigError(f"{source}: {exc}") from None
    return line


def load_line(path: str | Path) -> Line:
    """The :class:`Line` of a line file (module docstring); errors name the file and key."""
    from vivgym.resources import resolve_config_path

    source = resolve_config_path(path, "lines")
    return line_from_dict(load_yaml(source), str(source))
