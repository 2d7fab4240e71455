"""Amplitude and frequency of a sampled oscillation, to high accuracy.

Samples of a coordinate ``u`` together with ``u̇`` and ``ü`` determine a quintic Hermite
interpolant on each sampling interval (error ``O(h⁶)``), so extrema and zero crossings are
located far more accurately than the sampling step, which is coarse (the fast integrator takes
~20 steps per period).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["extrema", "harmonic_envelope", "oscillation_amplitude", "zero_crossing_frequency"]

_GRID = np.linspace(0.0, 1.0, 129)


def _hermite_basis(t: NDArray) -> tuple[NDArray, ...]:
    """The six quintic Hermite basis polynomials on [0, 1] at ``t``: for ``u0, d0, s0, s1,
    d1, u1`` (values, first and second derivatives at the left and right ends)."""
    t2, t3 = t * t, t * t * t
    t4, t5 = t3 * t, t3 * t2
    return (1 - 10 * t3 + 15 * t4 - 6 * t5, t - 6 * t3 + 8 * t4 - 3 * t5,
            0.5 * (t2 - 3 * t3 + 3 * t4 - t5), 0.5 * (t3 - 2 * t4 + t5),
            -4 * t3 + 7 * t4 - 3 * t5, 10 * t3 - 15 * t4 + 6 * t5)


def _quintic_hermite(u0: NDArray, u1: NDArray, d0: NDArray, d1: NDArray, s0: NDArray,
                     s1: NDArray, t: NDArray) -> NDArray:
    """Interpolants of each interval (rows) at the common points ``t`` (columns).

    Derivatives are already scaled by ``h`` and ``h²``.
    """
    coefficients = (u0, d0, s0, s1, d1, u1)
    basis = _hermite_basis(t)
    return sum(c[:, None] * b[None, :] for c, b in zip(coefficients, basis, strict=True))


def _interp_at(u0: NDArray, u1: NDArray, d0: NDArray, d1: NDArray, s0: NDArray,
               s1: NDArray, s: NDArray) -> NDArray:
    """Each interval's interpolant at its own point ``s``."""
    coefficients = (u0, d0, s0, s1, d1, u1)
    return sum(c * b for c, b in zip(coefficients, _hermite_basis(s), strict=True))


def extrema(t: ArrayLike, u: ArrayLike, du: ArrayLike, ddu: ArrayLike
            ) -> tuple[NDArray, NDArray]:
    """Local maxima and minima of ``u(t)`` refined by quintic Hermite interpolation.

    Parameters
    ----------
    t : array_like, shape (m,)
        Uniformly spaced sample times.
    u, du, ddu : array_like, shape (m,)
        The coordinate and its first two time derivatives at ``t``.

    Returns
    -------
    maxima, minima : ndarray
        Values of the local maxima and minima found between samples.
    """
    t, u, du, ddu = (np.asarray(v, dtype=float) for v in (t, u, du, ddu))
    if len(t) < 2:
        return np.empty(0), np.empty(0)
    h = t[1] - t[0]
    change = np.nonzero(np.sign(du[:-1]) != np.sign(du[1:]))[0]
    if len(change) == 0:
        return np.empty(0), np.empty(0)
    i = change
    curve = _quintic_hermite(u[i], u[i + 1], h * du[i], h * du[i + 1], h * h * ddu[i],
                             h * h * ddu[i + 1], _GRID)
    is_max = du[i] > du[i + 1]
    return _vertex(curve[is_max]), -_vertex(-curve[~is_max])


def _vertex(rows: NDArray) -> NDArray:
    """Maximum of each row of finely sampled smooth curves, refined by the parabola through
    the largest sample and its neighbours."""
    if rows.size == 0:
        return np.empty(0)
    k = np.clip(np.argmax(rows, axis=1), 1, rows.shape[1] - 2)
    r = np.arange(rows.shape[0])
    left, mid, right = rows[r, k - 1], rows[r, k], rows[r, k + 1]
    curvature = left - 2.0 * mid + right
    with np.errstate(divide="ignore", invalid="ignore"):
        vertex = mid - 0.125 * (right - left) ** 2 / curvature
    return np.where(curvature < 0.0, np.maximum(vertex, rows.max(axis=1)), rows.max(axis=1))


def oscillation_amplitude(t: ArrayLike, u: ArrayLike, du: ArrayLike, ddu: ArrayLike) -> float:
    """Half the peak-to-peak excursion, ``(max u − min u)/2``, over the samples.

    Uses interpolated extrema; falls back to the sampled range when no extremum lies inside.
    """
    u_arr = np.asarray(u, dtype=float)
    maxima, minima = extrema(t, u, du, ddu)
    top = max(maxima.max(initial=-np.inf), u_arr.max())
    bottom = min(minima.min(initial=np.inf), u_arr.min())
    return 0.5 * float(top - bottom)


def zero_crossing_frequency(t: ArrayLike, u: ArrayLike, du: ArrayLike, ddu: ArrayLike
                            ) -> float:
    """Circular frequency from upward crossings of the mean of ``u``: ``2π (K−1)/(t_K − t_1)``.

    Crossing times are refined by bisection on the quintic Hermite interpolant. Returns NaN if
    fewer than two crossings are found.
    """
    t, u, du, ddu = (np.asarray(v, dtype=float) for v in (t, u, du, ddu))
    level = 0.5 * (u.max() + u.min())
    v = u - level
    up = np.nonzero((v[:-1] < 0.0) & (v[1:] >= 0.0))[0]
    if len(up) < 2:
        return float("nan")
    h = t[1] - t[0]
    lo = np.zeros(len(up))
    hi = np.ones(len(up))
    args = (v[up], v[up + 1], h * du[up], h * du[up + 1], h * h * ddu[up],
            h * h * ddu[up + 1])
    for _ in range(50):
        mid = 0.5 * (lo + hi)
        below = _interp_at(*args, mid) < 0.0
        lo = np.where(below, mid, lo)
        hi = np.where(below, hi, mid)
    times = t[up] + h * 0.5 * (lo + hi)
    return float(2.0 * np.pi * (len(times) - 1) / (times[-1] - times[0]))




def harmonic_envelope(u: ArrayLike, du: ArrayLike, omega: float) -> NDArray[np.float64]:
    """``sqrt(u² + (u̇/ω)²)``: the amplitude of a near-harmonic oscillation at ``ω`` from any
    single sample (smooth where decimated samples of ``u`` alias)."""
    return np.hypot(np.asarray(u, dtype=float), np.asarray(du, dtype=float) / omega)
