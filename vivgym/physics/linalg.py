"""Small linear algebra compiled with numba, shared by the ROM's and the slow flow's
integrators: a batched matrix exponential (scaling and squaring with a Taylor series, free of
BLAS so that it runs inside numba's threads), a 3 × 3 solve, and the sparse row sums of the
multi-mode ROM's kernels (:func:`sparse_rows`, :func:`sparse_row_dot`,
:func:`sparse_row_triple`).

Sparse rows are stored padded ("ELLPACK"): row ``i`` of a matrix with columns as the batch is
``Σ_r c[at[i, r], :] · x[rows[i, r], :]``, ``at`` the rows of the coefficient array holding the
nonzero entries and ``rows`` the state rows they multiply; every row has the same length, a
multiple of four, padded with a coefficient row of zeros. The sums run four entries at a time
with their indices held in scalars, so that the loop over the batch columns is a straight line
LLVM vectorises (it does not vectorise loops of eight or fewer columns, nor ones whose
indices it has to reload).
"""

from __future__ import annotations

import numba
import numpy as np
from numpy.typing import NDArray

__all__ = [
    "expm_batch",
    "solve3",
    "sparse_row_dot",
    "sparse_row_triple",
    "sparse_row_triple_shared",
    "sparse_rows",
]

GROUP = 4
"""Entries summed per pass of :func:`sparse_row_dot` and :func:`sparse_row_triple`; row lengths
are multiples of it."""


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


def sparse_rows(mask: NDArray, at: NDArray, rows: NDArray, zero: int
                ) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """Padded index tables of the nonzero entries of a row-wise sum (module docstring).

    Parameters
    ----------
    mask : ndarray of bool, shape (m, k)
        ``mask[i, r]``: entry ``r`` of output row ``i`` is kept (not an exact zero).
    at, rows : ndarray of int, shape (m, k)
        Its coefficient row and state row(s); ``rows`` may have a trailing axis (shape
        ``(m, k, f)``) for entries that multiply several state rows.
    zero : int
        A coefficient row of zeros, for the padding.

    Returns
    -------
    at, rows : ndarray of int, shapes (m, R) and (m, R[, f])
        The kept entries of each row first, then padding (coefficient ``zero``, state row 0);
        ``R`` is the longest row rounded up to a multiple of :data:`GROUP` (at least one
        group).
    """
    mask = np.asarray(mask, dtype=bool)
    counts = mask.sum(axis=1)
    length = max(GROUP, -(-int(counts.max(initial=0)) // GROUP) * GROUP)
    at_out = np.full((mask.shape[0], length), zero, dtype=np.int64)
    rows_out = np.zeros((mask.shape[0], length, *rows.shape[2:]), dtype=np.int64)
    for i in range(mask.shape[0]):
        kept = np.flatnonzero(mask[i])
        at_out[i, :len(kept)] = at[i, kept]
        rows_out[i, :len(kept)] = rows[i, kept]
    return at_out, rows_out


@numba.njit(cache=True, inline="always")
def sparse_row_dot(c: NDArray, at: NDArray, rows: NDArray, x: NDArray, i: int, out: NDArray,
                   columns: int) -> None:
    """``out[b] += Σ_r c[at[i, r], b] · x[rows[i, r], b]`` for every column ``b`` (tables of
    :func:`sparse_rows`)."""
    for g in range(0, at.shape[1], GROUP):
        a0, a1, a2, a3 = at[i, g], at[i, g + 1], at[i, g + 2], at[i, g + 3]
        r0, r1, r2, r3 = rows[i, g], rows[i, g + 1], rows[i, g + 2], rows[i, g + 3]
        for b in range(columns):
            out[b] += (c[a0, b] * x[r0, b] + c[a1, b] * x[r1, b] + c[a2, b] * x[r2, b]
                       + c[a3, b] * x[r3, b])


@numba.njit(cache=True, inline="always")
def sparse_row_triple(c: NDArray, at: NDArray, rows: NDArray, u: NDArray, v: NDArray, i: int,
                      out: NDArray, columns: int) -> None:
    """``out[b] += Σ_r c[at[i, r], b] · u[rows[i, r, 0], b] · v[rows[i, r, 1], b]`` for every
    column ``b`` (tables of :func:`sparse_rows` with two state rows per entry)."""
    for g in range(0, at.shape[1], GROUP):
        a0, a1, a2, a3 = at[i, g], at[i, g + 1], at[i, g + 2], at[i, g + 3]
        u0, u1, u2, u3 = rows[i, g, 0], rows[i, g + 1, 0], rows[i, g + 2, 0], rows[i, g + 3, 0]
        v0, v1, v2, v3 = rows[i, g, 1], rows[i, g + 1, 1], rows[i, g + 2, 1], rows[i, g + 3, 1]
        for b in range(columns):
            out[b] += (c[a0, b] * u[u0, b] * v[v0, b] + c[a1, b] * u[u1, b] * v[v1, b]
                       + c[a2, b] * u[u2, b] * v[v2, b] + c[a3, b] * u[u3, b] * v[v3, b])


@numba.njit(cache=True, inline="always")
def sparse_row_triple_shared(c: NDArray, at: NDArray, rows: NDArray, u: NDArray, v: NDArray,
                             i: int, out: NDArray, columns: int) -> None:
    """As :func:`sparse_row_triple` with coefficients ``c`` (1-D) the same for every column:
    they are read once per group instead of streamed per column."""
    for g in range(0, at.shape[1], GROUP):
        c0, c1, c2, c3 = c[at[i, g]], c[at[i, g + 1]], c[at[i, g + 2]], c[at[i, g + 3]]
        u0, u1, u2, u3 = rows[i, g, 0], rows[i, g + 1, 0], rows[i, g + 2, 0], rows[i, g + 3, 0]
        v0, v1, v2, v3 = rows[i, g, 1], rows[i, g + 1, 1], rows[i, g + 2, 1], rows[i, g + 3, 1]
        for b in range(columns):
            out[b] += (c0 * u[u0, b] * v[v0, b] + c1 * u[u1, b] * v[v1, b]
                       + c2 * u[u2, b] * v[v2, b] + c3 * u[u3, b] * v[v3, b])
