"""Batched fourth-order Lawson integrator of the multi-mode ROM.

The step of :mod:`vivgym.physics.rom.lawson` (:func:`~vivgym.physics.rom.lawson.lawson_step`:
the linear part propagated exactly by ``E = exp(L h/2)``, the cubic terms by classical RK4)
with the multi-mode cubic terms of :mod:`vivgym.physics.multimode.equations`; chunking and
matrix exponential are the single-mode integrator's own. The step is a fraction of the period of
``ω̄_s``: every mode of the basis lies near it (they are chosen around lock-in).
"""

from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np
from numpy.typing import ArrayLike, NDArray

from vivgym.physics.linalg import expm_batch
from vivgym.physics.multimode.equations import (
    cubic_terms,
    linear_matrix,
    parameter_layout,
    state_size,
)
from vivgym.physics.rom.lawson import (
    _FAST,
    DEFAULT_STEPS_PER_PERIOD,
    _chunk,
    _unchunk,
    lawson_step,
)

__all__ = ["MultiModeLawson"]


@numba.njit(cache=True, inline="always")
def _cubic(x: NDArray, p: NDArray, out: NDArray, width: int, dims: tuple) -> None:
    """:func:`cubic_terms` in the form :func:`lawson_step` calls (``dims = (K, n)``)."""
    cubic_terms(x, p, out, width, dims[0], dims[1])


def _make_kernel(width: int, K: int, n: int):
    """The parallel chunk loop for ``width`` columns, ``K`` modes and ``n`` absorbers (closure
    constants: constant loop bounds; numba caches each combination)."""
    d = 4 * K + 2 * n

    @numba.njit(cache=True, parallel=True, fastmath=_FAST)
    def kernel(x: NDArray, p: NDArray, e: NDArray, h: NDArray, n_steps: int, stride: int,
               records: NDArray) -> None:
        for c in numba.prange(x.shape[0]):
            w = np.empty((8, d, width), dtype=x.dtype)
            xc = x[c].copy()
            k = 0
            countdown = stride
            for _ in range(n_steps):
                lawson_step(xc, p[c], e[c], h[c], w, width, d, _cubic, (K, n))
                countdown -= 1
                if countdown == 0:
                    records[c, k] = xc
                    k += 1
                    countdown = stride
            x[c] = xc

    return kernel


_KERNELS: dict[tuple[int, int, int], object] = {}


@dataclass
class MultiModeLawson:
    """A batch of multi-mode ROM trajectories advanced by the Lawson-RK4 integrator.

    Parameters
    ----------
    params : array_like, shape (B, P) or (P,)
        One parameter vector per trajectory (:attr:`MultiModeParameters.vector`), all with
        ``modes`` modes and ``n_absorbers`` absorbers.
    modes, n_absorbers : int
        ``K`` and ``n``.
    steps_per_period : int
        Steps per period ``2π/ω̄_s``.
    """

    params: NDArray
    modes: int
    n_absorbers: int = 0
    steps_per_period: int = DEFAULT_STEPS_PER_PERIOD

    def __post_init__(self) -> None:
        if self.steps_per_period < 4:
            raise ValueError(f"steps_per_period: must be >= 4, got {self.steps_per_period}")
        self.set_params(self.params)

    def set_params(self, params: ArrayLike) -> None:
        """Replace the parameter vectors; recompute the steps and propagators."""
        params = np.ascontiguousarray(np.atleast_2d(np.asarray(params, dtype=float)))
        size = parameter_layout(self.modes, self.n_absorbers)["size"]
        if params.shape[1] != size:
            raise ValueError(f"params: expected vectors of length {size} for "
                             f"{self.modes} modes and {self.n_absorbers} absorbers, got "
                             f"{params.shape[1]}")
        if not np.all(np.isfinite(params)):
            raise ValueError("params: every parameter must be finite")
        self.params = params
        self.h = 2.0 * np.pi / (params[:, 0] * self.steps_per_period)
        half = np.stack([linear_matrix(row, self.modes, self.n_absorbers) * (0.5 * hb)
                         for row, hb in zip(params, self.h, strict=True)])
        width = 1 if len(params) == 1 else 8
        self._width = width
        coefficients = np.stack([self.h, 0.5 * self.h, self.h / 6.0, np.full_like(self.h, 2.0)],
                                axis=1)
        self._p = _chunk(params, width)
        self._e = _chunk(expm_batch(half), width)
        self._h = _chunk(coefficients, width)

    @property
    def batch_size(self) -> int:
        """``B``."""
        return self.params.shape[0]

    @property
    def dimension(self) -> int:
        """State size ``4K + 2n``."""
        return state_size(self.modes, self.n_absorbers)

    def advance(self, x: ArrayLike, n_steps: int, *, stride: int = 0
                ) -> tuple[NDArray, NDArray]:
        """Advance states ``x`` (``(B, d)``) by ``n_steps`` steps; record every ``stride``
        steps (0: none). Returns the final states and the records ``(B, n_steps // stride,
        d)``, as :meth:`vivgym.physics.rom.LawsonBatch.advance`."""
        x = np.atleast_2d(np.asarray(x, dtype=float))
        if x.shape != (self.batch_size, self.dimension):
            raise ValueError(f"x: expected shape {(self.batch_size, self.dimension)}, "
                             f"got {x.shape}")
        if n_steps < 0 or stride < 0:
            raise ValueError("n_steps and stride must be >= 0")
        key = (self._width, self.modes, self.n_absorbers)
        if key not in _KERNELS:
            _KERNELS[key] = _make_kernel(*key)
        xc = _chunk(x, self._width)
        n_rec = n_steps // stride if stride > 0 else 0
        records = np.empty((xc.shape[0], n_rec, *xc.shape[1:]))
        _KERNELS[key](xc, self._p, self._e, self._h, int(n_steps), int(stride), records)
        x_end = _unchunk(xc, self.batch_size)
        if n_rec:
            r = np.moveaxis(records, -1, 1)
            rec = r.reshape((-1, n_rec, self.dimension))[: self.batch_size]
        else:
            rec = np.empty((self.batch_size, 0, self.dimension))
        return np.ascontiguousarray(x_end), np.ascontiguousarray(rec)
