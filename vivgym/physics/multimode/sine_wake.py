"""The wake saturation of a sine basis by the cosine series of ``Q²``.

On the modes of a bare span, ``Y_j = √2 sin n_jπξ`` (:func:`~vivgym.physics.multimode.basis.
sine_integrals`), the ROM's wake saturation ``Σ_mjk W_imjk q_j q_k q̇_m`` (``W_imjk =
∫Y_iY_mY_jY_k``, ``B = I``) need not be summed over the tensor. With
``2 sin a sin b = cos(a − b) − cos(a + b)``::

    Q² = Σ_f c_f cos fπξ,   c_f = Σ_{|n_j − n_k| = f} q_j q_k − Σ_{n_j + n_k = f} q_j q_k

and, with ``∫₀¹ cos aπξ cos fπξ dξ = ½ δ_af`` (``1`` at ``a = f = 0``)::

    ∫ Y_i Y_m Q² dξ = c_0                                   (i = m, from f = 0)
                      + ½ c_{|n_i − n_m|} [i ≠ m] − ½ c_{n_i + n_m}

so the saturation of mode ``i`` is ``Σ_m q̇_m g_im`` with the ``g_im`` above: the ``K(K+1)/2``
pair products scattered into at most ``K² + 1`` frequencies, then ``2K²`` products, instead of
the tensor's nonzero entries (310 for seven consecutive modes). It is the same sum regrouped:
the kernels use it only where the parameter vectors' wake tensor is the sine basis's
(:func:`sine_mode_numbers`), and it agrees with the tensor to round-off
(``tests/test_multimode.py``).
"""

from __future__ import annotations

import numba
import numpy as np
from numpy.typing import NDArray

from vivgym.physics.multimode.basis import sine_integrals
from vivgym.physics.multimode.equations import wake_block

__all__ = ["NO_SERIES", "basis_sine_numbers", "series_contraction", "sine_mode_numbers",
           "sine_wake_sum", "sine_wake_tables"]


def sine_wake_tables(numbers: NDArray[np.int64]) -> tuple[NDArray, ...]:
    """Index tables of the cosine-series saturation for sine modes ``numbers`` (``K``).

    Returns
    -------
    tuple of ndarray
        ``(pair_slots, pair_weight, gather_slots, gather_weight, count)``: for each pair
        ``j ≤ k`` (row-major, as :func:`~vivgym.physics.multimode.equations.pair_products`)
        the slots of ``|n_j − n_k|`` and ``n_j + n_k`` (shape ``(K(K+1)/2, 2)``) and its
        multiplicity (1 on the diagonal, else 2); for each ``(i, m)`` the slots of
        ``|n_i − n_m|`` and ``n_i + n_m`` (shape ``(K, K, 2)``) and their weights
        ``(1 or ½, −½)``, 1 where ``n_i = n_m`` (shape ``(K, K, 2)``);
        ``count = [number of slots]``. A slot is one frequency; the pairs' frequencies and
        the ``(i, m)``'s are the same set, at most ``K² + 1`` of them.
    """
    n = np.asarray(numbers, dtype=np.int64)
    K = len(n)
    difference = np.abs(n[:, None] - n[None, :])
    total = n[:, None] + n[None, :]
    frequencies = np.unique(np.concatenate([difference.ravel(), total.ravel()]))
    gather_slots = np.stack([np.searchsorted(frequencies, difference),
                             np.searchsorted(frequencies, total)], axis=-1).astype(np.int64)
    j, k = np.triu_indices(K)
    pair_slots = np.ascontiguousarray(gather_slots[j, k])
    pair_weight = np.where(j == k, 1.0, 2.0)
    gather_weight = np.stack([np.where(difference == 0, 1.0, 0.5), np.full((K, K), -0.5)],
                             axis=-1)  # ∫ cos 0 = 1, ∫ cos² fπξ = ½
    return (pair_slots, pair_weight, gather_slots, gather_weight,
            np.array([len(frequencies)], dtype=np.int64))


def _numbers(slope: NDArray) -> NDArray[np.int64] | None:
    """``n_j`` if every slope matrix of ``slope`` (shape ``(B, K, K)``) is ``diag((n_jπ)²)``
    with integer ``n_j ≥ 1``, the same for all."""
    K = slope.shape[-1]
    diagonal = np.einsum("bii->bi", slope)
    if np.any(slope != diagonal[:, :, None] * np.eye(K)) or np.any(diagonal <= 0.0):
        return None
    numbers = np.rint(np.sqrt(diagonal[0]) / np.pi).astype(np.int64)
    if np.any(numbers < 1) or np.any(np.abs(diagonal - (np.pi * numbers) ** 2)
                                     > 1e-12 * diagonal):
        return None
    return numbers


def _close(tensor: NDArray, expected: NDArray) -> bool:
    return bool(np.all(np.abs(tensor - expected) <= 1e-13 * np.max(np.abs(expected))))


def sine_mode_numbers(params: NDArray, modes: int, layout: dict[str, int]
                      ) -> NDArray[np.int64] | None:
    """The mode numbers ``n_j`` of a sine basis, if every parameter vector of ``params``
    (shape ``(B, P)``) is on one: its slope block ``S`` is ``diag((n_jπ)²)`` with integer
    ``n_j`` and its wake tensor is :func:`sine_integrals`'s (to 1e-13 of its largest entry).
    ``None`` otherwise (absorbers make the basis the coupled modes', and the tensor dense)."""
    params = np.atleast_2d(params)
    K = modes
    numbers = _numbers(params[:, layout["slope"]:layout["slope"] + K * K].reshape(-1, K, K))
    if numbers is None:
        return None
    expected = wake_block(np.eye(K), sine_integrals(numbers)["quartic"])
    return numbers if _close(params[:, layout["wake"]:layout["absorbers"]], expected) else None


def basis_sine_numbers(slope: NDArray, overlap: NDArray, quartic: NDArray
                       ) -> NDArray[np.int64] | None:
    """As :func:`sine_mode_numbers` for one basis's integrals ``S``, ``B`` (the identity)
    and ``W``."""
    K = slope.shape[0]
    numbers = _numbers(slope[None])
    if numbers is None or not np.array_equal(overlap, np.eye(K)):
        return None
    return numbers if _close(quartic, sine_integrals(numbers)["quartic"]) else None


@numba.njit(cache=True, inline="always")
def series_contraction(u: NDArray, u0: int, v: NDArray, v0: int, out: NDArray, o0: int,
                       step: int, tables: tuple, work: NDArray, columns: int, K: int) -> None:
    """``out[o0 + step·i, b] = Σ_mjk W_imjk u_j u_k v_m`` for every column ``b``, with
    ``u_j = u[u0 + step·j, b]`` and ``v_m = v[v0 + step·m, b]`` (real or complex), by the
    cosine series of the module docstring (tables of :func:`sine_wake_tables`; ``work``
    scratch of at least ``K² + 1`` rows and ``u``'s dtype)."""
    pair_slots, pair_weight, gather_slots, gather_weight, count = tables
    for s in range(count[0]):
        for b in range(columns):
            work[s, b] = 0.0
    q = 0
    for j in range(K):
        for k in range(j, K):
            difference, total = pair_slots[q, 0], pair_slots[q, 1]
            weight = pair_weight[q]
            for b in range(columns):
                product = weight * u[u0 + step * j, b] * u[u0 + step * k, b]
                work[difference, b] += product
                work[total, b] -= product
            q += 1
    for i in range(K):
        row = out[o0 + step * i]
        for b in range(columns):
            row[b] = 0.0
        for m in range(K):
            s0, s1 = gather_slots[i, m, 0], gather_slots[i, m, 1]
            w0, w1 = gather_weight[i, m, 0], gather_weight[i, m, 1]
            for b in range(columns):
                row[b] += (w0 * work[s0, b] + w1 * work[s1, b]) * v[v0 + step * m, b]


@numba.njit(cache=True, inline="always")
def sine_wake_sum(x: NDArray, tables: tuple, pattern: tuple, work: NDArray, out: NDArray,
                  columns: int, K: int) -> None:
    """``out[2K + 2i + 1] = Σ_mjk W_imjk q_j q_k q̇_m`` (:func:`series_contraction` on the
    ROM's state rows), the ``wake_form`` of
    :func:`~vivgym.physics.multimode.equations.cubic_terms` on a sine basis (``pattern``
    unused; ``work`` its scratch)."""
    series_contraction(x, 2 * K, x, 2 * K + 1, out, 2 * K + 1, 2, tables, work, columns, K)


NO_SERIES = (np.zeros((0, 2), dtype=np.int64), np.zeros(0), np.zeros((0, 0, 2), dtype=np.int64),
             np.zeros((0, 0, 2)), np.zeros(1, dtype=np.int64))
"""Empty tables (no frequencies): the slow flow's placeholder off a sine basis."""
