"""Right-hand sides of the slow flow (module docstring of :mod:`vivgym.physics.slowflow`):
rotating frame ``(Ã, B)``, the wake's frame ``(Re u, Im u, b)`` with its analytic Jacobian, and
the polar flow ``(a, q, Γ)`` of paper Eq. 33 with its Jacobian.
"""

from __future__ import annotations

import numba
import numpy as np
from numpy.typing import ArrayLike, NDArray

from vivgym.physics.slowflow.coefficients import (
    K_BACKBONE,
    K_CL0_SQ,
    K_COUPLING,
    K_DECAY,
    K_DETUNING,
    K_FEEDBACK,
    K_FOUR_R,
    K_Q0_HALF,
    K_W0,
    K_W2,
    K_W4,
    K_WAKE,
    K_WAKE_GAIN,
    SlowFlowCoefficients,
)

__all__ = [
    "polar_jacobian",
    "polar_rhs",
    "rotating_rhs",
    "slow_rhs",
    "wake_frame_jacobian",
    "wake_frame_rhs",
]


@numba.njit(cache=True)
def slow_rhs(z: NDArray, k: NDArray, out: NDArray) -> None:
    """Rotating-frame slow flow ``z' = f(z)``, ``z = (Re Ã, Im Ã, Re B, Im B)``, into ``out``.

    ``Ã' = (−iΔ − D + i k2 |Ã|²) Ã − i c B`` and
    ``B' = (k4 (C_L0² − 4r |B|²) + i w(|B|)) B + k7 Ã`` with the wake's second-order phase
    rate ``w(b) = k10 + k11 b² + k12 b⁴`` (zero in the first-order flow; ``B = q0/2`` fixed
    with sinusoidal lift). No singularity at ``a = 0``.
    """
    ar, ai = z[0], z[1]
    if k[K_WAKE] > 0.0:
        br, bi = z[2], z[3]
    else:
        br, bi = k[K_Q0_HALF], 0.0
    a2 = ar * ar + ai * ai
    rot = -k[K_DETUNING] + k[K_BACKBONE] * a2  # imaginary part of the factor multiplying Ã
    out[0] = -k[K_DECAY] * ar - rot * ai + k[K_COUPLING] * bi
    out[1] = -k[K_DECAY] * ai + rot * ar - k[K_COUPLING] * br
    if k[K_WAKE] > 0.0:
        b2 = br * br + bi * bi
        gain = k[K_WAKE_GAIN] * (k[K_CL0_SQ] - k[K_FOUR_R] * b2)
        turn = k[K_W0] + (k[K_W2] + k[K_W4] * b2) * b2  # second-order wake phase rate w(|B|)
        out[2] = gain * br - turn * bi + k[K_FEEDBACK] * ar
        out[3] = gain * bi + turn * br + k[K_FEEDBACK] * ai
    else:
        out[2] = 0.0
        out[3] = 0.0


@numba.njit(cache=True)
def wake_frame_rhs(z: NDArray, k: NDArray, out: NDArray) -> None:
    """The slow flow in the frame of the wake's phase: ``z = (Re u, Im u, b)`` with
    ``b = |B| > 0`` and ``u = Ã e^{−i arg B}``.

    The common phase is factored out, so steady states are fixed points (adaptive steps grow
    without bound near them) and ``a = 0`` is regular; ``b = 0`` is not (use
    :func:`slow_rhs` there). With ``φ' = k7 Im u / b + w(b)`` (``w`` as in :func:`slow_rhs`):
    ``u' = (−iΔ − D + i k2 |u|² − iφ') u − i c b``, ``b' = k4 (C_L0² − 4r b²) b + k7 Re u``.
    Wake model only.
    """
    ur, ui, b = z[0], z[1], z[2]
    b2 = b * b
    phase_rate = k[K_FEEDBACK] * ui / b + k[K_W0] + (k[K_W2] + k[K_W4] * b2) * b2
    rot = -k[K_DETUNING] + k[K_BACKBONE] * (ur * ur + ui * ui) - phase_rate
    out[0] = -k[K_DECAY] * ur - rot * ui
    out[1] = -k[K_DECAY] * ui + rot * ur - k[K_COUPLING] * b
    out[2] = k[K_WAKE_GAIN] * (k[K_CL0_SQ] - k[K_FOUR_R] * b * b) * b + k[K_FEEDBACK] * ur


def rotating_rhs(z: ArrayLike, co: SlowFlowCoefficients) -> NDArray[np.float64]:
    """:func:`slow_rhs` for states of shape ``(..., 4)`` (``a = 2|Ã|``, ``q = 2|B|``)."""
    z = np.asarray(z, dtype=float)
    flat = np.ascontiguousarray(z.reshape(-1, 4))
    out = np.empty_like(flat)
    k = co.vector
    for i in range(len(flat)):
        slow_rhs(flat[i], k, out[i])
    return out.reshape(z.shape)


def polar_rhs(state: ArrayLike, co: SlowFlowCoefficients) -> NDArray[np.float64]:
    """The polar slow flow ``(a', q', Γ')`` of Eq. 33 (singular at ``a = 0`` or ``q = 0``).

    With sinusoidal lift ``q`` is fixed at ``q0`` (``q' = 0``) and ``Γ`` is the phase of the
    lift relative to the cable.
    """
    state = np.asarray(state, dtype=float)
    a, q, gamma = state[..., 0], state[..., 1], state[..., 2]
    c, half_f = co.coupling, 0.5 * co.omega_y * co.F
    da = -co.decay * a + c * q * np.sin(gamma)
    if co.wake:
        dq = co.wake_gain(q) * q + half_f * a * np.cos(gamma)
        dphi = -half_f * (a / q) * np.sin(gamma) + co.wake_frequency(q)
    else:
        dq = np.zeros_like(q)
        dphi = np.zeros_like(q)
    dtheta = -co.detuning + co.backbone * a * a - c * (q / a) * np.cos(gamma)
    return np.stack([da, dq, dphi - dtheta], axis=-1)


def polar_jacobian(state: ArrayLike, co: SlowFlowCoefficients) -> NDArray[np.float64]:
    """Jacobian of :func:`polar_rhs` by central differences, shape ``(..., 3, 3)``.

    Steps are relative to each coordinate; the polar flow is smooth away from ``a, q = 0``.
    """
    state = np.asarray(state, dtype=float)
    out = np.empty((*state.shape[:-1], 3, 3))
    for j in range(3):
        if j < 2:
            size = 1e-6 * np.maximum(np.abs(state[..., j]), 1e-3)
        else:
            size = np.full(state.shape[:-1], 1e-6)
        plus = state.copy()
        minus = state.copy()
        plus[..., j] += size
        minus[..., j] -= size
        out[..., :, j] = (polar_rhs(plus, co) - polar_rhs(minus, co)) / (2.0 * size[..., None])
    return out


@numba.njit(cache=True)
def wake_frame_jacobian(z: NDArray, k: NDArray, jac: NDArray) -> None:
    """Analytic Jacobian of :func:`~vivgym.physics.slowflow.wake_frame_rhs`."""
    ur, ui, b = z[0], z[1], z[2]
    b2 = b * b
    turn = k[K_W0] + (k[K_W2] + k[K_W4] * b2) * b2
    d_turn = (2.0 * k[K_W2] + 4.0 * k[K_W4] * b2) * b  # w'(b)
    rot = -k[K_DETUNING] + k[K_BACKBONE] * (ur * ur + ui * ui) - k[K_FEEDBACK] * ui / b - turn
    d_ur, d_ui = 2.0 * k[K_BACKBONE] * ur, 2.0 * k[K_BACKBONE] * ui - k[K_FEEDBACK] / b
    d_b = k[K_FEEDBACK] * ui / b2 - d_turn
    jac[0, 0] = -k[K_DECAY] - d_ur * ui
    jac[0, 1] = -rot - d_ui * ui
    jac[0, 2] = -d_b * ui
    jac[1, 0] = rot + d_ur * ur
    jac[1, 1] = -k[K_DECAY] + d_ui * ur
    jac[1, 2] = d_b * ur - k[K_COUPLING]
    jac[2, 0] = k[K_FEEDBACK]
    jac[2, 1] = 0.0
    jac[2, 2] = k[K_WAKE_GAIN] * (k[K_CL0_SQ] - 3.0 * k[K_FOUR_R] * b * b)
