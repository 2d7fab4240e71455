"""Batched fourth-order Lawson integrator of the multi-mode ROM.

The step of :mod:`vivgym.physics.rom.lawson` (:func:`~vivgym.physics.rom.lawson.lawson_step`:
the linear part propagated exactly by ``E = exp(L h/2)``, the cubic terms by classical RK4)
with the multi-mode cubic terms of :mod:`vivgym.physics.multimode.equations`; chunking and
matrix exponential are the single-mode integrator's own. The step is a fraction of the period of
``ω̄_s``: every mode of the basis lies near it (they are chosen around lock-in).

Exact zeros are skipped, found once per :meth:`MultiModeLawson.set_params` over the whole
batch. Without absorbers the basis integrals are closed forms (:func:`~vivgym.physics.
multimode.basis.sine_integrals`): ``M``, ``D``, ``K``, ``S`` and the lift are diagonal, the
linear matrix is one 4 × 4 block per mode (``y_i, ẏ_i, q_i, q̇_i``) and so is ``E``
(:func:`~vivgym.physics.linalg.expm_batch` keeps the zeros), and the wake tensor is nonzero only
where ``i ± j ± k ± l = 0``. ``E`` is then applied as sparse rows (four entries per row instead
of ``d``) and the cubic terms sum only their nonzero coefficients
(:func:`~vivgym.physics.multimode.equations.cubic_pattern`); with absorbers every matrix is
dense and ``E`` is the dense product of the single-mode ROM. Either way the arithmetic is the
dense computation's, less terms that are exactly zero, so results agree to round-off
(``tests/test_multimode.py``). The wake tensor depends on the basis alone; when it is the same
for every trajectory of the batch it is read once per entry instead of once per column, and on
the sine basis of a bare span the saturation is not summed over the tensor at all but over the
cosine series of ``Q²`` (:mod:`vivgym.physics.multimode.sine_wake`: 2K² + K(K+1) products
instead of the tensor's 310 nonzero entries for seven modes). Batches come in chunks of 16, 64
or 128 columns so that LLVM vectorises the loops over them; the chunks run in threads, each a
compiled loop over the steps that releases the GIL (one combination of sizes compiles in about
45 s on 2 cores, against about 3 minutes inside a parallel ``prange``).
"""

from __future__ import annotations

from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numba
import numpy as np
from numpy.typing import ArrayLike, NDArray

from vivgym.physics.linalg import expm_batch, sparse_row_dot, sparse_rows
from vivgym.physics.multimode.equations import (
    cubic_pattern,
    cubic_terms,
    linear_matrix,
    parameter_layout,
    shared_tensor_wake,
    state_size,
    tensor_wake,
    with_zero_row,
    work_size,
)
from vivgym.physics.multimode.sine_wake import sine_mode_numbers, sine_wake_sum, sine_wake_tables
from vivgym.physics.rom.lawson import (
    _FAST,
    DEFAULT_STEPS_PER_PERIOD,
    _chunk,
    _matvec,
    _unchunk,
    _velocity_matvec,
    lawson_step,
)

__all__ = ["PER_COLUMN", "SHARED", "SINE", "MultiModeLawson", "propagator_rows"]


PER_COLUMN, SHARED, SINE = 0, 1, 2
"""How the kernels evaluate the wake saturation (:func:`~vivgym.physics.multimode.equations.
cubic_terms`' ``wake_form``): the tensor read per column, the tensor shared by the batch, or
the sine basis's cosine series (:mod:`vivgym.physics.multimode.sine_wake`)."""


@numba.njit(cache=True, inline="always")
def _cubic(x: NDArray, p: NDArray, out: NDArray, width: int, dims: tuple) -> None:
    """:func:`cubic_terms` in the form :func:`lawson_step` calls, the wake tensor per column
    (``dims = (K, n, pattern, work, …)``)."""
    cubic_terms(x, p, out, width, dims[0], dims[1], dims[2], dims[3], p, tensor_wake)


@numba.njit(cache=True, inline="always")
def _cubic_shared_wake(x: NDArray, p: NDArray, out: NDArray, width: int, dims: tuple
                       ) -> None:
    """As :func:`_cubic` with the wake tensor the same for the whole batch, one column of
    ``p`` (``dims = (K, n, pattern, work, wake)``)."""
    cubic_terms(x, p, out, width, dims[0], dims[1], dims[2], dims[3], dims[4],
                shared_tensor_wake)


@numba.njit(cache=True, inline="always")
def _cubic_sine(x: NDArray, p: NDArray, out: NDArray, width: int, dims: tuple) -> None:
    """As :func:`_cubic` on a sine basis, the saturation by its cosine series
    (``dims = (K, n, pattern, work, tables)``, :func:`sine_wake_tables`)."""
    cubic_terms(x, p, out, width, dims[0], dims[1], dims[2], dims[3], dims[4], sine_wake_sum)


@numba.njit(cache=True, inline="always", fastmath=_FAST)
def _sparse_propagate(e: tuple, x: NDArray, out: NDArray, width: int, d: int) -> None:
    """``out = E x`` with ``E`` as sparse rows ``e = (values, at, rows, …)``."""
    values, at, rows = e[0], e[1], e[2]
    for i in range(d):
        row = out[i]
        for b in range(width):
            row[b] = 0.0
        sparse_row_dot(values, at, rows, x, i, row, width)


@numba.njit(cache=True, inline="always", fastmath=_FAST)
def _sparse_propagate_velocity(e: tuple, x: NDArray, out: NDArray, width: int, d: int
                               ) -> None:
    """As :func:`_sparse_propagate` with the rows of ``E``'s velocity columns ``e[3:6]``."""
    _sparse_propagate(e[3:], x, out, width, d)


def propagator_rows(e: NDArray, velocity: bool = False
                    ) -> tuple[NDArray[np.float64], NDArray[np.int64], NDArray[np.int64]]:
    """Sparse rows of propagators ``e`` (shape ``(B, d, d)``): their union of nonzero entries.

    Returns ``values`` (shape ``(B, d·R)``: row ``i``'s ``R`` entries, padding zeros),
    ``at`` (``at[i, r] = R i + r``) and ``rows`` (shape ``(d, R)``, the columns of ``E``) as
    :func:`vivgym.physics.linalg.sparse_rows`; ``velocity`` keeps only the velocity columns
    1, 3, 5, … (what :func:`lawson_step` propagates the cubic terms with).
    """
    batch, d = e.shape[0], e.shape[1]
    mask = np.any(e != 0.0, axis=0)
    if velocity:
        mask[:, 0::2] = False
    entries, rows = sparse_rows(mask, np.arange(d * d).reshape(d, d),
                                np.broadcast_to(np.arange(d), (d, d)), d * d)
    padded = np.concatenate([e.reshape(batch, d * d), np.zeros((batch, 1))], axis=1)
    return padded[:, entries.ravel()], np.arange(entries.size).reshape(entries.shape), rows


def _chunk_propagators(e: tuple, c: int) -> tuple | NDArray:
    """Chunk ``c`` of the propagators: sparse rows (:func:`propagator_rows`, full and
    velocity) or the dense ``E``."""
    if len(e) == 1:
        return e[0][c]
    return (e[0][c], e[1], e[2], e[3][c], e[4], e[5])


def _make_kernel(width: int, K: int, n: int, sparse: bool, wake_form: int):
    """The loop over steps of one chunk of ``width`` columns, ``K`` modes and ``n``
    absorbers, with ``E`` as sparse rows or dense and the wake saturation in ``wake_form``
    (:data:`SINE` …). All are closure constants (constant loop bounds; the branches on
    ``sparse``, ``shared`` and ``sine`` are pruned before typing), plain numbers, so that
    numba caches each combination on disk under a stable key. It releases the GIL: the
    chunks run in threads (:func:`_each_chunk`), not in a ``prange`` whose parallel passes
    over the inlined step took minutes to compile."""
    # plain numbers in the closure: numba's cache key pickles them (np.int64 would differ)
    width, K, n, sparse, wake_form = int(width), int(K), int(n), bool(sparse), int(wake_form)
    d = 4 * K + 2 * n
    rows = work_size(K)
    shared = wake_form == SHARED
    sine = wake_form == SINE

    @numba.njit(cache=True, nogil=True, fastmath=_FAST)
    def advance_chunk(xc: NDArray, pc: NDArray, ec: object, hc: NDArray, pattern: tuple,
                      wake: object, n_steps: int, stride: int, records: NDArray) -> None:
        w = np.empty((8, d, width), dtype=xc.dtype)
        work = np.empty((rows, width), dtype=xc.dtype)
        dims = (K, n, pattern, work, wake)
        k = 0
        countdown = stride
        for _ in range(n_steps):
            if sparse:
                if sine:
                    lawson_step(xc, pc, ec, hc, w, width, d, _cubic_sine, dims,
                                _sparse_propagate, _sparse_propagate_velocity)
                elif shared:
                    lawson_step(xc, pc, ec, hc, w, width, d, _cubic_shared_wake, dims,
                                _sparse_propagate, _sparse_propagate_velocity)
                else:
                    lawson_step(xc, pc, ec, hc, w, width, d, _cubic, dims,
                                _sparse_propagate, _sparse_propagate_velocity)
            elif sine:
                lawson_step(xc, pc, ec, hc, w, width, d, _cubic_sine, dims, _matvec,
                            _velocity_matvec)
            elif shared:
                lawson_step(xc, pc, ec, hc, w, width, d, _cubic_shared_wake, dims,
                            _matvec, _velocity_matvec)
            else:
                lawson_step(xc, pc, ec, hc, w, width, d, _cubic, dims, _matvec,
                            _velocity_matvec)
            countdown -= 1
            if countdown == 0:
                records[k] = xc
                k += 1
                countdown = stride

    return advance_chunk


_KERNELS: dict[tuple[int, int, int, bool, int], object] = {}


def _each_chunk(task: Callable[[int], None], count: int) -> None:
    """``task(c)`` for the ``count`` chunks, in up to ``numba.get_num_threads()`` threads
    (compiled tasks release the GIL). The pool's threads end with the call; numba's own
    threading layer, started by ``get_num_threads``, is the fork-safe one that
    :mod:`vivgym` selects."""
    threads = min(count, numba.get_num_threads())
    if threads <= 1:
        for c in range(count):
            task(c)
        return
    with ThreadPoolExecutor(threads) as pool:
        for _ in pool.map(task, range(count)):
            pass


def _chunk_width(batch: int, threads: int | None = None) -> int:
    """Columns per chunk: 16 or more vectorise (fewer are unrolled into scalar code), and
    wider chunks amortise each step's loop over more columns. 128 once every thread
    (default ``numba.get_num_threads()``) gets a whole chunk of them; 256 columns of the
    bare 7-mode ROM run in 0.90–0.97 of the time of chunks of 64 on 2 cores."""
    threads = numba.get_num_threads() if threads is None else threads
    if batch == 1:
        return 1
    if batch <= 128:
        return 16
    return 128 if batch >= 128 * threads else 64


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

    Attributes
    ----------
    sparse : bool
        ``E`` is applied as sparse rows (it has exact zeros in every trajectory, e.g. without
        absorbers), else as the dense product.
    wake_form : int
        How the wake saturation is summed: :data:`SINE` on a sine basis (the bare span's
        modes, :func:`~vivgym.physics.multimode.sine_wake.sine_mode_numbers`), else
        :data:`SHARED` when every trajectory has the same wake tensor (stored once), else
        :data:`PER_COLUMN`.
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
        """Replace the parameter vectors; recompute the steps, the propagators and the
        pattern of exact zeros the kernel skips (module docstring)."""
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
        width = _chunk_width(len(params))
        self._width = width
        coefficients = np.stack([self.h, 0.5 * self.h, self.h / 6.0, np.full_like(self.h, 2.0)],
                                axis=1)
        self._p = _chunk(with_zero_row(params.T).T, width)
        self._pattern = cubic_pattern(params, self.modes, self.n_absorbers)
        lay = parameter_layout(self.modes, self.n_absorbers)
        tensor = params[:, lay["wake"]:lay["absorbers"]]
        numbers = sine_mode_numbers(params, self.modes, lay)
        if numbers is not None:
            self.wake_form, self._wake = SINE, sine_wake_tables(numbers)
        elif np.all(tensor == tensor[0]):
            self.wake_form, self._wake = SHARED, with_zero_row(params[0])
        else:
            self.wake_form, self._wake = PER_COLUMN, with_zero_row(params[0])
        self._h = _chunk(coefficients, width)
        e = expm_batch(half)
        values, at, rows = propagator_rows(e)
        self.sparse = at.shape[1] < self.dimension
        if self.sparse:
            velocity_values, velocity_at, velocity_rows = propagator_rows(e, velocity=True)
            self._e = (_chunk(values, width), at, rows, _chunk(velocity_values, width),
                       velocity_at, velocity_rows)
        else:
            self._e = (_chunk(e, width),)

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
        key = (self._width, self.modes, self.n_absorbers, self.sparse, self.wake_form)
        if key not in _KERNELS:
            _KERNELS[key] = _make_kernel(*key)
        xc = _chunk(x, self._width)
        n_rec = n_steps // stride if stride > 0 else 0
        records = np.empty((xc.shape[0], n_rec, *xc.shape[1:]))
        advance_chunk = _KERNELS[key]

        def run(c: int) -> None:
            advance_chunk(xc[c], self._p[c], _chunk_propagators(self._e, c), self._h[c],
                          self._pattern, self._wake, int(n_steps), int(stride), records[c])

        _each_chunk(run, xc.shape[0])
        x_end = _unchunk(xc, self.batch_size)
        if n_rec:
            r = np.moveaxis(records, -1, 1)
            rec = r.reshape((-1, n_rec, self.dimension))[: self.batch_size]
        else:
            rec = np.empty((self.batch_size, 0, self.dimension))
        return np.ascontiguousarray(x_end), np.ascontiguousarray(rec)
