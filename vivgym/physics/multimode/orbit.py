"""Relative periodic orbits of the multi-mode slow flow: two modes at their own frequencies.

When two cable modes ``j``, ``k`` share the wake, each vibrating at its own frequency
``ω̄_s + ν_j`` and ``ω̄_s + ν_k``, the slow-flow state is periodic in the frame rotating with
``ν_j``: ``z(τ + T) = e^{iθ} z(τ)`` with the beat period ``T = 2π/|ν_j − ν_k|`` and the turn
``θ = ν_j T`` (``z = (A, B)``; the flow is equivariant under ``z → e^{iφ} z``). Such an orbit
attracts only weakly: its slow Floquet multipliers are ``1 − O(ζ ω T)``, about 0.998 a period
on a bare Drake span at 1 m/s, so integrating onto it takes tens of decay times, and a
window-to-window settling test stops it a percent or two short. Newton on the period map
reaches it in a few periods.

Newton–Picard (Lust & Roose): Newton on the cable's ``A(0)``, ``T`` and ``θ`` (``2K + 2`` real
unknowns, the map's derivative in ``A(0)`` by finite differences, one march a column), the
wake's ``B(0)`` replaced at each iteration by its image ``B(T) e^{−iθ}`` (Picard). The wake
relaxes at rates of order one (Van der Pol saturation), so over a period of hundreds of time
units it forgets its start, and the cable feels that start only through the lift, ``O(10⁻⁴)``.
The two conditions that pin the orbit's phase and time origin are
``Re⟨iA_r, A − A_r⟩ = 0`` and ``Re⟨A'_r, A − A_r⟩ = 0`` (``A_r`` the start, ``A'_r`` its rate).
The map is a fixed-step Dormand–Prince march with the step below the stability bound of the
start's Jacobian, so that it is smooth in its start and the finite differences are its
derivative to rounding.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from vivgym.physics.multimode.slowflow import SlowFlowModel, rhs_scratch
from vivgym.physics.multimode.steady import (
    _flow,
    _integrate,
    _residual_jacobian,
    phase_rates,
)

__all__ = ["RelativePeriodicOrbit", "beat", "floquet", "relative_periodic_orbit"]


@dataclass(frozen=True)
class RelativePeriodicOrbit:
    """A relative periodic orbit ``z(τ + T) = e^{iθ} z(τ)`` of the slow flow.

    Attributes
    ----------
    z : ndarray, shape (2K,), complex
        ``(A, B)`` at the orbit's time origin.
    period : float
        ``T``, slow time.
    turn : float
        ``θ`` [rad].
    peak : ndarray, shape (2K,)
        Largest ``|A_j|``, ``|B_j|`` over a period.
    multipliers : ndarray, complex
        The cable's Floquet multipliers (of ``∂A(T)/∂A(0) e^{−iθ}``), the two neutral ones
        (phase and time origin) removed: at the orbit, or for an orbit found from ``near``
        (:func:`relative_periodic_orbit`) from the last derivative Newton used
        (:func:`floquet` computes them at the orbit).
    stable : bool
        Every multiplier within ``1 + 1e-3`` (the slowest decay is ``1 − O(10⁻³)`` a period;
        a growth below ``1e-3`` a period is below what a settling test resolves).
    derivative : ndarray, shape (2K, 2K)
        Derivative of the residual ``A(T) e^{−iθ} − A(0)`` in ``(Re A(0), Im A(0))``, that of
        the multipliers (the monodromy less the identity).
    steps : int
        Steps of the march over a period.
    """

    z: NDArray[np.complex128]
    period: float
    turn: float
    peak: NDArray[np.float64]
    multipliers: NDArray[np.complex128]
    stable: bool
    derivative: NDArray[np.float64]
    steps: int


def _march(z: NDArray, args: tuple, h: float, steps: int, peak: NDArray) -> NDArray:
    """``steps`` Dormand–Prince steps of ``h`` from ``z`` (in place; ``_integrate`` with
    no error control); raises ``peak[i]`` to the largest ``|z_i|`` met; returns ``f(z)`` at
    the end."""
    _integrate(z, args, steps * h, h, 0.0, peak)
    rate = np.empty_like(z)
    _flow(z, args, rate, rhs_scratch(len(z) // 2, args[10]))
    return rate


_REFRESH = 0.8
"""The residual's ratio between iterations above which the derivative is computed anew (at
0.5 it is computed at nearly every iteration, for the same convergence)."""


def _real(z: NDArray) -> NDArray[np.float64]:
    return np.concatenate([z.real, z.imag])


def _complex(x: NDArray) -> NDArray[np.complex128]:
    return x[:len(x) // 2] + 1j * x[len(x) // 2:]


def _stable_step(model: SlowFlowModel, z: NDArray) -> float:
    """``2.5/ρ(Df(z))``, under Dormand–Prince's stability bound on the real axis (3.3/ρ;
    its amplification there is 0.24), at most 2 (the outer modes' detuning turns in about
    60)."""
    d = len(z)
    jac = np.empty((2 * d + 1, 2 * d + 1))
    _residual_jacobian(np.concatenate([z.real, z.imag, [0.0]]), model.arrays(), d - 1, jac)
    radius = float(np.max(np.abs(np.linalg.eigvals(jac[:2 * d, :2 * d]))))  # Df at ν = 0
    return min(2.0, 2.5 / max(radius, 1e-300))


def beat(model: SlowFlowModel, z: NDArray, longest: float = math.inf
         ) -> tuple[float, float] | None:
    """The period and turn of the beating of the two largest cable modes of ``z``, from
    their mean phase rates over about four beats (the beat period estimated from their
    linear detunings); ``None`` for a single mode, when they turn at one rate or when (either
    estimate) they beat more slowly than ``longest``."""
    K = model.modes
    if K < 2:
        return None
    order = np.argsort(np.abs(z[:K]))[::-1]
    j, k = int(order[0]), int(order[1])
    spacing = abs(model.detuning[j] - model.detuning[k])
    if not 2.0 * math.pi / longest < spacing:
        return None
    rates, _ = phase_rates(model, z, 8.0 * math.pi / spacing)
    difference = abs(rates[j] - rates[k])
    if not (difference > 1e-3 * spacing and 2.0 * math.pi / longest < difference):
        return None
    period = 2.0 * math.pi / difference
    return period, float(rates[j]) * period


def relative_periodic_orbit(model: SlowFlowModel, z: NDArray, period: float, turn: float,
                            *, near: RelativePeriodicOrbit | None = None,
                            iterations: int = 30, tol: float = 1e-7
                            ) -> RelativePeriodicOrbit | None:
    """Newton–Picard (module docstring) from ``z = (A, B)`` with the guesses ``period`` and
    ``turn``, or from ``near``, an orbit of a nearby model (a damping retuned, say); ``None``
    unless it converges (relative step in ``A`` and change of ``B`` below ``tol``) within
    ``iterations``.

    The map's derivative is computed at the start (or taken from ``near``) and again only
    when an iteration has not cut the residual by :data:`_REFRESH` (a chord method: the
    Picard half converges linearly anyway), and, unless from ``near``, once more at the
    orbit, for its multipliers (else they are those of the last derivative). It gives up
    once the residual has fallen by less than 10 % in two iterations running or has grown
    tenfold, or when a fourth derivative would be needed: the state is not near such an
    orbit (three modes beating, say)."""
    args = model.arrays()
    if near is not None:
        z, period, turn = near.z, near.period, near.turn
    z = np.array(z, dtype=np.complex128)
    K = model.modes
    if not (np.all(np.isfinite(z)) and period > 0.0 and np.any(z[:K] != 0.0)):
        return None
    ref = z[:K].copy()
    rate = np.empty_like(z)
    _flow(z, args, rate, rhs_scratch(K, args[10]))
    pin = np.stack([_real(1j * ref), _real(rate[:K])])  # phase and time origin
    steps = math.ceil(period / _stable_step(model, z))
    n = 2 * K
    jac = np.zeros((n + 2, n + 2))
    jac[n:, :n] = pin
    if near is not None:
        jac[:n, :n] = near.derivative
    first = last = math.inf
    derivatives = stalled = 0
    for count in range(iterations):
        rotate = np.exp(-1j * turn)
        end = z.copy()
        f_end = _march(end, args, period / steps, steps, np.zeros(2 * K))
        if not np.all(np.isfinite(end)):
            return None
        residual = np.concatenate([_real(end[:K] * rotate - z[:K]),
                                   pin @ _real(z[:K] - ref)])
        size = float(np.linalg.norm(residual[:n]))
        scale = float(np.linalg.norm(z[:K]))
        if count == 0:
            first = size
        stalled = stalled + 1 if size > 0.9 * last else 0
        if size > 10.0 * first or stalled == 2:
            return None
        if (count == 0 and near is None) or size > _REFRESH * last:
            if derivatives == 3:
                return None
            _derivative(jac, z, args, period / steps, steps, rotate, residual[:n])
            derivatives += 1
        last = size
        jac[:n, n] = _real(f_end[:K] * rotate)
        jac[:n, n + 1] = _real(-1j * end[:K] * rotate)
        try:
            delta = np.linalg.solve(jac, -residual)
        except np.linalg.LinAlgError:
            return None
        big = float(np.max(np.abs(delta[:n])))
        if big > 0.3 * scale:  # damped far from the orbit
            delta *= 0.3 * scale / big
        wake = end[K:] * rotate
        moved = float(np.linalg.norm(wake - z[K:])) / max(float(np.linalg.norm(wake)), 1e-300)
        z[:K] += _complex(delta[:n])
        z[K:] = wake
        period += float(delta[n])
        turn += float(delta[n + 1])
        if not period > 0.0:
            return None
        if big <= tol * scale and moved <= tol:
            return _orbit(model, z, period, turn, steps, None if near is None else jac[:n, :n])
    return None


def _derivative(jac: NDArray, z: NDArray, args: tuple, h: float, steps: int,
                rotate: complex, residual: NDArray) -> None:
    """``jac[:2K, :2K]``: the derivative of the residual ``A(T) e^{−iθ} − A(0)`` in ``A(0)``
    (real and imaginary parts), by forward differences of the march."""
    K = len(z) // 2
    eps = 1e-7 * float(np.linalg.norm(z[:K]))
    for c in range(2 * K):
        start = z.copy()
        start[c % K] += eps if c < K else 1j * eps
        _march(start, args, h, steps, np.zeros(2 * K))
        jac[:2 * K, c] = (_real(start[:K] * rotate - z[:K]) - residual) / eps
        jac[c, c] -= 1.0


def _orbit(model: SlowFlowModel, z: NDArray, period: float, turn: float, steps: int,
           derivative: NDArray | None) -> RelativePeriodicOrbit:
    """The orbit from its converged start: peaks over a period, and the residual's
    ``derivative`` in ``A(0)`` (computed at the orbit when not given) with the
    multipliers."""
    K = len(z) // 2
    args = model.arrays()
    peak = np.zeros(len(z))
    end = z.copy()
    _march(end, args, period / steps, steps, peak)
    if derivative is None:
        jac = np.empty((2 * K + 2, 2 * K + 2))
        rotate = np.exp(-1j * turn)
        _derivative(jac, z, args, period / steps, steps, rotate,
                    _real(end[:K] * rotate - z[:K]))
        derivative = jac[:2 * K, :2 * K]
    derivative = derivative.copy()
    mu = np.linalg.eigvals(derivative + np.eye(2 * K))
    neutral = np.argsort(np.abs(mu - 1.0))[:2]
    mu = np.delete(mu, neutral)
    stable = bool(np.all(np.abs(mu) <= 1.0 + 1e-3))
    return RelativePeriodicOrbit(z, period, turn, peak, mu, stable, derivative, steps)


def floquet(model: SlowFlowModel, orbit: RelativePeriodicOrbit) -> RelativePeriodicOrbit:
    """``orbit`` with its multipliers and stability computed at the orbit."""
    return _orbit(model, orbit.z, orbit.period, orbit.turn, orbit.steps, None)
