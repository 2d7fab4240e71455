"""Stranded conductors: published data and the stiffnesses that follow from their stranding.

A conductor is concentric layers of round wires. Its axial stiffness is the sum over wires,
``EA = Σ E_w A_w`` (lay angles neglected, a few per cent stiffer than measured). Its bending
stiffness is not one number: with the wires free to slip on each other every wire bends about
its own axis, ``EI_min = Σ E_w π d_w⁴/64``; with them stuck the section bends as one,
``EI_max = Σ E_w (π d_w⁴/64 + A_w r_w²/2)`` (a wire at radius ``r`` in a layer of wires spread
round the circle contributes ``A r² cos²θ``, whose mean is ``A r²/2``). Real conductors sit
between the two, nearer ``EI_min`` at the large amplitudes of vibration (EPRI, *Transmission
Line Reference Book: Wind-Induced Conductor Motion* ("Orange Book"), 2nd ed., 2006, ch. 3).

Data (diameter, mass per length, rated tensile strength, stranding) are the manufacturers'
tables for ASTM B232 ACSR (e.g. Southwire, *Overhead Conductor Manual*, 2nd ed., 2007);
moduli: aluminium 1350-H19 wire 68.9 GPa, galvanised steel core wire 200 GPa.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

__all__ = ["CONDUCTORS", "MATCH_DIAMETER", "MATCH_MASS", "Conductor", "Layer", "conductor",
           "matching_conductor"]

E_ALUMINIUM = 68.9e9
E_STEEL = 200.0e9


@dataclass(frozen=True)
class Layer:
    """``count`` wires of diameter ``wire`` [m] and modulus ``modulus`` [Pa] with their
    centres at radius ``radius`` [m] (0 for a centre wire)."""

    count: int
    wire: float
    modulus: float
    radius: float

    @property
    def area(self) -> float:
        """Cross-section of the layer's wires [m²]."""
        return self.count * math.pi * self.wire**2 / 4.0


def _layers(core: tuple[int, ...], core_wire: float, outer: tuple[int, ...],
            outer_wire: float) -> tuple[Layer, ...]:
    """Concentric layers: the steel core (centre wire, then layers of 6, 12, …), then the
    aluminium layers, each touching the one below."""
    layers, radius, top = [], 0.0, 0.0
    for i, count in enumerate(core):
        radius = 0.0 if i == 0 else top + core_wire / 2.0
        layers.append(Layer(count, core_wire, E_STEEL, radius))
        top = radius + core_wire / 2.0
    for count in outer:
        radius = top + outer_wire / 2.0
        layers.append(Layer(count, outer_wire, E_ALUMINIUM, radius))
        top = radius + outer_wire / 2.0
    return tuple(layers)


@dataclass(frozen=True)
class Conductor:
    """A stranded conductor.

    Parameters
    ----------
    name : str
        Code word.
    diameter : float
        Overall diameter ``D`` [m] (published).
    mass : float
        Mass per length ``m`` [kg/m] (published).
    rts : float
        Rated tensile strength [N] (published).
    layers : tuple of Layer
        The stranding, centre first.
    source : str
        Where the published numbers come from.
    """

    name: str
    diameter: float
    mass: float
    rts: float
    layers: tuple[Layer, ...]
    source: str

    @property
    def ea(self) -> float:
        """Axial stiffness ``Σ E A`` of the wires [N]."""
        return sum(layer.modulus * layer.area for layer in self.layers)

    @property
    def ei_min(self) -> float:
        """Bending stiffness with the wires free to slip, ``Σ E π d⁴/64`` [N m²]."""
        return sum(layer.count * layer.modulus * math.pi * layer.wire**4 / 64.0
                   for layer in self.layers)

    @property
    def ei_max(self) -> float:
        """Bending stiffness with the wires stuck, ``Σ E (π d⁴/64 + A r²/2)`` [N m²]."""
        return self.ei_min + sum(layer.modulus * layer.area * layer.radius**2 / 2.0
                                 for layer in self.layers)

    @property
    def outer_wire(self) -> float:
        """Diameter of the outer layer's wires ``d`` [m] (the Poffenberger–Swart ``d``)."""
        return self.layers[-1].wire

    @property
    def outer_modulus(self) -> float:
        """Modulus of the outer layer's wires ``E`` [Pa]."""
        return self.layers[-1].modulus

    @property
    def stranded_diameter(self) -> float:
        """Diameter of the stranding's outer envelope [m] (checks the published ``D``)."""
        top = self.layers[-1]
        return 2.0 * (top.radius + top.wire / 2.0)


_TABLE = "ASTM B232 ACSR, manufacturer's table (Southwire Overhead Conductor Manual, 2007)"

_INCH = 0.0254
_LB_PER_KFT = 0.45359237 / 304.8
_LBF = 4.4482216152605

_CORES = {7: (1, 6), 19: (1, 6, 12)}
_ALUMINIUM = {26: (10, 16), 30: (12, 18), 54: (12, 18, 24), 84: (12, 18, 24, 30)}


def _acsr(name: str, kcmil: float, aluminium: int, steel: int, aluminium_wire: float,
          steel_wire: float, diameter: float, mass: float, rts: float) -> Conductor:
    """An ACSR entry from the ASTM B232 table in its own units: wire and overall diameters
    [in], mass [lb/1000 ft], rated breaking strength [lbf]."""
    return Conductor(name, diameter * _INCH, mass * _LB_PER_KFT, rts * _LBF,
                     _layers(_CORES[steel], steel_wire * _INCH, _ALUMINIUM[aluminium],
                             aluminium_wire * _INCH),
                     f"ACSR {name.capitalize()} {kcmil:g} kcmil {aluminium}/{steel}; {_TABLE}")


CONDUCTORS: dict[str, Conductor] = {
    "linnet": _acsr("linnet", 336.4, 26, 7, 0.1137, 0.0884, 0.720, 463.0, 14100.0),
    "hawk": _acsr("hawk", 477.0, 26, 7, 0.1355, 0.1054, 0.858, 656.0, 19500.0),
    "grosbeak": _acsr("grosbeak", 636.0, 26, 7, 0.1564, 0.1216, 0.990, 874.0, 25000.0),
    "drake": Conductor("drake", 0.02814, 1.628, 140.0e3,
                       _layers((1, 6), 3.45e-3, (10, 16), 4.44e-3),
                       f"ACSR Drake 795 kcmil 26/7; {_TABLE}"),
    "condor": _acsr("condor", 795.0, 54, 7, 0.1214, 0.1214, 1.093, 1023.0, 28200.0),
    "cardinal": _acsr("cardinal", 954.0, 54, 7, 0.1329, 0.1329, 1.196, 1229.0, 33800.0),
    "falcon": _acsr("falcon", 1590.0, 54, 19, 0.1716, 0.1030, 1.545, 2044.0, 54500.0),
    "bluebird": _acsr("bluebird", 2156.0, 84, 19, 0.1602, 0.0961, 1.762, 2511.0, 60300.0),
}
"""The catalog (``conductor: {catalog: drake}`` in a line file), common ACSR from 336.4 to
2156 kcmil. Drake keeps the rounded SI values of the issue that set it (RTS 140 kN; the
table's 31,200 lbf is 138.8 kN). Drake's stranding gives ``EI_min`` = 43.9 N m², ``EI_max``
= 1598 N m² and ``EA`` = 4.08e7 N; every entry's stranding reproduces its published
diameter to 0.2 % and its mass to within the lay's 1–3 % (tested)."""


def conductor(name: str) -> Conductor:
    """The catalog entry ``name`` (case-insensitive)."""
    key = name.lower()
    if key not in CONDUCTORS:
        raise KeyError(f"no conductor {name!r} in the catalog (have: {', '.join(CONDUCTORS)})")
    return CONDUCTORS[key]


MATCH_DIAMETER, MATCH_MASS = 0.01, 0.02
"""Relative tolerances on ``D`` and ``m`` within which a conductor given by its numbers is
taken to be a catalog entry (:func:`matching_conductor`). The closest two entries, Drake and
Condor, differ by 1.4 % in ``D`` and 7 % in ``m``."""


def matching_conductor(diameter: float, mass: float) -> Conductor | None:
    """The catalog entry whose published ``D`` [m] and ``m`` [kg/m] are within
    :data:`MATCH_DIAMETER` and :data:`MATCH_MASS` of ``diameter`` and ``mass``, or ``None``.

    A line file may give a conductor by its numbers alone; the Poffenberger–Swart stress
    needs its outer wires, which such a file does not state. A conductor of the same overall
    diameter and mass as a catalog entry has that entry's stranding.
    """
    found = [c for c in CONDUCTORS.values()
             if abs(diameter / c.diameter - 1.0) <= MATCH_DIAMETER
             and abs(mass / c.mass - 1.0) <= MATCH_MASS]
    if not found:
        return None
    return min(found, key=lambda c: abs(diameter / c.diameter - 1.0)
               + abs(mass / c.mass - 1.0))
