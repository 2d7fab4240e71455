"""The paper's parameter sets (``configs/paper/fig*.yaml``) and the validation of config files.

The transcription checks compare against the figure captions of
``gupta-malla-barry-viv-power-lines.txt``; the values marked "our choice" in the YAML headers
(sweep values lost with the figure legends, sigma ranges) are only checked for consistency.
"""

from __future__ import annotations

import copy
import math
from pathlib import Path
from typing import Any

import pytest
import yaml

from vivgym.config import ParameterSet, load_parameter_set
from vivgym.errors import ConfigError
from vivgym.params import System
from vivgym.yamlio import load_yaml

PI4 = math.pi ** 4
ROOT = Path(__file__).resolve().parents[1]
PAPER = ROOT / "configs" / "paper"
FIGURES = range(2, 18)
UNSTARRED = (2, 3, 4, 5)
STARRED = tuple(range(6, 18))
PAPER_FILES = sorted(PAPER.glob("fig*.yaml"))


def load(n: int) -> ParameterSet:
    return load_parameter_set(PAPER / f"fig{n}.yaml")


def raw(n: int) -> dict[str, Any]:
    return load_yaml(PAPER / f"fig{n}.yaml")


def approx(x: float) -> Any:
    return pytest.approx(x, rel=1e-12, abs=1e-15)


def both(ps_or_system: ParameterSet | System, field: str) -> list[float]:
    """The value of ``field`` for every absorber of the base system."""
    system = ps_or_system.system if isinstance(ps_or_system, ParameterSet) else ps_or_system
    return [getattr(a, field) for a in system.absorbers]


# --------------------------------------------------------------------------------------------
# The files exist and load


def test_every_figure_from_2_to_17_has_a_file() -> None:
    names = {p.name for p in PAPER_FILES}
    assert names == {f"fig{n}.yaml" for n in FIGURES}


@pytest.mark.parametrize("path", PAPER_FILES, ids=lambda p: p.stem)
def test_paper_file_loads_and_is_documented(path: Path) -> None:
    ps = load_parameter_set(path)
    assert ps.name == path.stem
    assert ps.caption.strip() and ps.notes.strip() and ps.title.strip()
    assert ps.system.mode == 1
    assert len(ps.system.absorbers) == 2
    text = path.read_text()
    assert text.startswith("# Paper Fig."), "header comment quoting the caption"
    if path.stem != "fig2":  # Fig. 2's caption head is lost in the extraction
        assert ps.caption.startswith(f"Fig. {path.stem[3:]} ") or ps.caption.startswith(
            f"Fig.{path.stem[3:]} ")


@pytest.mark.parametrize("path", PAPER_FILES, ids=lambda p: p.stem)
def test_every_variant_builds(path: Path) -> None:
    ps = load_parameter_set(path)
    variants = ps.variants()
    assert variants
    labels = [label for label, _ in variants]
    assert len(set(labels)) == len(labels), "variant labels must be distinct"
    for _, system in variants:
        assert isinstance(system, System)
        physical = system.physical()
        assert not physical.scaling.starred
        assert [a.xi for a in physical.absorbers] == [a.xi for a in system.absorbers]


@pytest.mark.parametrize("n", STARRED)
def test_starred_sets_convert_with_epsilon_squared(n: int) -> None:
    ps = load(n)
    s = ps.system
    assert s.scaling.starred is True
    assert s.scaling.epsilon == 0.01
    p = s.physical()
    assert p.cable.f_L == approx(1e-4 * s.cable.f_L)
    assert p.cable.mu == approx(1e-4 * s.cable.mu)
    assert approx(1e-4 * s.wake.F) == p.wake.F
    assert approx(0.01 * s.wake.C_L0) == p.wake.C_L0
    assert both(p, "c") == [approx(1e-4 * c) for c in both(s, "c")]
    # not rescaled
    assert p.cable.alpha == s.cable.alpha and p.wake.G == s.wake.G
    assert both(p, "k") == both(s, "k") and both(p, "gamma") == both(s, "gamma")
    for _, variant in ps.variants():
        assert variant.physical().cable.f_L == approx(1e-4 * variant.cable.f_L)


@pytest.mark.parametrize("n", UNSTARRED)
def test_unstarred_sets_are_physical(n: int) -> None:
    s = load(n).system
    assert s.scaling.starred is False
    assert s.physical() is s


@pytest.mark.parametrize("n", STARRED)
def test_frequency_response_figures_have_a_sigma_range(n: int) -> None:
    ps = load(n)
    assert ps.sigma_range is not None
    lo, hi = ps.sigma_range
    assert lo < 0 < hi
    assert lo <= -200 and hi >= 200  # covers the range the slow flow was checked on (Fig. 8)


# --------------------------------------------------------------------------------------------
# Spot checks of the transcription against the captions


@pytest.mark.parametrize("n", (2, 3, 4))
def test_figs_2_to_4_time_response_set(n: int) -> None:
    ps = load(n)
    s = ps.system
    assert ps.sigma == (-0.1,)  # caption (the text says +0.1)
    assert (s.cable.s, s.cable.lam, s.cable.mu, s.cable.f_L, s.cable.alpha) == (
        2.0, 0.9988, 0.002, 0.2, 0.01)
    assert (0.3763, 0.28, approx(1.2534e-2)) == (s.wake.G, s.wake.C_L0, s.wake.F)
    assert both(s, "xi") == [0.1, 0.9]
    assert both(s, "alpha1") == [0.01, 0.01]
    assert both(s, "alpha2") == [0.2, 0.2]
    assert both(s, "k") == [approx(2 * PI4)] * 2
    assert both(s, "gamma") == [0.0, 0.0] and both(s, "c") == [0.0, 0.0]
    assert ps.sweep is None and not ps.panels


def test_fig3_and_fig4_differ_only_in_epsilon() -> None:
    s3, s4 = load(3).system, load(4).system
    assert s3.scaling.epsilon == 0.01
    assert s4.scaling.epsilon == 0.001
    assert s3.cable == s4.cable and s3.wake == s4.wake and s3.absorbers == s4.absorbers


def test_fig5_linear_vs_nonlinear_at_three_detunings() -> None:
    ps = load(5)
    s = ps.system
    eps2 = s.scaling.epsilon ** 2
    assert s.cable.f_L == 20.0
    assert both(s, "k") == [approx(2 * PI4)] * 2
    assert [eps2 * x for x in ps.sigma] == [approx(-0.1), approx(0.0), approx(0.1)]
    assert [panel.sigma for panel in ps.panels] == [(-1000.0,), (0.0,), (1000.0,)]
    assert ps.sweep is not None and ps.sweep.parameter == "absorbers.gamma"
    gammas = sorted({v.absorbers[0].gamma for _, v in ps.variants()})
    assert gammas[0] == 0.0 and gammas[1] > 0.0
    assert len(ps.variants()) == 6


@pytest.mark.parametrize("n", (6, 7))
def test_figs_6_and_7_wake_set(n: int) -> None:
    s = load(n).system
    assert s.cable.f_L == 1000.0 and s.cable.alpha == 0.0 and s.cable.mu == 0.2
    assert both(s, "k") == [approx(PI4 / 2.5)] * 2
    assert both(s, "gamma") == [approx(PI4 / 5)] * 2  # gamma = k11/2
    assert both(s, "c") == [30.0, 30.0]
    assert (0.3763, 28.0, approx(125.34)) == (s.wake.G, s.wake.C_L0, s.wake.F)


def test_fig7_compares_wake_and_sinusoidal_lift() -> None:
    variants = load(7).variants()
    models = [v.lift.model for _, v in variants]
    assert models.count("wake") == 1 and models.count("sinusoidal") == 3
    q0 = sorted(v.lift.q0 for _, v in variants if v.lift.model == "sinusoidal")
    assert q0[0] < q0[1] < q0[2]
    assert q0[1] == approx(28 * math.sqrt(2 / 3))  # stand-in: the uncoupled wake amplitude


def test_fig8_set_and_gamma_sweep() -> None:
    ps = load(8)
    s = ps.system
    assert s.scaling.starred and s.scaling.epsilon == 0.01
    assert s.cable.f_L == 2000.0
    assert s.physical().cable.f_L == approx(0.2)
    assert (s.cable.s, s.cable.lam, s.cable.mu, s.cable.alpha) == (2.0, 0.9988, 0.2, 0.01)
    assert both(s, "k") == [approx(PI4 / 2.5)] * 2
    assert both(s, "xi") == [0.1, 0.9]
    assert both(s, "c") == [30.0, 30.0]
    assert (0.3763, 28.0, approx(125.34)) == (s.wake.G, s.wake.C_L0, s.wake.F)
    assert ps.sweep is not None and ps.sweep.parameter == "absorbers.gamma"
    gammas = [v.absorbers[0].gamma for _, v in ps.variants()]
    assert gammas[0] == 0.0 and all(g > 0 for g in gammas[1:])
    # transcribed exactly, as an expression, not as a rounded number
    assert raw(8)["absorbers"][0]["k"] == "pi**4/2.5"


def test_fig9_has_an_nva_and_a_k_zero_nes_variant() -> None:
    ps = load(9)
    assert ps.sweep is not None and ps.sweep.parameter == "absorbers.k"
    ks = {label: v.absorbers[0].k for label, v in ps.variants()}
    assert sorted(ks.values()) == [0.0, approx(PI4 / 2.5)]
    for _, v in ps.variants():
        assert [a.gamma for a in v.absorbers] == [approx(PI4 / 2.5)] * 2
        assert v.cable.f_L == 2000.0 and v.cable.alpha == 0.01


def test_fig10_suspended_mass_with_and_without_damping() -> None:
    ps = load(10)
    s = ps.system
    assert ps.sweep is not None and ps.sweep.parameter == "absorbers.alpha2"
    assert both(s, "k") == [approx(PI4)] * 2
    assert s.cable.f_L == 100.0 and s.cable.alpha == 0.1
    dampings = {v.absorbers[0].c for _, v in ps.variants()}
    assert dampings == {0.0, 30.0}
    assert len(ps.variants()) == 2 * len(ps.sweep.values)


def test_fig11_in_span_mass_sweep() -> None:
    ps = load(11)
    assert ps.sweep is not None and ps.sweep.parameter == "absorbers.alpha1"
    assert both(ps, "alpha2") == [0.1, 0.1]  # printed .1 (0.2 elsewhere)
    assert both(ps, "k") == [approx(PI4)] * 2


@pytest.mark.parametrize(("n", "parameter"), [
    (12, "absorbers.c"), (13, "absorbers.k"), (14, "absorbers.xi"), (15, "cable.s"),
    (16, "cable.alpha"), (17, "wake.G"),
])
def test_figs_12_to_17_sweep_the_named_parameter(n: int, parameter: str) -> None:
    ps = load(n)
    assert ps.sweep is not None and ps.sweep.parameter == parameter
    s = ps.system
    assert s.cable.f_L == 100.0 and s.cable.alpha == 0.1 and s.cable.s == 2.0
    assert both(s, "gamma") == [approx(PI4 / 2)] * 2
    assert both(s, "alpha2") == [0.2, 0.2]


def test_fig13_keeps_gamma_while_k_varies() -> None:
    ks = []
    for _, v in load(13).variants():
        assert [a.gamma for a in v.absorbers] == [approx(PI4 / 2)] * 2
        ks.append(v.absorbers[0].k)
    assert approx(PI4) in ks and ks == sorted(ks)


def test_fig14_positions_are_symmetric_pairs() -> None:
    for _, v in load(14).variants():
        xi1, xi2 = (a.xi for a in v.absorbers)
        assert xi1 + xi2 == approx(1.0) and xi1 < 0.5


def test_fig15_sweeps_tension() -> None:
    values = [v.cable.s for _, v in load(15).variants()]
    assert 2.0 in values and len(values) >= 3


def test_fig17_reading_of_the_wake_coefficients() -> None:
    ps = load(17)
    assert approx(1.2534e4) == ps.system.wake.F  # printed F* = 1.2534e^4, kept (see header)
    assert ps.system.wake.C_L0 == 28.0
    assert 0.3763 in [v.wake.G for _, v in ps.variants()]


def test_fig10_reads_f_star_as_in_the_sibling_figures() -> None:
    assert approx(125.34) == load(10).system.wake.F  # printed e^3 in a garbled fragment


# --------------------------------------------------------------------------------------------
# Validation of config files: every error is a ConfigError naming the key


BASE: dict[str, Any] = {
    "name": "base",
    "scaling": {"epsilon": 0.01, "starred": True},
    "cable": {"s": 2, "lam": 0.9988, "mu": 0.2, "f_L": 2000, "alpha": 0.01},
    "wake": {"G": 0.3763, "C_L0": 28, "F": "1.2534e2"},
    "absorbers": [
        {"xi": 0.1, "alpha1": 0.01, "alpha2": 0.2, "k": "pi**4/2.5", "gamma": 0, "c": 30},
        {"xi": 0.9, "alpha1": 0.01, "alpha2": 0.2, "k": "pi**4/2.5", "gamma": 0, "c": 30},
    ],
}


def write(tmp_path: Path, data: dict[str, Any]) -> Path:
    path = tmp_path / "case.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def modified(**changes: Any) -> dict[str, Any]:
    """BASE with ``changes`` applied; keys are dotted paths, ``absorbers.1.xi`` style."""
    data = copy.deepcopy(BASE)
    for dotted, value in changes.items():
        *parents, leaf = dotted.split(".")
        node: Any = data
        for part in parents:
            node = node[int(part)] if isinstance(node, list) else node[part]
        node[int(leaf) if isinstance(node, list) else leaf] = value
    return data


def expect_error(tmp_path: Path, data: dict[str, Any], *fragments: str) -> str:
    path = write(tmp_path, data)
    with pytest.raises(ConfigError) as info:
        load_parameter_set(path)
    message = str(info.value)
    assert str(path) in message
    for fragment in fragments:
        assert fragment in message, f"{fragment!r} not in {message!r}"
    return message


def test_base_case_loads(tmp_path: Path) -> None:
    ps = load_parameter_set(write(tmp_path, BASE))
    assert ps.system.absorbers[0].k == approx(PI4 / 2.5)


def test_unknown_key(tmp_path: Path) -> None:
    data = modified(**{"cable.sx": 2})
    expect_error(tmp_path, data, "cable.sx", "unknown key")
    expect_error(tmp_path, modified(bogus=1), "bogus", "unknown key")
    expect_error(tmp_path, modified(**{"absorbers.0.mass": 1}), "absorbers[0].mass",
                 "unknown key")


def test_missing_key(tmp_path: Path) -> None:
    data = copy.deepcopy(BASE)
    del data["absorbers"][1]["alpha2"]
    expect_error(tmp_path, data, "absorbers[1].alpha2", "missing")


@pytest.mark.parametrize("xi", [0, 1, 1.5, -0.1])
def test_absorber_position_outside_the_span(tmp_path: Path, xi: float) -> None:
    expect_error(tmp_path, modified(**{"absorbers.0.xi": xi}), "absorbers[0].xi", "(0, 1)")


@pytest.mark.parametrize("positions", [(0.9, 0.1), (0.5, 0.5)])
def test_positions_must_increase(tmp_path: Path, positions: tuple[float, float]) -> None:
    data = modified(**{"absorbers.0.xi": positions[0], "absorbers.1.xi": positions[1]})
    expect_error(tmp_path, data, "absorbers[1].xi", "strictly increasing")


@pytest.mark.parametrize("field", ["alpha1", "alpha2", "k", "gamma", "c"])
def test_negative_absorber_parameters(tmp_path: Path, field: str) -> None:
    expect_error(tmp_path, modified(**{f"absorbers.1.{field}": -1}), f"absorbers[1].{field}")


@pytest.mark.parametrize("field", ["s", "lam", "mu", "f_L", "alpha"])
def test_negative_cable_parameters(tmp_path: Path, field: str) -> None:
    expect_error(tmp_path, modified(**{f"cable.{field}": -0.5}), f"cable.{field}")


def test_zero_suspended_mass(tmp_path: Path) -> None:
    expect_error(tmp_path, modified(**{"absorbers.0.alpha2": 0}), "absorbers[0].alpha2",
                 "(0, inf)")


def test_zero_linear_stiffness_is_an_nes_and_accepted(tmp_path: Path) -> None:
    ps = load_parameter_set(write(tmp_path, modified(**{"absorbers.0.k": 0, "absorbers.1.k": 0})))
    assert both(ps, "k") == [0.0, 0.0]


@pytest.mark.parametrize("literal", [".nan", ".inf", "-.inf", ".NaN"])
def test_non_finite_values(tmp_path: Path, literal: str) -> None:
    text = yaml.safe_dump(BASE, sort_keys=False).replace("f_L: 2000", f"f_L: {literal}")
    assert literal in text
    path = tmp_path / "case.yaml"
    path.write_text(text)
    with pytest.raises(ConfigError, match=r"cable\.f_L: must be finite"):
        load_parameter_set(path)


def test_integer_too_large_for_a_float(tmp_path: Path) -> None:
    text = yaml.safe_dump(BASE, sort_keys=False).replace("f_L: 2000", "f_L: 1" + "0" * 400)
    path = tmp_path / "case.yaml"
    path.write_text(text)
    with pytest.raises(ConfigError, match=r"cable\.f_L: must be finite"):
        load_parameter_set(path)


@pytest.mark.parametrize("expression", [
    "pi**", "1.2534e^2", "import os", "__import__('os')", "x + 1", "(-1)**0.5", "10**1000",
    "1/0", "nan", "inf", "", "[1]",
])
def test_bad_expression_strings(tmp_path: Path, expression: str) -> None:
    expect_error(tmp_path, modified(**{"absorbers.1.k": expression}), "absorbers[1].k")


def test_good_expression_strings(tmp_path: Path) -> None:
    data = modified(**{"absorbers.0.k": "2*pi**4", "absorbers.1.k": "(pi**4/2.5)/2",
                       "wake.F": "1.2534e2", "cable.mu": "2e-1"})
    ps = load_parameter_set(write(tmp_path, data))
    assert both(ps, "k") == [approx(2 * PI4), approx(PI4 / 5)]
    assert approx(125.34) == ps.system.wake.F and ps.system.cable.mu == approx(0.2)


def test_non_numbers(tmp_path: Path) -> None:
    expect_error(tmp_path, modified(**{"cable.s": True}), "cable.s")
    expect_error(tmp_path, modified(**{"cable.s": None}), "cable.s")
    expect_error(tmp_path, modified(**{"cable.s": [2]}), "cable.s")
    expect_error(tmp_path, modified(**{"scaling.starred": "yes"}), "scaling.starred")
    expect_error(tmp_path, modified(**{"scaling.epsilon": 1}), "scaling.epsilon")
    expect_error(tmp_path, modified(mode=0), "mode")


def test_sweep_values_are_validated(tmp_path: Path) -> None:
    data = modified(sweep={"parameter": "absorbers.c", "values": [30, -1]})
    expect_error(tmp_path, data, "sweep.values[1]", "absorbers[0].c")
    data = modified(sweep={"parameter": "absorbers.xi", "values": [[0.2, 0.8], [0.8, 0.2]]})
    expect_error(tmp_path, data, "sweep.values[1]", "absorbers[1].xi", "strictly increasing")
    data = modified(sweep={"parameter": "absorbers.xi", "values": [[0.2, 0.8, 0.9]]})
    expect_error(tmp_path, data, "sweep.values[0]", "expected 2 values")
    data = modified(sweep={"parameter": "cable.sx", "values": [1]})
    expect_error(tmp_path, data, "sweep.values[0]", "cable.sx")
    data = modified(sweep={"parameter": "wake.G", "values": [".nan"]})
    expect_error(tmp_path, data, "sweep.values[0]")
    data = modified(sweep={"parameter": "wake.G", "values": []})
    expect_error(tmp_path, data, "sweep.values", "non-empty")


def test_panels_are_validated(tmp_path: Path) -> None:
    data = modified(panels=[{"label": "a", "set": {"lift.model": "harmonic"}}])
    expect_error(tmp_path, data, "panels[0].set.lift.model")
    data = modified(panels=[{"label": "a", "set": {"absorbers[1].xi": 1.0}}])
    expect_error(tmp_path, data, "panels[0].set.absorbers[1].xi", "absorbers[1].xi")
    data = modified(panels=[{"label": "a", "sigma": "pi**"}])
    expect_error(tmp_path, data, "panels[0].sigma")
    data = modified(panels=[{"set": {}}])
    expect_error(tmp_path, data, "panels[0].label", "missing")


def test_lift_model_can_be_set_per_panel(tmp_path: Path) -> None:
    data = modified(panels=[{"label": "wake"},
                            {"label": "sine", "set": {"lift.model": "sinusoidal",
                                                      "lift.q0": "28*(2/3)**0.5"}}])
    variants = dict(load_parameter_set(write(tmp_path, data)).variants())
    assert variants["wake"].lift.model == "wake"
    assert variants["sine"].lift.model == "sinusoidal"
    assert variants["sine"].lift.q0 == approx(28 * math.sqrt(2 / 3))


def test_sigma_range_must_be_ordered(tmp_path: Path) -> None:
    expect_error(tmp_path, modified(sigma_range=[300, -300]), "sigma_range")
    expect_error(tmp_path, modified(sigma_range=[-300, ".inf"]), "sigma_range[1]")


def test_unreadable_and_invalid_yaml(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="cannot read"):
        load_parameter_set(tmp_path / "missing.yaml")
    path = tmp_path / "broken.yaml"
    path.write_text("cable: {s: 2\n")
    with pytest.raises(ConfigError, match="not valid YAML"):
        load_parameter_set(path)
