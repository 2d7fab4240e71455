"""Whether the slow flow can be trusted: the ordering the averaging assumes (docs/model.md §7c).

Averaging replaces the ROM by its mean over one fast period ``2π/ω_y`` and is the first terms of
an expansion in the ratio of the slow rates to ``ω_y``. Every term of the slow flow is such a
rate (physical units, amplitude-free where possible):

- ``decay``      ``D = d/2m`` (structural, stall and absorber damping);
- ``coupling``   ``sqrt(c · ω_y F̄/2)``: the cable–wake exchange rate; ``c = f_L b1/(2ω_y m)``
  and ``ω_y F̄/2`` alone depend on how ``y`` and ``q`` are normalised, their product does not
  (at a steady state the two rates ``c q/a`` and ``(ω_y F̄/2) a/q`` are reported too);
- ``detuning``   ``|Δ|``;
- ``backbone``   ``3κ_eff a²/(8 ω_y m)``: the Duffing frequency shift at the cable amplitude;
- ``wake_growth`` ``ω̄_s G C_L0²/2``: the Van der Pol rate, ``ε_w ω̄_s/2`` with ``ε_w = G C_L0²``.

The relative error of a steady amplitude is of the order of the largest ratio ``μ = rate/ω_y``
(the first neglected terms are ``O(μ)`` relative to the retained ones), except for the Duffing
term, whose averaging error is second order (``(5/12) μ_b²``, Lindstedt's
``−(15/256)(κa²/ω²)²``) and, under lock-in, reaches the amplitude only through the detuning:
it is trusted up to ``μ_b = 1`` (estimate ``threshold · μ_b``; the NES of Fig. 9, ``μ_b ≈ 0.59``,
agrees with the ROM within 0.6 %). At a steady state the wake's
forcing relative to its restoring force is ``F̄ a/q``, twice the ``feedback_rate``.
:data:`VALIDITY_THRESHOLD` is calibrated on the
paper's parameter sets against long ROM runs: the sets whose slow flow agrees with the ROM
within a few per cent have ``μ ≤ 0.064``; the Fig. 17 set (``F̄ ≈ 1.25``, first-order slow flow
14–53 % above the ROM) has ``μ ≈ 1.06`` (wake feedback ``F̄ a/2q``).
"""

from __future__ import annotations

import math

import numpy as np

from vivgym.physics.slowflow.coefficients import SlowFlowCoefficients

__all__ = ["VALIDITY_THRESHOLD", "slow_flow_validity"]


VALIDITY_THRESHOLD = 0.1
"""Largest slow rate relative to ``ω_y`` at which the slow flow is trusted. The paper's sets
that agree with the ROM within a few per cent lie at or below 0.064 (Fig. 9's NES, wake
feedback); the Fig. 17 set (``F̄ ≈ 1.25``) is at 1.06, ten times the threshold."""


def _steady_amplitudes(co: SlowFlowCoefficients) -> tuple[float, float]:
    """Cable and wake amplitudes ``(a, q)`` of the largest steady state at the coefficients'
    own detuning, or (no nontrivial state) the bound ``a = c q*/D`` with the free wake
    ``q* = C_L0/sqrt(r)``."""
    q_free = co.C_L0 / math.sqrt(co.wake_ratio) if co.wake else co.q0
    if co.wake and co.F > 0.0 and co.G > 0.0 and co.lift_gain > 0.0:
        from vivgym.physics.slowflow.steady import frequency_response, states_at

        width = max(abs(co.detuning), co.decay, 1e-12) * 1e-3
        curve = frequency_response(co, (co.detuning - width, co.detuning + width),
                                   points=2000, include_trivial=False)
        found = states_at(curve, co.detuning)
        if found:
            best = max(found, key=lambda s: s["a"])
            return best["a"], best["q"]
    return co.coupling * q_free / max(co.decay, 1e-300), q_free


def slow_flow_validity(co: SlowFlowCoefficients, amplitude: float | None = None
                       ) -> dict[str, object]:
    """The slow rates of ``co`` relative to ``ω_y`` and a warning if any exceeds
    :data:`VALIDITY_THRESHOLD` (module docstring).

    Parameters
    ----------
    co : SlowFlowCoefficients
        The slow flow's coefficients (at the shedding frequency of interest).
    amplitude : float, optional
        Cable modal amplitude ``a`` for the Duffing shift; default: the largest steady state at
        ``co``'s detuning (or the bound ``c q*/D`` if there is none).

    Returns
    -------
    dict
        ``"ratios"`` (each rate over ``ω_y``: ``decay``, ``coupling``, ``detuning``,
        ``backbone``, ``wake_growth``, and at the steady state ``lift_rate`` = ``c q/a``,
        ``feedback_rate`` = ``(ω_y F̄/2) a/q``), ``"c_over_omega"`` and
        ``"feedback_over_omega"`` (``c/ω_y``, ``(ω_y F̄/2)/ω_y``), ``"estimates"`` (the
        error each term suggests: its ratio, or ``threshold · backbone``; ``feedback`` is
        ``(ω_y F̄/2)/ω_y``, amplitude-free), ``"amplitude"``,
        ``"wake_amplitude"``, ``"measure"`` (the largest estimate), ``"limiting"`` (its name),
        ``"threshold"``, ``"valid"`` and ``"warning"`` (empty when valid).
    """
    w = co.omega_y
    half_f = 0.5 * co.omega_y * co.F if co.wake else 0.0
    if amplitude is None:
        a, q = _steady_amplitudes(co)
    else:
        a = float(amplitude)
        q = _steady_amplitudes(co)[1] if co.wake else co.q0
    ratios = {
        "decay": co.decay / w,
        "coupling": math.sqrt(abs(co.coupling * half_f)) / w if co.wake else 0.0,
        "detuning": abs(co.detuning) / w,
        "backbone": abs(co.backbone) * a * a / w,
        "wake_growth": (0.5 * co.omega_s * co.G * co.C_L0 ** 2) / w if co.wake else 0.0,
    }
    if co.wake and a > 0.0 and q > 0.0:
        ratios["lift_rate"] = co.coupling * q / a / w
        ratios["feedback_rate"] = half_f * a / q / w
    else:
        ratios["lift_rate"] = co.coupling * co.q0 / a / w if a > 0.0 else 0.0
        ratios["feedback_rate"] = 0.0
    ratios = {k: float(v) for k, v in ratios.items()}
    # error estimates: O(μ) for every first-order term; the Duffing term's averaging error is
    # second order (Lindstedt: (5/12) μ_b²) and, under lock-in, enters the amplitude only
    # through the detuning: measured, the NES of Fig. 9 (μ_b ≈ 0.59) agrees with the ROM within
    # 0.6 %, so it is trusted up to μ_b = 1 (a shift as large as ω_y itself)
    estimates = {k: v for k, v in ratios.items() if k not in ("backbone", "coupling")}
    estimates["backbone"] = VALIDITY_THRESHOLD * ratios["backbone"]
    estimates["coupling"] = ratios["coupling"]
    # the wake's forcing coefficient itself, amplitude-free: (ω_y F̄/2)/ω_y = F̄/2, which the
    # averaging orders as O(ε²) (the paper's F̄ = ε² F*); at a steady state its effect is the
    # feedback rate above, but a set with F̄/2 = O(1) (Fig. 17) is outside the ordering at any
    # amplitude
    estimates["feedback"] = half_f / w
    limiting = max(estimates, key=estimates.get)
    measure = estimates[limiting]
    valid = bool(np.isfinite(measure) and measure <= VALIDITY_THRESHOLD)
    warning = "" if valid else (
        f"slow flow outside its validity: the {limiting.replace('_', ' ')} term's error "
        f"estimate is {measure:.3g} (rate/ω_y; trusted up to {VALIDITY_THRESHOLD:g}); "
        f"averaging assumes all "
        f"slow rates small against ω_y, and its steady amplitudes may be off by tens of per cent "
        f"(compare with the ROM: vivgym compare)")
    return {"ratios": ratios, "estimates": estimates, "c_over_omega": float(co.coupling / w),
            "feedback_over_omega": float(half_f / w), "amplitude": float(a),
            "wake_amplitude": float(q), "measure": float(measure), "limiting": limiting,
            "threshold": VALIDITY_THRESHOLD, "valid": valid, "warning": warning}
