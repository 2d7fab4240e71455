"""The reduced-order model: exact eigenvalue, energy, classical limits, integrator accuracy."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from vivgym.config import load_parameter_set, with_override
from vivgym.params import System
from vivgym.physics.basis import modal_basis
from vivgym.physics.modes import natural_frequencies
from vivgym.physics.rom import (
    LawsonBatch,
    energy,
    integrate_reference,
    linear_matrix,
    rhs,
    rom_parameters,
)
from vivgym.simulation import initial_state, measure_oscillation, simulate_steady

PAPER = Path(__file__).resolve().parent.parent / "configs" / "paper"


def paper(name: str) -> System:
    return load_parameter_set(PAPER / f"{name}.yaml").system


def switched_off(system: System) -> System:
    """Damping, stall, lift and wake coupling all zero (nonlinear springs kept)."""
    for path in ("cable.mu", "cable.f_L", "cable.alpha", "absorbers.c", "wake.F", "wake.G"):
        system = with_override(system, path, 0.0)
    return system


@pytest.mark.parametrize(("name", "mode", "overrides"), [
    ("fig8", 1, {}),
    ("fig8", 2, {}),
    ("fig8", 3, {}),
    ("fig3", 1, {}),
    ("fig9", 1, {"absorbers.k": 0.0}),              # nonlinear energy sink
    ("fig15", 1, {"cable.s": 50.0}),
    ("fig11", 4, {"absorbers.alpha1": 0.1}),
])
def test_linear_part_has_the_exact_coupled_frequency(name: str, mode: int,
                                                     overrides: dict) -> None:
    system = switched_off(paper(name))
    for path, value in overrides.items():
        system = with_override(system, path, value)
    basis = modal_basis(system, mode)
    p = rom_parameters(system, basis, basis.omega).vector
    eig = np.linalg.eigvals(linear_matrix(p))
    structural = eig[np.abs(eig.imag) > 0]
    closest = structural[np.argmin(np.abs(np.abs(structural.imag) - basis.omega))]
    assert abs(abs(closest.imag) - basis.omega) / basis.omega < 1e-8
    assert abs(closest.real) < 1e-8 * basis.omega


def test_linear_matrix_is_the_jacobian_at_rest() -> None:
    system = paper("fig8")
    basis = modal_basis(system)
    p = rom_parameters(system, basis, basis.omega * 1.001).vector
    d = 8
    jac = np.empty((d, d))
    for j in range(d):
        step = np.zeros(d)
        step[j] = 1e-6
        jac[:, j] = (rhs(step, p) - rhs(-step, p)) / 2e-6
    np.testing.assert_allclose(jac, linear_matrix(p), rtol=1e-8, atol=1e-8)


def _conservative_case() -> tuple[np.ndarray, object, np.ndarray]:
    system = with_override(switched_off(paper("fig8")), "absorbers.gamma", "pi**4/2.5")
    basis = modal_basis(system)
    params = rom_parameters(system, basis, basis.omega)
    x0 = np.zeros(8)
    x0[0], x0[4], x0[7] = 1.0, 0.1, -2.0  # large: cubic terms matter (κy² ≈ 0.27 K)
    return params.vector, params, x0


def test_energy_is_conserved_by_the_reference_integrator() -> None:
    p, params, x0 = _conservative_case()
    period = 2 * np.pi / params.omega_s
    sol = integrate_reference(p, x0, (0.0, 200 * period), rtol=1e-12, atol=1e-14,
                              t_eval=np.linspace(0, 200 * period, 2001))
    e = energy(sol.y.T, params)
    assert params.kappa * x0[0] ** 2 > 0.25 * params.stiffness
    assert np.all(params.gamma > 0)
    assert np.max(np.abs(e / e[0] - 1.0)) < 1e-9


def test_fast_integrator_conserves_energy_at_response_amplitudes() -> None:
    """y = 0.1 (κy²/K ≈ 3e-3, the size of the paper's steady responses), default step: the
    energy error over 200 periods (measured 6e-5) stays far below what the weakest damping of
    the paper's sets removes in that time (μ̄ = 2e-5: ~5e-3)."""
    p, params, x0 = _conservative_case()
    x0 = 0.1 * x0
    integrator = LawsonBatch(p)
    _, rec = integrator.advance(x0[None, :], 200 * integrator.steps_per_period, stride=10)
    drift = np.max(np.abs(energy(rec[0], params) / energy(x0, params) - 1.0))
    assert drift < 2e-4, drift


def test_fast_integrator_converges_at_fourth_order_when_strongly_nonlinear() -> None:
    """At κy²/K ≈ 0.27 the cubic terms are not small and the default step is too coarse;
    halving the step must cut the energy error by at least 2⁴."""
    p, params, x0 = _conservative_case()
    drifts = []
    for spp in (40, 80):
        integrator = LawsonBatch(p, spp)
        x_end, _ = integrator.advance(x0[None, :], 10 * spp)
        drifts.append(abs(energy(x_end[0], params) / energy(x0, params) - 1.0))
    assert drifts[1] < drifts[0] / 16
    assert drifts[1] < 1e-4


def test_uncoupled_wake_reaches_the_van_der_pol_amplitude() -> None:
    system = with_override(paper("fig3"), "wake.F", 0.0)
    basis = modal_basis(system)
    result = simulate_steady(system, sigma=0.0)
    expected = system.wake.C_L0 * np.sqrt(basis.b1 / basis.b12)
    assert result.steady
    assert result.amplitude_q == pytest.approx(expected, rel=1e-4)
    # Van der Pol q'' − μ(1 − q²/A²) q' + q = 0 (time in units of 1/ω_s) with μ = G C_L0²
    # oscillates at ω_s (1 − μ²/16 + O(μ⁴))
    # (a shift of 5.4e-5 here; the integrator's phase error is below 1e-6)
    mu = system.wake.G * system.wake.C_L0 ** 2
    assert result.frequency == pytest.approx(result.omega_s * (1 - mu ** 2 / 16), rel=2e-6)


def test_sinusoidal_lift_is_an_exact_harmonic() -> None:
    system = with_override(paper("fig3"), "lift.q0", 0.3)
    system = with_override(system, "lift.model", "sinusoidal")
    basis = modal_basis(system)
    params = rom_parameters(system, basis, basis.omega * 0.999)
    integrator = LawsonBatch(params.vector)
    x0 = initial_state(system, basis)
    steps = 5000
    _, rec = integrator.advance(x0[None, :], steps, stride=1)
    t = integrator.h[0] * np.arange(1, steps + 1)
    np.testing.assert_allclose(rec[0, :, 2], 0.3 * np.cos(params.omega_s * t), atol=1e-12)


def test_linear_forced_response_matches_closed_form() -> None:
    """Sinusoidal lift, no cubic terms: y = Re(Ŷ e^{iωt}) with the dynamic stiffness of the
    damped absorbers, [−ω²M + iωd + K + Σ Y_p² k̃_p(−α2p ω²)/(k̃_p − α2p ω²)] Ŷ = f_L b1 q0,
    k̃_p = k_p + iω c_p."""
    system = paper("fig3")
    for path, value in (("lift.model", "sinusoidal"), ("lift.q0", 0.2), ("cable.lam", 0.0),
                        ("cable.mu", 0.01), ("absorbers.c", 0.5)):
        system = with_override(system, path, value)
    basis = modal_basis(system)
    for omega in (basis.omega * 0.97, basis.omega, basis.omega * 1.02):
        params = rom_parameters(system, basis, omega)
        kc = params.k + 1j * omega * params.c
        absorbers = np.sum(params.y_absorbers ** 2 * kc * (-params.alpha2 * omega ** 2)
                           / (kc - params.alpha2 * omega ** 2))
        dyn = (-omega ** 2 * params.modal_mass + 1j * omega * params.damping
               + params.stiffness + absorbers)
        expected = abs(params.lift_gain * 0.2 / dyn)
        sigma = (omega - basis.omega) / system.scaling.epsilon ** 2
        result = simulate_steady(system, sigma, basis=basis, params=params, tolerance=1e-6)
        assert result.steady
        assert result.amplitude_y == pytest.approx(expected, rel=2e-5)
        assert result.frequency == pytest.approx(omega, rel=1e-7)


def test_retuned_absorbers_reuse_the_basis_as_a_ritz_model() -> None:
    """Retuning k_p without recomputing Y keeps a Rayleigh–Ritz model: its frequency is an
    upper bound of the exact one and stays close to it."""
    system = switched_off(paper("fig8"))
    basis = modal_basis(system)
    params = rom_parameters(system, basis, basis.omega)
    for factor in (0.85, 1.0, 1.15):
        retuned = params.with_absorber_settings(k=params.k * factor)
        structural = np.delete(np.delete(linear_matrix(retuned.vector), [2, 3], 0), [2, 3], 1)
        eig = np.linalg.eigvals(structural)  # the wake (rows 2, 3) is decoupled here
        ritz = np.sort(np.abs(eig.imag[eig.imag > 0]))
        exact = natural_frequencies(system.cable.s,
                                    with_override(system, "absorbers.k",
                                                  float(params.k[0] * factor)).absorbers, 1)[0]
        assert ritz[0] >= exact * (1 - 1e-10)
        assert ritz[0] == pytest.approx(exact, rel=2e-2)
    np.testing.assert_array_equal(retuned.y_absorbers, params.y_absorbers)
    with pytest.raises(ValueError, match="k: absorber settings"):
        params.with_absorber_settings(k=[-1.0, 1.0])


def test_batch_trajectories_match_single_runs() -> None:
    system = with_override(paper("fig8"), "absorbers.gamma", "pi**4/2.5")
    basis = modal_basis(system)
    vectors = np.stack([rom_parameters(system, basis, basis.omega + 1e-4 * s).vector
                        for s in (-150.0, 0.0, 150.0)])
    x0 = initial_state(system, basis)
    batch = LawsonBatch(vectors)
    x_batch, _ = batch.advance(np.repeat(x0[None, :], 3, axis=0), 2000)
    big = LawsonBatch(np.repeat(vectors, 100, axis=0))  # the wide (64-column) kernel
    x_big, _ = big.advance(np.repeat(x0[None, :], 300, axis=0), 2000)
    for i in range(3):
        single = LawsonBatch(vectors[i])
        x_single, _ = single.advance(x0[None, :], 2000)
        np.testing.assert_allclose(x_batch[i], x_single[0], rtol=1e-10, atol=1e-14)
        np.testing.assert_allclose(x_big[100 * i:100 * (i + 1)], np.repeat(x_single, 100, 0),
                                   rtol=1e-10, atol=1e-14)


def _fast_vs_reference(system: System, sigma: float, precision: str = "float64") -> float:
    """Relative difference of the steady cable amplitude: Lawson (default step) against
    solve_ivp(DOP853, rtol=1e-10), over the same 400 periods from the same near-steady state."""
    basis = modal_basis(system)
    omega_s = system.shedding_frequency(basis.omega, sigma)
    p = rom_parameters(system, basis, omega_s).vector
    warm = LawsonBatch(p, 64)
    x, _ = warm.advance(initial_state(system, basis)[None, :], 64 * 3000)
    fast = LawsonBatch(p, precision=precision)
    spp = fast.steps_per_period
    x_end, _ = fast.advance(x, spp * 360)
    _, rec = fast.advance(x_end, spp * 40, stride=1)
    t = fast.h[0] * np.arange(rec.shape[1])
    a_fast = measure_oscillation(t, rec[0], p, 0)[0]
    period = 2 * np.pi / omega_s
    t_eval = 360 * period + t
    sol = integrate_reference(p, x[0], (0.0, t_eval[-1]), t_eval=t_eval, rtol=1e-10,
                              atol=1e-13)
    a_ref = measure_oscillation(t_eval, sol.y.T, p, 0)[0]
    return a_fast / a_ref - 1.0


@pytest.mark.parametrize("precision", ["float64", "float32"])
@pytest.mark.parametrize(("gamma", "sigma"), [("0", -100.0), ("pi**4/2.5", 0.0)])
def test_fast_integrator_steady_amplitude_within_0_1_percent(gamma: str, sigma: float,
                                                             precision: str) -> None:
    system = with_override(paper("fig8"), "absorbers.gamma", gamma)
    assert abs(_fast_vs_reference(system, sigma, precision)) < 1e-3


@pytest.mark.slow
@pytest.mark.parametrize("precision", ["float64", "float32"])
@pytest.mark.parametrize("gamma", ["0", "pi**4/5", "pi**4/2.5", "2*pi**4/2.5"])
@pytest.mark.parametrize("sigma", [-200.0, -100.0, -50.0, 0.0, 50.0, 100.0, 200.0])
def test_fast_integrator_accuracy_over_the_fig8_sweep(gamma: str, sigma: float,
                                                      precision: str) -> None:
    system = with_override(paper("fig8"), "absorbers.gamma", gamma)
    assert abs(_fast_vs_reference(system, sigma, precision)) < 1e-3


def test_absorbers_retune_between_calls_without_a_new_basis() -> None:
    system = with_override(paper("fig8"), "absorbers.gamma", "pi**4/2.5")
    basis = modal_basis(system)
    params = rom_parameters(system, basis, basis.omega)
    integrator = LawsonBatch(params.vector)
    x, _ = integrator.advance(initial_state(system, basis)[None, :], 500)
    retuned = params.with_absorber_settings(k=params.k * 1.1, c=params.c * 3.0)
    integrator.set_params(retuned.vector)
    x_continued, _ = integrator.advance(x, 500)
    fresh = LawsonBatch(retuned.vector)
    x_fresh, _ = fresh.advance(x, 500)
    np.testing.assert_array_equal(x_continued, x_fresh)
    assert not np.allclose(x_continued, LawsonBatch(params.vector).advance(x, 500)[0])
    with pytest.raises(ValueError, match="params: every parameter must be finite"):
        integrator.set_params(np.full_like(retuned.vector, np.nan))


def test_expm_batch_matches_scipy() -> None:
    """The BLAS-free matrix exponential of the Lawson propagators vs scipy.linalg.expm."""
    import scipy.linalg

    from vivgym.physics.linalg import expm_batch

    rng = np.random.default_rng(0)
    for scale in (0.01, 0.3, 3.0):
        a = rng.standard_normal((10, 8, 8)) * scale
        want = np.stack([scipy.linalg.expm(m) for m in a])
        np.testing.assert_allclose(expm_batch(a), want, rtol=0, atol=1e-13 * np.abs(want).max())


@pytest.mark.parametrize("width", [1, 8, 64])
def test_chunks_are_new_arrays_holding_every_row(width: int) -> None:
    """The kernels advance chunks in place, so a chunk is never a view of the caller's
    rows (a one-column chunk of a contiguous batch would be one); unchunking gives the rows
    back, the padding dropped."""
    from vivgym.physics.rom.lawson import _chunk, _unchunk

    rows = np.arange(5 * 6, dtype=float).reshape(5, 6)
    chunks = _chunk(rows, width)
    assert chunks.shape == (-(-5 // width), 6, width) and chunks.flags["C_CONTIGUOUS"]
    assert not np.shares_memory(chunks, rows)
    assert np.array_equal(_unchunk(chunks, 5), rows)
    if width > 5:  # padded with copies of the last row
        assert np.array_equal(chunks[0, :, 5:], np.repeat(rows[-1][:, None], width - 5, 1))
