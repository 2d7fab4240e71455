"""Steady states of the slow flow and frequency-response curves, by exact parametrisation.

Steady states of the rotating-frame slow flow (:mod:`vivgym.physics.slowflow`) are
relative equilibria: ``Ã`` and ``B`` rotate together at a slow rate ``ν`` (the cable responds
at ``ω̄_s + ν``). With ``ρ = B/Ã`` the wake equation gives
``ρ = (ω_y F̄/2)/(i(ν − w(q)) − g(q))`` (``w``: the wake's second-order phase rate, zero in the
first-order flow) and the cable equation splits into ``Im ρ = D/c`` (``D = d/2m``) and
``Δ = −ν + β a² − c Re ρ`` (``β = 3κ_eff/(8 ω_y m)``). The first is a circle in the
``(ν − w, g)`` plane,

    ν − w = ν_m (1 − cos t)/2,   g = −(ν_m/2) sin t,   ν_m = −(ω_y F̄/2) c/D,   t ∈ (0, 2π),

and each point of it gives ``q`` from ``g(q)``, then ``w(q)`` and ``ν``, ``a = q/|ρ|`` and the
detuning ``Δ`` explicitly:
the whole frequency-response curve, every branch and fold, is the image of one circle, with no
root finding (this is the paper's ``G1(a, q) = 0`` of Eq. 44 solved in closed form). ``t → 0``
and ``t → 2π`` are the small-amplitude tails ``σ → ±∞``; where ``g`` would exceed the wake's
linear growth ``ω̄_s G C_L0²/2`` no ``q`` exists and the curve ends on the trivial state. The weak
dependence of the coefficients on ``ω̄_s = ω_y + Δ`` (stall damping, wake growth) is resolved by
fixed-point iteration at each point.

With sinusoidal lift the curve is the classical forced Duffing one, parametrised by ``a``.
Stability: eigenvalues of the Jacobian of the polar flow ``(a, q, Γ)``; the trivial state's from
the linearised rotating-frame flow.

:func:`settle_tail` finishes a long integration near a stable steady state by the linearised
flow about it (Newton's method on the wake-frame flow).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np
from numpy.typing import NDArray

from vivgym.physics.linalg import expm_batch, solve3
from vivgym.physics.slowflow.coefficients import SlowFlowCoefficients
from vivgym.physics.slowflow.equations import polar_jacobian, wake_frame_jacobian, wake_frame_rhs

__all__ = [
    "TAIL_TOLERANCE",
    "FrequencyResponse",
    "frequency_response",
    "settle_tail",
    "states_at",
    "trivial_stability",
]


@dataclass(frozen=True)
class FrequencyResponse:
    """Steady states along a frequency-response curve (physical, unscaled amplitudes).

    Attributes
    ----------
    detuning : ndarray
        ``Δ = ω̄_s − ω_y`` of each point (``σ = Δ/ε²``).
    a, q : ndarray
        Cable modal amplitude and wake amplitude.
    gamma : ndarray
        Phase ``Γ`` of the wake relative to the cable.
    frequency : ndarray
        Response frequency ``ω̄_s + ν``.
    stable : ndarray of bool
        Linear stability of the steady state.
    branch : ndarray of int
        Branch index; points are ordered along each branch. Branch 0 is the trivial state.
    fold : ndarray of bool
        True at points next to a fold (``dΔ`` changes sign along the branch).
    """

    detuning: NDArray[np.float64]
    a: NDArray[np.float64]
    q: NDArray[np.float64]
    gamma: NDArray[np.float64]
    frequency: NDArray[np.float64]
    stable: NDArray[np.bool_]
    branch: NDArray[np.int64]
    fold: NDArray[np.bool_]


def trivial_stability(co: SlowFlowCoefficients) -> bool:
    """Whether ``a = q = 0`` is stable: the linearised rotating-frame flow decays."""
    if not co.wake:
        return False  # a harmonic lift never lets the cable rest
    matrix = np.array([[-1j * co.detuning - co.decay, -1j * co.coupling],
                       [0.5 * co.omega_y * co.F,
                        co.wake_gain(0.0) + 1j * co.wake_frequency(0.0)]], dtype=complex)
    return bool(np.all(np.linalg.eigvals(matrix).real < 0.0))


def _wake_points(co: SlowFlowCoefficients, t: NDArray, iterations: int = 6
                 ) -> tuple[NDArray, ...]:
    half_f = 0.5 * co.omega_y * co.F
    omega_s = np.full(t.shape, co.omega_s)
    for _ in range(iterations):
        decay = (co.damping_fixed + co.stall_gain / omega_s) / (2.0 * co.modal_mass)
        nu_m = -half_f * co.coupling / decay
        # the circle is in (ν − w(q), g): the wake's own phase rate w shifts it along ν
        nu_rel = nu_m * 0.5 * (1.0 - np.cos(t))
        g = -0.5 * nu_m * np.sin(t)
        growth = 0.5 * omega_s * co.G
        with np.errstate(invalid="ignore", divide="ignore"):
            q2 = (co.C_L0 ** 2 - g / growth) / co.wake_ratio
            q = np.sqrt(q2)
            w = co.wake_frequency(q, omega_s)
            nu = nu_rel + w
            norm = g * g + nu_rel * nu_rel
            rho_abs = half_f / np.sqrt(norm)
            a = q / rho_abs
            re_rho = -half_f * g / norm
            delta = -nu + co.backbone * a * a - co.coupling * re_rho
        omega_s = co.omega_y + np.where(np.isfinite(delta), delta, 0.0)
    with np.errstate(invalid="ignore"):
        # Γ is the phase of ρ = B/Ã
        gamma = np.angle(half_f / (1j * nu_rel - g))
    return delta, a, q, gamma, omega_s + nu, omega_s


def _duffing_points(co: SlowFlowCoefficients, s: NDArray, iterations: int = 6
                    ) -> tuple[NDArray, ...]:
    """Sinusoidal lift: ``s ∈ (0, 2π)``, ``sin Γ = sin(s/2)`` sweeps both branches."""
    omega_s = np.full(s.shape, co.omega_s)
    q0 = co.q0
    for _ in range(iterations):
        decay = (co.damping_fixed + co.stall_gain / omega_s) / (2.0 * co.modal_mass)
        a_max = co.coupling * q0 / decay
        sin_g = np.sin(0.5 * s)
        cos_g = np.where(s < np.pi, 1.0, -1.0) * np.sqrt(np.clip(1.0 - sin_g ** 2, 0.0, None))
        a = a_max * sin_g
        with np.errstate(divide="ignore", invalid="ignore"):
            delta = co.backbone * a * a - co.coupling * (q0 / a) * cos_g
        omega_s = co.omega_y + np.where(np.isfinite(delta), delta, 0.0)
    gamma = np.arctan2(sin_g, cos_g)
    return delta, a, np.full(s.shape, q0), gamma, omega_s, omega_s


def frequency_response(co: SlowFlowCoefficients, detuning_range: tuple[float, float], *,
                       points: int = 2000, include_trivial: bool = True) -> FrequencyResponse:
    """All steady states with ``Δ`` in ``detuning_range``, ordered along each branch.

    Parameters
    ----------
    co : SlowFlowCoefficients
        Coefficients (at any ``ω̄_s``; each point uses its own).
    detuning_range : (float, float)
        ``(Δ_min, Δ_max)``; ``Δ = ε² σ``.
    points : int
        Samples of the parametrising circle (the curve is refined near its tails so that the
        points inside the range are roughly evenly spread).
    include_trivial : bool
        Add the trivial state ``a = q = 0`` (wake model only) as branch 0 on a grid of
        ``points//4`` detunings.
    """
    lo, hi = detuning_range
    if not lo < hi:
        raise ValueError(f"detuning_range: expected (min, max) with min < max, got "
                         f"{detuning_range!r}")
    if co.wake and (co.F <= 0.0 or co.G <= 0.0 or co.lift_gain <= 0.0):
        raise ValueError("frequency_response: the wake model needs F > 0, G > 0 and f_L > 0 "
                         "for nontrivial steady states")
    if not co.wake and co.q0 <= 0.0:
        raise ValueError("frequency_response: sinusoidal lift needs q0 > 0")
    # cluster samples near the tails t → 0, 2π where Δ runs off to ±∞
    u = np.linspace(0.0, 1.0, points + 2)[1:-1]
    t = 2.0 * np.pi * (0.5 - 0.5 * np.cos(np.pi * u)) ** 1.0
    t = np.concatenate([np.geomspace(1e-9, t[0], 200, endpoint=False), t,
                        2.0 * np.pi - np.geomspace(t[0], 1e-9, 200)[1:]])
    make = _wake_points if co.wake else _duffing_points
    delta, a, q, gamma, frequency, omega_s = make(co, t)
    valid = np.isfinite(delta) & np.isfinite(a) & (a > 0) & (q > 0)
    inside = valid & (delta >= lo) & (delta <= hi)

    out: dict[str, list[NDArray]] = {k: [] for k in
                                     ("detuning", "a", "q", "gamma", "frequency", "stable",
                                      "branch", "fold")}
    branch_id = 0
    if include_trivial and co.wake:
        grid = np.linspace(lo, hi, max(points // 4, 2))
        stable = np.array([trivial_stability(co.at_shedding_frequency(co.omega_y + dl))
                           for dl in grid])
        for key, value in (("detuning", grid), ("a", np.zeros_like(grid)),
                           ("q", np.zeros_like(grid)), ("gamma", np.zeros_like(grid)),
                           ("frequency", co.omega_y + grid), ("stable", stable),
                           ("branch", np.zeros(grid.shape, dtype=int)),
                           ("fold", np.zeros(grid.shape, dtype=bool))):
            out[key].append(value)
    # contiguous runs of valid points inside the range are the branches
    edges = np.flatnonzero(np.diff(np.concatenate([[0], inside.astype(int), [0]])))
    for start, stop in zip(edges[::2], edges[1::2], strict=True):
        if stop - start < 2:
            continue
        branch_id += 1
        sel = slice(start, stop)
        states = np.stack([a[sel], q[sel], gamma[sel]], axis=-1)
        stable = np.empty(stop - start, dtype=bool)
        for i, (state, ws) in enumerate(zip(states, omega_s[sel], strict=True)):
            jac = polar_jacobian(state, co.at_shedding_frequency(ws))
            eig = np.linalg.eigvals(jac if co.wake else jac[np.ix_([0, 2], [0, 2])])
            stable[i] = bool(np.all(eig.real < 0.0))
        slope = np.sign(np.diff(delta[sel]))
        turn = np.flatnonzero(slope[1:] * slope[:-1] < 0) + 1
        fold = np.zeros(stop - start, dtype=bool)
        fold[turn] = True
        for key, value in (("detuning", delta[sel]), ("a", a[sel]), ("q", q[sel]),
                           ("gamma", gamma[sel]), ("frequency", frequency[sel]),
                           ("stable", stable), ("branch", np.full(stop - start, branch_id)),
                           ("fold", fold)):
            out[key].append(value)
    return FrequencyResponse(**{k: np.concatenate(v) if v else np.empty(0)
                                for k, v in out.items()})


def states_at(curve: FrequencyResponse, detuning: float) -> list[dict[str, float | bool]]:
    """Every steady state of ``curve`` at exactly ``detuning``, by linear interpolation
    between the neighbouring samples of each branch (trivial branch excluded).

    Returns
    -------
    list of dict
        ``{"a", "q", "frequency", "stable", "branch"}`` for each crossing, sorted by ``a``;
        ``stable`` is that of the nearer sample.
    """
    found = []
    for branch in np.unique(curve.branch[curve.branch > 0]):
        idx = np.flatnonzero(curve.branch == branch)
        d = curve.detuning[idx] - detuning
        cross = np.flatnonzero(d[:-1] * d[1:] <= 0.0)
        for c in cross:
            i, j = idx[c], idx[c + 1]
            span = curve.detuning[j] - curve.detuning[i]
            w = 0.0 if span == 0.0 else (detuning - curve.detuning[i]) / span
            near = i if w < 0.5 else j
            found.append({
                "a": float((1 - w) * curve.a[i] + w * curve.a[j]),
                "q": float((1 - w) * curve.q[i] + w * curve.q[j]),
                "frequency": float((1 - w) * curve.frequency[i] + w * curve.frequency[j]),
                "stable": bool(curve.stable[near]),
                "branch": int(branch),
            })
    return sorted(found, key=lambda state: state["a"])


TAIL_TOLERANCE = 1e-3
"""Largest distance (relative) from a stable steady state at which :func:`settle_tail`
replaces the rest of a warm-up by the linearised flow (error about its square)."""


@numba.njit(cache=True)
def settle_tail(y: NDArray, k: NDArray, remaining: float) -> bool:
    """Finish a long integration of ``y`` (wake frame, in place) over ``remaining`` by the
    linearised flow about the steady state it is settling to, if it is close enough.

    Newton's method on the wake-frame flow (:func:`~vivgym.physics.slowflow.wake_frame_rhs`,
    analytic Jacobian) from ``y`` finds the steady state ``z*``. If ``|y − z*| ≤
    TAIL_TOLERANCE |z*|`` and ``z*`` is stable (Routh–Hurwitz on the Jacobian ``J``), the state
    after ``remaining`` is ``z* + exp(J remaining)(y − z*)``, with an error of the order of
    the square of that distance. Returns whether it was applied (``y`` is unchanged if not).
    """
    z = y.copy()
    f = np.empty(3)
    step = np.empty(3)
    jac = np.empty((3, 3))
    converged = False
    for _ in range(30):
        wake_frame_rhs(z, k, f)
        wake_frame_jacobian(z, k, jac)
        for i in range(3):
            f[i] = -f[i]
        solve3(jac, f, step)
        size = 0.0
        for i in range(3):
            z[i] += step[i]
            size = max(size, abs(step[i]))
        if not (math.isfinite(size) and z[2] > 0.0):
            return False
        if size <= 1e-14 * max(abs(z[0]), abs(z[1]), z[2]):
            converged = True
            break
    if not converged:
        return False
    scale = math.sqrt(z[0] * z[0] + z[1] * z[1] + z[2] * z[2])
    distance = math.sqrt((y[0] - z[0]) ** 2 + (y[1] - z[1]) ** 2 + (y[2] - z[2]) ** 2)
    if not distance <= TAIL_TOLERANCE * scale:
        return False
    wake_frame_jacobian(z, k, jac)
    # characteristic polynomial λ³ + a2 λ² + a1 λ + a0 of J
    a2 = -(jac[0, 0] + jac[1, 1] + jac[2, 2])
    a1 = (jac[0, 0] * jac[1, 1] - jac[0, 1] * jac[1, 0] + jac[0, 0] * jac[2, 2]
          - jac[0, 2] * jac[2, 0] + jac[1, 1] * jac[2, 2] - jac[1, 2] * jac[2, 1])
    a0 = -(jac[0, 0] * (jac[1, 1] * jac[2, 2] - jac[1, 2] * jac[2, 1])
           - jac[0, 1] * (jac[1, 0] * jac[2, 2] - jac[1, 2] * jac[2, 0])
           + jac[0, 2] * (jac[1, 0] * jac[2, 1] - jac[1, 1] * jac[2, 0]))
    if not (a2 > 0.0 and a0 > 0.0 and a2 * a1 > a0):
        return False
    a = np.empty((1, 3, 3))
    for i in range(3):
        for j in range(3):
            a[0, i, j] = jac[i, j] * remaining
    e = expm_batch(a)[0]
    d0, d1, d2 = y[0] - z[0], y[1] - z[1], y[2] - z[2]
    for i in range(3):
        y[i] = z[i] + e[i, 0] * d0 + e[i, 1] * d1 + e[i, 2] * d2
    return True
