"""Steady states of the multi-mode slow flow: relative equilibria by Newton, and settling.

A relative equilibrium ``z(τ) = z₀ e^{iντ}`` (``z = (A, B)``) solves ``f(z₀) = iν z₀``; with
the phase of its largest entry fixed it is a regular root of ``4K + 1`` real equations in
``4K + 1`` unknowns (``z₀`` and ``ν``), found by Newton (compiled, exact Jacobian).
Its stability is that of the flow in the frame rotating with ``ν``: the eigenvalues of
``Df − iν``, the phase mode's zero removed.

:func:`steady_state` starts from a given state (a sweep's previous point: the branch is
followed while it exists and is stable, the hysteresis) or from a seed: the flow is
integrated (Dormand–Prince 5(4)) until the wake has saturated and the cable's response is
built up, then polished. When no stable relative equilibrium is near the trajectory, the
modes vibrate at their own frequencies: two beating modes make a relative periodic orbit,
found by Newton on the period map (:mod:`~vivgym.physics.multimode.orbit`) and taken once
the trajectory reaches it; otherwise it integrates on, window by window, until the modes'
peaks stop changing (``steady``) or the time runs out.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numba
import numpy as np
from numpy.typing import NDArray

from vivgym.physics.multimode.slowflow import (
    SlowFlowModel,
    rhs_scratch,
    slow_jacobian,
    slow_rhs,
)

if TYPE_CHECKING:
    from vivgym.physics.multimode.orbit import RelativePeriodicOrbit

__all__ = ["SteadyState", "envelope", "phase_rates", "relative_equilibrium", "settle",
           "single_mode_states", "steady_state"]

_A = np.array([[0, 0, 0, 0, 0, 0],
               [1 / 5, 0, 0, 0, 0, 0],
               [3 / 40, 9 / 40, 0, 0, 0, 0],
               [44 / 45, -56 / 15, 32 / 9, 0, 0, 0],
               [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729, 0, 0],
               [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656, 0],
               [35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84]])
_E = np.array([71 / 57600, 0, -71 / 16695, 71 / 1920, -17253 / 339200, 22 / 525, -1 / 40])
"""Dormand–Prince 5(4) tableau (the last row of ``_A`` is the fifth-order solution)."""


@numba.njit(cache=True, inline="always")
def _flow(z: NDArray, args: tuple, out: NDArray, scratch: tuple) -> None:
    """``out = f(z)`` (:func:`slow_rhs`; ``scratch`` from :func:`rhs_scratch`)."""
    K = z.shape[0] // 2
    slow_rhs(z[:K], z[K:], args[0], args[1], args[2], args[3], args[4], args[5], args[6],
             args[7], args[8], args[9], args[10], args[11], out[:K], out[K:], scratch[0],
             scratch[1])


@numba.njit(cache=True, inline="always")
def _modulus(x: complex) -> float:
    """``|x|`` without ``hypot``'s guard against overflow (the flow's amplitudes are O(1)),
    a tenth of an integration step's cost."""
    return math.sqrt(x.real * x.real + x.imag * x.imag)


@numba.njit(cache=True)
def _integrate(z: NDArray, args: tuple, duration: float, h: float, rtol: float,
               peak: NDArray) -> tuple[NDArray, float]:
    """Dormand–Prince 5(4) from ``z`` over ``duration``; returns the end state and the last
    step, and raises ``peak[i]`` to the largest ``|z_i|`` met at the steps. With ``rtol``
    zero, a fixed-step march: ``duration/h`` (a whole number) steps of ``h``, none rejected.

    A step whose error estimate is not finite (it overflowed, or a stage passed ~1e154,
    where ``|z|`` overflows) is rejected and the step cut fivefold; a state that is not
    finite to begin with is returned as it is. Raises ``RuntimeError`` when the step is not
    a positive number or falls below ``1e-12`` of ``duration`` (the last step, cut to the
    time left, may be shorter)."""
    d = z.shape[0]
    for i in range(d):
        if not (math.isfinite(z[i].real) and math.isfinite(z[i].imag)):
            return z, h
    k = np.empty((7, d), dtype=np.complex128)
    stage = np.empty(d, dtype=np.complex128)
    scratch = rhs_scratch(d // 2, args[10])
    t = 0.0
    _flow(z, args, k[0], scratch)
    while t < duration:
        if not (h > 0.0 and h >= 1e-12 * duration):  # NaN fails both
            raise RuntimeError("slow flow: the integration step is not positive or fell "
                               "below 1e-12 of the duration (a flow that blows up, or a "
                               "bad first step)")
        last = h >= duration - t if rtol > 0.0 else 1.5 * h > duration - t  # no sliver
        if last:
            h = duration - t
        for s in range(1, 7):
            for i in range(d):
                acc = z[i]
                for r in range(s):
                    acc += h * _A[s, r] * k[r, i]
                stage[i] = acc
            _flow(stage, args, k[s], scratch)
        err = 0.0
        for i in range(d if rtol > 0.0 else 0):
            e = 0j
            for r in range(7):
                e += _E[r] * k[r, i]
            scale = rtol * (_modulus(z[i]) + _modulus(stage[i])) + 1e-14
            ratio = h * _modulus(e) / scale if scale < math.inf else math.nan
            if ratio > err or ratio != ratio:  # a NaN stays (``max`` would drop it)
                err = ratio
        if err <= 1.0:
            t = duration if last else t + h  # exactly: no sliver of a step left over
            z[:] = stage
            k[0] = k[6]
            for i in range(d):
                peak[i] = max(peak[i], _modulus(z[i]))
        if rtol > 0.0:  # else a fixed step
            if err <= 1e30:
                h *= min(4.0, max(0.2, 0.9 * (1.0 / max(err, 1e-10)) ** 0.2))
            else:  # overflowed, or NaN
                h *= 0.2
    return z, h


@numba.njit(cache=True)
def _residual(u: NDArray, args: tuple, pivot: int, out: NDArray) -> None:
    """``f(z) − iνz`` (real and imaginary parts) and ``Im z_pivot`` for ``u = (Re z, Im z,
    ν)``."""
    d = (u.shape[0] - 1) // 2
    z = u[:d] + 1j * u[d:2 * d]
    f = np.empty(d, dtype=np.complex128)
    _flow(z, args, f, rhs_scratch(d // 2, args[10]))
    nu = u[2 * d]
    for i in range(d):
        r = f[i] - 1j * nu * z[i]
        out[i] = r.real
        out[d + i] = r.imag
    out[2 * d] = u[d + pivot]


@numba.njit(cache=True)
def _residual_jacobian(u: NDArray, args: tuple, pivot: int, jac: NDArray) -> None:
    """The Jacobian of :func:`_residual` at ``u``, from the Wirtinger derivatives ``P``,
    ``Q`` of :func:`slow_jacobian` (``∂Re f/∂x = Re(P + Q)``, ``∂Re f/∂y = −Im(P − Q)``,
    ``∂Im f/∂x = Im(P + Q)``, ``∂Im f/∂y = Re(P − Q)``), the ``−iνz`` term and the pivot
    row."""
    n = u.shape[0]
    d = (n - 1) // 2
    K = d // 2
    z = u[:d] + 1j * u[d:2 * d]
    p = np.empty((d, d), dtype=np.complex128)
    q = np.empty((d, d), dtype=np.complex128)
    slow_jacobian(z[:K], z[K:], args[0], args[1], args[2], args[3], args[4], args[5], args[6],
                  args[7], args[8], args[9], args[10], args[11], p, q)
    nu = u[2 * d]
    for i in range(d):
        p[i, i] -= 1j * nu
    for i in range(d):
        for k in range(d):
            total = p[i, k] + q[i, k]
            difference = p[i, k] - q[i, k]
            jac[i, k] = total.real
            jac[i, d + k] = -difference.imag
            jac[d + i, k] = total.imag
            jac[d + i, d + k] = difference.real
        jac[i, 2 * d] = z[i].imag  # ∂(−iνz)/∂ν = −iz
        jac[d + i, 2 * d] = -z[i].real
    for k in range(n):
        jac[2 * d, k] = 0.0
    jac[2 * d, d + pivot] = 1.0


@numba.njit(cache=True)
def _newton(u: NDArray, args: tuple, pivot: int, iterations: int, tol: float
            ) -> tuple[NDArray, bool, NDArray]:
    """Newton on :func:`_residual` with the exact Jacobian (:func:`_residual_jacobian`);
    returns the root, convergence and the last Jacobian."""
    n = u.shape[0]
    d = (n - 1) // 2
    r = np.empty(n)
    jac = np.empty((n, n))
    scale = 0.0
    for i in range(d):
        scale = max(scale, abs(u[i] + 1j * u[d + i]))
    for _ in range(iterations):
        _residual(u, args, pivot, r)
        _residual_jacobian(u, args, pivot, jac)
        delta = np.linalg.solve(jac, -r)
        big = 0.0
        for i in range(2 * d):
            big = max(big, abs(delta[i]))
        damp = 1.0 if big <= 0.5 * scale else 0.5 * scale / big  # damped far from a root
        for i in range(n):
            u[i] += damp * delta[i]
        big *= damp
        if big <= tol * scale:
            _residual_jacobian(u, args, pivot, jac)  # at the root: its stability
            return u, True, jac
    return u, False, jac


@dataclass(frozen=True)
class SteadyState:
    """A steady (or settled) state of the slow flow.

    Attributes
    ----------
    a, b : ndarray, shape (K,), complex
        ``A_j``, ``B_j`` at the end (``y_j`` swings ``2|A_j|``).
    nu : float
        Rotation rate of a relative equilibrium (response frequency ``ω̄_s + ν``); for a
        multi-frequency state, that of the largest cable mode.
    steady : bool
        The amplitudes ``|A_j|``, ``|B_j|`` no longer change: a stable relative equilibrium
        (Newton-converged, stable in its rotating frame) or a state in which modes vibrate
        at their own frequencies with constant amplitudes.
    coherent : bool
        A relative equilibrium (every mode at one frequency).
    time : float
        Slow time integrated.
    """

    a: NDArray[np.complex128]
    b: NDArray[np.complex128]
    nu: float
    steady: bool
    coherent: bool
    time: float

    def envelope(self, shape: NDArray) -> float:
        """:func:`envelope` of the cable amplitudes ``A``."""
        return envelope(shape, self.a, self.coherent)


def envelope(shape: NDArray, a: NDArray, coherent: bool) -> float:
    """The largest amplitude over the span of modes vibrating with complex amplitudes ``a``:
    ``max_x |Σ_j Y_j(x) a_j|`` when they share one frequency (``coherent``), else
    ``max_x Σ_j |Y_j(x)||a_j|`` (modes at different frequencies pass through every relative
    phase). ``shape``: the modes on a grid of the span, ``(N, K)``."""
    if coherent:  # real and imaginary parts apart: no complex copy of ``shape``
        return float(np.max(np.hypot(shape @ a.real, shape @ a.imag)))
    return float(np.max(np.abs(shape) @ np.abs(a)))


def _rate(z: NDArray, args: tuple) -> float:
    """The cable's mean rotation rate ``Im(A^H A')/|A|²`` (``ν`` of a relative equilibrium)."""
    f = np.empty_like(z)
    _flow(z, args, f, rhs_scratch(len(z) // 2, args[10]))
    return float(np.vdot(z[:len(z) // 2], f[:len(z) // 2]).imag
                 / max(np.vdot(z[:len(z) // 2], z[:len(z) // 2]).real, 1e-300))


def relative_equilibrium(model: SlowFlowModel, z: NDArray, nu: float | None = None,
                         *, iterations: int = 30, within: float | None = None
                         ) -> tuple[NDArray, float, bool, bool]:
    """Newton from ``z = (A, B)`` (complex, ``2K``) to a relative equilibrium.

    Returns the root, its ``ν``, whether Newton converged, and whether the root is stable.
    With ``within``, a root whose moduli differ from ``z``'s by ``within`` or more (relative,
    in the Euclidean norm) counts as not stable without its eigenvalues being computed: for
    callers that want only a stable root near ``z``.
    """
    root, nu, ok, stable, _ = _equilibrium(model, z, nu, iterations, within, direction=False)
    return root, nu, ok, stable


def _equilibrium(model: SlowFlowModel, z: NDArray, nu: float | None, iterations: int,
                 within: float | None = None, *, direction: bool = True
                 ) -> tuple[NDArray, float, bool, bool, NDArray | None]:
    """:func:`relative_equilibrium`, and (``direction``) the most unstable direction
    (complex ``2K``) of an unstable root: the eigenvectors are computed only then."""
    args = model.arrays()
    z = np.asarray(z, dtype=np.complex128)
    d = len(z)
    pivot = int(np.argmax(np.abs(z[d // 2:]))) + d // 2  # the wake: never zero at lock-in
    z = z * np.exp(-1j * np.angle(z[pivot]))
    nu = _rate(z, args) if nu is None else float(nu)
    u = np.concatenate([z.real, z.imag, [nu]])
    try:
        u, ok, jac = _newton(u, args, pivot, iterations, 1e-12)
    except Exception:  # a singular Jacobian
        return z, nu, False, False, None
    root = u[:d] + 1j * u[d:2 * d]
    if not ok or not np.all(np.isfinite(u)):
        return root, float(u[-1]), False, False, None
    if within is not None and not (np.linalg.norm(np.abs(root) - np.abs(z))
                                   < within * np.linalg.norm(z)):
        return root, float(u[-1]), True, False, None
    ev = np.linalg.eigvals(jac[:2 * d, :2 * d])
    keep = np.ones(len(ev), dtype=bool)
    keep[int(np.argmin(np.abs(ev)))] = False  # the phase mode
    worst = int(np.argmax(np.where(keep, ev.real, -np.inf)))
    stable = bool(ev[worst].real < 1e-9 * max(1.0, float(np.max(np.abs(ev)))))
    if stable or not direction:
        return root, float(u[-1]), True, stable, None
    ev, vectors = np.linalg.eig(jac[:2 * d, :2 * d])
    keep = np.ones(len(ev), dtype=bool)
    keep[int(np.argmin(np.abs(ev)))] = False
    worst = int(np.argmax(np.where(keep, ev.real, -np.inf)))
    v = vectors[:, worst].real  # a real direction of (Re z, Im z) in the unstable space
    return root, float(u[-1]), True, stable, v[:d] + 1j * v[d:]


SETTLE_RTOL = 1e-5
"""Relative tolerance of :func:`settle`. The settled amplitudes of a bare Drake span at
1–6 m/s (multi-frequency states included) agree with those at ``1e-7`` to four digits, at
half the cost; at ``1e-4`` they drift by 0.7 %."""


def settle(model: SlowFlowModel, z: NDArray, duration: float, h: float | None = None,
           peak: NDArray | None = None, rtol: float = SETTLE_RTOL) -> tuple[NDArray, float]:
    """Integrate from ``z`` over ``duration`` (:func:`_integrate`); ``peak``, if given, is
    raised to the largest ``|z_i|`` on the way."""
    if not rtol > 0.0:  # NaN too (``_integrate`` marches fixed steps at 0)
        raise ValueError(f"rtol: must be > 0, got {rtol!r}")
    z = np.array(z, dtype=np.complex128)
    h = 0.1 / model.omega_s if h is None else h
    peak = np.zeros(len(z)) if peak is None else peak
    return _integrate(z, model.arrays(), float(duration), h, float(rtol), peak)


def phase_rates(model: SlowFlowModel, z: NDArray, duration: float, *, samples: int = 400
                ) -> tuple[NDArray[np.float64], NDArray]:
    """The mean phase rate of each entry of ``z = (A, B)`` over ``duration`` of the flow from
    ``z`` (its phase unwrapped at ``samples`` points; for a multi-frequency state, each
    amplitude's dominant frequency relative to ``ω̄_s``), and the state at the end."""
    if not duration > 0.0:
        raise ValueError(f"duration: must be > 0, got {duration!r}")
    z = np.array(z, dtype=np.complex128)
    step = duration / samples
    phases = np.empty((samples + 1, len(z)))
    phases[0] = np.angle(z)
    h = None
    for i in range(samples):
        z, h = settle(model, z, step, h)
        phases[i + 1] = np.angle(z)
    turned = np.unwrap(phases, axis=0)
    return (turned[-1] - turned[0]) / duration, z


def steady_state(model: SlowFlowModel, z0: NDArray, *, follow: bool = False,
                 max_time: float | None = None, tol: float = 5e-3,
                 retune: Callable[[SlowFlowModel, SteadyState], SlowFlowModel] | None = None
                 ) -> SteadyState:
    """The state the slow flow settles on from ``z0 = (A, B)``.

    Parameters
    ----------
    model : SlowFlowModel
        The flow; its cable's linear flow must decay (``ValueError`` otherwise: the windows
        are its decay times).
    z0 : ndarray, shape (2K,), complex
        Start: a seed, or (``follow``) the previous state of a sweep; not all zero when the
        wake is on (``ValueError``: the flow would stay at rest and call it steady).
    follow : bool
        Try Newton from ``z0`` first (a branch followed through a sweep).
    max_time : float, optional
        Longest slow time integrated (default 200 decay times of the band).
    tol : float
        Relative change of the modal amplitudes' peaks between two windows of two decay
        times below which a multi-frequency state counts as steady; its amplitudes are then
        the last window's peaks (modes at their own frequencies beat: the instantaneous
        ``|A_j|`` swing within a window, their peaks do not). Two beating modes are
        instead taken on their relative periodic orbit, with its peaks over a period, once
        a window's two largest cable modes are within 15 % of it (:data:`_ORBIT_TRIES`).
    retune : callable, optional
        ``retune(model, state)`` after each window of the integration whose peaks are
        within 10 % of the last window's (``state``: the window's peaks as a multi-frequency
        state): the flow to go on with (an amplitude-dependent
        damping, say); the state is steady only once it returns ``model`` itself.
    """
    K = model.modes
    args = model.arrays()
    decay = model.slowest_decay_rate
    if not decay > 0.0:
        raise ValueError(f"model: the cable's linear flow must decay (its slowest rate is "
                         f"{decay:.3g}); the windows of the integration are its decay times")
    max_time = 200.0 / decay if max_time is None else float(max_time)
    z = np.asarray(z0, dtype=np.complex128)
    if model.wake and not np.any(z != 0.0):
        raise ValueError("z0: all zero, the cable at rest with no wake, a state the flow "
                         "never leaves though any disturbance grows from it; start from a "
                         "seed (a small wake)")
    if follow:
        root, nu, ok, stable = relative_equilibrium(model, z)
        if ok and stable:
            return SteadyState(root[:K], root[K:], nu, True, True, 0.0)
    t, h = 0.0, None
    window = 2.0 / decay
    orbit_tries, candidate = 0, None
    previous = np.abs(z)
    peak = np.abs(z)
    while t < max_time:
        peak = np.zeros(len(z))
        for _ in range(_NEWTON_TRIES):  # Newton a few times a window: a transient that
            z, h = settle(model, z, window / _NEWTON_TRIES, h, peak)  # nears a stable root
            t += window / _NEWTON_TRIES  # ends there
            root, nu, ok, stable = relative_equilibrium(model, z, within=0.1)
            if ok and stable:
                return SteadyState(root[:K], root[K:], nu, True, True, t)
        change = np.linalg.norm(peak - previous) / max(np.linalg.norm(peak), 1e-300)
        if change <= _SETTLING:  # a relative periodic orbit near: sought, then confirmed
            if (candidate is None and orbit_tries < _ORBIT_TRIES  # by the trajectory
                    and change <= _ORBIT_CHANGE * 0.5 ** orbit_tries):
                orbit_tries += 1
                candidate = _orbit_candidate(model, z)
            if candidate is not None and _same_pair(candidate[1].peak, peak, K):
                found, model = _orbit_state(*candidate, model, t, retune)
                if found is not None:
                    return found
                candidate, args, previous = None, model.arrays(), peak
                continue  # lost: a window more, on the model it ended on
        # retuned once the transient is over
        same = (retune is None or change > _SETTLING
                or (new := retune(model, _peaks(z, peak, args, t, False))) is model)
        if same and change <= tol:
            return _peaks(z, peak, args, t, True)
        if not same:
            model, args = new, new.arrays()
        previous = peak
    return _peaks(z, peak, args, t, False)


_NEWTON_TRIES = 4
"""Newton attempts per window of :func:`steady_state`'s integration."""
_SETTLING = 0.1
"""Change of the peaks between windows below which :func:`steady_state` takes the
transient for over: it then seeks a relative periodic orbit and retunes the model."""
_ORBIT_TRIES = 3
"""Attempts at a relative periodic orbit per :func:`steady_state`: at the first window
within :data:`_ORBIT_CHANGE` of the last, then at windows twice, four times as close. An
orbit found is the steady state once a window's two largest cable modes (that window's or
a later one's) are its own, within 15 % (:func:`_same_pair`)."""
_ORBIT_CHANGE = 0.05
"""Largest change between windows at which an orbit is first sought; it halves with each
attempt."""
_ORBIT_PERIODS = 1.0 / 12.0
"""Longest beat period, in windows, for which an orbit is sought: Newton costs some 30
periods of integration, which must be well under the windows it saves."""
_ORBIT_RETUNES = 8
"""Most retunings (``retune``) of a relative periodic orbit before it counts as steady."""


def _same_pair(orbit: NDArray, window: NDArray, K: int) -> bool:
    """Whether the two largest cable modes of an orbit's peaks are the window's, each within
    15 % of it (the window's smaller modes may still be decaying from the start)."""
    pair = np.argsort(orbit[:K])[::-1][:2]
    return (set(pair) == set(np.argsort(window[:K])[::-1][:2])
            and bool(np.all(np.abs(window[pair] - orbit[pair]) <= 0.15 * orbit[pair])))


def _orbit_candidate(model: SlowFlowModel, z: NDArray
                     ) -> tuple[SlowFlowModel, RelativePeriodicOrbit] | None:
    """The relative periodic orbit that Newton reaches from ``z``
    (:mod:`~vivgym.physics.multimode.orbit`), with its model; ``None`` when there is none,
    or the beat is too slow to be worth it (:data:`_ORBIT_PERIODS`). Its stability is left
    for :func:`_orbit_state`, once the trajectory has reached it."""
    from vivgym.physics.multimode.orbit import beat, relative_periodic_orbit  # builds on this

    guess = beat(model, z, longest=_ORBIT_PERIODS * 2.0 / model.slowest_decay_rate)
    orbit = None if guess is None else relative_periodic_orbit(model, z, *guess, exact=False)
    return None if orbit is None else (model, orbit)


def _orbit_state(at: SlowFlowModel, orbit: RelativePeriodicOrbit, model: SlowFlowModel,
                 t: float, retune: Callable[[SlowFlowModel, SteadyState], SlowFlowModel] | None
                 ) -> tuple[SteadyState | None, SlowFlowModel]:
    """The steady state of :func:`steady_state` on ``orbit`` (of the model ``at``), found
    again on ``model`` and after each ``retune`` that changes the model, and stable there;
    ``None`` when it is lost. Also the model to go on with."""
    from vivgym.physics.multimode.orbit import floquet, relative_periodic_orbit

    for _ in range(_ORBIT_RETUNES):
        if model is not at:
            orbit = relative_periodic_orbit(model, orbit.z, orbit.period, orbit.turn,
                                            derivative=orbit.derivative, exact=False)
            if orbit is None:
                return None, model
            at = model
        state = _peaks(orbit.z, orbit.peak, model.arrays(), t, True)
        model = model if retune is None else retune(model, state)
        if model is at:
            return (state if floquet(model, orbit).stable else None), model
    return None, model


def _peaks(z: NDArray, peak: NDArray, args: tuple, t: float, steady: bool) -> SteadyState:
    """A multi-frequency state: the window's peak amplitudes with the last phases."""
    K = len(z) // 2
    a = peak * np.exp(1j * np.angle(z))
    return SteadyState(a[:K], a[K:], _rate(z, args), steady, False, t)


def single_mode_states(model: SlowFlowModel) -> list[tuple[NDArray, float]]:
    """The stable relative equilibria that grow out of each mode alone: Newton from the
    wake's free limit cycle in mode ``j`` and the cable's linear response to it, one start
    per mode (distinct roots with a non-zero cable kept)."""
    K = model.modes
    free = 0.5 * np.sqrt(model.cl0_sq / max(model.wake_tensor[0, 0, 0, 0] / 4.0, 1e-300))
    out: list[tuple[NDArray, float]] = []
    for j in range(K):
        for shift in (1.0, 0.5, 0.0):
            nu = -shift * model.detuning[j]  # locked at the mode, halfway, at the wind
            z = np.zeros(2 * K, dtype=np.complex128)
            z[K + j] = free
            z[j] = -1j * model.lift[j, j] * free / (1j * nu + model.linear[j, j])
            root, nu, ok, stable, direction = _equilibrium(model, z, nu, 30)
            if ok and not stable and direction is not None and np.max(np.abs(root[:K])) > 0:
                # mode j alone is an invariant, unstable state: the wake spreads over its
                # neighbours; follow the unstable direction both ways
                for sign in (1.0, -1.0):
                    step = direction / np.linalg.norm(direction) * 0.3 * np.linalg.norm(root)
                    cand, nu2, ok2, stable2, _ = _equilibrium(model, root + sign * step,
                                                              None, 40)
                    if ok2 and stable2:
                        root, nu, ok, stable = cand, nu2, ok2, stable2
                        break
            if ok and stable and np.max(np.abs(root[:K])) > 1e-9 * free:
                break
        else:
            continue
        if all(np.linalg.norm(np.abs(root) - np.abs(r)) > 1e-6 * np.linalg.norm(root)
               for r, _ in out):
            out.append((root, nu))
    return out
