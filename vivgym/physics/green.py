"""Green's function (receptance) of the pinned tensioned beam, exponentially scaled.

``H(x, y; ω)`` solves ``H'''' − 2 s² H'' − ω² H = δ(x − y)`` with ``H = H'' = 0`` at ``x = 0, 1``.
With the factorisation of :mod:`vivgym.physics.beam`,

    H = [ sin(a x<) sin(a(1−x>)) / (a sin a) − sinh(b x<) sinh(b(1−x>)) / (b sinh b) ] / (a² + b²)

where ``x< = min(x, y)``, ``x> = max(x, y)``. Its modal expansion is
``Σ_j 2 sin(jπx) sin(jπy) / (ω_j² − ω²)``. The hyperbolic ratio is evaluated as a sum of
decaying exponentials, so nothing overflows for large ``s`` or high modes.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from vivgym.physics.beam import wavenumbers

__all__ = ["receptance"]


def _sinh_ratio(b: NDArray, u: NDArray, v: NDArray) -> NDArray:
    """``sinh(b u) sinh(b v) / sinh(b)`` for ``u, v ≥ 0``, ``u + v ≤ 1``, without overflow."""
    num = (np.exp(b * (u + v - 1.0)) - np.exp(b * (u - v - 1.0))
           - np.exp(b * (v - u - 1.0)) + np.exp(-b * (u + v + 1.0)))
    return num / (-2.0 * np.expm1(-2.0 * b))


def receptance(omega: ArrayLike, s: float, x: ArrayLike, y: ArrayLike) -> NDArray[np.float64]:
    """Point receptance matrix ``H(x_i, y_j; ω)`` of the bare pinned beam.

    Parameters
    ----------
    omega : array_like
        Frequencies ``ω > 0``, shape ``(W,)`` (or scalar).
    s : float
        Tension parameter.
    x, y : array_like
        Points in [0, 1], shapes ``(P,)`` and ``(Q,)``.

    Returns
    -------
    ndarray, shape (W, P, Q)
        Displacement at ``x_i`` per unit point force at ``y_j``.
    """
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    a, b = wavenumbers(omega, s)
    a = a[:, None, None]
    b = b[:, None, None]
    x = np.asarray(x, dtype=float)[None, :, None]
    y = np.asarray(y, dtype=float)[None, None, :]
    lo = np.minimum(x, y)
    hi = np.maximum(x, y)
    trig = np.sin(a * lo) * np.sin(a * (1.0 - hi)) / (a * np.sin(a))
    hyp = _sinh_ratio(b, lo, 1.0 - hi) / b
    return (trig - hyp) / (a * a + b * b)
