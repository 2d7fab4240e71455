"""Running the ROM to a steady state and measuring it (the engine of ``vivgym simulate``)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from vivgym.params import System
from vivgym.physics.basis import ModalBasis, modal_basis
from vivgym.physics.response import oscillation_amplitude, zero_crossing_frequency
from vivgym.physics.rom import (
    DEFAULT_STEPS_PER_PERIOD,
    LawsonBatch,
    RomParameters,
    linear_matrix,
    rhs,
    rom_parameters,
    state_size,
)

__all__ = ["SimulationResult", "initial_state", "measure_oscillation", "simulate_steady",
           "slow_time_scale"]


@dataclass(frozen=True)
class SimulationResult:
    """Outcome of :func:`simulate_steady`.

    Amplitudes are half peak-to-peak over the final measurement window, in the model's
    unscaled nondimensional units: ``amplitude_midspan`` is that of ``w(0.5, τ) = Y(0.5) y``
    (``w`` = displacement / radius of gyration), ``amplitude_y`` that of the modal coordinate
    ``y`` (with ``∫Y² = 1``), ``amplitude_q`` that of the modal wake variable ``q``.
    """

    sigma: float
    omega_y: float
    omega_s: float
    amplitude_y: float
    amplitude_q: float
    amplitude_midspan: float
    amplitude_absorbers: tuple[float, ...]
    frequency: float
    steady: bool
    duration: float
    windows: int
    final_state: NDArray
    envelope_time: NDArray
    envelope_y: NDArray
    history_time: NDArray
    history: NDArray
    window_time: NDArray
    window: NDArray
    notes: tuple[str, ...] = field(default_factory=tuple)

    def summary(self) -> dict[str, object]:
        """JSON-ready summary (the fields documented for ``vivgym simulate --json``)."""
        return {
            "sigma": self.sigma,
            "omega_y": self.omega_y,
            "omega_s": self.omega_s,
            "amplitude_midspan": self.amplitude_midspan,
            "amplitude_y": self.amplitude_y,
            "amplitude_q": self.amplitude_q,
            "amplitude_absorbers": list(self.amplitude_absorbers),
            "frequency": self.frequency,
            "steady": self.steady,
            "duration": self.duration,
            "notes": list(self.notes),
        }


def initial_state(system: System, basis: ModalBasis, fraction: float = 0.1) -> NDArray:
    """A small initial state: cable and absorbers at rest, the wake at ``fraction`` of its
    free Van der Pol amplitude ``C_L0 sqrt(b1/b12)`` (or at ``q0`` for sinusoidal lift)."""
    phys = system.physical()
    x0 = np.zeros(state_size(system.n_absorbers))
    if phys.lift.model == "sinusoidal":
        x0[2] = phys.lift.q0
    else:
        free = phys.wake.C_L0 * np.sqrt(basis.b1 / basis.b12)
        x0[2] = fraction * free if free > 0.0 else 1e-3
    return x0


def slow_time_scale(p: NDArray) -> float:
    """``1/min |Re λ|`` over the eigenvalues ``λ`` of the linear part: how long transients
    take (the slowest linear growth or decay)."""
    rates = np.abs(np.linalg.eigvals(linear_matrix(p)).real)
    rates = rates[rates > 0.0]
    return float(1.0 / rates.min()) if len(rates) else float("inf")


def measure_oscillation(t: NDArray, states: NDArray, p: NDArray, index: int
                        ) -> tuple[float, float]:
    """Amplitude and frequency of state coordinate ``index`` over sampled ROM ``states``
    (accelerations from the ROM right-hand side feed the quintic Hermite interpolation)."""
    rates = rhs(np.ascontiguousarray(states.T), np.repeat(p[:, None], len(states), axis=1)).T
    u, du, ddu = states[:, index], rates[:, index], rates[:, index + 1]
    return (oscillation_amplitude(t, u, du, ddu), zero_crossing_frequency(t, u, du, ddu))


def simulate_steady(system: System, sigma: float, *, duration: float | None = None,
                    tolerance: float = 1e-4, steps_per_period: int = DEFAULT_STEPS_PER_PERIOD,
                    basis: ModalBasis | None = None, x0: NDArray | None = None,
                    params: RomParameters | None = None, measure_periods: int = 40,
                    max_windows: int = 400) -> SimulationResult:
    """Integrate the ROM from a small state until the oscillation amplitude is steady.

    The run proceeds in windows of ``max(200 periods, T_slow/2)`` (``T_slow`` from
    :func:`slow_time_scale`); each window ends with ``measure_periods`` periods sampled at
    every step, from which amplitude and frequency are measured. The response is *steady* when
    the cable amplitude, the wake amplitude and the frequency have each changed by less than
    ``tolerance`` (relative) from one window to the next twice in a row (three windows that
    agree). A frequency that cannot be measured (no oscillation) is left out of the test.

    Parameters
    ----------
    system : System
        Parameter set (starred sets are converted).
    sigma : float
        Detuning; ``ω̄_s = ω_y + ε² σ``.
    duration : float, optional
        Fixed simulated time ``τ``; by default run until steady or ``max_windows`` windows.
    tolerance : float
        Relative change that counts as steady.
    steps_per_period : int
        Integrator steps per shedding period.
    basis, params, x0 : optional
        Precomputed basis, ROM parameters (override ``system``'s absorbers), initial state.
    measure_periods : int
        Length of each measurement window in shedding periods.
    max_windows : int
        Cap on the number of windows without ``duration``.
    """
    if tolerance <= 0.0:
        raise ValueError(f"tolerance: must be > 0, got {tolerance!r}")
    if duration is not None and not duration > 0.0:
        raise ValueError(f"duration: must be > 0, got {duration!r}")
    basis = basis if basis is not None else modal_basis(system)
    omega_s = system.shedding_frequency(basis.omega, sigma)
    if not omega_s > 0.0:
        raise ValueError(f"sigma: gives a shedding frequency {omega_s:g} <= 0 "
                         f"(omega_y = {basis.omega:g}, epsilon = {system.scaling.epsilon:g})")
    params = params if params is not None else rom_parameters(system, basis, omega_s)
    p = params.vector
    integrator = LawsonBatch(p, steps_per_period)
    h = float(integrator.h[0])
    x = (initial_state(system, basis) if x0 is None else np.asarray(x0, dtype=float))[None, :]
    period = 2.0 * np.pi / omega_s
    measure_steps = int(measure_periods * steps_per_period)
    window_time = max(200.0 * period, 0.5 * min(slow_time_scale(p), 1e4 * period))
    window_steps = max(int(window_time / h), measure_steps + 1)
    total_steps = None
    if duration is not None:
        total_steps = max(round(duration / h), measure_steps + 1)
        n_windows = max(1, total_steps // window_steps)
        window_steps = max(total_steps // n_windows, measure_steps + 1)
    else:
        n_windows = max_windows
    stride = max(1, (window_steps - measure_steps) // 200)

    t = 0.0
    hist_t: list[NDArray] = [np.array([0.0])]
    hist_x: list[NDArray] = [x.copy()]
    env_t: list[float] = []
    env_y: list[float] = []
    previous: tuple[float, float, float] | None = None
    stable_checks = 0
    steady = False
    measures: tuple[float, float, float] = (np.nan, np.nan, np.nan)
    w_t = np.empty(0)
    w_x = np.empty((0, x.shape[1]))
    done = 0
    for window in range(1, n_windows + 1):
        done = window
        lead = window_steps - measure_steps
        if total_steps is not None and window == n_windows:  # the last window takes the rest
            lead = max(total_steps - (n_windows - 1) * window_steps - measure_steps, 0)
        x, rec = integrator.advance(x, lead, stride=stride)
        hist_t.append(t + h * stride * np.arange(1, rec.shape[1] + 1))
        hist_x.append(rec[0])
        t += lead * h
        x, rec = integrator.advance(x, measure_steps, stride=1)
        w_t = t + h * np.arange(1, measure_steps + 1)
        w_x = rec[0]
        hist_t.append(w_t[stride - 1::stride])
        hist_x.append(w_x[stride - 1::stride])
        t += measure_steps * h
        if not np.all(np.isfinite(x)):
            break
        amp_y, freq = measure_oscillation(w_t, w_x, p, 0)
        amp_q, _ = measure_oscillation(w_t, w_x, p, 2)
        measures = (amp_y, amp_q, freq)
        env_t.append(t)
        env_y.append(amp_y)
        if previous is not None:
            change = max(abs(a - b) / max(abs(b), 1e-300) for a, b in
                         zip(measures, previous, strict=True) if np.isfinite(a) and
                         np.isfinite(b))
            stable_checks = stable_checks + 1 if change < tolerance else 0
            if stable_checks >= 2:
                steady = True
                if duration is None:
                    break
        previous = measures
    notes = []
    if not np.all(np.isfinite(x)):
        notes.append("the integration diverged (non-finite state)")
    if not steady:
        notes.append(f"steady state not reached within tau = {t:.6g} "
                     f"({t / period:.0f} shedding periods): amplitude or frequency still "
                     f"changes by more than {tolerance:g} between windows; pass a longer "
                     f"--duration")
    amp_abs = []
    for i in range(system.n_absorbers):
        amp_abs.append(measure_oscillation(w_t, w_x, p, 4 + 2 * i)[0] if len(w_t) else np.nan)
    amp_y, amp_q, freq = measures
    return SimulationResult(
        sigma=float(sigma), omega_y=basis.omega, omega_s=omega_s, amplitude_y=amp_y,
        amplitude_q=amp_q, amplitude_midspan=abs(basis.y_midspan) * amp_y,
        amplitude_absorbers=tuple(float(a) for a in amp_abs), frequency=freq, steady=steady,
        duration=t, windows=done, final_state=x[0], envelope_time=np.array(env_t),
        envelope_y=np.array(env_y), history_time=np.concatenate(hist_t),
        history=np.concatenate(hist_x), window_time=w_t, window=w_x, notes=tuple(notes))
