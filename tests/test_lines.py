"""Real lines in SI units: the catalog's stiffnesses, modes in Hz, lock-in, the line file."""

from __future__ import annotations

import dataclasses
import json
import math

import numpy as np
import pytest

from vivgym.cli.main import main
from vivgym.errors import ConfigError
from vivgym.lines import (
    CONDUCTORS,
    line_frequencies,
    line_from_dict,
    load_line,
    lock_in,
    taut_beam_frequency,
)
from vivgym.lines.catalog import E_ALUMINIUM

DRAKE = {"diameter": 0.02814, "mass": 1.628, "ea": 3.9e7, "rts": 140000.0}


def drake(ei: float, span: float, fraction: float, **wind: float):
    return line_from_dict({"conductor": {**DRAKE, "ei": ei}, "span": span,
                           "tension": {"fraction_rts": fraction}, "wind": wind})


@pytest.mark.parametrize("ei", [44.0, 1600.0])
@pytest.mark.parametrize("span", [300.0, 400.0])
@pytest.mark.parametrize("fraction", [0.20, 0.25])
def test_modes_equal_the_taut_beam_closed_form(ei: float, span: float, fraction: float) -> None:
    """The exact mode solver in Hz against f_n = n/(2L) sqrt(H/m) sqrt(1 + n²π²EI/(HL²))."""
    line = drake(ei, span, fraction)
    n = np.arange(1, 301)
    np.testing.assert_allclose(line_frequencies(line, 300), taut_beam_frequency(line, n),
                               rtol=1e-9, atol=0.0)


def test_modes_to_mode_300_at_s_of_twenty_thousand() -> None:
    """A 1000 m span at 25 % RTS with slipping strands: s = 1.99e4, still exact to 1e-9."""
    from vivgym.lines import tension_parameter

    line = drake(44.0, 1000.0, 0.25)
    assert tension_parameter(line) == pytest.approx(1.994e4, rel=1e-3)
    np.testing.assert_allclose(line_frequencies(line, 300),
                               taut_beam_frequency(line, np.arange(1, 301)), rtol=1e-9)


def test_the_tension_parameter_of_a_real_span_is_in_the_thousands() -> None:
    """s = L sqrt(H/(2EI)): about 900 with stuck strands, 5400 with slipping ones (Drake,
    300 m, 20 % RTS), as the issue on real lines states."""
    from vivgym.lines import tension_parameter

    assert tension_parameter(drake(1600.0, 300.0, 0.2)) == pytest.approx(887.4, rel=1e-3)
    assert tension_parameter(drake(44.0, 300.0, 0.2)) == pytest.approx(5351.0, rel=1e-3)


def _wire_mass(c) -> float:
    """The mass per length of a conductor's wires laid straight [kg/m]: aluminium 2703,
    steel 7780 kg/m³."""
    return sum(layer.area * (2703.0 if layer.modulus < 1e11 else 7780.0) for layer in c.layers)


@pytest.mark.parametrize("name", sorted(CONDUCTORS))
def test_every_catalog_stranding_gives_its_published_diameter_and_mass(name) -> None:
    """Each entry's wires (the ASTM B232 stranding) make its published diameter to 0.2 %
    and its published mass less the lay's 1–3 % (aluminium 2703, steel 7780 kg/m³): a slip
    in a wire diameter, the diameter or the mass shows; the outer wires are aluminium."""
    c = CONDUCTORS[name]
    assert c.stranded_diameter == pytest.approx(c.diameter, rel=2e-3)
    wires = _wire_mass(c)
    assert 0.97 < wires / c.mass < 0.99
    assert c.outer_modulus == E_ALUMINIUM and c.ei_min < c.ei_max
    assert line_from_dict({"conductor": {"catalog": name.upper()}, "span": 300.0,
                           "tension": {"fraction_rts": 0.2}}).diameter == c.diameter


def test_drakes_stranding_gives_its_published_sizes_and_stiffness_range() -> None:
    """26 aluminium wires of 4.44 mm on 7 steel wires of 3.45 mm: the envelope is the
    published 28.14 mm; EI between 44 (slipping) and 1600 N m² (stuck); EA near 3.9e7 N."""
    c = CONDUCTORS["drake"]
    assert c.stranded_diameter == pytest.approx(c.diameter, rel=2e-3)
    assert c.ei_min == pytest.approx(44.0, rel=0.01)
    assert c.ei_max == pytest.approx(1600.0, rel=0.01)
    assert c.ea == pytest.approx(3.9e7, rel=0.06)
    # the wires' mass (aluminium 2703, steel 7780 kg/m³) is the published mass less the lay
    wires = _wire_mass(c)
    assert 0.97 < wires / c.mass < 1.0


@pytest.mark.parametrize("wind", [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0])
def test_lock_in_names_the_mode_nearest_to_the_shedding_frequency(wind: float) -> None:
    line = load_line("drake_300m")
    result = lock_in(line, wind)
    f_s = 0.2 * wind / 0.02814
    assert result["shedding_hz"] == pytest.approx(f_s, rel=1e-12)
    n = np.arange(1, 1000)
    nearest = int(np.argmin(np.abs(taut_beam_frequency(line, n) - f_s))) + 1
    assert result["mode"] == nearest
    band = [m["mode"] for m in result["band"]]
    assert nearest in band and all(abs(m["frequency_hz"] / f_s - 1) <= 0.05
                                   for m in result["band"])
    # neighbours about 1 % apart at 3 m/s (mode ~ 97)
    if wind == 3.0:
        assert 90 <= nearest <= 100
        f = line_frequencies(line, nearest + 1)
        assert f[nearest] / f[nearest - 1] - 1 == pytest.approx(1.0 / nearest, rel=0.05)


@pytest.mark.parametrize(("data", "needle"), [
    ({"conductor": {"catalog": "drake"}, "span": 300, "tension": {"fraction_rts": 0.2},
      "sag": 3}, "sag: unknown key"),
    ({"conductor": {"catalog": "unobtainium"}, "span": 300,
      "tension": {"fraction_rts": 0.2}}, "conductor.catalog: no conductor 'unobtainium'"),
    ({"conductor": {"diameter": 0.03}, "span": 300, "tension": {"newtons": 1e4}},
     "conductor: missing mass, ei, ea, rts"),
    ({"conductor": {"catalog": "drake"}, "span": 300, "tension": {"fraction_rts": 1.2}},
     "tension.fraction_rts: must be"),
    ({"conductor": {"catalog": "drake"}, "span": 300,
      "tension": {"fraction_rts": 0.2, "newtons": 1e4}}, "tension: give exactly one"),
    ({"conductor": {"catalog": "drake"}, "span": 300, "tension": {"newtons": 2e5}},
     "tension.newtons: must be"),
    ({"conductor": {"catalog": "drake", "ei": 1e-3}, "span": 5000,
      "tension": {"fraction_rts": 0.5}}, "tension parameter s"),
    ({"conductor": {"catalog": "drake"}, "span": 300, "tension": {"fraction_rts": 0.2},
      "wind": {"speed": 0}}, "wind.speed: must be"),
])
def test_line_files_are_validated(data: dict, needle: str) -> None:
    with pytest.raises(ConfigError, match=needle.replace("(", r"\(").replace(")", r"\)")):
        line_from_dict(data)


def test_cli_modes_and_lockin_json(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["line", "modes", "drake_300m", "--count", "5", "--json"]) == 0
    f = json.loads(capsys.readouterr().out)["frequency_hz"]
    assert len(f) == 5 and f == sorted(f)
    c = math.sqrt(28000.0 / 1.628)
    assert f[0] == pytest.approx(c / 600.0, rel=1e-4)  # EI barely matters at mode 1
    assert main(["line", "lockin", "drake_300m", "--wind", "3", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert set(data) >= {"mode", "frequency_hz", "shedding_hz"}
    assert data["mode"] == lock_in(load_line("drake_300m"), 3.0)["mode"]
    assert main(["line", "lockin", "drake_300m", "--wind", "99"]) == 2


def test_energy_balance_of_drake_at_3_m_s() -> None:
    """Drake, 300 m, 28 kN, St = 0.2, 3 m/s, no damper, default constants: y_max of a few mm,
    where wind power and self-damping balance; the Poffenberger–Swart stress and
    π d E sqrt(m/EI) f y_max agree within 1 %."""
    from vivgym.lines.energy_balance import energy_balance, self_damping_power, wind_power

    line = line_from_dict({"conductor": {"catalog": "drake"}, "span": 300.0,
                           "tension": {"newtons": 28000.0}, "wind": {"speed": 3.0}})
    r = energy_balance(line)
    assert 1e-3 < r["y_max_m"] < 1e-2
    f = 0.2 * 3.0 / 0.02814
    assert r["frequency_hz"] == pytest.approx(f, rel=1e-12)
    pw, pd = wind_power(line, r["y_max_m"], f), self_damping_power(line, r["y_max_m"], f)
    assert pw == pytest.approx(pd, rel=1e-9)
    # the default k = D[mm]/sqrt(m RTS[kN]) and the CIGRE curve at the balance, by hand
    k = 28.14 / math.sqrt(1.628 * 140.0)
    y = r["y_max_m"]
    x = y / 0.02814
    by_hand = f**3 * 0.02814**4 * (-99.73 * x**3 + 101.62 * x**2 + 0.1627 * x + 0.2256)
    assert by_hand == pytest.approx(k * y**2.44 * f**5.63 / 28.0**2.76, rel=1e-9)
    d, e = 4.44e-3, 68.9e9
    assert r["stress_pa"] == pytest.approx(
        math.pi * d * e * math.sqrt(1.628 / line.ei) * f * y, rel=0.01)


@pytest.mark.parametrize("name", ["drake_300m", "drake_300m_damper"])
def test_energy_balance_root_is_brents(name) -> None:
    """The balance's bisection lands on the root scipy's Brent method finds in the same
    bracket, to 1e-11, for both clamp motions at 1–7 m/s; an end that does not bracket a
    fall through zero is an error."""
    import scipy.optimize

    from vivgym.lines.energy_balance import (
        bracketed_root,
        dampers_power,
        energy_balance,
        self_damping_power,
        wind_power,
    )
    from vivgym.lines.modes import shedding_frequency

    line = load_line(name)
    for wind in (1.0, 2.5, 4.0, 7.0):
        f = shedding_frequency(line, wind)
        for clamp in ("standing_wave", "wave_impedance"):
            def residual(y: float, clamp: str = clamp, f: float = f) -> float:
                return (wind_power(line, y, f) - self_damping_power(line, y, f)
                        - dampers_power(line, y, f, clamp))

            brent = scipy.optimize.brentq(residual, 1e-9 * line.diameter,
                                          1.05 * line.diameter, xtol=1e-15, rtol=1e-13)
            y = energy_balance(line, wind, clamp=clamp)["y_max_m"]
            assert y == pytest.approx(brent, rel=1e-11)  # brentq: xtol 1e-15 m absolute
    with pytest.raises(ValueError, match="fall through zero"):
        bracketed_root(lambda y: 1.0 - y, 2.0, 3.0)
    with pytest.raises(ValueError, match="0 < low < high"):
        bracketed_root(lambda y: 1.0 - y, 0.0, 3.0)
    with pytest.raises(ValueError, match="NaN"):  # not a root at the edge of the NaNs
        bracketed_root(lambda y: 1.0 if y < 0.4 else (math.nan if y < 0.9 else -1.0), 0.1,
                       1.0)


def test_bending_amplitude_and_stress_limits() -> None:
    """For k x_b → 0 the boundary-layer shape makes K·Y_b the clamp-curvature stress exactly;
    Y_b grows linearly with y_max."""
    from vivgym.lines.stress import bending_amplitude, clamp_stress, poffenberger_swart

    args = (0.5, 28000.0, 1.628, 44.0)  # 0.5 Hz: k x_b ≈ 2e-3
    yb = bending_amplitude(0.01, *args)
    assert bending_amplitude(0.02, *args) == pytest.approx(2 * yb, rel=1e-12)
    sigma = poffenberger_swart(yb, 28000.0, 44.0, 4.44e-3, 68.9e9)
    assert sigma == pytest.approx(clamp_stress(0.01, 0.5, 1.628, 44.0, 4.44e-3, 68.9e9),
                                  rel=1e-5)


def test_cli_ebm_json(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["line", "ebm", "drake_300m", "--wind", "3", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert set(data) >= {"y_max_m", "yb_m", "stress_pa", "frequency_hz"}
    assert 1e-3 < data["y_max_m"] < 1e-2 and data["stress_pa"] > 0


def test_a_conductor_given_by_its_numbers_takes_the_matching_stranding(
        tmp_path, capsys: pytest.CaptureFixture[str]) -> None:
    """The issue's own line file names Drake by its numbers, without its outer wires: the
    stress takes Drake's outer wires (its D and m), says so on standard error, and agrees
    with π d E sqrt(m/EI) f y_max within 1 %."""
    path = tmp_path / "drake_by_numbers.yaml"
    path.write_text("conductor: {diameter: 0.02814, mass: 1.628, ei: 44.0, ea: 3.9e7, "
                    "rts: 140000}\nspan: 300.0\ntension: {newtons: 28000}\n"
                    "wind: {speed: 3.0, strouhal: 0.2, air_density: 1.204}\ndampers: []\n")
    line = load_line(path)
    assert line.wire_source == "matched drake" and line.conductor == ""
    assert (line.wire_diameter, line.wire_modulus) == (4.44e-3, E_ALUMINIUM)
    assert main(["line", "ebm", str(path), "--json"]) == 0
    out = capsys.readouterr()
    data = json.loads(out.out)
    assert "outer wires of the catalog's drake" in out.err
    f, y = data["frequency_hz"], data["y_max_m"]
    assert data["stress_pa"] == pytest.approx(
        math.pi * 4.44e-3 * E_ALUMINIUM * math.sqrt(1.628 / 44.0) * f * y, rel=0.01)


def test_only_a_conductor_of_a_catalog_entrys_size_takes_its_stranding() -> None:
    from vivgym.lines.catalog import MATCH_DIAMETER, matching_conductor
    from vivgym.lines.energy_balance import energy_balance

    for name, c in CONDUCTORS.items():
        assert matching_conductor(c.diameter, c.mass).name == name
        assert matching_conductor(c.diameter * (1 + 1.5 * MATCH_DIAMETER), c.mass) is None
    given = line_from_dict({"conductor": {**DRAKE, "ei": 44.0, "wire_diameter": 4e-3},
                            "span": 300.0, "tension": {"fraction_rts": 0.2}})
    assert (given.wire_diameter, given.wire_source) == (4e-3, "line file")
    other = line_from_dict({"conductor": {**DRAKE, "diameter": 0.025, "ei": 44.0},
                            "span": 300.0, "tension": {"fraction_rts": 0.2}})
    assert other.wire_diameter is None and other.wire_source == ""
    assert energy_balance(other)["stress_pa"] is None


BASE = {"conductor": {"catalog": "drake"}, "span": 300.0, "tension": {"fraction_rts": 0.2}}


def _damper(*branches: tuple[float, float], position: float = 150.0, clamp: float = 5.0):
    return dict(BASE, dampers=[{"position": position, "clamp_mass": clamp, "branches": [
        {"mass": m, "frequency": f, "damping_ratio": 0.05} for m, f in branches]}])


def test_a_damper_at_midspan_leaves_the_antisymmetric_modes_alone() -> None:
    """Modes with a node at midspan do not move the damper there: exactly the bare ones."""
    bare = line_frequencies(line_from_dict(BASE), 40)
    damped = line_frequencies(line_from_dict(_damper((4.0, 10.0))), 40)
    np.testing.assert_allclose(damped[[1, 3, 5, 7]], bare[[1, 3, 5, 7]], rtol=1e-12)
    assert damped[0] < bare[0]  # the clamp mass lowers the first (symmetric) mode


def test_two_equal_branches_are_one_branch_of_their_mass_plus_a_mode_at_their_resonance(
        ) -> None:
    """Two identical branches at one clamp: their antisymmetric motion does not touch the
    conductor (a mode at exactly their resonance); the rest is one branch of twice the mass."""
    one = line_frequencies(line_from_dict(_damper((4.0, 10.0), position=37.0)), 60)
    two = line_frequencies(line_from_dict(_damper((2.0, 10.0), (2.0, 10.0), position=37.0)),
                           61)
    np.testing.assert_allclose(np.sort(np.append(one, 10.0)), two, rtol=1e-9)


def test_damper_branches_map_to_the_models_absorbers() -> None:
    """α2 = M/(mL), resonance sqrt(k/α2) = 2π f T0, damping ratio c/(2 sqrt(k α2)) = ζ."""
    from vivgym.lines import time_scale
    from vivgym.lines.dampers import model_absorbers

    line = line_from_dict(_damper((4.0, 10.0), (1.5, 30.0)))
    a = model_absorbers(line.dampers, line.span, line.mass, line.ei)
    t0 = time_scale(line)
    assert [x.xi for x in a] == [0.5, 0.5]
    assert a[0].alpha1 == pytest.approx(5.0 / (1.628 * 300.0)) and a[1].alpha1 == 0.0
    assert a[1].alpha2 == pytest.approx(1.5 / (1.628 * 300.0))
    assert math.sqrt(a[1].k / a[1].alpha2) == pytest.approx(2 * math.pi * 30.0 * t0)
    assert a[1].c / (2 * math.sqrt(a[1].k * a[1].alpha2)) == pytest.approx(0.05)


@pytest.mark.parametrize(("dampers", "needle"), [
    ([{"position": 0.0, "branches": [{"mass": 1, "frequency": 10}]}], r"dampers\[0\]\.position"),
    ([{"position": 1.0, "branches": []}], r"dampers\[0\]\.branches: a list of 1 to 8"),
    ([{"position": 1.0, "branches": [{"mass": 1}]}], r"branches\[0\]\.frequency: missing"),
    ([{"position": 1.0, "branches": [{"mass": -1, "frequency": 3}]}],
     r"branches\[0\]\.mass: must be"),
    ([{"position": 1.0, "clamp": 1, "branches": [{"mass": 1, "frequency": 3}]}],
     r"dampers\[0\]\.clamp: unknown key"),
])
def test_dampers_are_validated(dampers: list, needle: str) -> None:
    with pytest.raises(ConfigError, match=needle):
        line_from_dict(dict(BASE, dampers=dampers))


def test_a_branch_at_its_resonance_dissipates_m_omega_cubed_x_squared_over_4_zeta() -> None:
    """Base-driven mass-spring-dashpot at ω = ω_b: Im S = M ω²/(2ζ), so P = M ω³ X²/(4ζ);
    without damping nothing is dissipated at any frequency."""
    from vivgym.lines.dampers import Branch, Damper, damper_power

    damper = Damper(1.0, 0.7, (Branch(1.6, 9.0, 0.08),))
    omega = 2 * math.pi * 9.0
    assert damper_power(damper, 9.0, 2e-3) == pytest.approx(
        1.6 * omega**3 * 4e-6 / (4 * 0.08), rel=1e-9)
    lossless = Damper(1.0, 0.7, (Branch(1.6, 9.0, 0.0), Branch(1.0, 28.0, 0.0)))
    for f in (3.0, 9.0 + 1e-3, 20.0, 50.0):
        assert damper_power(lossless, f, 1e-3) == pytest.approx(0.0, abs=1e-12)


def test_a_stockbridge_damper_lowers_the_energy_balance_amplitude() -> None:
    from vivgym.lines.energy_balance import (
        dampers_power,
        energy_balance,
        self_damping_power,
        wind_power,
    )

    damper = [{"position": 1.2, "clamp_mass": 0.8, "branches": [
        {"mass": 1.6, "frequency": 9.0, "damping_ratio": 0.1},
        {"mass": 1.0, "frequency": 28.0, "damping_ratio": 0.1}]}]
    bare, damped = line_from_dict(BASE), line_from_dict(dict(BASE, dampers=damper))
    for wind in (1.0, 3.0, 5.0):
        a, b = energy_balance(bare, wind), energy_balance(damped, wind)
        assert b["y_max_m"] < a["y_max_m"] and b["stress_pa"] < a["stress_pa"]
        y, f = b["y_max_m"], b["frequency_hz"]
        assert wind_power(damped, y, f) == pytest.approx(
            self_damping_power(damped, y, f) + dampers_power(damped, y, f), rel=1e-9)
    # a damper at a node of the standing wave does nothing
    f = 0.2 * 3.0 / 0.02814
    node = math.pi / (2 * math.pi * f * math.sqrt(1.628 / 28000.0))
    at_node = line_from_dict(dict(BASE, dampers=[dict(damper[0], position=node)]))
    assert dampers_power(at_node, 5e-3, f) == pytest.approx(0.0, abs=1e-12)


def test_cli_sweep_json_and_plot(tmp_path, capsys: pytest.CaptureFixture[str]) -> None:
    plot = tmp_path / "sweep.png"
    assert main(["line", "sweep", "drake_300m_damper", "--wind-min", "1", "--wind-max", "7",
                 "--points", "4", "--plot", str(plot), "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["wind_speed"] == [1.0, 3.0, 5.0, 7.0]
    rows = data["energy_balance"]
    line = load_line("drake_300m_damper")
    assert rows["mode"] == [lock_in(line, u)["mode"] for u in (1.0, 3.0, 5.0, 7.0)]
    assert all(0 < y < 1 for y in rows["y_max_over_d"])
    assert plot.stat().st_size > 10_000
    assert main(["line", "sweep", "drake_300m", "--wind-min", "5", "--wind-max", "2"]) == 2


# --- The dynamic model of a line -------------------------------------------------------------

def _drake_dict(**extra: object) -> dict:
    return {"conductor": {"catalog": "drake"}, "span": 300.0,
            "tension": {"fraction_rts": 0.2}, **extra}


@pytest.mark.parametrize(("extra", "needle"), [
    ({"wake": {"coupling": "displacement"}}, "wake.coupling"),
    ({"wake": {"lift_coefficient": 5.0}}, "wake.lift_coefficient"),
    ({"wake": {"strength": 1.0}}, "strength"),
    ({"self_damping": {"ratio": 0.9}}, "self_damping.ratio"),
])
def test_wake_and_damping_keys_are_validated(extra: dict, needle: str) -> None:
    with pytest.raises(ConfigError, match=needle):
        line_from_dict(_drake_dict(**extra))


def test_line_model_is_the_paper_model_in_the_lock_in_mode_time_unit() -> None:
    from vivgym.lines.model import line_model

    line = line_from_dict(_drake_dict(self_damping={"ratio": 3e-4}))
    model = line_model(line, 3.0, 3)
    p = model.params
    assert model.basis.modes.tolist() == [96, 97, 98]
    # frequencies of the band near 1 in the model's unit: K/M on the diagonal is ω²
    omega2 = np.diag(p.stiffness) / np.diag(p.mass)
    assert np.allclose(np.sqrt(omega2)[1], 1.0, rtol=1e-12)
    f_hz = np.sqrt(omega2) / (2 * math.pi * model.time_unit)
    assert np.allclose(f_hz, taut_beam_frequency(line, np.array([96, 97, 98])), rtol=1e-9)
    # λ = EA D²/EI in the model's unit (times 1/ω̄_n²), fluid damping ratio C_D ρ D²/(8π St m)
    reference = model.basis.omegas[1]
    assert p.lam * reference**2 == pytest.approx(line.ea * line.diameter**2 / line.ei,
                                                 rel=1e-12)
    fluid = p.damping[1, 1] / (2.0 * p.mass[1, 1]) - 3e-4
    expected = line.drag_coefficient * line.air_density * line.diameter**2 / (
        8 * math.pi * line.strouhal * line.mass)
    # the wake's linear frequency sits 1 − ε²/16 above St U/D (its limit cycle sheds at it);
    # the drag c = (C_D/2)ρUD does not depend on it
    strouhal = 2 * math.pi * line.strouhal * 3.0 / line.diameter * model.time_unit
    assert p.omega_s * (1.0 - line.van_der_pol**2 / 16.0) == pytest.approx(strouhal, rel=1e-12)
    assert fluid == pytest.approx(expected * strouhal, rel=1e-9)
    assert pytest.approx(0.5 * 0.3 * 12.0) == p.A
    assert p.F == 0.0


def test_equivalent_damping_ratio_dissipates_the_power_law() -> None:
    from vivgym.lines.energy_balance import self_damping_power
    from vivgym.lines.model import equivalent_damping_ratio

    line = line_from_dict(_drake_dict())
    y, f = 6.7e-3, 21.3
    zeta = equivalent_damping_ratio(line, y, f)
    omega = 2 * math.pi * f
    # span- and time-averaged power of c = 2ζmω on y sin(kx) sin(ωt): c ω² y²/4
    power = 2 * zeta * line.mass * omega * omega**2 * y**2 / 4
    assert power == pytest.approx(self_damping_power(line, y, f), rel=1e-12)
    assert 1e-4 < zeta < 1e-3


def test_cli_simulate_json_locks_in_near_the_lockin_mode(capsys: pytest.CaptureFixture[str]
                                                          ) -> None:
    main(["line", "simulate", "drake_300m", "--wind", "6", "--modes", "3", "--json"])
    out = json.loads(capsys.readouterr().out)
    assert set(out) >= {"y_max_m", "y_max_over_d", "frequency_hz", "dominant_mode", "yb_m",
                        "stress_pa", "steady"}
    main(["line", "lockin", "drake_300m", "--wind", "6", "--json"])
    lock = json.loads(capsys.readouterr().out)
    assert abs(out["dominant_mode"] - lock["mode"]) <= 1
    assert out["steady"] and 0.03 < out["y_max_over_d"] < 1.0
    assert out["frequency_hz"] == pytest.approx(lock["shedding_hz"], rel=0.02)


@pytest.mark.parametrize("mode", [40, 41, 42, 127, 128, 129, 130, 131])
def test_wave_impedance_clamp_motion_is_the_exact_coupled_modes(mode: int) -> None:
    """With undamped branches the clamp's motion over the antinode of the reflected wave
    (a taut string with the damper's dynamic stiffness) is that of the exact coupled mode
    (bending included: within 3 %), around both branch resonances (9 and 28 Hz), where the
    undisturbed standing wave is out by up to 2000 times."""
    from vivgym.lines.dampers import Branch, Damper, model_absorbers
    from vivgym.lines.energy_balance import clamp_motion
    from vivgym.lines.modes import tension_parameter, time_scale
    from vivgym.physics.modes import mode_shape, natural_frequencies

    line = load_line("drake_300m_damper")
    d = line.dampers[0]
    undamped = Damper(d.position, d.clamp_mass,
                      tuple(Branch(b.mass, b.frequency, 0.0) for b in d.branches))
    line = dataclasses.replace(line, dampers=(undamped,))
    absorbers = model_absorbers(line.dampers, line.span, line.mass, line.ei)
    s = tension_parameter(line)
    omega = natural_frequencies(s, absorbers, mode)[-1]
    shape = mode_shape(omega, s, absorbers)
    xi = np.linspace(0.0, 1.0, 40 * mode + 1)
    exact = abs(shape(np.array([d.position / line.span]))[0]) / np.max(np.abs(shape(xi)))
    frequency = omega / (2 * math.pi * time_scale(line))
    assert clamp_motion(line, undamped, 1.0, frequency, "wave_impedance") == pytest.approx(
        exact, rel=0.03)


def test_wave_impedance_clamp_motion_without_a_damper_is_the_standing_wave() -> None:
    from vivgym.lines.dampers import Branch, Damper
    from vivgym.lines.energy_balance import clamp_motion

    line = load_line("drake_300m")
    feather = Damper(1.2, 1e-9, (Branch(1e-9, 9.0, 0.1),))
    for f in (7.1, 21.3, 49.7):
        wave = clamp_motion(line, feather, 0.01, f)
        assert clamp_motion(line, feather, 0.01, f, "wave_impedance") == pytest.approx(
            wave, rel=1e-6)
    with pytest.raises(ValueError, match="clamp"):
        clamp_motion(line, feather, 0.01, 7.1, "reflected")


def test_sweep_of_a_damped_line_has_both_energy_balances(capsys) -> None:
    main(["line", "sweep", "drake_300m_damper", "--wind-min", "3", "--wind-max", "4",
          "--points", "3", "--energy-balance-only", "--json"])
    out = json.loads(capsys.readouterr().out)
    standing, reflected = out["energy_balance"], out["energy_balance_wave_impedance"]
    assert len(reflected["y_max_m"]) == 3
    # at 4 m/s the 28 Hz branch resonates: the reflected wave moves its clamp less, so the
    # damper does less
    assert reflected["y_max_m"][-1] > 2 * standing["y_max_m"][-1]
