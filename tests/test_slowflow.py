"""The slow flow and its frequency-response curves against classical results and the ROM."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest
import scipy.integrate

from vivgym.config import load_parameter_set, with_override
from vivgym.params import System
from vivgym.physics.basis import modal_basis
from vivgym.physics.response import zero_crossing_frequency
from vivgym.physics.rom import integrate_reference, rhs, rom_parameters
from vivgym.physics.slowflow import (
    frequency_response,
    rotating_rhs,
    slow_flow_coefficients,
    states_at,
)
from vivgym.simulation import simulate_steady

PAPER = Path(__file__).resolve().parent.parent / "configs" / "paper"


def paper(name: str) -> System:
    return load_parameter_set(PAPER / f"{name}.yaml").system


def bare_duffing() -> System:
    """One cable mode, no absorbers, harmonic lift: a forced Duffing oscillator."""
    system = with_override(paper("fig8"), "lift.model", "sinusoidal")
    system = with_override(system, "lift.q0", 60.0)   # q0 = 0.6 physical
    system = with_override(system, "cable.mu", 200.0)  # μ̄ = 0.02: peak shift 3.5 μ, bistable
    return System(cable=system.cable, wake=system.wake, absorbers=(), scaling=system.scaling,
                  lift=system.lift)


def test_duffing_curve_matches_the_closed_form_mms_response() -> None:
    """Nayfeh & Mook: u'' + 2μu' + ω²u + αu³ = F cos Ωt, Ω = ω + s, has steady amplitudes
    with [μ² + (s − 3αa²/(8ω))²] a² = (F/2ω)², peak a = F/(2ωμ) at s = 3αa²/(8ω), and the
    branch between the two folds unstable."""
    system = bare_duffing()
    basis = modal_basis(system)
    params = rom_parameters(system, basis, basis.omega)
    co = slow_flow_coefficients(params, basis.omega, q0=system.physical().lift.q0)
    frc = frequency_response(co, (-0.05, 0.1), points=3000)
    alpha = co.kappa_eff / co.modal_mass
    force = co.lift_gain * co.q0 / co.modal_mass
    omega = co.omega_y
    s, a = frc.detuning, frc.a
    # the stall damping 2 f_L ᾱ b1/Ω follows the forcing frequency Ω = ω + s
    mu_s = (co.damping_fixed + co.stall_gain / (omega + s)) / (2 * co.modal_mass)
    residual = (mu_s ** 2 + (s - 3 * alpha * a ** 2 / (8 * omega)) ** 2) * a ** 2 \
        - (force / (2 * omega)) ** 2
    mu = float(mu_s[np.argmax(a)])
    assert np.max(np.abs(residual)) < 1e-9 * (force / (2 * omega)) ** 2
    peak = force / (2 * omega * mu)
    assert a.max() == pytest.approx(peak, rel=1e-6)
    # (the samples are dense in a, not in s, at the peak)
    assert s[np.argmax(a)] == pytest.approx(3 * alpha * peak ** 2 / (8 * omega), rel=5e-3)
    # folds: ds/da = 0; the closed form gives them where (s − 3αa²/8ω)(s − 9αa²/8ω) + μ² = 0
    folds = np.flatnonzero(frc.fold)
    assert len(folds) == 2
    for j in folds:
        k = 3 * alpha * a[j] ** 2 / (8 * omega)
        # (fold points are the samples next to the turn: zero to the sampling resolution)
        assert (s[j] - k) * (s[j] - 3 * k) + mu ** 2 == pytest.approx(
            0.0, abs=1e-2 * (mu ** 2 + k ** 2))
    # exactly the points between the folds are unstable
    lo, hi = sorted(folds)
    unstable = ~frc.stable
    assert np.all(unstable[lo + 2:hi - 1]) and not np.any(unstable[:lo - 1])
    assert not np.any(unstable[hi + 2:])


def test_uncoupled_slow_wake_reaches_the_van_der_pol_amplitude() -> None:
    system = with_override(paper("fig8"), "wake.F", 0.0)
    basis = modal_basis(system)
    co = slow_flow_coefficients(rom_parameters(system, basis, basis.omega), basis.omega)
    sol = scipy.integrate.solve_ivp(lambda _t, z: rotating_rhs(z, co), (0, 2000),
                                    [0.0, 0.0, 0.01, 0.0], rtol=1e-10, atol=1e-12)
    q = 2 * np.hypot(sol.y[2, -1], sol.y[3, -1])
    assert q == pytest.approx(system.physical().wake.C_L0 * np.sqrt(basis.b1 / basis.b12),
                              rel=1e-8)


@pytest.mark.parametrize("gamma", ["0", "pi**4/2.5"])
def test_duffing_backbone_matches_free_rom_oscillation(gamma: str) -> None:
    """Free, undamped ROM oscillation at amplitude a has frequency ω_y + 3κ_eff a²/(8 ω_y m),
    with the absorbers' cubic springs and suspended masses in κ_eff and m."""
    system = with_override(paper("fig8"), "absorbers.gamma", gamma)
    for path in ("cable.mu", "cable.f_L", "cable.alpha", "absorbers.c", "wake.F", "wake.G"):
        system = with_override(system, path, 0.0)
    basis = modal_basis(system)
    params = rom_parameters(system, basis, basis.omega)
    co = slow_flow_coefficients(params, basis.omega)
    amplitude = 0.05
    x0 = np.zeros(8)
    x0[0] = amplitude
    x0[4::2] = basis.psi * basis.y_absorbers * amplitude  # start on the linear mode
    period = 2 * np.pi / basis.omega
    t = np.linspace(0, 200 * period, 8001)
    sol = integrate_reference(params.vector, x0, (0, t[-1]), t_eval=t, rtol=1e-11,
                              atol=1e-14)
    rates = rhs(np.ascontiguousarray(sol.y), np.repeat(params.vector[:, None], len(t), 1))
    freq = zero_crossing_frequency(t, sol.y[0], rates[0], rates[1])
    shift = freq - co.omega_y
    assert shift == pytest.approx(co.backbone * amplitude ** 2, rel=0.03)


def _slow_vs_rom(system: System, sigma: float) -> tuple[float, float]:
    """(Δa, Δω): relative differences of the stable slow-flow state the ROM settles on."""
    basis = modal_basis(system)
    eps2 = system.scaling.epsilon ** 2
    co = slow_flow_coefficients(rom_parameters(system, basis, basis.omega), basis.omega)
    curve = frequency_response(co, (eps2 * (sigma - 5), eps2 * (sigma + 5)), points=4000,
                               include_trivial=False)
    rom = simulate_steady(system, sigma, basis=basis)
    assert rom.steady
    stable = [s for s in states_at(curve, eps2 * sigma) if s["stable"]]
    best = min(stable, key=lambda s: abs(s["a"] - rom.amplitude_y))
    return best["a"] / rom.amplitude_y - 1.0, best["frequency"] / rom.frequency - 1.0


@pytest.mark.parametrize(("gamma", "sigma"), [("0", 0.0), ("pi**4/2.5", -100.0)])
def test_slow_flow_agrees_with_long_rom_runs(gamma: str, sigma: float) -> None:
    da, dw = _slow_vs_rom(with_override(paper("fig8"), "absorbers.gamma", gamma), sigma)
    assert abs(da) < 0.03
    assert abs(dw) < 1e-3


@pytest.mark.slow
@pytest.mark.parametrize("gamma", ["0", "pi**4/5", "pi**4/2.5", "2*pi**4/2.5"])
@pytest.mark.parametrize("sigma", [-200.0, -100.0, -50.0, 0.0, 50.0, 100.0, 200.0])
def test_slow_flow_agrees_with_rom_over_the_fig8_sweep(gamma: str, sigma: float) -> None:
    da, dw = _slow_vs_rom(with_override(paper("fig8"), "absorbers.gamma", gamma), sigma)
    assert abs(da) < 0.03
    assert abs(dw) < 1e-3


def test_slow_flow_error_shrinks_with_the_small_terms() -> None:
    """Starred values fixed: halving ε cuts the amplitude error by about 4 (measured 2.56 %
    at ε = 0.01, 0.63 % at ε = 0.005)."""
    base = paper("fig8")
    errors = []
    for eps in (0.01, 0.005):
        system = dataclasses.replace(base, scaling=dataclasses.replace(base.scaling,
                                                                       epsilon=eps))
        errors.append(abs(_slow_vs_rom(system, 0.0)[0]))
    assert errors[1] < errors[0] / 3


@pytest.mark.parametrize(("wake_phase_frame", "method"), [(True, "rosenbrock"), (True, "dopri"),
                                                         (False, "dopri")])
def test_compiled_slow_flow_integrator_matches_scipy(wake_phase_frame: bool,
                                                     method: str) -> None:
    from vivgym.physics.slowflow import integrate_slow_flow

    system = with_override(paper("fig8"), "absorbers.gamma", "pi**4/2.5")
    basis = modal_basis(system)
    co = slow_flow_coefficients(rom_parameters(system, basis, basis.omega + 5e-3),
                                basis.omega)
    # B = 0 initially makes the integrator use the rotating frame; B ≠ 0 the wake's frame
    z0 = np.array([0.01, 0.0, 0.03, 0.01]) if wake_phase_frame else np.array([0.02, 0.0,
                                                                              0.0, 0.0])
    t_end = 3000.0
    times, states = integrate_slow_flow(z0, co, t_end, rtol=1e-10, atol=1e-13,
                                        method=method)
    ref = scipy.integrate.solve_ivp(lambda _t, z: rotating_rhs(z, co), (0, t_end), z0,
                                    method="DOP853", rtol=1e-11, atol=1e-14)
    assert times[-1] == pytest.approx(t_end, rel=1e-12)
    for got, want in ((np.hypot(*states[-1, :2]), np.hypot(*ref.y[:2, -1])),
                      (np.hypot(*states[-1, 2:]), np.hypot(*ref.y[2:, -1]))):
        assert got == pytest.approx(want, rel=1e-7)
    if method == "rosenbrock":  # A-stable: steps grow far beyond the explicit limit (~9)
        assert np.max(np.diff(times)) > 50.0


@pytest.mark.parametrize("method", ["rosenbrock", "dopri"])
def test_slow_flow_integration_lands_exactly_on_awkward_end_times(method: str) -> None:
    """A step that ends a rounding error short of t_end must not leave a sliver of a step
    (which once made the step-size check report an underflow)."""
    from vivgym.physics.slowflow import integrate_slow_flow

    system = paper("fig4")
    basis = modal_basis(system)
    omega_s = system.shedding_frequency(basis.omega, -0.1)
    co = slow_flow_coefficients(rom_parameters(system, basis, omega_s), basis.omega)
    z0 = np.array([0.0, 0.0, 0.0115, 0.0])
    for t_end in (7432.459547813462, 1234.5678901234567, 0.1 + 0.2):
        times, _ = integrate_slow_flow(z0, co, t_end, rtol=1e-9, atol=1e-13, method=method)
        assert times[-1] == t_end
