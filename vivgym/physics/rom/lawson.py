"""The ROM's fast batched exponential integrator (fourth-order Lawson).

The fast integrator is the fourth-order Lawson (integrating-factor Runge–Kutta) method: the
linear part ``L`` of the ROM (:func:`vivgym.physics.rom.linear_matrix`) is propagated exactly by
``E = exp(L h/2)`` and only the small cubic terms are integrated by classical RK4. Structural
and absorber oscillations, damping, the wake's linear growth and the harmonic lift are thus
exact, whatever their frequencies; the error comes from the cubic terms alone, which lets the
step be a sizeable fraction of a period. With ``u = e^{-Lt} x`` and ``N`` the cubic terms, one
step is (all in the original variables)::

    A1 = N(x),              X2 = E(x + h/2 A1)
    A2 = N(X2),             X3 = E x + h/2 A2
    A3 = N(X3),             X4 = E(E x + h A3)
    A4 = N(X4),             x⁺ = E(E x + h/6 (E A1 + 2 A2 + 2 A3)) + h/6 A4

A batch of independent trajectories, each with its own parameter vector and step, is advanced
in one call, in parallel over trajectories.
"""

from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np
from numpy.typing import ArrayLike, NDArray

from vivgym.physics.linalg import expm_batch
from vivgym.physics.rom.equations import HEAD, P_OMEGA_S, cubic_terms, linear_matrix, state_size

__all__ = [
    "DEFAULT_STEPS_PER_PERIOD",
    "LawsonBatch",
    "step_size",
]


DEFAULT_STEPS_PER_PERIOD = 20
"""Lawson steps per shedding period ``2π/ω̄_s``: keeps steady amplitudes within 0.1 % of a
tight DOP853 reference (``tests/test_rom.py``; measured errors a few 1e-4). Strongly nonlinear
or absorber-dominated transients need more (the error grows like ``h⁴`` and the cube of the
cubic terms' size)."""


def step_size(p: ArrayLike, steps_per_period: int = DEFAULT_STEPS_PER_PERIOD) -> NDArray:
    """Lawson step ``h = 2π / (ω̄_s · steps_per_period)`` for each parameter vector.

    The linear part is exact at any step, so the step only has to resolve what the cubic terms
    see: the response, locked in near ``ω̄_s``.
    """
    p = np.atleast_2d(np.asarray(p, dtype=float))
    return 2.0 * np.pi / (p[:, P_OMEGA_S] * steps_per_period)


_FAST = {"reassoc", "contract"}  # lets LLVM vectorise sums; keeps NaN/inf semantics


@numba.njit(cache=True, inline="always", fastmath=_FAST)
def _matvec(m: NDArray, x: NDArray, out: NDArray, width: int, d: int) -> None:
    """``out[:, b] = m[:, :, b] @ x[:, b]`` for every column ``b``.

    Compiled with constant ``width`` and ``d``: the sum over ``j`` unrolls into registers.
    LLVM vectorises the loop over columns when there are 16 or more; eight it unrolls into
    scalar code.
    """
    for i in range(d):
        for b in range(width):
            acc = m[i, 0, b] * x[0, b]
            for j in range(1, d):
                acc += m[i, j, b] * x[j, b]
            out[i, b] = acc


@numba.njit(cache=True, inline="always", fastmath=_FAST)
def _velocity_matvec(m: NDArray, x: NDArray, out: NDArray, width: int, d: int) -> None:
    """As :func:`_matvec` for an ``x`` that is zero but in the velocity rows 1, 3, 5, …
    (the cubic terms act on accelerations only)."""
    for i in range(d):
        for b in range(width):
            acc = m[i, 1, b] * x[1, b]
            for j in range(3, d, 2):
                acc += m[i, j, b] * x[j, b]
            out[i, b] = acc


@numba.njit(cache=True, inline="always", fastmath=_FAST)
def lawson_step(x: NDArray, p: NDArray, e: object, h: NDArray, w: NDArray, width: int,
                d: int, cubic, dims: tuple, propagate, propagate_velocity) -> None:
    """Advance the columns of ``x`` (shape (d, C)) by one Lawson-RK4 step in place.

    ``p`` (P, C) parameters, ``e`` the propagators ``E = exp(L h/2)`` in the form
    ``propagate(e, x, out, width, d)`` (``out = E x``) and ``propagate_velocity`` (the same
    for an ``x`` that is zero but in the velocity rows) read: this module's dense
    ``(d, d, C)`` array with :func:`_matvec` and :func:`_velocity_matvec`, or the multi-mode
    ROM's sparse rows. ``h`` (4, C) step coefficients ``h, h/2, h/6, 2`` (arrays, so that
    float32 columns stay float32), ``w`` (8, d, C) scratch; ``cubic(x, p, out, width, dims)``
    writes the model's cubic terms (this module's single-mode ROM, or
    :mod:`vivgym.physics.multimode`'s), ``dims`` its sizes and fixed data. Callers pass
    compile-time constants for ``width``, ``d`` and the sizes in ``dims``.
    """
    a1, ex, ea1, xs, a2, a3, a4, tmp = w[0], w[1], w[2], w[3], w[4], w[5], w[6], w[7]
    cubic(x, p, a1, width, dims)
    propagate(e, x, ex, width, d)
    propagate_velocity(e, a1, ea1, width, d)
    for i in range(d):
        for b in range(width):
            xs[i, b] = ex[i, b] + h[1, b] * ea1[i, b]
    cubic(xs, p, a2, width, dims)
    for i in range(d):
        for b in range(width):
            xs[i, b] = ex[i, b] + h[1, b] * a2[i, b]
    cubic(xs, p, a3, width, dims)
    for i in range(d):
        for b in range(width):
            tmp[i, b] = ex[i, b] + h[0, b] * a3[i, b]
    propagate(e, tmp, xs, width, d)
    cubic(xs, p, a4, width, dims)
    for i in range(d):
        for b in range(width):
            tmp[i, b] = ex[i, b] + h[2, b] * (ea1[i, b] + h[3, b] * (a2[i, b] + a3[i, b]))
    propagate(e, tmp, xs, width, d)
    for i in range(d):
        for b in range(width):
            x[i, b] = xs[i, b] + h[2, b] * a4[i, b]


@numba.njit(cache=True, inline="always")
def _cubic(x: NDArray, p: NDArray, out: NDArray, width: int, dims: tuple) -> None:
    """:func:`cubic_terms` in the form :func:`lawson_step` calls (``dims = (n,)``)."""
    cubic_terms(x, p, out, width, dims[0])


def _make_chunk_kernel(width: int, n: int):
    """Compile the parallel chunk loop for chunks of ``width`` columns and ``n`` absorbers.

    Both are closure constants, so every inner loop has constant bounds (fully unrolled over
    the state, vectorised over columns without remainders). Numba caches the machine code of
    each combination on disk.
    """
    d = 4 + 2 * n

    @numba.njit(cache=True, parallel=True, fastmath=_FAST)
    def kernel(x: NDArray, p: NDArray, e: NDArray, h: NDArray, n_steps: int, stride: int,
               records: NDArray) -> None:
        n_chunks = x.shape[0]
        for c in numba.prange(n_chunks):
            w = np.empty((8, d, width), dtype=x.dtype)
            xc = x[c].copy()
            pc = p[c]
            ec = e[c]
            hc = h[c]
            k = 0
            countdown = stride
            for _ in range(n_steps):
                lawson_step(xc, pc, ec, hc, w, width, d, _cubic, (n,), _matvec,
                            _velocity_matvec)
                countdown -= 1
                if countdown == 0:  # never true when stride == 0
                    records[c, k] = xc
                    k += 1
                    countdown = stride
            x[c] = xc

    return kernel


_KERNELS: dict[tuple[int, int], object] = {}


def _chunk_kernel(width: int, n: int):
    """The compiled kernel for (``width``, ``n``), made on first use."""
    key = (width, n)
    if key not in _KERNELS:
        _KERNELS[key] = _make_chunk_kernel(width, n)
    return _KERNELS[key]


def _chunk(a: NDArray, width: int) -> NDArray:
    """(B, ...) → (n_chunks, ..., width), padding with copies of the last row: a new
    C-contiguous array, never a view of ``a`` (kernels advance it in place)."""
    batch = a.shape[0]
    n_chunks = -(-batch // width)
    pad = n_chunks * width - batch
    if pad:
        a = np.concatenate([a, np.repeat(a[-1:], pad, axis=0)])
    a = a.reshape((n_chunks, width, *a.shape[1:]))
    return np.array(np.moveaxis(a, 1, -1), order="C")


def _unchunk(a: NDArray, batch: int) -> NDArray:
    """Inverse of :func:`_chunk`."""
    a = np.moveaxis(a, -1, 1)
    return a.reshape((-1, *a.shape[2:]))[:batch]


@dataclass
class LawsonBatch:
    """A batch of ROM trajectories advanced by the Lawson-RK4 integrator.

    Parameters
    ----------
    params : array_like, shape (B, P) or (P,)
        One parameter vector per trajectory (:attr:`RomParameters.vector`); all must have the
        same number of absorbers.
    steps_per_period : int
        Steps per period ``2π/ω̄_s`` of the shedding frequency of each trajectory.
    precision : {"float64", "float32"}
        Arithmetic of the kernel. ``float32`` doubles the vector width (about 1.6× faster
        batches) at a round-off of ~1e-7 relative per step, far below the 0.1 % accuracy of the
        default step; states are returned as float64 either way.

    Notes
    -----
    Changing parameters (e.g. retuned absorbers) is a call to :meth:`set_params`; it
    recomputes the steps and the propagators ``exp(L h/2)`` (microseconds per trajectory),
    never the modal basis.
    """

    params: NDArray
    steps_per_period: int = DEFAULT_STEPS_PER_PERIOD
    precision: str = "float64"

    def __post_init__(self) -> None:
        if self.steps_per_period < 4:
            raise ValueError(f"steps_per_period: must be >= 4, got {self.steps_per_period}")
        if self.precision not in ("float64", "float32"):
            raise ValueError(f"precision: must be 'float64' or 'float32', got {self.precision!r}")
        self.set_params(self.params)

    def set_params(self, params: ArrayLike, h: ArrayLike | None = None) -> None:
        """Replace the parameter vectors and recompute steps and propagators.

        Parameters
        ----------
        params : array_like, shape (B, P)
            New parameter vectors (same ``B`` and number of absorbers).
        h : array_like, optional
            Steps to use instead of :func:`step_size`.
        """
        params = np.ascontiguousarray(np.atleast_2d(np.asarray(params, dtype=float)))
        if not np.all(np.isfinite(params)):
            raise ValueError("params: every parameter must be finite")
        self.params = params
        self.h = (step_size(params, self.steps_per_period) if h is None
                  else np.broadcast_to(np.asarray(h, dtype=float), (len(params),)).copy())
        half = np.stack([linear_matrix(row) * (0.5 * hb)
                         for row, hb in zip(params, self.h, strict=True)])
        width = 1 if len(params) == 1 else 8 if len(params) <= 128 else 64
        self._width = width
        coefficients = np.stack([self.h, 0.5 * self.h, self.h / 6.0, np.full_like(self.h, 2.0)],
                                axis=1)
        dtype = np.dtype(self.precision)
        self._p = _chunk(params, width).astype(dtype, copy=False)
        self._e = _chunk(expm_batch(half), width).astype(dtype, copy=False)
        self._h = _chunk(coefficients, width).astype(dtype, copy=False)

    @property
    def batch_size(self) -> int:
        """Number of trajectories ``B``."""
        return self.params.shape[0]

    @property
    def dimension(self) -> int:
        """State size ``4 + 2n``."""
        return state_size((self.params.shape[1] - HEAD) // 5)

    def advance(self, x: ArrayLike, n_steps: int, *, stride: int = 0
                ) -> tuple[NDArray, NDArray]:
        """Advance states ``x`` (shape ``(B, d)``) by ``n_steps`` steps of each one's ``h``.

        Parameters
        ----------
        x : array_like, shape (B, d)
            Initial states (not modified).
        n_steps : int
            Number of steps; trajectory ``b`` advances by ``n_steps * h[b]`` in time.
        stride : int
            Record the state every ``stride`` steps (0: record nothing).

        Returns
        -------
        x_end : ndarray, shape (B, d)
            Final states.
        records : ndarray, shape (B, n_steps // stride, d)
            States at times ``(i+1) * stride * h[b]``, ``i = 0, 1, …``.
        """
        x = np.atleast_2d(np.asarray(x, dtype=float))
        if x.shape != (self.batch_size, self.dimension):
            raise ValueError(f"x: expected shape {(self.batch_size, self.dimension)}, "
                             f"got {x.shape}")
        if n_steps < 0 or stride < 0:
            raise ValueError("n_steps and stride must be >= 0")
        xc = _chunk(x, self._width).astype(self.precision, copy=False)  # a new array
        n_rec = n_steps // stride if stride > 0 else 0
        records = np.empty((xc.shape[0], n_rec, *xc.shape[1:]), dtype=xc.dtype)
        kernel = _chunk_kernel(self._width, (self.dimension - 4) // 2)
        kernel(xc, self._p, self._e, self._h, int(n_steps), int(stride), records)
        x_end = _unchunk(xc, self.batch_size).astype(float)
        if n_rec:
            # records: (chunks, n_rec, d, width) -> (B, n_rec, d)
            r = np.moveaxis(records, -1, 1)  # (chunks, width, n_rec, d)
            rec_out = r.reshape((-1, n_rec, self.dimension))[: self.batch_size]
        else:
            rec_out = np.empty((self.batch_size, 0, self.dimension))
        return x_end, np.ascontiguousarray(rec_out, dtype=float)
