"""Between ROM states and slow-flow (complex-amplitude) states.

With ``y = A e^{iω_y τ} + c.c.`` and ``q = B e^{iω̄_s τ} + c.c.`` at ``τ = 0``:
``A = (y − i ẏ/ω_y)/2`` and ``B = (q − i q̇/ω̄_s)/2``. The inverse puts the structure in its
linear mode: ``y = 2 Re A``, ``ẏ = −2 ω_y Im A``, ``v_p = φ_p y``, ``v̇_p = φ_p ẏ``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["complex_amplitudes", "rom_state"]


def complex_amplitudes(x: ArrayLike, omega_y: ArrayLike, omega_s: ArrayLike
                       ) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]:
    """``(A, B)`` of ROM states ``x`` of shape ``(..., 4 + 2n)``."""
    x = np.asarray(x, dtype=float)
    a = 0.5 * (x[..., 0] - 1j * x[..., 1] / np.asarray(omega_y))
    b = 0.5 * (x[..., 2] - 1j * x[..., 3] / np.asarray(omega_s))
    return a, b


def rom_state(a: ArrayLike, b: ArrayLike, phi: ArrayLike, omega_y: ArrayLike,
              omega_s: ArrayLike) -> NDArray[np.float64]:
    """ROM states from complex amplitudes ``A``, ``B`` (shape ``(...)``) and the mode's
    suspended-mass amplitudes ``φ`` (shape ``(..., n)``); inverse of
    :func:`complex_amplitudes` on the mode."""
    a = np.asarray(a, dtype=complex)
    b = np.asarray(b, dtype=complex)
    phi = np.asarray(phi, dtype=float)
    y = 2.0 * a.real
    dy = -2.0 * np.asarray(omega_y) * a.imag
    q = 2.0 * b.real
    dq = -2.0 * np.asarray(omega_s) * b.imag
    absorbers = np.stack([phi * y[..., None], phi * dy[..., None]], axis=-1)
    head = np.stack([y, dy, q, dq], axis=-1)
    return np.concatenate([head, absorbers.reshape(*phi.shape[:-1], -1)], axis=-1)
