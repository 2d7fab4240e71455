"""Steady aeolian vibration of a real line by the multi-mode slow flow or the ROM.

Both start from the same seed: the cable at rest and a small wake with a common phase,
``1 %`` of the free Van der Pol amplitude in the band's mode nearest the shedding frequency
(the mode ``vivgym line lockin`` names on a bare span) and half that in each other mode. The
seed leans towards the mode the energy balance assumes, and the flow says whether its lock-in
holds or which mode takes over. Seeded alike, the modes race (their linear growth rates are
the wake's own and differ by less than 1e-4) and the winner can change with the band's
width (``docs/lines.md`` §10). A sweep passes each steady state on to the
next wind speed (the hysteresis of a slowly changing wind).

Physical outputs (SI): the antinode amplitude ``y_max`` (zero to peak, the largest ``|W(x)|``
of the steady vibration over the span), the response frequency, the dominant mode (largest
modal amplitude), and the bending amplitude and stress at the clamp of
:mod:`vivgym.lines.stress` at that amplitude and frequency.
"""

from __future__ import annotations

import dataclasses
import math
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from vivgym.lines.config import Line
from vivgym.lines.model import LineModel, band_modes, equivalent_damping_ratio, line_model
from vivgym.lines.modes import shedding_frequency, tension_parameter
from vivgym.lines.stress import bending_amplitude, poffenberger_swart
from vivgym.physics.multimode.condensation import condensed_slow_flow, matched_rom_parameters
from vivgym.physics.multimode.equations import MultiModeParameters
from vivgym.physics.multimode.lawson import MultiModeLawson
from vivgym.physics.multimode.slowflow import SlowFlowModel, slow_flow_model
from vivgym.physics.multimode.steady import SteadyState, envelope, phase_rates, steady_state

__all__ = ["BACKENDS", "LineResponse", "first_damping_ratio", "for_rom", "response_band",
           "rom_model", "rom_response", "rom_state",
           "settled_response", "simulate_line", "slowflow_response"]

BACKENDS = ("slowflow", "rom")
SEED = 0.01
"""Initial wake amplitude in the band's mode nearest the shedding frequency, as a fraction of
the free Van der Pol amplitude."""
SEED_OTHERS = 0.5
"""Initial wake amplitude in the band's other modes, as a fraction of that mode's."""


@dataclass(frozen=True)
class LineResponse:
    """A steady response in model units and SI.

    Attributes
    ----------
    model : LineModel
        The model it belongs to.
    y : ndarray, shape (K,), complex
        Modal cable amplitudes ``A_j`` (``y_j = A_j e^{iωt} + c.c.``; for the ROM, the
        complex amplitudes fitted over the last window).
    b : ndarray, shape (K,), complex
        Wake amplitudes ``B_j`` (same convention).
    frequency_hz : float
        Response frequency (of the largest mode).
    steady : bool
        Whether the amplitudes stopped changing.
    coherent : bool
        Every mode at one frequency (a relative equilibrium of the slow flow); else the
        modes vibrate at their own frequencies.
    y_max_m : float
        Antinode amplitude [m, zero to peak]: ``max_x |W|``, for a multi-frequency state
        ``max_x Σ_j |Y_j(x)| 2|A_j| D``, which the phases reach in time.
    """

    model: LineModel
    y: NDArray[np.complex128]
    b: NDArray[np.complex128]
    frequency_hz: float
    steady: bool
    coherent: bool
    y_max_m: float

    @property
    def dominant_mode(self) -> int:
        """The mode number with the largest modal amplitude."""
        return int(self.model.line_modes[int(np.argmax(np.abs(self.y)))])

    @property
    def band_edge(self) -> bool:
        """The largest mode is the band's first or last (of three or more): the state leans
        on modes the band leaves out, and a wider band (``--modes``) may settle elsewhere."""
        modes = self.model.line_modes
        return len(modes) >= 3 and self.dominant_mode in (int(modes[0]), int(modes[-1]))

    def summary(self) -> dict[str, Any]:
        """The JSON of ``vivgym line simulate`` (SI units)."""
        line = self.model.line
        yb = bending_amplitude(self.y_max_m, self.frequency_hz, line.tension, line.mass,
                               line.ei)
        stress = (None if line.wire_diameter is None else
                  poffenberger_swart(yb, line.tension, line.ei, line.wire_diameter,
                                     line.wire_modulus))
        return {"y_max_m": self.y_max_m, "y_max_over_d": self.y_max_m / line.diameter,
                "frequency_hz": self.frequency_hz, "dominant_mode": self.dominant_mode,
                "yb_m": yb, "stress_pa": stress, "steady": bool(self.steady),
                "single_frequency": bool(self.coherent), "band_edge": self.band_edge,
                "wind_speed_m_s": self.model.wind_speed,
                "modes": self.model.line_modes.tolist(),
                "modal_antinode_m": (2.0 * math.sqrt(2.0) * np.abs(self.y)
                                     * line.diameter).tolist(),
                "damping_ratio": self.model.damping_ratio}


def _grid(model: LineModel) -> NDArray[np.float64]:
    """The basis shapes on a grid of the span (:attr:`MultiModeBasis.sampled`)."""
    return model.basis.sampled


def _seed(model: LineModel, others: float | None = None) -> tuple[NDArray, NDArray]:
    """The seed ``(A, B)`` of the module docstring: the cable at rest, the wake led by the
    band's mode nearest the shedding frequency, the other modes at ``others`` of it
    (default :data:`SEED_OTHERS`; ``1``: every mode alike)."""
    others = SEED_OTHERS if others is None else others
    p = model.params
    K = p.modes
    free = p.C_L0 * math.sqrt(1.0 / np.max(np.einsum("iiii->i", p.quartic)))
    wake = np.full(K, 0.5 * SEED * others * free, dtype=complex)
    f_s = shedding_frequency(model.line, model.wind_speed)
    wake[np.argmin(np.abs(model.frequencies_hz - f_s))] = 0.5 * SEED * free
    return np.zeros(K, dtype=complex), wake


Retune = Callable[[LineModel, SlowFlowModel, SteadyState], LineModel]
"""``retune(model, flow, state)``: the model to go on with after a window of integration
(``state``: the window's peak amplitudes); ``model`` itself when it stands."""


def slowflow_response(model: LineModel, start: NDArray | None = None, *, follow: bool = False,
                      decays: float = 200.0, retune: Retune | None = None
                      ) -> tuple[LineResponse, SteadyState]:
    """The state the slow flow settles on from ``start`` (``(A, B)`` in its modal
    coordinates, complex ``2K``; default :data:`SEED`), or (``follow``) the relative
    equilibrium Newton reaches from ``start`` if it is stable; at most ``decays`` decay
    times of the band are integrated, with the model changed by ``retune`` on the way
    (:func:`~vivgym.physics.multimode.steady.steady_state`). A condensed model's dampers are
    then re-evaluated at the steady state's frequency, or at each mode's for a
    multi-frequency state (all at the largest mode's where the modes' own frequencies would
    make the cable's linear flow grow), and it settles again until they agree (at most
    :data:`_FREQUENCY_ITERATIONS` passes; a ``RuntimeWarning`` says when they run out). The
    response belongs to the last model."""
    flow = line_slow_flow(model)
    z0 = np.concatenate(_seed(model)) if start is None else np.asarray(start, dtype=complex)
    slowest = flow.slowest_decay_rate
    current = {"model": model, "flow": flow}

    def flow_retune(f: SlowFlowModel, window: SteadyState) -> SlowFlowModel:
        new = retune(current["model"], f, window)
        if new is not current["model"]:
            current["model"], current["flow"] = new, line_slow_flow(new)
        return current["flow"]

    tuning = None if retune is None else flow_retune
    state = steady_state(flow, z0, follow=follow and start is not None,
                         max_time=decays / slowest, retune=tuning)
    for passes in range(_FREQUENCY_ITERATIONS + 1):  # a condensed model's dampers at the
        if not state.steady:  # frequency of its relative equilibrium, or of each mode
            break
        if state.coherent:
            new, built = _at_response_frequency(current["model"], state.nu), None
        elif not current["model"].condensed or current["model"].matched:
            break
        else:
            flow = current["flow"]
            rates, _ = phase_rates(flow, np.concatenate([state.a, state.b]),
                                   _RATE_WINDOW / flow.slowest_decay_rate)
            new, built = _at_mode_frequencies(current["model"], rates[:flow.modes],
                                              np.abs(state.a))
        if new is current["model"]:
            break
        if passes == _FREQUENCY_ITERATIONS:
            warnings.warn(f"the dampers' frequency did not converge in {passes} "
                          f"pass{'es' if passes != 1 else ''} at "
                          f"{current['model'].wind_speed} m/s: the response is the last "
                          "pass's, its dampers at the frequencies of the state before it",
                          RuntimeWarning, stacklevel=2)
            break
        current["model"] = new
        current["flow"] = line_slow_flow(new) if built is None else built
        state = steady_state(current["flow"], np.concatenate([state.a, state.b]), follow=True,
                             max_time=decays / slowest, retune=tuning)
    model, flow = current["model"], current["flow"]
    cable = flow.cable @ state.a
    response = LineResponse(model=model, y=cable, b=state.b,
                            frequency_hz=model.to_hz(model.params.omega_s + state.nu),
                            steady=state.steady, coherent=state.coherent,
                            y_max_m=_span_amplitude(model, flow, state))
    return response, state


_FREQUENCY_TOL = 1e-5
"""Relative distance of a condensed model's damper frequency from a relative equilibrium's
frequency below which the equilibrium stands (0.2–0.5 % of Drake's mode spacing at
1–7 m/s)."""
_FREQUENCY_ITERATIONS = 8
"""Most re-evaluations of a condensed model's dampers at a relative equilibrium's
frequency."""


_RATE_TOL = 1e-4
"""The same for a multi-frequency state's modes, whose phase rates are means over a window
of :data:`_RATE_WINDOW` decay times (1–4 % of Drake's mode spacing at 1–7 m/s)."""
_RATE_WINDOW = 2.0
"""Decay times of the band over which a multi-frequency state's phase rates are measured."""


def _at_response_frequency(model: LineModel, nu: float) -> LineModel:
    """A condensed ``model`` with its dampers at the response frequency ``ω̄_s + ν``, or
    ``model`` itself when they are within :data:`_FREQUENCY_TOL` of it already, or when it
    is not condensed."""
    return _at(model, model.params.omega_s + nu, _FREQUENCY_TOL)


def _at_mode_frequencies(model: LineModel, rates: NDArray, amplitudes: NDArray
                         ) -> tuple[LineModel, SlowFlowModel | None]:
    """A condensed ``model`` with each mode's column of the dampers' term at that mode's
    frequency ``ω̄_s + ν_j`` (``rates``: the ``ν_j`` of a multi-frequency state), with its
    slow flow; or ``(model, None)`` when every one is within :data:`_RATE_TOL` of it
    already, or when it is not condensed. A mode below a tenth of the largest
    ``amplitudes`` has no frequency of its own (its phase slips between what its neighbours
    force): it takes the largest mode's, and it is left out of the test. Columns at
    different frequencies need not be passive: where the cable's linear flow would grow
    with no wind, every column is taken at the largest mode's frequency, as the ROM takes
    them."""
    rates = np.asarray(rates, dtype=float)
    main = int(np.argmax(amplitudes))
    strong = amplitudes >= 0.1 * np.max(amplitudes)
    rates = np.where(strong, rates, rates[main])
    new = _at(model, model.params.omega_s + rates, _RATE_TOL, strong)
    if new is model:
        return model, None
    flow = line_slow_flow(new)
    if not flow.slowest_decay_rate > 0.0:
        new = _at(model, model.params.omega_s + rates[main], _RATE_TOL)
        flow = None if new is model else line_slow_flow(new)
    return new, flow


def _at(model: LineModel, target: float | NDArray, tol: float,
        tested: NDArray | None = None) -> LineModel:
    if not model.condensed or model.matched:
        return model
    miss = np.abs(target - model.damper_omega)
    if np.max(miss if tested is None else np.where(tested, miss, 0.0)) <= (
            tol * model.params.omega_s):
        return model
    return model.with_damper_frequency(target)


def _span_amplitude(model: LineModel, flow: SlowFlowModel, state: SteadyState) -> float:
    """The antinode amplitude [m] of a slow-flow state: ``2D`` times its envelope over the
    span (:meth:`SteadyState.envelope`)."""
    return float(2.0 * state.envelope(_grid(model) @ flow.cable) * model.line.diameter)


def line_slow_flow(model: LineModel) -> SlowFlowModel:
    """The slow flow of a line model: for a condensed model the sine band with the dampers'
    point impedances and the modes outside the band eliminated
    (:func:`~vivgym.physics.multimode.condensation.condensed_slow_flow`); the impedance form
    when the dampers are in the basis (their branches are heavily damped and may resonate
    in the band); else the modal form."""
    if model.condensed and not model.matched:
        return condensed_slow_flow(model.params, _model_omegas(model), model.basis.modes,
                                   s=tension_parameter(model.line), unit=model.unit,
                                   absorbers=model.absorbers, frequency=model.damper_omega)
    form = "impedance" if model.params.n_absorbers else "modal"
    return slow_flow_model(model.params, _model_omegas(model), form=form)


def _model_omegas(model: LineModel) -> NDArray[np.float64]:
    """The basis frequencies in the model's time unit."""
    t0 = model.time_unit * 2.0 * math.pi
    return model.frequencies_hz * t0


def rom_response(model: LineModel, start: NDArray | None = None, *, decays: float = 60.0,
                 window: float = 200.0, steps_per_period: int = 24
                 ) -> tuple[LineResponse, NDArray]:
    """The ROM integrated from ``start`` (state vector; default :data:`SEED`) for ``decays``
    decay times of the band's most lightly damped mode. Each mode's amplitude is its
    largest swing over the last ``window`` periods and its frequency that of its zero
    crossings; modes above a tenth of the largest at one frequency (to 1e-4) make a
    single-frequency state, whose amplitudes are then fitted with their phases. Steady when
    every amplitude of the last window is within 0.5 % of the window before."""
    p = model.params
    K, n = p.modes, p.n_absorbers
    x0 = np.zeros(4 * K + 2 * n)
    if start is None:
        _, b0 = _seed(model)
        x0[2 * K:4 * K:2] = 2.0 * b0.real
    else:
        x0[:] = start
    batch = MultiModeLawson(p.vector, K, n, steps_per_period)
    decay = _slowest_decay(p)
    periods = decays / decay / (2.0 * math.pi / p.omega_s)
    per_window = round(window * steps_per_period)
    total = max(int(periods * steps_per_period) - 2 * per_window, 0)
    x, _ = batch.advance(x0[None], total)
    x, records = batch.advance(x, 2 * per_window, stride=1)
    y = records[0][:, 0:2 * K:2]
    h = float(batch.h[0])
    early = np.max(np.abs(y[:per_window]), axis=0)
    late = np.max(np.abs(y[per_window:]), axis=0)
    steady = bool(np.all(np.abs(late - early) <= 5e-3 * np.max(late)))
    omegas = np.array([_crossing_frequency(y[per_window:, j], h) for j in range(K)])
    main = int(np.argmax(late))
    strong = late >= 0.1 * late[main]
    coherent = bool(np.all(np.abs(omegas[strong] - omegas[main]) <= 1e-4 * omegas[main]))
    times = h * np.arange(per_window + 1, 2 * per_window + 1)
    amplitudes = (_complex_amplitudes(y[per_window:], times, omegas[main]) if coherent
                  else 0.5 * late.astype(complex))
    y_max = 2.0 * envelope(_grid(model), amplitudes, coherent)
    wake = _complex_amplitudes(records[0][per_window:, 2 * K:4 * K:2], times, omegas[main])
    return LineResponse(model=model, y=amplitudes, b=wake,
                        frequency_hz=model.to_hz(omegas[main]), steady=steady,
                        coherent=coherent, y_max_m=y_max * model.line.diameter), x[0]


def _slowest_decay(p: MultiModeParameters) -> float:
    """The band's slowest modal decay rate: ``min D_jj/(2M_jj)``, or with coupled matrices
    and no suspended masses (a matched ROM, whose dashpot couples the modes) the smallest
    ``−Re λ`` of the cable's ``M ÿ + D ẏ + K y = 0``."""
    diagonal = not (np.any(p.mass - np.diag(np.diag(p.mass)))
                    or np.any(p.damping - np.diag(np.diag(p.damping))))
    if diagonal or p.n_absorbers:
        return float(np.min(np.diag(p.damping) / np.diag(p.mass))) * 0.5
    K = p.modes
    inv_mass = np.linalg.inv(p.mass)
    state = np.block([[np.zeros((K, K)), np.eye(K)],
                      [-inv_mass @ p.stiffness, -inv_mass @ p.damping]])
    return float(np.min(-np.linalg.eigvals(state).real))


def rom_model(model: LineModel, frequency: float | None = None) -> LineModel:
    """The model the ROM runs: ``model``, or for a condensed one its sine band with the
    dampers' condensed term as the mass, spring and dashpot that match it at ``frequency``
    (model units; default the model's damper frequency, the response frequency after
    :func:`slowflow_response`; needed when that is one per mode, :attr:`LineModel.matched`)."""
    if not model.condensed or model.matched:
        return model
    at = model.damper_omega if frequency is None else float(frequency)
    if np.ndim(at) != 0:
        raise ValueError("frequency: the model's dampers are at one frequency per mode; "
                         "give the one the ROM matches them at")
    params = matched_rom_parameters(model.params, model.basis.modes,
                                    s=tension_parameter(model.line), unit=model.unit,
                                    absorbers=model.absorbers, frequency=float(at))
    return dataclasses.replace(model, params=params, damper_frequency=float(at),
                               matched=True)


def for_rom(response: LineResponse) -> LineResponse:
    """``response`` on the model of :func:`rom_model` (the same basis), so that
    :func:`rom_state` can start the ROM from it; a multi-frequency state's dampers are
    matched at its largest mode's frequency."""
    model = response.model
    at = model.damper_omega
    if np.ndim(at) != 0:
        at = float(at[int(np.argmax(np.abs(response.y)))])
    rom = rom_model(model, float(at))
    return response if rom is model else dataclasses.replace(response, model=rom)


def rom_state(response: LineResponse) -> NDArray[np.float64]:
    """The ROM state at the phase origin of a steady response: cable ``y = 2 Re A``,
    ``ẏ = −2ω Im A`` (and the wake alike), each suspended mass on its harmonic response
    ``V_p = κ_p Y_pᵀA/(κ_p − α2p ω²)``, ``κ_p = k_p + iωc_p``, at the response frequency."""
    model = response.model
    p = model.params
    K, n = p.modes, p.n_absorbers
    omega = 2.0 * math.pi * model.time_unit * response.frequency_hz
    x = np.zeros(4 * K + 2 * n)
    x[0:2 * K:2], x[1:2 * K:2] = 2.0 * response.y.real, -2.0 * omega * response.y.imag
    x[2 * K:4 * K:2] = 2.0 * response.b.real
    x[2 * K + 1:4 * K:2] = -2.0 * omega * response.b.imag
    kappa = p.k + 1j * omega * p.c
    v = kappa * (p.y_absorbers @ response.y) / (kappa - p.alpha2 * omega**2)
    x[4 * K::2], x[4 * K + 1::2] = 2.0 * v.real, -2.0 * omega * v.imag
    return x


def _crossing_frequency(s: NDArray, h: float) -> float:
    """Mean angular frequency of a sampled signal from its upward zero crossings (linear
    interpolation)."""
    up = np.flatnonzero((s[:-1] < 0.0) & (s[1:] >= 0.0))
    if len(up) < 2:
        return float("nan")
    t = (up + s[up] / (s[up] - s[up + 1])) * h
    return 2.0 * math.pi * (len(t) - 1) / (t[-1] - t[0])


def _complex_amplitudes(y: NDArray, t: NDArray, omega: float) -> NDArray[np.complex128]:
    """Least-squares ``A_j`` with ``y_j(t) ≈ A_j e^{iωt} + c.c.`` over the samples."""
    design = np.stack([np.cos(omega * t), -np.sin(omega * t)], axis=1)
    coef, *_ = np.linalg.lstsq(design, y, rcond=None)
    return 0.5 * (coef[0] + 1j * coef[1])


def first_damping_ratio(line: Line, wind_speed: float | None = None) -> float:
    """The power law's equivalent ratio at the energy balance's amplitude and ``St U/D``: the
    first guess of :func:`settled_response` (on a bare Drake span the slow flow's
    single-frequency amplitudes are within 10 % of the balance's, the others within a factor
    2; docs/lines.md §10). ``1e-3`` when the balance has no root."""
    from vivgym.lines.energy_balance import energy_balance

    try:
        balance = energy_balance(line, wind_speed)
    except ValueError:
        return 1e-3
    return equivalent_damping_ratio(line, balance["y_max_m"], balance["frequency_hz"])


def response_band(line: Line, wind_speed: float, modes: int) -> NDArray[np.int64]:
    """The band :func:`settled_response` takes without ``numbers``: the ``modes`` sine modes
    nearest the shedding frequency when the line has dampers (its model is condensed), else
    its coupled modes (:func:`~vivgym.lines.model.band_modes`)."""
    return band_modes(line, wind_speed, modes, dampers=not line.dampers)


def settled_response(line: Line, wind_speed: float | None = None, modes: int = 7,
                     start: NDArray | None = None, *, follow: bool = False,
                     damping_ratio: float | None = None, decays: float = 200.0,
                     numbers: NDArray | None = None, iterations: int = 12
                     ) -> tuple[LineResponse, SteadyState]:
    """The slow flow's steady vibration with the power law's damping ratio at its own
    amplitude (the line's ``self_damping.ratio`` when it has one).

    The ratio solves ``ζ = ζ_P(y(ζ))`` (:func:`~vivgym.lines.model.equivalent_damping_ratio`
    at the amplitude ``y(ζ)`` the slow flow reaches with ``ζ``): a multi-frequency state
    is retuned window by window as it settles (to 0.5 %); a relative equilibrium by the
    secant method on ``log ζ``, each solve starting from the last state, to 0.1 % in ``ζ`` or
    0.5 % in ``y`` (at most ``iterations`` solves; a state still not steady after three
    stops it). A first solve that ends unsteady is followed by Newton from its end, which
    finds a relative equilibrium the trajectory wanders near.

    ``start`` and ``follow`` as :func:`slowflow_response`; ``damping_ratio`` is the first
    guess (default :func:`first_damping_ratio`); ``decays`` bounds each settling;
    ``numbers`` gives the modes instead of the ``modes`` nearest the shedding frequency.
    """
    u = line.wind_speed if wind_speed is None else wind_speed
    if damping_ratio is None and line.damping_ratio is None:
        damping_ratio = first_damping_ratio(line, u)
    numbers = response_band(line, u, modes) if numbers is None else numbers
    model = line_model(line, u, modes, damping_ratio=damping_ratio, numbers=numbers,
                       condensed=bool(line.dampers))
    if line.damping_ratio is not None:
        return slowflow_response(model, start, follow=follow, decays=decays)
    response, state = slowflow_response(model, start, follow=follow, decays=decays,
                                        retune=_power_law)
    model = response.model
    history: list[tuple[float, float]] = []  # (log ζ, log ζ_P(y(ζ)) − log ζ)
    for count in range(iterations):
        here = math.log(model.damping_ratio)
        zeta_p = _power_law_ratio(model.line, response.y_max_m, response.frequency_hz)
        history.append((here, math.log(zeta_p) - here))
        if abs(history[-1][1]) <= _RATIO_TOL or (state.steady and not state.coherent):
            break  # a steady multi-frequency state was retuned while it settled
        if not state.steady and count >= 2:
            break
        step = history[-1][1]
        if len(history) >= 2:
            (l0, g0), (l1, g1) = history[-2], history[-1]
            if g1 != g0 and (l1 - l0) * (g1 - g0) < 0.0:  # g falls through its root
                step = -g1 * (l1 - l0) / (g1 - g0)
        step = max(-2.0, min(2.0, step))  # at most a factor e² a step
        previous = response.y_max_m
        response, state = slowflow_response(
            model.with_damping_ratio(math.exp(here + step)),
            np.concatenate([state.a, state.b]), follow=True, decays=decays,
            retune=_power_law)
        model = response.model
        if abs(response.y_max_m - previous) <= 5e-3 * max(previous, 1e-30) and count >= 1:
            break
    return response, state


_RATIO_TOL = 1e-3
"""Relative tolerance of the power law's damping ratio at the amplitude reached."""
_RETUNE_TOL = 5e-3
"""The same while a multi-frequency state settles: its window peaks scatter by the settling
tolerance (0.5 %), and ``ζ_P ∝ y^0.44`` (``l − 2`` of the power law) follows them."""


def _power_law_ratio(line: Line, y_max: float, frequency: float) -> float:
    """:func:`~vivgym.lines.model.equivalent_damping_ratio` at antinode amplitude ``y_max``
    [m] (at least ``1e-6 D``) and ``frequency`` [Hz]."""
    return equivalent_damping_ratio(line, max(y_max, 1e-6 * line.diameter), frequency)


def _power_law(model: LineModel, flow: SlowFlowModel, window: SteadyState) -> LineModel:
    """:data:`Retune` to the power law's ratio at a window's peak amplitudes (their envelope
    over the span) and the cable's rotation frequency."""
    zeta = _power_law_ratio(model.line, _span_amplitude(model, flow, window),
                            model.to_hz(model.params.omega_s + window.nu))
    if abs(math.log(zeta / model.damping_ratio)) <= _RETUNE_TOL:
        return model
    return model.with_damping_ratio(zeta)


def simulate_line(line: Line, wind_speed: float | None = None, modes: int = 7,
                  backend: str = "slowflow") -> dict[str, Any]:
    """``vivgym line simulate``: the steady vibration of ``line`` at ``wind_speed`` on
    ``modes`` modes around lock-in, by ``backend``, from the seed (module docstring).

    Without ``self_damping.ratio`` the damping ratio is the power law's at the slow flow's
    amplitude (:func:`settled_response`); the ROM then runs with that ratio.
    """
    if backend not in BACKENDS:
        raise ValueError(f"backend: must be one of {', '.join(BACKENDS)}, got {backend!r}")
    response, _ = settled_response(line, wind_speed, modes)
    if backend == "rom":
        response, _ = rom_response(for_rom(response).model)
    return response.summary()
