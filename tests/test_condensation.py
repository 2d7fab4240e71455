"""The dampers as condensed point impedances on a sine band
(:mod:`vivgym.physics.multimode.condensation`): the closed-form Green's function against the
mode sum, the condensed band against a direct solve on thousands of modes, and what it
changes on a resonating damper."""

from __future__ import annotations

import numpy as np
import pytest

from vivgym.lines.config import load_line
from vivgym.lines.model import line_model
from vivgym.lines.modes import tension_parameter
from vivgym.lines.simulate import line_slow_flow
from vivgym.physics.multimode.condensation import (
    attachment_motion,
    condensed_impedance,
    green_function,
    out_of_band_receptance,
    point_impedances,
)

MODES = np.arange(1, 400_001, dtype=float)


def _mode_sum(s, omega_sq, xi, eta, skip=()):
    n = MODES[~np.isin(MODES, skip)]
    w2 = (n * np.pi) ** 2 * ((n * np.pi) ** 2 + 2 * s * s)
    return np.sum(2 * np.sin(n * np.pi * xi) * np.sin(n * np.pi * eta) / (w2 - omega_sq))


@pytest.mark.parametrize(("s", "mode", "detune", "damping"),
                         [(900.0, 100, 1.003, 1e-3), (2e4, 300, 0.999, 0.0),
                          (5.0, 3, 1.2, 0.05)])
@pytest.mark.parametrize(("xi", "eta"), [(0.004, 0.004), (0.004, 0.3), (0.71, 0.5)])
def test_green_function_is_the_mode_sum(s, mode, detune, damping, xi, eta) -> None:
    w = mode * np.pi * np.sqrt((mode * np.pi) ** 2 + 2 * s * s) * detune
    omega_sq = w * w - 1j * w * damping * w
    exact = green_function(s, omega_sq, xi, eta)
    assert exact == pytest.approx(_mode_sum(s, omega_sq, xi, eta), rel=1e-8)


def test_receptance_is_the_sum_outside_the_band() -> None:
    s, band = 900.0, np.arange(97, 104)
    w = 100 * np.pi * np.sqrt((100 * np.pi) ** 2 + 2 * s * s) * 1.002
    omega_sq = w * w - 1j * w * 2e-4 * w
    points = [0.004, 0.0045, 0.6]
    r = out_of_band_receptance(s, omega_sq, points, band)
    direct = np.array([[_mode_sum(s, omega_sq, p, q, skip=band) for q in points]
                       for p in points])
    assert np.allclose(r, direct, rtol=1e-8, atol=0)
    # the band's own terms are most of G near a resonance: leaving them in fails
    full = green_function(s, omega_sq, 0.6, 0.6)
    assert abs(full - direct[2, 2]) > 0.5 * abs(direct[2, 2])


def _drake_at_4():
    line = load_line("drake_300m_damper")
    model = line_model(line, 4.0, 7, damping_ratio=3e-4, condensed=True)
    flow = line_slow_flow(model)
    ref, s = model.unit, tension_parameter(line)
    big, d = flow.expansion * ref, model.params.damping[0, 0] * ref  # in T₀ units
    ab = model.absorbers
    S = point_impedances(big, [a.alpha1 for a in ab], [a.alpha2 for a in ab],
                         [a.k for a in ab], [a.c for a in ab])
    xi = np.array([a.xi for a in ab])
    band = model.basis.modes
    z_band = (band * np.pi) ** 2 * ((band * np.pi) ** 2 + 2 * s * s) - big * big + 1j * big * d
    # the flow's Z = 2iΩΛ, back in T₀ units
    z_model = 1j * 2 * flow.expansion * flow.linear * ref**2
    return s, big, d, xi, S, band, z_band, z_model


def test_condensed_band_is_the_damped_cables_receptance() -> None:
    """On the 7-mode sine band of Drake with its damper at 4 m/s (28 Hz branch resonating),
    the inverse of the slow flow's ``Z = 2iΩΛ`` is the band's block of the damped cable's
    receptance, by Woodbury's identity on the whole cable with the closed-form ``G`` at the
    attachment points (not the band's Schur complement of the module): every factor of the
    model's time unit is checked."""
    s, big, d, xi, S, band, z_band, z_model = _drake_at_4()
    g = green_function(s, big * big - 1j * big * d, xi[:, None], xi[None, :])
    y = np.sqrt(2) * np.sin(np.pi * np.outer(xi, band))
    inv = np.diag(1 / z_band)
    woodbury = inv - inv @ y.T @ np.diag(S) @ np.linalg.solve(np.eye(len(S)) + g @ np.diag(S),
                                                               y) @ inv
    received = np.linalg.inv(z_model)
    assert np.max(np.abs(received - woodbury)) < 1e-10 * np.max(np.abs(woodbury))
    # the dampers change it by far more than the tolerance
    assert np.max(np.abs(received - inv)) > 1e-3 * np.max(np.abs(inv))
    # and the modes outside the band matter: without R the dampers' term is off by 5 %
    term = z_model - np.diag(z_band)
    plain = condensed_impedance(y, S, np.zeros((len(S), len(S))))
    assert np.max(np.abs(plain - term)) > 0.05 * np.max(np.abs(term))


def test_direct_solves_on_more_modes_converge_to_the_condensed_band() -> None:
    """The band's Schur complement of the bare cable's first N sine modes with the damper's
    point impedances tends to the condensed band as N grows (truncation error ~N^-2.5;
    0.09 at 1000 modes, 0.023 at 2000, 0.004 at 4000, 6e-4 at 8000)."""
    s, big, d, xi, S, band, z_band, z_model = _drake_at_4()
    term = z_model - np.diag(z_band)
    errors = []
    for count in (1000, 2000):
        n = np.arange(1, count + 1)
        z = (n * np.pi) ** 2 * ((n * np.pi) ** 2 + 2 * s * s) - big * big + 1j * big * d
        y = np.sqrt(2) * np.sin(np.pi * np.outer(xi, n))
        full = np.diag(z) + y.T @ np.diag(S) @ y
        b = np.isin(n, band)
        schur = full[np.ix_(b, b)] - full[np.ix_(b, ~b)] @ np.linalg.solve(
            full[np.ix_(~b, ~b)], full[np.ix_(~b, b)])
        errors.append(np.max(np.abs(schur - np.diag(z_band) - term)) / np.max(np.abs(term)))
    assert errors[1] < 0.03
    assert errors[1] < errors[0] / 3


def test_a_resonating_damper_moves_its_clamp_as_the_reflected_wave() -> None:
    """At 4 m/s the damper's 28 Hz branch resonates; its half-power width spans 26 modes.
    On the sine band with the damper condensed, the slow flow's clamp moves as the wave the
    damped damper reflects (the energy balance's ``wave_impedance`` clamp of a taut string,
    a second method: 7 % below it on 7 modes, 10 % on 11), and the amplitude changes by
    less than 10 % between them. On the undamped coupled modes (the ROM's basis) the
    clamp moves less than half as much."""
    from vivgym.lines.energy_balance import clamp_motion
    from vivgym.lines.simulate import slowflow_response

    line = load_line("drake_300m_damper")
    damper = line.dampers[0]
    out = {}
    for K in (7, 11):
        model = line_model(line, 4.0, K, damping_ratio=4e-4, condensed=True)
        response, state = slowflow_response(model)
        assert state.steady and state.coherent
        there = response.model  # the dampers at the response frequency
        x = attachment_motion(there.params, there.basis.modes, state.a,
                              s=tension_parameter(line), unit=there.unit,
                              absorbers=there.absorbers, frequency=there.damper_omega)
        out[K] = (response.y_max_m, 2 * abs(x[0]) * line.diameter / response.y_max_m,
                  response.frequency_hz)
    reflected = clamp_motion(line, damper, 1.0, out[7][2], "wave_impedance")
    for K in (7, 11):
        assert out[K][1] == pytest.approx(reflected, rel=0.15), K
    assert out[11][0] == pytest.approx(out[7][0], rel=0.1)
    coupled = line_model(line, 4.0, 7, damping_ratio=4e-4)
    response, state = slowflow_response(coupled)
    xi = np.array([damper.position / line.span])
    clamp = 2 * abs(sum(shape(xi)[0] * a for shape, a in
                        zip(coupled.basis.shapes, response.y, strict=True)))
    assert clamp * line.diameter / response.y_max_m < 0.5 * reflected


def test_matched_elements_are_passive_and_exact_at_their_frequency() -> None:
    """The ROM's mass, spring and dashpot matrices of the damper at 4 m/s: their impedance
    at ``Ω`` is the condensed term to 1e-12, ``M`` and ``K`` are positive semi-definite, and
    the ROM's receptance at ``Ω`` is the band's block of the damped cable's, by Woodbury's
    identity on the whole cable (as the slow flow's). The damper's one attachment point
    makes ``Re T`` of rank one: mass-like at 4 m/s, stiff at 1.25 m/s."""
    from vivgym.physics.multimode.condensation import matched_elements, matched_rom_parameters

    s, big, d, xi, S, band, z_band, z_model = _drake_at_4()
    term = z_model - np.diag(z_band)
    mass, stiffness, damping = matched_elements(term, big)
    assert np.max(np.abs(stiffness - big**2 * mass + 1j * big * damping - term)) < (
        1e-12 * np.max(np.abs(term)))
    for matrix in (mass, stiffness, damping):
        assert np.allclose(matrix, matrix.T, rtol=0, atol=1e-14 * np.max(np.abs(term)))
        assert np.linalg.eigvalsh(matrix).min() >= -1e-12 * np.max(np.abs(matrix))
    assert np.max(np.abs(stiffness)) < 1e-12 * np.max(np.abs(mass)) * big**2  # a mass
    with pytest.raises(ValueError, match="term"):
        matched_elements(np.conj(term), big)  # an active "damper"
    # the ROM's parameters, in the model's time unit, against Woodbury
    line = load_line("drake_300m_damper")
    model = line_model(line, 4.0, 7, damping_ratio=3e-4, condensed=True)
    ref = model.unit
    rom = matched_rom_parameters(model.params, band, s=s, unit=ref,
                                 absorbers=model.absorbers, frequency=big / ref)
    w = big / ref
    received = np.linalg.inv(rom.stiffness - w * w * rom.mass + 1j * w * rom.damping) / ref**2
    g = green_function(s, big * big - 1j * big * d, xi[:, None], xi[None, :])
    y = np.sqrt(2) * np.sin(np.pi * np.outer(xi, band))
    inv = np.diag(1 / z_band)
    woodbury = inv - inv @ y.T @ np.diag(S) @ np.linalg.solve(np.eye(len(S)) + g @ np.diag(S),
                                                               y) @ inv
    assert np.max(np.abs(received - woodbury)) < 1e-10 * np.max(np.abs(woodbury))
    # at 1.25 m/s (the 9 Hz branch) the term is stiff: a spring, no mass
    slow = line_model(line, 1.25, 7, damping_ratio=3e-4, condensed=True)
    bare = slow.params
    stiff = matched_rom_parameters(bare, slow.basis.modes, s=s, unit=slow.unit,
                                   absorbers=slow.absorbers, frequency=bare.omega_s)
    added = stiff.stiffness - bare.stiffness
    assert np.trace(added) > 1e-3 * np.trace(bare.stiffness) / 7
    assert np.max(np.abs(stiff.mass - bare.mass)) < 1e-12 * np.max(np.abs(added))


def test_the_rom_of_a_condensed_state_runs_on_the_same_band() -> None:
    """``for_rom``: the condensed slow flow's state at 5 m/s keeps its band, amplitudes and
    frequency; the ROM's model is the matched one (no suspended masses to integrate), and
    the ROM's damping exceeds the bare band's by the dashpot."""
    from vivgym.lines.simulate import for_rom, rom_model, rom_state, slowflow_response

    line = load_line("drake_300m_damper")
    model = line_model(line, 5.0, 3, damping_ratio=4e-4, condensed=True)
    response, _ = slowflow_response(model)
    moved = for_rom(response)
    assert moved.model.matched and moved.model.params.n_absorbers == 0
    assert np.array_equal(moved.model.basis.modes, response.model.basis.modes)
    assert np.array_equal(moved.y, response.y) and moved.frequency_hz == response.frequency_hz
    assert np.trace(moved.model.params.damping) > np.trace(response.model.params.damping)
    assert len(rom_state(moved)) == 4 * 3
    assert for_rom(moved) is moved and rom_model(moved.model) is moved.model
    with pytest.raises(ValueError, match="matched"):
        moved.model.with_damper_frequency(1.0)


@pytest.mark.slow
def test_the_rom_follows_the_slow_flow_where_a_branch_resonates() -> None:
    """At 4 m/s the damper's 28 Hz branch resonates. A long run of the matched ROM started
    on the slow flow's relative equilibrium stays on it: amplitude within 3 %, frequency to
    1e-4, the same mode (the ROM on undamped coupled modes gave 2–5 times the amplitude)."""
    from vivgym.lines.simulate import for_rom, rom_response, rom_state, slowflow_response

    line = load_line("drake_300m_damper")
    model = line_model(line, 4.0, 7, damping_ratio=4e-4, condensed=True)
    response, state = slowflow_response(model)
    assert state.steady and state.coherent
    start = for_rom(response)
    rom, _ = rom_response(start.model, rom_state(start))
    assert rom.steady and rom.coherent
    assert rom.dominant_mode == response.dominant_mode
    assert rom.y_max_m == pytest.approx(response.y_max_m, rel=0.03)
    assert rom.frequency_hz == pytest.approx(response.frequency_hz, rel=1e-4)


def test_a_relative_equilibrium_sees_its_dampers_at_its_own_frequency() -> None:
    """At 4 m/s the response lies about one mode spacing below the wake's ω̄_s, where the
    modes just outside the band make the dampers' term differ by tens of per cent:
    ``slowflow_response`` re-evaluates it at the relative equilibrium's frequency until the
    two agree, and the flow built there has that state as a stable root."""
    from vivgym.lines.simulate import _model_omegas, slowflow_response
    from vivgym.physics.multimode.slowflow import slow_flow_model
    from vivgym.physics.multimode.steady import relative_equilibrium

    line = load_line("drake_300m_damper")
    model = line_model(line, 4.0, 7, damping_ratio=4e-4, condensed=True)
    response, state = slowflow_response(model)
    assert state.steady and state.coherent
    there = response.model
    omega = there.params.omega_s + state.nu
    assert there.damper_frequency == pytest.approx(omega, rel=1e-5)
    assert abs(omega / there.params.omega_s - 1) > 5e-3  # far from where it started
    flow = line_slow_flow(there)
    _, nu, ok, stable = relative_equilibrium(flow, np.concatenate([state.a, state.b]))
    assert ok and stable and nu == pytest.approx(state.nu, abs=1e-8)
    # the dampers' term at ω̄_s is off by more than 10 % of the term at the response
    bare = slow_flow_model(model.params, _model_omegas(model), form="impedance").linear
    at_response, at_wake = flow.linear - bare, line_slow_flow(model).linear - bare
    assert np.max(np.abs(at_wake - at_response)) > 0.1 * np.max(np.abs(at_response))


def test_an_unconverged_damper_frequency_is_reported(monkeypatch: pytest.MonkeyPatch
                                                      ) -> None:
    """At 4 m/s the response moves about a mode spacing from where the dampers start: one
    pass does not bring them to its frequency, and ``slowflow_response`` says so rather
    than returning the state as if it had. (Seeded with every mode alike, the first
    settling ends on the relative equilibrium; from the default seed it ends on several
    frequencies first.)"""
    from vivgym.lines import simulate

    model = line_model(load_line("drake_300m_damper"), 4.0, 7, damping_ratio=4e-4,
                       condensed=True)
    monkeypatch.setattr(simulate, "_FREQUENCY_ITERATIONS", 1)
    start = np.concatenate(simulate._seed(model, others=1.0))
    with pytest.warns(RuntimeWarning, match="did not converge in 1 pass at 4.0 m/s"):
        response, state = simulate.slowflow_response(model, start)
    assert state.steady
    omega = response.model.params.omega_s + state.nu
    assert abs(response.model.damper_frequency / omega - 1) > simulate._FREQUENCY_TOL


def test_each_mode_can_see_the_dampers_at_its_own_frequency() -> None:
    """``condensed_slow_flow`` with one frequency per mode: equal ones give the one-frequency
    flow exactly, and column ``j`` of the dampers' term is the one-frequency term's column
    ``j`` at ``ω_j``."""
    from vivgym.lines.simulate import _model_omegas
    from vivgym.physics.multimode.condensation import condensed_slow_flow

    line = load_line("drake_300m_damper")
    model = line_model(line, 4.0, 5, damping_ratio=4e-4, condensed=True)
    args = (model.params, _model_omegas(model), model.basis.modes)
    kw = dict(s=tension_parameter(line), unit=model.unit, absorbers=model.absorbers)
    w = model.params.omega_s
    one = condensed_slow_flow(*args, **kw, frequency=w).linear
    assert np.array_equal(condensed_slow_flow(*args, **kw, frequency=np.full(5, w)).linear, one)
    omegas = w * (1 + np.array([-8e-3, -4e-3, 0.0, 4e-3, 8e-3]))
    mixed = condensed_slow_flow(*args, **kw, frequency=omegas).linear
    for j, omega in enumerate(omegas):
        column = condensed_slow_flow(*args, **kw, frequency=omega).linear[:, j]
        assert np.allclose(mixed[:, j], column, rtol=0, atol=1e-14 * np.max(np.abs(one)))
    assert np.max(np.abs(mixed - one)) > 1e-3 * np.max(np.abs(one))
    with pytest.raises(ValueError, match="one frequency per band mode"):
        model.with_damper_frequency(np.ones(4))
    with pytest.raises(ValueError, match="frequency: must be finite"):
        condensed_slow_flow(*args, **kw, frequency=np.r_[omegas[:4], np.nan])


def test_a_multi_frequency_state_sees_the_dampers_at_its_modes_frequencies() -> None:
    """At 5 m/s the damped span settles from rest on a state whose modes turn at their own
    rates, about one mode spacing below ``ω̄_s``. ``slowflow_response`` re-evaluates each
    mode's column of the dampers' term at its mode's measured frequency until they agree
    to 1e-4 of ``ω̄_s``: the strong modes of the final state turn where their columns are."""
    from vivgym.lines.simulate import _RATE_TOL, settled_response
    from vivgym.physics.multimode.steady import phase_rates

    line = load_line("drake_300m_damper")
    response, state = settled_response(line, 5.0, 7)
    assert state.steady and not state.coherent
    model = response.model
    at = np.asarray(model.damper_frequency) - model.params.omega_s
    assert at.shape == (7,) and np.all(at < -0.5 * np.ptp(np.diag(line_slow_flow(model)
                                                                   .linear).imag) / 6)
    flow = line_slow_flow(model)
    rates, _ = phase_rates(flow, np.concatenate([state.a, state.b]),
                           2.0 / flow.slowest_decay_rate)
    strong = np.abs(state.a) >= 0.1 * np.max(np.abs(state.a))
    assert np.max(np.abs(rates[:7] - at)[strong]) <= 2 * _RATE_TOL * model.params.omega_s


def test_mode_frequencies_that_would_make_the_cable_grow_fall_back_to_one() -> None:
    """Columns of the dampers' term at different frequencies need not be passive: with each
    mode's column at its own natural frequency the cable's linear flow of the 7-mode band at
    4 m/s grows with no wind (slowest rate below zero). ``_at_mode_frequencies`` then takes
    every column at the largest mode's frequency, and the flow decays; rates a quarter as
    far apart keep a column per mode. ``steady_state`` refuses a flow that does not decay."""
    from vivgym.lines.simulate import _at_mode_frequencies
    from vivgym.physics.multimode.steady import steady_state

    model = line_model(load_line("drake_300m_damper"), 4.0, 7, damping_ratio=4e-4,
                       condensed=True)
    omega_s = model.params.omega_s
    natural = np.diag(line_slow_flow(model).linear).imag
    amplitudes = np.array([0.1, 0.2, 0.5, 1.0, 0.4, 0.2, 0.1])
    growing = line_slow_flow(model.with_damper_frequency(omega_s + natural))
    assert growing.slowest_decay_rate < 0.0
    with pytest.raises(ValueError, match="model: the cable's linear flow must decay"):
        steady_state(growing, np.full(14, 1e-3 + 0j))
    one, flow = _at_mode_frequencies(model, natural, amplitudes)
    assert one.damper_frequency == pytest.approx(omega_s + natural[3], rel=1e-15)
    assert line_slow_flow(one).slowest_decay_rate > 0.0
    assert np.array_equal(flow.linear, line_slow_flow(one).linear)  # built once, returned
    mild, _ = _at_mode_frequencies(model, 0.25 * natural, amplitudes)
    assert np.allclose(mild.damper_frequency, omega_s + 0.25 * natural, rtol=1e-15)
    same, none = _at_mode_frequencies(mild, 0.25 * natural, amplitudes)
    assert same is mild and none is None
