"""Stockbridge dampers on a real span, and their place in the paper's absorber model.

A Stockbridge damper is a clamp on the conductor carrying two (or more) suspended masses on
messenger cables: each suspended mass with its cable is a *branch* with its own resonance. In
a line file::

    dampers:
      - position: 1.2                  # m from the span's end
        clamp_mass: 0.8                # kg, moves with the conductor
        branches:                      # each: suspended mass [kg], resonance [Hz], damping ratio
          - {mass: 1.6, frequency: 9.0, damping_ratio: 0.05}
          - {mass: 1.0, frequency: 28.0, damping_ratio: 0.05}

A damper may instead name an entry of :data:`DAMPER_CATALOG`, ``{catalog: NAME, position:
1.2}``.

Each branch becomes one absorber of the model (:class:`vivgym.params.Absorber`) at
``ξ = position/L``: suspended mass ``α2 = M_b/(m L)``, stiffness ``k = α2 ω_b²`` and dashpot
``c = 2 ζ α2 ω_b`` with ``ω_b = 2π f_b T₀`` (``T₀ = L² sqrt(m/EI)``), so that its resonance is
``f_b`` and its damping ratio ``ζ``; the clamp mass is the first branch's in-span mass
``α1 = M_c/(m L)``. (Check: ``k = K L³/EI`` with ``K = M_b (2π f_b)²``, as the model scales
springs.)
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from vivgym.errors import ConfigError
from vivgym.params import Absorber
from vivgym.validation import check_keys, check_mapping, check_number

__all__ = ["DAMPER_CATALOG", "MAX_BRANCHES", "MAX_DAMPERS", "Branch", "Damper", "damper_power",
           "dynamic_stiffness", "model_absorbers", "parse_dampers"]

MAX_DAMPERS, MAX_BRANCHES = 20, 8


@dataclass(frozen=True)
class Branch:
    """A suspended mass [kg] on its messenger, with its resonance [Hz] and damping ratio."""

    mass: float
    frequency: float
    damping_ratio: float


@dataclass(frozen=True)
class Damper:
    """A damper at ``position`` [m] from the span's end, clamp mass [kg], its branches."""

    position: float
    clamp_mass: float
    branches: tuple[Branch, ...]


DAMPER_CATALOG: dict[str, dict] = {
    "generic_2r_medium": {
        "clamp_mass": 0.8,
        "branches": [{"mass": 1.6, "frequency": 9.0, "damping_ratio": 0.1},
                     {"mass": 1.0, "frequency": 28.0, "damping_ratio": 0.1}],
        "about": "two resonances (9 and 28 Hz) for conductors of 25-32 mm",
    },
    "generic_2r_large": {
        "clamp_mass": 1.0,
        "branches": [{"mass": 2.4, "frequency": 7.0, "damping_ratio": 0.1},
                     {"mass": 1.5, "frequency": 22.0, "damping_ratio": 0.1}],
        "about": "two resonances (7 and 22 Hz), heavier, for conductors of 30-40 mm",
    },
}
"""Generic Stockbridge dampers: a clamp and two branches. These are illustrative numbers of
the size and tuning of common two-resonance dampers, NOT a manufacturer's data; a real
damper's masses, resonances and damping come from its data sheet or a forced-response test
(IEEE Std 664), and go into a line file as ``clamp_mass`` and ``branches``."""


def parse_dampers(data: object, span: float) -> tuple[Damper, ...]:
    """Validated dampers of a line file's ``dampers`` list (errors name ``dampers[i]…``)."""
    if not isinstance(data, list):
        raise ConfigError("dampers: expected a list of {position, clamp_mass, branches}")
    if len(data) > MAX_DAMPERS:
        raise ConfigError(f"dampers: at most {MAX_DAMPERS}, got {len(data)}")
    out = []
    for i, block in enumerate(data):
        key = f"dampers[{i}]"
        block = dict(check_mapping(block, key))
        if "catalog" in block:
            check_keys(block, key, required=("catalog", "position"))
            name = block.pop("catalog")
            if name not in DAMPER_CATALOG:
                raise ConfigError(f"{key}.catalog: no damper {name!r} (have: "
                                  f"{', '.join(DAMPER_CATALOG)})")
            entry = DAMPER_CATALOG[name]
            block.update(clamp_mass=entry["clamp_mass"], branches=entry["branches"])
        check_keys(block, key, required=("position", "branches"), optional=("clamp_mass",))
        position = check_number(block["position"], f"{key}.position", 0.0, span,
                                low_open=True, high_open=True)
        clamp = check_number(block.get("clamp_mass", 0.0), f"{key}.clamp_mass", 0.0, 1000.0)
        branches = block["branches"]
        if not isinstance(branches, list) or not 1 <= len(branches) <= MAX_BRANCHES:
            raise ConfigError(f"{key}.branches: a list of 1 to {MAX_BRANCHES} "
                              "{mass, frequency, damping_ratio}")
        parsed = []
        for j, b in enumerate(branches):
            bkey = f"{key}.branches[{j}]"
            b = check_mapping(b, bkey)
            check_keys(b, bkey, required=("mass", "frequency"), optional=("damping_ratio",))
            parsed.append(Branch(
                check_number(b["mass"], f"{bkey}.mass", 0.0, 1000.0, low_open=True),
                check_number(b["frequency"], f"{bkey}.frequency", 0.0, 1000.0, low_open=True),
                check_number(b.get("damping_ratio", 0.0), f"{bkey}.damping_ratio", 0.0, 2.0)))
        out.append(Damper(position, clamp, tuple(parsed)))
    return tuple(out)


def model_absorbers(dampers: tuple[Damper, ...], span: float, mass: float, ei: float
                    ) -> tuple[Absorber, ...]:
    """The model's absorbers (one per branch, module docstring) of ``dampers`` on a span of
    length ``span`` [m], conductor mass ``mass`` [kg/m] and bending stiffness ``ei``."""
    t0 = span**2 * math.sqrt(mass / ei)
    out = []
    for d in dampers:
        for j, b in enumerate(d.branches):
            alpha2 = b.mass / (mass * span)
            omega = 2.0 * math.pi * b.frequency * t0
            out.append(Absorber(xi=d.position / span,
                                alpha1=d.clamp_mass / (mass * span) if j == 0 else 0.0,
                                alpha2=alpha2, k=alpha2 * omega**2, gamma=0.0,
                                c=2.0 * b.damping_ratio * alpha2 * omega))
    return tuple(out)


def dynamic_stiffness(damper: Damper, frequency: float) -> complex:
    """``S(ω)`` [N/m]: the force the conductor applies to the damper per unit displacement of
    the clamp, ``X e^{iωt}``. A branch (mass ``M``, spring ``K = M ω_b²``, dashpot
    ``C = 2 ζ M ω_b``) gives ``−(K + iωC) M ω² / (K + iωC − M ω²)``, the clamp ``−M_c ω²``."""
    omega = 2.0 * math.pi * frequency
    total = complex(-damper.clamp_mass * omega**2)
    for b in damper.branches:
        wb = 2.0 * math.pi * b.frequency
        spring = complex(b.mass * wb**2, omega * 2.0 * b.damping_ratio * b.mass * wb)
        total += -spring * b.mass * omega**2 / (spring - b.mass * omega**2)
    return total


def damper_power(damper: Damper, frequency: float, amplitude: float) -> float:
    """Mean power [W] the damper dissipates when its clamp moves ``amplitude`` [m, zero to
    peak] at ``frequency`` [Hz]: ``½ ω X² Im S(ω)``."""
    omega = 2.0 * math.pi * frequency
    return 0.5 * omega * amplitude**2 * dynamic_stiffness(damper, frequency).imag
