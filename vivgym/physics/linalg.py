"""Small dense linear algebra compiled with numba, shared by the ROM's and the slow flow's
integrators: a batched matrix exponential (scaling and squaring with a Taylor series, free of
BLAS so that it runs inside numba's threads) and a 3 × 3 solve.
"""

from __future__ import annotations

import numba
import numpy as np
from numpy.typing import NDArray

__all__ = [
    "expm_batch",
    "solve3",
]


@numba.njit(cache=True)
def _matmul(a: NDArray, b: NDArray, out: NDArray) -> None:
    d = a.shape[0]
    for i in range(d):
        for j in range(d):
            acc = 0.0
            for k in range(d):
                acc += a[i, k] * b[k, j]
            out[i, j] = acc


@numba.njit(cache=True)
def expm_batch(a: NDArray) -> NDArray:
    """``exp(A)`` of each matrix of ``a`` (shape ``(B, d, d)``) by scaling and squaring with a
    degree-18 Taylor polynomial after scaling to ``‖A‖₁ ≤ 1/2``.

    The truncation error is below ``(1/2)^19/19! ≈ 1.6e-23`` relative before squaring, so the
    result agrees with :func:`scipy.linalg.expm` to round-off (tested). Written in plain loops
    so that no BLAS thread pool is woken: on few cores, OpenBLAS threads spinning beside
    numba's slowed the ROM environment sixteen-fold.
    """
    batch, d = a.shape[0], a.shape[1]
    out = np.empty_like(a)
    term = np.empty((d, d))
    work = np.empty((d, d))
    for m in range(batch):
        norm = 0.0
        for j in range(d):
            col = 0.0
            for i in range(d):
                col += abs(a[m, i, j])
            norm = max(norm, col)
        squarings = 0
        while norm > 0.5:
            norm *= 0.5
            squarings += 1
        scale = 0.5 ** squarings
        # Horner: E = I + A(I + A/2(I + A/3(… )))
        result = np.eye(d)
        for n in range(18, 0, -1):
            _matmul(a[m], result, work)
            for i in range(d):
                for j in range(d):
                    term[i, j] = work[i, j] * scale / n + (1.0 if i == j else 0.0)
            result[:, :] = term
        for _ in range(squarings):
            _matmul(result, result, work)
            result[:, :] = work
        out[m] = result
    return out


@numba.njit(cache=True)
def solve3(m: NDArray, rhs: NDArray, out: NDArray) -> None:
    """``out = m⁻¹ rhs`` for a 3×3 ``m`` (Cramer's rule; ``m = I/(γh) − J`` is well
    conditioned)."""
    c00 = m[1, 1] * m[2, 2] - m[1, 2] * m[2, 1]
    c01 = m[1, 2] * m[2, 0] - m[1, 0] * m[2, 2]
    c02 = m[1, 0] * m[2, 1] - m[1, 1] * m[2, 0]
    det = m[0, 0] * c00 + m[0, 1] * c01 + m[0, 2] * c02
    c10 = m[0, 2] * m[2, 1] - m[0, 1] * m[2, 2]
    c11 = m[0, 0] * m[2, 2] - m[0, 2] * m[2, 0]
    c12 = m[0, 1] * m[2, 0] - m[0, 0] * m[2, 1]
    c20 = m[0, 1] * m[1, 2] - m[0, 2] * m[1, 1]
    c21 = m[0, 2] * m[1, 0] - m[0, 0] * m[1, 2]
    c22 = m[0, 0] * m[1, 1] - m[0, 1] * m[1, 0]
    r0, r1, r2 = rhs[0], rhs[1], rhs[2]
    out[0] = (c00 * r0 + c10 * r1 + c20 * r2) / det
    out[1] = (c01 * r0 + c11 * r1 + c21 * r2) / det
    out[2] = (c02 * r0 + c12 * r1 + c22 * r2) / det
