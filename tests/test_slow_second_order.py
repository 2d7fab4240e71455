"""The slow flow's second-order Van der Pol wake term (docs/model.md §7b) and its validity
measure (vivgym.physics.slowflow.validity), directly and through the CLI."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from vivgym.cli.main import main
from vivgym.comparison import slow_flow_frequency
from vivgym.config import load_parameter_set
from vivgym.physics.basis import modal_basis
from vivgym.physics.rom import rom_parameters
from vivgym.physics.slowflow import (
    SlowFlowCoefficients,
    frequency_response,
    slow_flow_coefficients,
    states_at,
)
from vivgym.physics.slowflow.validity import slow_flow_validity
from vivgym.simulation import simulate_steady

ROOT = Path(__file__).resolve().parent.parent


def _free_wake(eps: float, form: str) -> SlowFlowCoefficients:
    omega_s, G, r = 50.0, 2.0, 1.5
    return SlowFlowCoefficients(omega_y=omega_s, omega_s=omega_s, modal_mass=1.0,
                                damping_fixed=0.1, stall_gain=0.0, kappa_eff=0.0,
                                lift_gain=0.0, G=G, C_L0=np.sqrt(eps / G), F=0.0,
                                wake_ratio=r, wake=True, q0=0.0, wake_form=form)


@pytest.mark.parametrize("form", ["steady", "limit_cycle", "free"])
def test_free_wake_limit_cycle_frequency_is_the_second_order_van_der_pol_one(form: str
                                                                             ) -> None:
    """F̄ = 0: the slow flow's limit cycle turns at ω̄_s (1 − ε²/16) in every wake form, and
    at ω̄_s in the first-order flow."""
    eps = 0.1
    co = _free_wake(eps, form)
    q_free = co.C_L0 / np.sqrt(co.wake_ratio)
    slow = slow_flow_frequency(np.array([0.0, 0.0, 0.5 * q_free, 0.0]), co) / co.omega_s
    assert slow - 1.0 == pytest.approx(-eps ** 2 / 16, rel=1e-12)
    assert slow_flow_frequency(np.array([0.0, 0.0, 0.5 * q_free, 0.0]), co.first_order) \
        == co.omega_s


def test_van_der_pol_limit_cycle_frequency_by_direct_integration() -> None:
    """A direct integration of q̈ − ω̄_s G (C_L0² − 4 r q²) q̇ + ω̄_s² q = 0 (the wake of
    :func:`_free_wake`) turns at ω̄_s (1 − ε²/16) to its next term 17ε⁴/3072."""
    eps = 0.1
    co = _free_wake(eps, "steady")
    ws, G, c2, r = co.omega_s, co.G, co.C_L0 ** 2, co.wake_ratio
    period = 2 * np.pi / ws
    # from the limit cycle's amplitude; 30/ε periods are ~190 times its relaxation time
    sol = solve_ivp(lambda _t, x: [x[1], ws * G * (c2 - 4 * r * x[0] ** 2) * x[1] - ws ** 2 * x[0]],
                    (0, (30 / eps + 100) * period), [np.sqrt(c2 / r), 0.0], method="DOP853",
                    rtol=1e-11, atol=1e-14, dense_output=True)
    t = np.linspace(sol.t[-1] - 100 * period, sol.t[-1], 200_001)
    q = sol.sol(t)[0]
    i = np.flatnonzero((q[:-1] < 0) & (q[1:] >= 0))
    crossings = t[i] - q[i] * (t[i + 1] - t[i]) / (q[i + 1] - q[i])
    direct = 2 * np.pi / np.mean(np.diff(crossings)) / ws
    assert direct - (1.0 - eps ** 2 / 16) == pytest.approx(17 * eps ** 4 / 3072, rel=0.05)


def _fig_sets(name: str):
    return list(load_parameter_set(ROOT / "configs" / "paper" / f"{name}.yaml").variants())


def _validity(system) -> dict:
    basis = modal_basis(system)
    co = slow_flow_coefficients(rom_parameters(system, basis, basis.omega), basis.omega,
                                q0=system.physical().lift.q0)
    return slow_flow_validity(co)


@pytest.mark.parametrize("name", ["fig2", "fig6", "fig8", "fig9", "fig10", "fig12", "fig14",
                                  "fig16"])
def test_sets_that_agree_with_the_rom_are_valid(name: str) -> None:
    for _, system in _fig_sets(name):
        v = _validity(system)
        assert v["warning"] == "" and v["valid"], (name, v["limiting"], v["measure"])


def test_fig17_set_is_flagged() -> None:
    for _, system in _fig_sets("fig17"):
        v = _validity(system)
        assert v["warning"] and not v["valid"]
        assert v["limiting"] == "feedback_rate"


def test_frc_cli_carries_validity(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["frc", str(ROOT / "configs/paper/fig8.yaml"), "--json"]) == 0
    out = capsys.readouterr()
    data = json.loads(out.out)
    assert data["validity"]["warning"] == "" and "warning" not in out.err
    assert main(["frc", str(ROOT / "configs/paper/fig17.yaml"), "--json"]) == 0
    out = capsys.readouterr()
    data = json.loads(out.out)
    assert data["validity"]["warning"] and data["validity"]["measure"] > 0.05
    assert "outside its validity" in out.err
    assert main(["frc", str(ROOT / "configs/paper/fig17.yaml")]) == 0
    assert "WARNING" in capsys.readouterr().out


def test_compare_cli_carries_validity(capsys: pytest.CaptureFixture[str]) -> None:
    for name, flagged in (("fig8", False), ("fig17", True)):
        assert main(["compare", str(ROOT / f"configs/paper/{name}.yaml"), "--sigma", "0",
                     "--duration", "3000", "--json"]) == 0
        out = capsys.readouterr()
        validity = json.loads(out.out)["validity"]
        assert bool(validity["warning"]) is flagged
        assert ("outside its validity" in out.err) is flagged


def _errors(gammas, sigmas, form: str | None) -> np.ndarray:
    base = _fig_sets("fig8")[0][1]
    errors = []
    for gamma in gammas:
        system = dataclasses.replace(base, absorbers=tuple(
            dataclasses.replace(a, gamma=gamma) for a in base.absorbers))
        basis = modal_basis(system)
        eps2 = system.scaling.epsilon ** 2
        co = slow_flow_coefficients(rom_parameters(system, basis, basis.omega), basis.omega)
        co = co.first_order if form is None else dataclasses.replace(co, wake_form=form)
        for sigma in sigmas:
            rom = simulate_steady(system, sigma, basis=basis)
            curve = frequency_response(co, (eps2 * (sigma - 5), eps2 * (sigma + 5)),
                                       points=4000, include_trivial=False)
            best = min((s for s in states_at(curve, eps2 * sigma) if s["stable"]),
                       key=lambda s: abs(s["a"] - rom.amplitude_y))
            errors.append(best["a"] / rom.amplitude_y - 1.0)
    return np.abs(errors)


@pytest.mark.slow
def test_second_order_wake_term_brings_fig8_within_the_issue_bounds() -> None:
    """Fig. 8 set, γ ∈ {0, k/2, k}, σ ∈ [−200, 200] (docs/validation.md): first order worst
    2.75 %, mean 1.46 %; limit-cycle form 1.34 % / 0.54 %; steady form 1.65 % /
    0.68 % — its worst case (γ = k, σ = 200) is a cable-side residual growing with γ, which the
    limit-cycle form partly cancels (docs/model.md §7b)."""
    k = np.pi ** 4 / 2.5
    gammas, sigmas = (0.0, k / 2, k), (-200.0, -100.0, -50.0, 0.0, 50.0, 100.0, 200.0)
    limit_cycle = _errors(gammas, sigmas, "limit_cycle")
    assert limit_cycle.max() <= 0.015 and limit_cycle.mean() <= 0.0075
    steady = _errors(gammas, sigmas, "steady")
    assert steady.max() <= 0.017 and steady.mean() <= 0.0075
