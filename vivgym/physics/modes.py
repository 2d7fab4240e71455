"""Exact linear modes of the conductor with absorbers (paper Eqs. 19–22).

On each segment between absorbers ``Y = C1 sin aξ + C2 cos aξ + C3 sinh bξ + C4 cosh bξ``;
the ends are pinned; ``Y, Y', Y''`` are continuous at each ``ξ_p`` and

    Y'''(ξ_p⁻) − Y'''(ξ_p⁺) = z_p(ω) Y(ξ_p),    z_p = −ω² α1p + k_p (1 − Ψ_p),
    Ψ_p = k_p / (k_p − α2p ω²),

so that the suspended mass moves as ``v_p = Ψ_p Y(ξ_p) y``.

**Frequencies** are found by counting, not by hunting sign changes of a determinant. By
Sylvester's law of inertia applied to the dynamic stiffness of the whole system (bare beam,
point impedances, suspended masses), the number of natural frequencies below ``ω`` is

    N(ω) = N_bare(ω) + #{p : α2p ω² > k_p} + pos(Z⁻¹ + H(ω)) − pos(Z),

with ``H`` the receptance of the bare beam at the absorber points (:mod:`.green`),
``Z = diag(z_p)`` and ``pos`` the number of positive eigenvalues. ``N`` is a step function
that rises by one at every natural frequency, whatever the poles of ``Ψ_p`` or of ``H``, so
bisection on it can neither miss nor invent a root. Absorbers with ``k_p = 0`` (energy sinks)
add a zero-frequency mode each, which is not reported.

**Mode shapes** are the null vectors of the ``4(n+1)`` boundary/continuity matrix of the paper,
written in the bounded local basis ``sin aT, cos aT, e^{−bT}, e^{−b(ℓ−T)}`` (``T`` the local
coordinate, ``ℓ`` the segment length) with rows scaled by ``b^m`` for an ``m``-th derivative, so
that it stays well conditioned for ``s`` in the thousands and modes in the hundreds.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from vivgym.params import Absorber
from vivgym.physics.beam import bare_count, bare_frequency, wavenumbers
from vivgym.physics.green import receptance

__all__ = [
    "ModeShape",
    "absorber_impedance",
    "characteristic_matrix",
    "frequency_count",
    "mode_shape",
    "natural_frequencies",
    "sine_mode",
]


def _arrays(absorbers: tuple[Absorber, ...]) -> tuple[NDArray, ...]:
    xi = np.array([a.xi for a in absorbers], dtype=float)
    a1 = np.array([a.alpha1 for a in absorbers], dtype=float)
    a2 = np.array([a.alpha2 for a in absorbers], dtype=float)
    k = np.array([a.k for a in absorbers], dtype=float)
    return xi, a1, a2, k


def absorber_impedance(omega: ArrayLike, absorbers: tuple[Absorber, ...]) -> NDArray:
    """Point dynamic stiffness ``z_p(ω) = −ω² α1p − k_p α2p ω² / (k_p − α2p ω²)``.

    This equals ``−ω² α1p + k_p (1 − Ψ_p)``; the cable feels the force ``−z_p Y(ξ_p)``.

    Returns
    -------
    ndarray, shape (W, n)
    """
    omega = np.atleast_1d(np.asarray(omega, dtype=float))[:, None]
    _, a1, a2, k = _arrays(absorbers)
    w2 = omega * omega
    with np.errstate(divide="ignore", invalid="ignore"):
        return -w2 * a1 - k * a2 * w2 / (k - a2 * w2)


def frequency_count(omega: ArrayLike, s: float, absorbers: tuple[Absorber, ...]) -> NDArray:
    """Number of natural frequencies (including zero-frequency modes) below ``ω > 0``.

    Parameters
    ----------
    omega : array_like
        Frequencies, shape ``(W,)``.
    s : float
        Tension parameter.
    absorbers : tuple of Absorber
        The attached absorbers.

    Returns
    -------
    ndarray of int, shape (W,)
    """
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    count = bare_count(omega, s)
    if not absorbers:
        return count
    xi, _, a2, k = _arrays(absorbers)
    count = count + np.sum(a2[None, :] * omega[:, None] ** 2 > k[None, :], axis=1)
    z = absorber_impedance(omega, absorbers)
    # An absorber with z_p = 0 exactly exerts no force: decouple it by an identity row and
    # column, whose +1 eigenvalue is cancelled in pos_z. At a pole of Ψ_p, z_p = ±inf and
    # 1/z_p = 0, which is the correct limit.
    inactive = z == 0.0
    with np.errstate(divide="ignore"):
        zinv = np.where(inactive, 1.0, 1.0 / np.where(inactive, 1.0, z))
    coupled = ~(inactive[:, :, None] | inactive[:, None, :])
    eye = np.eye(len(absorbers))[None, :, :]
    matrix = np.where(coupled, receptance(omega, s, xi, xi), 0.0) + zinv[:, :, None] * eye
    pos_a = np.sum(np.linalg.eigvalsh(matrix) > 0.0, axis=1)
    pos_z = np.sum(z > 0.0, axis=1) + np.sum(inactive, axis=1)
    return count + pos_a - pos_z


def natural_frequencies(s: float, absorbers: tuple[Absorber, ...], count: int, *,
                        iterations: int = 200) -> NDArray[np.float64]:
    """The lowest ``count`` nonzero natural frequencies of the cable with absorbers.

    Parameters
    ----------
    s : float
        Tension parameter ``s ≥ 0``.
    absorbers : tuple of Absorber
        The absorbers (``k_p``, ``α1p``, ``α2p``, ``ξ_p`` matter; ``γ_p`` and ``c_p`` do not).
    count : int
        How many frequencies, ``count ≥ 1``.
    iterations : int
        Upper bound on bisection steps; bisection stops at machine resolution.

    Returns
    -------
    ndarray, shape (count,)
        Ascending ``ω_1 ≤ … ≤ ω_count`` (repeated if a frequency is multiple).
    """
    if count < 1:
        raise ValueError(f"count: must be >= 1, got {count}")
    absorbers = tuple(absorbers)
    zero_modes = sum(1 for a in absorbers if a.k == 0.0)
    targets = zero_modes + np.arange(1, count + 1)
    hi_value = float(bare_frequency(count + len(absorbers) + 1, s)) * 1.01 + 1.0
    while frequency_count([hi_value], s, absorbers)[0] < targets[-1]:
        hi_value *= 2.0
    lo = np.zeros(count)
    hi = np.full(count, hi_value)
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        if np.all((mid <= lo) | (mid >= hi)):
            break
        below = frequency_count(mid, s, absorbers) >= targets  # root at or below mid
        hi = np.where(below, mid, hi)
        lo = np.where(below, lo, mid)
    return 0.5 * (lo + hi)


def _basis(a: float, b: float, ell: float, t: NDArray, order: int) -> NDArray:
    """Local basis ``sin aT, cos aT, e^{-bT}, e^{-b(ℓ-T)}`` differentiated ``order`` times and
    divided by ``b**order``; shape ``t.shape + (4,)``."""
    t = np.asarray(t, dtype=float)
    ratio = (a / b) ** order if b > 0 else 0.0
    phase = order * np.pi / 2.0
    return np.stack([
        ratio * np.sin(a * t + phase),
        ratio * np.cos(a * t + phase),
        (-1.0) ** order * np.exp(-b * t),
        np.exp(-b * (ell - t)),
    ], axis=-1)


def _segments(absorbers: tuple[Absorber, ...]) -> NDArray:
    return np.concatenate([[0.0], [a.xi for a in absorbers], [1.0]])


def characteristic_matrix(omega: float, s: float, absorbers: tuple[Absorber, ...]) -> NDArray:
    """The scaled ``4(n+1) × 4(n+1)`` matrix of Eq. 19 whose null vectors are mode shapes.

    Rows: ``Y = Y'' = 0`` at each end; at each absorber, continuity of ``Y, Y', Y''`` and the
    shear jump, each scaled to entries of order one.
    """
    absorbers = tuple(absorbers)
    n = len(absorbers)
    a, b = (float(v) for v in wavenumbers(omega, s))
    edges = _segments(absorbers)
    lengths = np.diff(edges)
    z = absorber_impedance(omega, absorbers)[0] if n else np.zeros(0)
    rows = np.zeros((4 * (n + 1), 4 * (n + 1)))
    rows[0, 0:4] = _basis(a, b, lengths[0], 0.0, 0)
    rows[1, 0:4] = _basis(a, b, lengths[0], 0.0, 2)
    rows[2, 4 * n:] = _basis(a, b, lengths[n], lengths[n], 0)
    rows[3, 4 * n:] = _basis(a, b, lengths[n], lengths[n], 2)
    for p in range(n):
        left = slice(4 * p, 4 * p + 4)
        right = slice(4 * p + 4, 4 * p + 8)
        r0 = 4 + 4 * p
        for m in range(3):
            rows[r0 + m, left] = _basis(a, b, lengths[p], lengths[p], m)
            rows[r0 + m, right] = -_basis(a, b, lengths[p + 1], 0.0, m)
        # Y'''⁻ − Y'''⁺ − z Y⁺ = 0, divided by (b³ + |z|) so that the pole of Ψ stays finite
        scale = b ** 3 + (abs(z[p]) if np.isfinite(z[p]) else 0.0)
        zy = z[p] / scale if np.isfinite(z[p]) else 1.0
        third = b ** 3 / scale if np.isfinite(z[p]) else 0.0
        rows[r0 + 3, left] = third * _basis(a, b, lengths[p], lengths[p], 3)
        rows[r0 + 3, right] = (-third * _basis(a, b, lengths[p + 1], 0.0, 3)
                               - zy * _basis(a, b, lengths[p + 1], 0.0, 0))
    return rows


@dataclass(frozen=True)
class ModeShape:
    """A coupled linear mode ``Y(ξ)`` at frequency ``ω``, normalised to ``∫₀¹ Y² dξ = 1``.

    Attributes
    ----------
    omega : float
        Natural frequency ``ω_y``.
    s : float
        Tension parameter.
    a, b : float
        Wavenumbers at ``omega``.
    edges : ndarray, shape (n+2,)
        ``0, ξ_1, …, ξ_n, 1``.
    coefficients : ndarray, shape (n+1, 4)
        Local-basis coefficients of each segment (see :func:`characteristic_matrix`).
    residual : float
        Smallest over largest singular value of the characteristic matrix at ``omega``.
    """

    omega: float
    s: float
    a: float
    b: float
    edges: NDArray
    coefficients: NDArray
    residual: float

    def derivative(self, xi: ArrayLike, order: int = 0) -> NDArray[np.float64]:
        """``d^m Y/dξ^m`` at ``xi`` (``m = order`` in 0…3); the right-hand limit at a joint."""
        xi = np.asarray(xi, dtype=float)
        flat = xi.ravel()
        seg = np.clip(np.searchsorted(self.edges, flat, side="right") - 1, 0,
                      len(self.edges) - 2)
        out = np.empty_like(flat)
        lengths = np.diff(self.edges)
        for i in np.unique(seg):
            sel = seg == i
            t = flat[sel] - self.edges[i]
            basis = _basis(self.a, self.b, lengths[i], t, order)
            out[sel] = basis @ self.coefficients[i] * self.b ** order
        return out.reshape(xi.shape)

    def __call__(self, xi: ArrayLike) -> NDArray[np.float64]:
        """``Y(ξ)``."""
        return self.derivative(xi, 0)

    def quadrature(self, points: int = 16) -> tuple[NDArray, NDArray]:
        """Gauss–Legendre nodes and weights on [0, 1] resolving this mode.

        Panels are a quarter of the trigonometric wavelength ``2π/a`` wide, graded
        geometrically into the boundary layers of width ``~40/b`` at every joint.
        """
        nodes, weights = np.polynomial.legendre.leggauss(points)
        breaks: list[float] = []
        for left, right in zip(self.edges[:-1], self.edges[1:], strict=True):
            ell = right - left
            layer = min(0.5 * ell, 40.0 / self.b) if self.b > 0 else 0.5 * ell
            grades = layer * 0.5 ** np.arange(8)[::-1]
            width = np.pi / (2.0 * max(self.a, 1.0))
            inner = np.linspace(left + layer, right - layer,
                                max(1, int(np.ceil((ell - 2.0 * layer) / width))) + 1)
            breaks.extend([left, *(left + grades[:-1]), *inner, *(right - grades[::-1][1:])])
        breaks.append(float(self.edges[-1]))
        edges = np.unique(np.array(breaks))
        # no panel wider than a quarter wavelength, the graded ones in the layers included
        # (they reach 40/b, many wavelengths of a high mode when s is small)
        width = np.pi / (2.0 * max(self.a, 1.0))
        pieces = np.maximum(1, np.ceil(np.diff(edges) / width).astype(int))
        if np.any(pieces > 1):
            edges = np.concatenate([np.linspace(lo, hi, k + 1)[:-1] for lo, hi, k in
                                    zip(edges[:-1], edges[1:], pieces, strict=True)]
                                   + [edges[-1:]])
        mid = 0.5 * (edges[1:] + edges[:-1])
        half = 0.5 * np.diff(edges)
        x = (mid[:, None] + half[:, None] * nodes[None, :]).ravel()
        w = (half[:, None] * weights[None, :]).ravel()
        return x, w


def sine_mode(number: int, s: float) -> ModeShape:
    """Mode ``number`` of the cable without absorbers: exactly ``√2 sin(nπξ)`` (pinned ends,
    ``Y = Y'' = 0``, for any tension and bending stiffness), at ``ω = nπ sqrt(n²π² + 2s²)``."""
    if number < 1:
        raise ValueError(f"number: must be >= 1, got {number}")
    a = number * math.pi
    omega = float(bare_frequency(number, s))
    b = float(wavenumbers(omega, s)[1])
    return ModeShape(omega=omega, s=float(s), a=a, b=b, edges=np.array([0.0, 1.0]),
                     coefficients=np.array([[math.sqrt(2.0), 0.0, 0.0, 0.0]]), residual=0.0)


def mode_shape(omega: float, s: float, absorbers: tuple[Absorber, ...]) -> ModeShape:
    """The mode shape at a natural frequency ``omega``, with ``∫Y² = 1`` and ``Y'(0) > 0``.

    Parameters
    ----------
    omega : float
        A natural frequency from :func:`natural_frequencies`.
    s : float
        Tension parameter.
    absorbers : tuple of Absorber
        The absorbers.
    """
    absorbers = tuple(absorbers)
    a, b = (float(v) for v in wavenumbers(omega, s))
    matrix = characteristic_matrix(omega, s, absorbers)
    _, sing, vt = np.linalg.svd(matrix)
    coefficients = vt[-1].reshape(len(absorbers) + 1, 4)
    shape = ModeShape(omega=float(omega), s=float(s), a=a, b=b, edges=_segments(absorbers),
                      coefficients=coefficients, residual=float(sing[-1] / sing[0]))
    x, w = shape.quadrature()
    norm = np.sqrt(np.sum(w * shape(x) ** 2))
    sign = 1.0 if shape.derivative(0.0, 1) >= 0.0 else -1.0
    return ModeShape(omega=shape.omega, s=shape.s, a=a, b=b, edges=shape.edges,
                     coefficients=sign * coefficients / norm, residual=shape.residual)
