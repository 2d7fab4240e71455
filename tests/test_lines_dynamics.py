"""The dynamic models of a real line: Griffin's curve, the slow flow against the ROM on both
sides of a hysteresis, lock-in from rest, dampers, sweeps."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest

from vivgym.cli.main import main
from vivgym.lines import load_line, lock_in
from vivgym.lines.continuation import carry_over, slowflow_sweep
from vivgym.lines.griffin import griffin_amplitude, mass_damping_unit, peak_amplitude
from vivgym.lines.model import (
    band_modes,
    equivalent_damping_ratio,
    free_wake_frequency_ratio,
    line_model,
)
from vivgym.lines.simulate import (
    _crossing_frequency,
    _model_omegas,
    _seed,
    first_damping_ratio,
    for_rom,
    line_slow_flow,
    rom_response,
    rom_state,
    settled_response,
    simulate_line,
    slowflow_response,
)
from vivgym.physics.multimode.lawson import MultiModeLawson
from vivgym.physics.multimode.slowflow import rhs_scratch, slow_flow_model
from vivgym.physics.multimode.steady import (
    _flow,
    relative_equilibrium,
    single_mode_states,
    steady_state,
)


@pytest.fixture(scope="module")
def drake():
    return load_line("drake_300m")


def test_mass_damping_unit_of_drake(drake) -> None:
    # μ_r = ρD²/(8π²St²m): S_G = 1 is a damping ratio of 1.85e-4 on Drake
    assert mass_damping_unit(drake) == pytest.approx(1.854e-4, rel=1e-3)
    assert griffin_amplitude(0.0) == pytest.approx(1.29 * 2 / np.sqrt(3))


@pytest.mark.parametrize("s_g", [0.3, 3.0])
def test_lock_in_peak_within_a_factor_two_of_griffin(drake, s_g: float) -> None:
    ratio = peak_amplitude(drake, s_g) / griffin_amplitude(s_g)
    assert 0.5 <= ratio <= 2.0


@pytest.mark.slow
def test_lock_in_peak_follows_griffin_over_two_decades(drake) -> None:
    s_g = np.logspace(np.log10(0.003), np.log10(0.3), 5)
    ratio = np.array([peak_amplitude(drake, s) for s in s_g]) / griffin_amplitude(s_g)
    assert np.all((ratio >= 0.5) & (ratio <= 2.0)), ratio
    # and the model falls with S_G, as the curve does
    assert np.all(np.diff(ratio * griffin_amplitude(s_g)) < 0.0)


def test_the_flow_from_the_seed_is_integrated_even_with_one_stable_single_mode_state(drake
                                                                                    ) -> None:
    # 3.75 m/s (lock-in mode 122) at the first guess of the damping ratio: of the band's
    # single-frequency states only mode 120's is stable, yet the flow from the seed ends on
    # modes 122 and 123 beating; a shortcut to the only stable single-mode state would miss it
    model = line_model(drake, 3.75, 7, damping_ratio=first_damping_ratio(drake, 3.75))
    flow = line_slow_flow(model)
    found = single_mode_states(flow)
    assert [int(model.basis.modes[np.argmax(np.abs(z[:7]))]) for z, _ in found] == [120]
    state = steady_state(flow, np.concatenate(_seed(model)))
    assert state.steady and not state.coherent
    assert list(model.basis.modes[np.argsort(np.abs(state.a))[-2:]]) == [123, 122]


def test_relative_equilibrium_solves_the_flow(drake) -> None:
    model = line_model(drake, 5.0, 3, damping_ratio=6e-4)
    flow = slow_flow_model(model.params, _model_omegas(model))
    state = steady_state(flow, np.concatenate(_seed(model)))
    assert state.steady and state.coherent
    root, nu, ok, stable = relative_equilibrium(flow, np.concatenate([state.a, state.b]))
    assert ok and stable
    f = np.empty_like(root)
    _flow(root, flow.arrays(), f, rhs_scratch(len(root) // 2, flow.arrays()[10]))
    assert np.max(np.abs(f - 1j * nu * root)) <= 1e-10 * np.max(np.abs(root))


@pytest.mark.parametrize(("wind", "coherent"), [(3.0, False), (5.0, True)])
def test_settled_damping_is_the_power_law_at_the_amplitude(drake, wind, coherent) -> None:
    # 3 m/s: neighbouring modes at their own frequencies, the ratio retuned as it settles;
    # 5 m/s: one frequency, by the secant on log ζ
    response, state = settled_response(drake, wind, 7, decays=60.0)
    assert state.steady and state.coherent == coherent
    target = equivalent_damping_ratio(drake, response.y_max_m, response.frequency_hz)
    assert response.model.damping_ratio == pytest.approx(target, rel=5e-3 if not coherent
                                                          else 1e-3)


def test_the_free_wake_sheds_at_the_strouhal_frequency(drake) -> None:
    # the ROM's exact Van der Pol wake, the cable held still (no lift): its limit cycle is
    # 1 − ε²/16 slower than its linear frequency, which the line model sets above St U/D
    model = line_model(drake, 7.0, 1)
    p = dataclasses.replace(model.params, lift=0.0 * model.params.lift)
    batch = MultiModeLawson(p.vector, 1, 0, 64)
    x = np.zeros(4)
    x[2] = 0.01
    x, _ = batch.advance(x[None], 64 * 400)
    _, records = batch.advance(x, 64 * 200, stride=1)
    q = records[0][:, 2]
    omega = _crossing_frequency(q, float(batch.h[0]))
    assert np.max(np.abs(records[0][:, 0])) == 0.0
    assert model.to_hz(omega) == pytest.approx(lock_in(drake, 7.0)["shedding_hz"], rel=1e-4)
    assert free_wake_frequency_ratio(0.3) == pytest.approx(1.0 - 0.09 / 16.0)


def _count_solves(monkeypatch) -> list[tuple[float, bool]]:
    """The ``(wind, follow)`` of each point a sweep solves, as the sweep runs."""
    import vivgym.lines.continuation as continuation

    calls: list[tuple[float, bool]] = []
    settled = continuation.settled_response

    def counted(line, wind, *args, **kwargs):
        calls.append((wind, kwargs.get("follow", False)))
        return settled(line, wind, *args, **kwargs)

    monkeypatch.setattr(continuation, "settled_response", counted)
    return calls


def test_a_coarse_sweep_computes_each_seeded_point_once(drake, monkeypatch) -> None:
    calls = _count_solves(monkeypatch)
    winds = [5.0, 5.5, 6.0]  # 0.5 m/s apart: the 3-mode bands share no mode
    seeded: dict = {}
    up = slowflow_sweep(drake, winds, 3, seeded=seeded)
    down = slowflow_sweep(drake, winds[::-1], 3, seeded=seeded)[::-1]
    assert calls == [(u, False) for u in winds]  # the falling sweep reused all three
    assert [r.y_max_m for r in up] == [r.y_max_m for r in down]


def test_a_sweep_follows_only_a_band_moved_by_one_mode(drake, monkeypatch) -> None:
    # one mode is 0.03 m/s here: 5.0 -> 5.03 moves the lock-in mode by one (162 -> 163),
    # 5.03 -> 5.09 by two, so the 3-mode bands share one mode and the point starts anew
    assert [lock_in(drake, u)["mode"] for u in (5.0, 5.03, 5.09)] == [162, 163, 165]
    calls = _count_solves(monkeypatch)
    out = slowflow_sweep(drake, [5.0, 5.03, 5.09], 3)
    assert calls == [(5.0, False), (5.03, True), (5.09, False)]
    assert all(abs(r.dominant_mode - lock_in(drake, r.model.wind_speed)["mode"]) <= 1
               and r.y_max_m > 0.03 * drake.diameter for r in out)


def test_a_damped_sweep_runs_on_the_band_line_simulate_takes(monkeypatch) -> None:
    # with dampers the model is the condensed sine band: the sweep's band is the sine modes
    # nearest the shedding frequency (lock-in mode 97 in the middle at 3 m/s), not the
    # coupled modes counted with the damper's, two more below 21 Hz
    from vivgym.lines.continuation import seeded_points
    from vivgym.lines.simulate import response_band

    line = load_line("drake_300m_damper")
    assert list(response_band(line, 3.0, 7)) == list(range(94, 101))
    assert list(band_modes(line, 3.0, 7)) == list(range(96, 103))
    calls = _count_solves(monkeypatch)
    point, _ = seeded_points(line, [3.0], 3)[3.0]
    alone, _ = settled_response(line, 3.0, 3)
    assert calls == [(3.0, False)]
    assert list(point.model.basis.modes) == list(alone.model.basis.modes) == [96, 97, 98]
    assert point.y_max_m == alone.y_max_m


def test_bands_follow_when_all_but_one_mode_is_shared() -> None:
    from vivgym.lines.continuation import _follows

    band = np.arange(118, 127)
    assert _follows(band, band) and _follows(band, band - 1) and _follows(band, band + 1)
    assert not _follows(band, band - 2)  # seven of nine shared
    assert not _follows(band, band - 8)  # one shared: carried over, the cable came to rest
    assert not _follows(band, None)
    assert _follows(np.array([5]), np.array([5])) and not _follows(np.array([5]), np.array([6]))


def test_steady_state_refuses_the_state_at_rest(drake) -> None:
    flow = line_slow_flow(line_model(drake, 5.0, 3))
    with pytest.raises(ValueError, match="z0"):
        steady_state(flow, np.zeros(6, dtype=complex))


def test_seeded_points_are_the_same_in_parallel(drake) -> None:
    from vivgym.lines.continuation import seeded_points

    # 5.5 and 5.51 share modes, but the rising wind jumps to 5.5 from 5.0 and the falling
    # wind to 5.51 from 6.0: every point starts from the seed in one direction or the other
    winds = [5.0, 5.5, 5.51, 6.0]
    one = seeded_points(drake, winds, 3, workers=1)
    two = seeded_points(drake, winds, 3, workers=2)
    assert sorted(one) == sorted(two) == [5.0, 5.5, 5.51, 6.0]
    assert all(one[u][0].y_max_m == two[u][0].y_max_m for u in one)
    assert sorted(seeded_points(drake, [5.0, 5.01, 5.02], 3)) == [5.0, 5.02]  # the ends


def test_carry_over_keeps_shared_modes() -> None:
    state = np.array([1, 2, 3, 4, 5, 6], dtype=complex)  # A on modes 10, 11, 12; then B
    out = carry_over(state, np.array([10, 11, 12]), np.array([11, 12, 13]))
    assert out.tolist() == [2, 3, 0, 5, 6, 0]


def _fixed(line, ratio: float):
    return dataclasses.replace(line, damping_ratio=ratio)


@pytest.mark.slow
def test_slow_flow_agrees_with_the_rom_on_both_sides_of_the_hysteresis(drake) -> None:
    # at 6.75 m/s the wind sheds at 47.97 Hz, between modes 218 (47.84 Hz) and 219 (48.07 Hz)
    line = _fixed(drake, 1.1e-3)
    f_s = lock_in(line, 6.75)["shedding_hz"]
    model = line_model(line, 6.75, 5)
    numbers = list(model.basis.modes)
    f = model.frequencies_hz
    assert f[numbers.index(218)] < f_s < f[numbers.index(219)]
    # a slowly rising wind keeps the mode below the shedding frequency, a falling one a mode
    # above it: two states at one wind
    rising = slowflow_sweep(line, np.linspace(6.71, 6.75, 5), 5)[-1]
    falling = slowflow_sweep(line, np.linspace(6.79, 6.75, 5), 5)[-1]
    assert rising.steady and falling.steady
    assert f[numbers.index(rising.dominant_mode)] < f_s < f[numbers.index(falling.dominant_mode)]
    # the stable single-frequency states at this wind, below and above f_s, each against a
    # long ROM run started on it
    states = single_mode_states(line_slow_flow(model))
    branches = [slowflow_response(model, root, follow=True)[0] for root, _ in states]
    sides = {bool(f[numbers.index(b.dominant_mode)] > f_s) for b in branches}
    assert sides == {False, True}
    for branch in branches:
        assert branch.steady and branch.coherent
        rom, _ = rom_response(branch.model, rom_state(branch))
        assert rom.steady
        assert rom.dominant_mode == branch.dominant_mode
        assert rom.y_max_m == pytest.approx(branch.y_max_m, rel=0.03)
        assert rom.frequency_hz == pytest.approx(branch.frequency_hz, rel=1e-4)


def test_slow_flow_agrees_with_the_rom_on_two_beating_modes(drake) -> None:
    # at 2 m/s the span settles from the seed on the lock-in mode and its upper neighbour,
    # each at its own frequency; a long ROM run started on that state keeps both, with the
    # same peak over the span (docs/lines.md section 10: within 3 % at 1-3.75 m/s)
    slow, _ = settled_response(drake, 2.0, 7)
    assert slow.steady and not slow.coherent
    rom, _ = rom_response(for_rom(slow).model, rom_state(for_rom(slow)))
    assert rom.steady and not rom.coherent
    pair = [int(j) for j in np.argsort(np.abs(slow.y))[::-1][:2]]
    assert [int(j) for j in np.argsort(np.abs(rom.y))[::-1][:2]] == pair
    assert np.abs(slow.y[pair[1]]) > 0.3 * np.abs(slow.y[pair[0]])  # two modes, not one
    assert slow.dominant_mode == lock_in(drake, 2.0)["mode"]
    assert rom.y_max_m == pytest.approx(slow.y_max_m, rel=0.03)


def test_both_models_hold_both_states_where_the_seed_reaches_different_ones(drake) -> None:
    # at 4 m/s mode 130 alone and modes 130 + 131 beating are both stable: from the seed
    # the slow flow locks in mode 130, the ROM ends beating; each model, started on the
    # other's state, stays on it with the same peak (docs/lines.md section 8)
    locked, _ = settled_response(drake, 4.0, 7)
    assert locked.steady and locked.coherent
    model = for_rom(locked).model
    beating, x = rom_response(model)
    assert beating.steady and not beating.coherent
    assert beating.y_max_m > 1.3 * locked.y_max_m
    # the ROM on the slow flow's lock-in
    held, _ = rom_response(model, rom_state(for_rom(locked)))
    assert held.coherent and held.dominant_mode == locked.dominant_mode
    assert held.y_max_m == pytest.approx(locked.y_max_m, rel=0.01)
    # the slow flow on the ROM's beating: complex amplitudes at the phase origin
    K = model.params.modes
    omega = 2.0 * np.pi * model.time_unit * beating.frequency_hz
    amplitudes = (x[0:4 * K:2] - 1j * x[1:4 * K:2] / omega) / 2.0
    slow, _ = slowflow_response(locked.model, amplitudes)
    assert slow.steady and not slow.coherent
    assert slow.y_max_m == pytest.approx(beating.y_max_m, rel=0.01)


@pytest.mark.slow
@pytest.mark.parametrize("wind", [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0])
def test_simulate_locks_in_the_lockin_mode_from_rest(drake, wind: float) -> None:
    out = simulate_line(drake, wind, 7)
    assert abs(out["dominant_mode"] - lock_in(drake, wind)["mode"]) <= 1
    assert 0.03 <= out["y_max_over_d"] <= 1.0


def test_a_catalog_damper_lowers_the_amplitude(drake) -> None:
    damped = load_line("drake_300m_damper")
    bare = simulate_line(drake, 5.0, 3)
    with_damper = simulate_line(damped, 5.0, 3)
    assert with_damper["y_max_m"] < 0.9 * bare["y_max_m"]


def test_cli_sweep_json_has_every_method(capsys: pytest.CaptureFixture[str]) -> None:
    main(["line", "sweep", "drake_300m", "--wind-min", "5", "--wind-max", "5.5", "--points",
          "2", "--modes", "3", "--rom", "--json"])
    out = json.loads(capsys.readouterr().out)
    for key in ("energy_balance", "slowflow_rising", "slowflow_falling", "rom"):
        assert len(out[key]["y_max_over_d"]) == 2, key
    # the three dynamic answers agree where the response is steady and single-frequency
    assert out["rom"]["y_max_over_d"][0] == pytest.approx(
        out["slowflow_rising"]["y_max_over_d"][0], rel=0.03)
    assert out["slowflow_rising"]["y_max_over_d"][0] == pytest.approx(
        out["energy_balance"]["y_max_over_d"][0], rel=0.25)


@pytest.mark.parametrize("frequency", [5.0, 9.0, 21.3, 28.0, 40.0])
def test_model_absorbers_have_the_dampers_dynamic_stiffness(frequency: float) -> None:
    """The model's branches and clamp, back in SI, give the damper's dynamic stiffness of
    :mod:`vivgym.lines.dampers` (two implementations: model units and SI)."""
    from vivgym.lines.dampers import dynamic_stiffness
    from vivgym.lines.modes import time_scale
    from vivgym.physics.multimode.slowflow import absorber_dynamic_stiffness

    line = load_line("drake_300m_damper")
    model = line_model(line, 3.0, 3)
    p = model.params
    omega = 2 * np.pi * frequency * model.time_unit  # in the model's time unit
    unit = line.ei / line.span**3 * (time_scale(line) / model.time_unit) ** 2
    clamp = -line.dampers[0].clamp_mass * (2 * np.pi * frequency) ** 2
    total = np.sum(absorber_dynamic_stiffness(p, omega)) * unit + clamp
    assert total == pytest.approx(dynamic_stiffness(line.dampers[0], frequency), rel=1e-10)


def test_a_resonating_damper_pins_the_conductor() -> None:
    """At 4 m/s the damper's 28 Hz branch resonates with the shedding: its dynamic stiffness
    exceeds the conductor's wave impedance ω sqrt(Hm), and on the undamped coupled modes (the
    ROM's basis; 3 modes, far narrower than the branch's half-power width) the clamp moves
    far less than the undisturbed standing wave y |sin k x_d| the energy balance assumes
    (docs/lines.md §10)."""
    from vivgym.lines.dampers import dynamic_stiffness
    from vivgym.lines.simulate import slowflow_response

    line = load_line("drake_300m_damper")
    response, _ = slowflow_response(line_model(line, 4.0, 3, damping_ratio=3e-4))
    damper = line.dampers[0]
    f = response.frequency_hz
    omega = 2 * np.pi * f
    assert abs(dynamic_stiffness(damper, f)) > 2 * omega * np.sqrt(line.tension * line.mass)
    xi = np.array([damper.position / line.span])
    clamp = 2 * abs(sum(shape(xi)[0] * a for shape, a in
                        zip(response.model.basis.shapes, response.y, strict=True))) * line.diameter
    k = omega * np.sqrt(line.mass / line.tension)
    wave = response.y_max_m * abs(np.sin(k * damper.position))
    assert clamp < 0.2 * wave


def test_with_damping_ratio_is_the_model_built_with_it(drake) -> None:
    built = line_model(drake, 3.0, 3, damping_ratio=4e-4)
    changed = line_model(drake, 3.0, 3, damping_ratio=1e-3).with_damping_ratio(4e-4)
    # equal to round-off (the off-diagonal overlaps are 1e-35 either way)
    assert np.allclose(changed.params.vector, built.params.vector, rtol=1e-12, atol=1e-20)
    assert changed.damping_ratio == 4e-4


@pytest.mark.slow
def test_a_band_over_the_branch_width_moves_the_clamp_as_the_reflected_wave() -> None:
    """At 1.25 m/s the 9 Hz branch resonates (half-power width ±0.9 Hz, ±4 modes). On 7
    undamped coupled modes (the ROM's basis) the slow flow's clamp barely moves (their
    near-node); on 11, which span the width, it moves as the wave the damped damper
    reflects (energy balance's ``wave_impedance`` clamp), and the amplitude falls by two
    orders. (The condensed band needs no such width: ``tests/test_condensation.py``.)"""
    from vivgym.lines.energy_balance import clamp_motion
    from vivgym.lines.simulate import slowflow_response

    line = load_line("drake_300m_damper")
    damper = line.dampers[0]
    xi = np.array([damper.position / line.span])
    out = {}
    for K in (7, 11):
        response, state = slowflow_response(line_model(line, 1.25, K, damping_ratio=1e-4))
        assert state.steady and state.coherent
        clamp = 2 * abs(sum(shape(xi)[0] * a for shape, a in
                            zip(response.model.basis.shapes, response.y, strict=True)))
        out[K] = (response.y_max_m, clamp * line.diameter / response.y_max_m,
                  response.frequency_hz)
    reflected = clamp_motion(line, damper, 1.0, out[11][2], "wave_impedance")
    assert out[7][1] < 0.2 * reflected
    assert out[11][1] == pytest.approx(reflected, rel=0.2)
    assert out[11][0] < 0.02 * out[7][0]


def test_a_state_at_the_band_edge_is_flagged(tmp_path, monkeypatch: pytest.MonkeyPatch,
                                             capsys: pytest.CaptureFixture[str]) -> None:
    # Hawk at 400 m and 25 % RTS, 4 m/s (lock-in mode 197). From the seed every band locks
    # in mode 197 near the energy balance. Seeded with every mode alike, the 7-mode band
    # 194-200 ends with its two edge modes moving and the five inside it at rest, a tenth
    # of the energy balance, and says so; 11 modes lock in mode 197 from that seed too
    from vivgym.lines import simulate

    path = tmp_path / "hawk.yaml"
    path.write_text("conductor: {catalog: hawk}\nspan: 400.0\ntension: {fraction_rts: 0.25}\n"
                    "wind: {speed: 4.0}\n")
    main(["line", "ebm", str(path), "--json"])
    ebm = json.loads(capsys.readouterr().out)
    main(["line", "simulate", str(path), "--json"])
    captured = capsys.readouterr()
    seeded = json.loads(captured.out)
    assert not seeded["band_edge"] and seeded["dominant_mode"] == 197 and not captured.err
    assert seeded["y_max_m"] == pytest.approx(ebm["y_max_m"], rel=0.2)
    monkeypatch.setattr(simulate, "SEED_OTHERS", 1.0)
    main(["line", "simulate", str(path), "--json"])
    captured = capsys.readouterr()
    narrow = json.loads(captured.out)
    assert narrow["band_edge"] and narrow["dominant_mode"] in (194, 200)
    assert "at 4 m/s the largest mode is at an edge of the 7-mode band" in captured.err
    main(["line", "simulate", str(path), "--modes", "11", "--json"])
    captured = capsys.readouterr()
    wide = json.loads(captured.out)
    assert not wide["band_edge"] and wide["dominant_mode"] == 197 and not captured.err
    assert narrow["y_max_m"] < 0.2 * ebm["y_max_m"]
    assert wide["y_max_m"] == pytest.approx(ebm["y_max_m"], rel=0.1)
