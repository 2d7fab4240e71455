"""Relative periodic orbits of the multi-mode slow flow: two modes at their own frequencies.

When two cable modes ``j``, ``k`` share the wake, each vibrating at its own frequency
``ω̄_s + ν_j`` and ``ω̄_s + ν_k``, the slow-flow state is periodic in the frame rotating with
``ν_j``: ``z(τ + T) = e^{iθ} z(τ)`` with the beat period ``T = 2π/|ν_j − ν_k|`` and the turn
``θ = ν_j T`` (``z = (A, B)``; the flow is equivariant under ``z → e^{iφ} z``). Such an orbit
attracts only weakly: its slow Floquet multipliers are ``1 − O(ζ ω T)``, about 0.998 a period
on a bare Drake span at 1 m/s, so integrating onto it takes tens of decay times, and a
window-to-window settling test stops it a percent or two short. Newton on the period map
reaches it in a few dozen periods of integration.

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
        The Floquet multipliers (of the monodromy ``∂z(T)/∂z(0) e^{−iθ}``), the two neutral
        ones (phase and time origin) removed; empty unless ``exact``.
    stable : bool or None
        The two neutral multipliers within :data:`_NEUTRAL` of 1 and every other within
        ``1 +`` :data:`_GROWTH` (the slowest decay is ``1 − O(10⁻³)`` a period); ``None``
        unless ``exact``.
    derivative : ndarray, shape (2K, 2K)
        Derivative of the residual ``A(T) e^{−iθ} − A(0)`` in ``(Re A(0), Im A(0))``, the
        wake's start held: Newton's last, or (``exact``) the monodromy's block at the orbit.
    exact : bool
        The multipliers were computed, from the monodromy at the orbit (:func:`floquet`).
        ``derivative`` plus the identity would not do: it leaves out the wake's response to
        a change of the cable's start, which moves the neutral multipliers by up to 4e-3
        (1 m/s, bare Drake), more than the slowest decay.
    steps : int
        Steps of the march over a period.
    """

    z: NDArray[np.complex128]
    period: float
    turn: float
    peak: NDArray[np.float64]
    multipliers: NDArray[np.complex128]
    stable: bool | None
    derivative: NDArray[np.float64]
    steps: int
    exact: bool


def _march(z: NDArray, args: tuple, h: float, steps: int, peak: NDArray) -> None:
    """``steps`` Dormand–Prince steps of ``h`` from ``z`` (in place; ``_integrate`` with
    no error control); raises ``peak[i]`` to the largest ``|z_i|`` met."""
    _integrate(z, args, steps * h, h, 0.0, peak)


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
                            *, derivative: NDArray | None = None,
                            exact: bool = True, iterations: int = 30, tol: float = 1e-7
                            ) -> RelativePeriodicOrbit | None:
    """Newton–Picard (module docstring) from ``z = (A, B)`` with the guesses ``period`` and
    ``turn`` (an orbit of a nearby model, a damping retuned say, gives all three and its
    ``derivative``); ``None`` unless it converges (relative step in ``A`` and change of
    ``B`` below ``tol``) within ``iterations``.

    The map's derivative in ``A(0)`` is computed at the start (or taken as ``derivative``) and
    again only when an iteration has not cut the residual by :data:`_REFRESH` (a chord
    method: the Picard half converges linearly anyway). A step moves ``A`` by at most 30 %
    and ``T`` by at most 10 %. Newton gives up once the residual has fallen by less than
    10 % in two iterations running or has grown tenfold, or when a fourth derivative would
    be needed: the state is not near such an orbit (three modes beating, say). With
    ``exact``, the whole monodromy is then computed at the orbit, for its multipliers (one
    march for each real entry of ``z``); else they are left for :func:`floquet`."""
    args = model.arrays()
    z = np.array(z, dtype=np.complex128)
    K = model.modes
    if not (np.all(np.isfinite(z)) and 0.0 < period < math.inf and np.any(z[:K] != 0.0)):
        return None
    ref = z[:K].copy()
    rate, scratch = np.empty_like(z), rhs_scratch(K, args[10])
    _flow(z, args, rate, scratch)
    pin = np.stack([_real(1j * ref), _real(rate[:K])])  # phase and time origin
    steps = math.ceil(period / _stable_step(model, z))
    n = 2 * K
    jac = np.zeros((n + 2, n + 2))
    jac[n:, :n] = pin
    if derivative is not None:
        jac[:n, :n] = derivative
    first = last = math.inf
    derivatives = stalled = 0
    for count in range(iterations):
        rotate = np.exp(-1j * turn)
        end = z.copy()
        _march(end, args, period / steps, steps, np.zeros(2 * K))
        if not np.all(np.isfinite(end)):
            return None
        _flow(end, args, rate, scratch)  # f at the end: the column of T
        residual = np.concatenate([_real(end[:K] * rotate - z[:K]),
                                   pin @ _real(z[:K] - ref)])
        size = float(np.linalg.norm(residual[:n]))
        scale = float(np.linalg.norm(z[:K]))
        if count == 0:
            first = size
        stalled = stalled + 1 if size > 0.9 * last else 0
        if size > 10.0 * first or stalled == 2:
            return None
        if (count == 0 and derivative is None) or size > _REFRESH * last:
            if derivatives == 3:
                return None
            _derivative(jac, z, args, period / steps, steps, rotate, residual[:n])
            derivatives += 1
        last = size
        jac[:n, n] = _real(rate[:K] * rotate)
        jac[:n, n + 1] = _real(-1j * end[:K] * rotate)
        try:
            delta = np.linalg.solve(jac, -residual)
        except np.linalg.LinAlgError:
            return None
        big = float(np.max(np.abs(delta[:n])))
        damp = min(1.0, 0.3 * scale / max(big, 1e-300), 0.1 * period / max(abs(delta[n]), 1e-300))
        if damp < 1.0:  # far from the orbit: at most 30 % of |A| and 10 % of T a step
            delta *= damp
            big *= damp
        wake = end[K:] * rotate
        moved = float(np.linalg.norm(wake - z[K:])) / max(float(np.linalg.norm(wake)), 1e-300)
        z[:K] += _complex(delta[:n])
        z[K:] = wake
        period += float(delta[n])
        turn += float(delta[n + 1])
        if not period > 0.0:
            return None
        if big <= tol * scale and moved <= tol:
            return _orbit(model, z, period, turn, steps, jac[:n, :n], exact)
    return None


def _derivative(jac: NDArray, z: NDArray, args: tuple, h: float, steps: int,
                rotate: complex, residual: NDArray, entries: int | None = None) -> None:
    """``jac[:2m, :2m]``: the derivative of the residual ``z(T) e^{−iθ} − z(0)`` of the
    first ``m = entries`` entries of ``z`` (default ``K``: the cable's ``A``) in their start
    (real parts, then imaginary), by forward differences of the march."""
    m = len(z) // 2 if entries is None else entries
    eps = 1e-7 * float(np.linalg.norm(z[:m]))
    for c in range(2 * m):
        start = z.copy()
        start[c % m] += eps if c < m else 1j * eps
        _march(start, args, h, steps, np.zeros(len(z)))
        jac[:2 * m, c] = (_real(start[:m] * rotate - z[:m]) - residual) / eps
        jac[c, c] -= 1.0


def _orbit(model: SlowFlowModel, z: NDArray, period: float, turn: float, steps: int,
           derivative: NDArray, exact: bool) -> RelativePeriodicOrbit:
    """The orbit from its converged start: its peaks over a period, Newton's last
    ``derivative``, and (``exact``) the monodromy at the orbit, by one march for each real
    entry of ``z``: its multipliers, its cable block less the identity the derivative."""
    d = len(z)
    K = d // 2
    args = model.arrays()
    peak = np.zeros(d)
    end = z.copy()
    _march(end, args, period / steps, steps, peak)
    if not exact:
        return RelativePeriodicOrbit(z, period, turn, peak, np.empty(0, dtype=complex), None,
                                     np.array(derivative), steps, False)
    rotate = np.exp(-1j * turn)
    jac = np.empty((2 * d, 2 * d))
    _derivative(jac, z, args, period / steps, steps, rotate, _real(end * rotate - z), d)
    cable = np.r_[0:K, d:d + K]  # (Re A, Im A) among (Re A, Re B, Im A, Im B)
    derivative = jac[np.ix_(cable, cable)]
    if not np.all(np.isfinite(jac)):
        return RelativePeriodicOrbit(z, period, turn, peak, np.full(2 * d - 2, np.nan),
                                     False, derivative, steps, True)
    mu = np.linalg.eigvals(jac + np.eye(2 * d))
    pair = np.argsort(np.abs(mu - 1.0))[:2]
    found = bool(np.all(np.abs(mu[pair] - 1.0) <= _NEUTRAL))
    mu = np.delete(mu, pair)
    stable = found and bool(np.all(np.abs(mu) <= 1.0 + _GROWTH))
    return RelativePeriodicOrbit(z, period, turn, peak, mu, stable, derivative, steps, True)


_NEUTRAL = 1e-4
"""How far from 1 the two neutral multipliers (phase and time origin) may lie: the finite
differences' error; further off, they cannot be told from a slow one."""
_GROWTH = 1e-4
"""Largest growth a period of a stable orbit's other multipliers, the same error. A growth
of 1e-4 a period, over the 12 or more periods of a window, is well below the window test's
0.5 %."""


def floquet(model: SlowFlowModel, orbit: RelativePeriodicOrbit) -> RelativePeriodicOrbit:
    """``orbit`` with its multipliers and stability computed at the orbit."""
    return _orbit(model, orbit.z, orbit.period, orbit.turn, orbit.steps, orbit.derivative,
                  True)
