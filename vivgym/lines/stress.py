"""Bending near a clamp: the amplitude ``Y_b`` 89 mm from it and the Poffenberger–Swart stress.

Near a clamp (suspension clamp or damper clamp) a vibrating tensioned beam bends in a boundary
layer of length ``1/p``, ``p = sqrt(H/EI)``: in a mode of wavenumber ``k = 2π f sqrt(m/H)`` and
antinode amplitude ``y_max`` (zero to peak), the clamped-end shape is

    W(x) = y_max [sin kx − (k/p)(1 − e^{−px})]     (W(0) = W'(0) = 0, k ≪ p),

so that the bending amplitude peak to peak at ``x_b`` is ``Y_b = 2 |W(x_b)|`` and the largest
curvature, at the clamp, is ``W''(0) = −y_max k p``. The stress of an outer wire (diameter ``d``,
modulus ``E``) is the Poffenberger–Swart formula ``σ_a = K Y_b``,
``K = d E p² / (4 (e^{−p x_b} − 1 + p x_b))`` (EPRI Orange Book, Eq. 3.2-15; ``x_b`` = 89 mm by
the IEEE convention), which with the shape above equals ``π d E sqrt(m/EI) f y_max`` up to
``sin k x_b ≈ k x_b`` (tested).
"""

from __future__ import annotations

import math

__all__ = ["BENDING_POINT", "bending_amplitude", "clamp_stress", "poffenberger_swart"]

BENDING_POINT = 0.089
"""``x_b`` [m]: where ``Y_b`` is measured, 89 mm from the last point of contact (IEEE 1966)."""


def bending_amplitude(y_max: float, frequency: float, tension: float, mass: float, ei: float,
                      x_b: float = BENDING_POINT) -> float:
    """``Y_b`` [m, peak to peak] at ``x_b`` of a mode at ``frequency`` [Hz] with antinode
    amplitude ``y_max`` [m, zero to peak]."""
    k = 2.0 * math.pi * frequency * math.sqrt(mass / tension)
    p = math.sqrt(tension / ei)
    return 2.0 * abs(y_max * (math.sin(k * x_b) - (k / p) * (1.0 - math.exp(-p * x_b))))


def poffenberger_swart(y_b: float, tension: float, ei: float, wire: float, modulus: float,
                       x_b: float = BENDING_POINT) -> float:
    """``σ_a = K Y_b`` [Pa], ``K = d E p² / (4 (e^{−p x_b} − 1 + p x_b))``, ``p = sqrt(H/EI)``;
    ``wire`` is the outer wires' diameter ``d`` [m] and ``modulus`` their ``E`` [Pa]."""
    p = math.sqrt(tension / ei)
    return wire * modulus * p**2 / (4.0 * (math.exp(-p * x_b) - 1.0 + p * x_b)) * y_b


def clamp_stress(y_max: float, frequency: float, mass: float, ei: float, wire: float,
                 modulus: float) -> float:
    """``π d E sqrt(m/EI) f y_max`` [Pa]: the outer wire's stress from the curvature at the
    clamp, ``E (d/2) y_max k p``."""
    return math.pi * wire * modulus * math.sqrt(mass / ei) * frequency * y_max
