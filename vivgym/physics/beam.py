"""The bare tensioned beam: wavenumbers and natural frequencies.

The linear operator of the conductor is ``Y'''' − 2 s² Y'' − ω² Y`` (paper Eq. 19a). It factors
as ``(D² + a²)(D² − b²)`` with

    a² = −s² + sqrt(s⁴ + ω²),    b² = s² + sqrt(s⁴ + ω²),    a b = ω,    b² − a² = 2 s²,

(paper Eq. 22 prints ``ω⁴`` under the root: a typo). ``a²`` is evaluated as ``ω²/b²`` so that it
keeps full precision when the tension dominates (``s² ≫ ω``).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["bare_count", "bare_frequency", "wavenumbers"]


def wavenumbers(omega: ArrayLike, s: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Return the trigonometric and hyperbolic wavenumbers ``(a, b)`` at frequency ``ω``.

    Parameters
    ----------
    omega : array_like
        Nondimensional circular frequency ``ω ≥ 0``.
    s : float
        Tension parameter.

    Returns
    -------
    a, b : ndarray
        ``a = sqrt(−s² + sqrt(s⁴+ω²))`` and ``b = sqrt(s² + sqrt(s⁴+ω²))``.
    """
    omega = np.asarray(omega, dtype=float)
    root = np.hypot(s * s, omega)
    b2 = s * s + root
    with np.errstate(invalid="ignore", divide="ignore"):
        a2 = np.where(b2 > 0.0, omega * omega / np.where(b2 > 0.0, b2, 1.0), 0.0)
    return np.sqrt(a2), np.sqrt(b2)


def bare_frequency(j: ArrayLike, s: float) -> NDArray[np.float64]:
    """Natural frequencies of the pinned tensioned beam, ``ω_j = jπ sqrt(j²π² + 2s²)``.

    Parameters
    ----------
    j : array_like of int
        Mode numbers ``j ≥ 1``.
    s : float
        Tension parameter.
    """
    kj = np.pi * np.asarray(j, dtype=float)
    return kj * np.sqrt(kj * kj + 2.0 * s * s)


def bare_count(omega: ArrayLike, s: float) -> NDArray[np.int64]:
    """Number of bare-beam natural frequencies strictly below ``ω``.

    ``ω_j < ω`` exactly when ``jπ < a(ω)``, so the count is ``ceil(a/π) − 1``.
    """
    a, _ = wavenumbers(omega, s)
    return np.maximum(np.ceil(a / np.pi) - 1.0, 0.0).astype(np.int64)
