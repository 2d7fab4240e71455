"""The paper's qualitative findings (Sec. 4.2 and the Conclusion) as numbers from the slow flow.

Each test takes the parameter sets of ``configs/paper/fig*.yaml`` (the swept values are ours:
the figure legends are lost), computes the slow flow's frequency-response curve (FRC) of the
cable's midspan amplitude ``|Y(0.5)| a`` for every swept value, reduces it to the metrics below
and asserts the ordering or size the paper states. ``docs/validation.md`` tabulates the measured
numbers and explains every finding the model does not reproduce (``xfail(strict=True)``).

Metrics of one FRC (stable = all eigenvalues of the polar slow flow in the left half-plane;
"nontrivial" = ``branch > 0``):

* ``peak``: the largest midspan amplitude over the stable nontrivial states.
* ``sigma_peak``: the detuning ``σ`` of that state. The curves harden (bend right), so
  ``sigma_peak`` measures how far the resonance is dragged along the backbone: the paper's
  "effective nonlinearity".
* ``width``: the half-power bandwidth, the σ-measure of the set of detunings at which a stable
  nontrivial state with amplitude ``≥ peak/√2`` exists (crossings interpolated linearly along
  each branch). On a hardening curve it runs from the rising flank to the upper fold.

The σ window of a curve starts at ``WINDOW`` and is widened until the peak and the half-power
band lie strictly inside it (more than ``EDGE`` times the band's extent from either end), so no
metric is cut by the window. The FRC is an exact parametrisation whose samples do not depend on
the window, so a wide window costs no resolution.

Wording → tolerance (one rule for every figure):

* "increases/decreases with p": every step of the sweep moves the metric the stated way by more
  than ``STEP`` (relative; 10x the measured numerical resolution) and the whole sweep by at least
  ``VISIBLE`` (a difference one would see on a printed figure);
* "slightly", "slowly": the same without ``VISIBLE``, and the whole change at most ``SMALL``;
* "barely", "without significant change", "saturates", "approximately equivalent": relative
  spread ``max/min − 1 ≤ SMALL``.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from vivgym.config import load_parameter_set, with_override
from vivgym.curves import curve_for
from vivgym.params import System
from vivgym.physics.slowflow import FrequencyResponse

PAPER = Path(__file__).resolve().parents[1] / "configs" / "paper"

POINTS = 1000      # samples of the parametrising circle per curve (converged: test at 4x)
STEP = 1e-3        # smallest relative step that counts as a change
VISIBLE = 0.02     # smallest relative change over a sweep that counts as a stated effect
SMALL = 0.10       # largest relative spread that counts as "barely" / "no significant change"
EDGE = 0.05        # the peak and band must lie this fraction of the band's extent inside
                   # the window (a window that cuts the curve puts them on its edge)

# Starting σ windows (widened automatically when a peak or band touches an end).
WINDOW = (-3000.0, 30000.0)
WIDE_WINDOW = (-5000.0, 500000.0)   # Figs. 9 (energy sink) and 17 (F* = 1.2534e4)
FIG6_WINDOW = (-3000.0, 3000.0)      # the σ range over which q_y is averaged for Fig. 7


# --------------------------------------------------------------------------------------------
# Metrics


@dataclass(frozen=True)
class Metrics:
    """Metrics of one FRC; amplitudes are unscaled midspan deflections ``W(L/2)/r``."""

    peak: float
    sigma_peak: float
    band: tuple[tuple[float, float], ...]
    width: float
    peak_modal: float          # the modal amplitude ``a`` at the peak (``∫Y² = 1``)
    q_peak: float              # the wake amplitude at the peak
    omega_y: float
    detuning_ratio: float      # ``ε² σ_peak / ω_y``: how far the peak is from ``ω_y``
    window: tuple[float, float]


def stable_intervals(curve: FrequencyResponse, sigma: np.ndarray, amplitude: np.ndarray,
                     threshold: float) -> list[tuple[float, float]]:
    """Merged σ-intervals over which a stable nontrivial state has ``amplitude ≥ threshold``.

    Two consecutive samples of a branch that are both stable cover the σ-interval between them
    (where the amplitude crosses the threshold inside it, up to the linearly interpolated
    crossing).
    """
    pieces = []
    for branch in np.unique(curve.branch[curve.branch > 0]):
        sel = curve.branch == branch
        s, v, st = sigma[sel], amplitude[sel] - threshold, curve.stable[sel]
        for i in np.flatnonzero(st[:-1] & st[1:] & ((v[:-1] >= 0) | (v[1:] >= 0))):
            s0, s1, v0, v1 = s[i], s[i + 1], v[i], v[i + 1]
            if v0 < 0:
                s0 = s0 + (s1 - s0) * v0 / (v0 - v1)
            elif v1 < 0:
                s1 = s0 + (s1 - s0) * v0 / (v0 - v1)
            pieces.append((min(s0, s1), max(s0, s1)))
    merged: list[list[float]] = []
    for lo, hi in sorted(pieces):
        if merged and lo <= merged[-1][1]:
            merged[-1][1] = max(merged[-1][1], hi)
        else:
            merged.append([lo, hi])
    return [(lo, hi) for lo, hi in merged]


def evaluate(system: System, window: tuple[float, float], points: int = POINTS
             ) -> tuple[Metrics, FrequencyResponse, np.ndarray]:
    """Metrics of the FRC in one σ window (no widening); also the curve and its σ."""
    curve, basis = curve_for(system, window, points=points)
    eps2 = system.scaling.epsilon ** 2
    sigma = curve.detuning / eps2
    amplitude = abs(basis.y_midspan) * curve.a
    ok = np.flatnonzero((curve.branch > 0) & curve.stable)
    assert ok.size, "no stable nontrivial state in the window"
    j = ok[np.argmax(amplitude[ok])]
    band = stable_intervals(curve, sigma, amplitude, amplitude[j] / math.sqrt(2.0))
    metrics = Metrics(
        peak=float(amplitude[j]), sigma_peak=float(sigma[j]),
        band=tuple(band), width=float(sum(hi - lo for lo, hi in band)),
        peak_modal=float(curve.a[j]), q_peak=float(curve.q[j]), omega_y=basis.omega,
        detuning_ratio=float(curve.detuning[j] / basis.omega), window=window)
    return metrics, curve, sigma


def measure(system: System, window: tuple[float, float] = WINDOW, points: int = POINTS,
            max_widenings: int = 8) -> Metrics:
    """Metrics of the FRC, widening the window until peak and band lie inside it."""
    lo, hi = window
    for _ in range(max_widenings + 1):
        m, _, _ = evaluate(system, (lo, hi), points)
        margin = EDGE * (m.band[-1][1] - m.band[0][0])
        left = min(m.sigma_peak, m.band[0][0]) < lo + margin
        right = max(m.sigma_peak, m.band[-1][1]) > hi - margin
        if not (left or right):
            return m
        width = hi - lo
        lo, hi = lo - 3 * width * left, hi + 3 * width * right
    raise AssertionError(f"peak or band still at the window edge after widening to "
                         f"[{lo:g}, {hi:g}]")


@functools.cache
def cached(system: System, window: tuple[float, float] = WINDOW) -> Metrics:
    return measure(system, window)


def sweep(figure: int, panel: str = "", window: tuple[float, float] = WINDOW
          ) -> list[Metrics]:
    """Metrics of every curve of a figure (of one panel, by label prefix), in sweep order."""
    variants = load_parameter_set(PAPER / f"fig{figure}.yaml").variants()
    return [cached(system, window) for label, system in variants if label.startswith(panel)]


def values(metrics: list[Metrics], name: str) -> np.ndarray:
    return np.array([getattr(m, name) for m in metrics])


# --------------------------------------------------------------------------------------------
# The wording of the paper as assertions


def changes(x: np.ndarray, direction: int, *, visible: bool = True) -> bool:
    """Each step moves ``x`` by more than ``STEP`` in ``direction``; with ``visible``, the
    whole sweep by at least ``VISIBLE``."""
    steps = direction * np.diff(x) / np.abs(x[:-1])
    total = direction * (x[-1] - x[0]) / abs(x[0])
    return bool(np.all(steps > STEP) and (not visible or total >= VISIBLE))


def spread(x: np.ndarray) -> float:
    return float(np.max(x) / np.min(x) - 1.0)


def shown(x: np.ndarray) -> str:
    return ", ".join(f"{v:.4g}" for v in x)


# --------------------------------------------------------------------------------------------
# Figs. 6-7: wake oscillator against sinusoidal lift


def stable_q_statistics(curve: FrequencyResponse, sigma: np.ndarray) -> tuple[float, ...]:
    """(mean, max, min) of the wake amplitude over the stable nontrivial states; the mean is
    the average over σ (trapezoid, each stable piece of branch weighted by its σ-extent)."""
    num = den = 0.0
    for branch in np.unique(curve.branch[curve.branch > 0]):
        sel = curve.branch == branch
        s, q, st = sigma[sel], curve.q[sel], curve.stable[sel]
        both = st[:-1] & st[1:]
        ds = np.abs(np.diff(s))[both]
        num += float(np.sum(0.5 * (q[:-1] + q[1:])[both] * ds))
        den += float(np.sum(ds))
    ok = (curve.branch > 0) & curve.stable
    return num / den, float(curve.q[ok].max()), float(curve.q[ok].min())


@functools.cache
def fig7() -> dict[str, Metrics]:
    """The Fig. 7 curves: the wake oscillator, and sinusoidal lifts whose amplitude is the mean,
    max and min of ``q`` over the Fig. 6 wake FRC (same parameter set) in ``FIG6_WINDOW``."""
    base = load_parameter_set(PAPER / "fig7.yaml").system
    assert base == load_parameter_set(PAPER / "fig6.yaml").system
    _, curve, sigma = evaluate(base, FIG6_WINDOW)
    eps = base.scaling.epsilon
    out = {"wake": cached(base)}
    sinusoidal = with_override(base, "lift.model", "sinusoidal")
    for name, q in zip(("mean", "max", "min"), stable_q_statistics(curve, sigma), strict=True):
        out[name] = cached(with_override(sinusoidal, "lift.q0", q / eps))  # q0 is starred
    return out


def test_fig6_wake_statistics_are_those_of_a_bounded_limit_cycle() -> None:
    base = load_parameter_set(PAPER / "fig6.yaml").system
    _, curve, sigma = evaluate(base, FIG6_WINDOW)
    mean, high, low = stable_q_statistics(curve, sigma)
    free = base.physical().wake.C_L0 * math.sqrt(2.0 / 3.0)   # C_L0 sqrt(b1/b12), sine mode
    assert low < mean < high
    # measured: 0.2280 < 0.2371 < 0.2568 (free Van der Pol amplitude about 0.229)
    assert low == pytest.approx(free, rel=0.05) and high < 1.2 * free


@pytest.mark.xfail(strict=True, reason=(
    "Fig. 7(i): the sinusoidal lift at the mean q_y does not overestimate the peak by "
    "VISIBLE = 2%: measured peak 0.3823 (sinusoidal, q0* = 23.71, the mean over "
    "[-3000, 3000]) vs 0.3809 (wake), ratio 1.004; averaging over [-10000, 10000] gives "
    "0.986, over [-300, 300] 1.022"))
def test_fig7_sinusoidal_lift_at_the_mean_wake_amplitude_overestimates_the_peak() -> None:
    c = fig7()
    assert c["mean"].peak >= (1.0 + VISIBLE) * c["wake"].peak


def test_fig7_max_and_min_sinusoidal_peaks_differ_significantly() -> None:
    c = fig7()
    # measured: 0.4142 (max q) vs 0.3677 (min q), +12.6 %
    assert c["max"].peak >= (1.0 + VISIBLE) * c["min"].peak


def test_fig7_min_sinusoidal_peak_is_about_the_wake_peak() -> None:
    c = fig7()
    # measured: 0.3677 vs 0.3809, -3.5 %
    assert spread(np.array([c["min"].peak, c["wake"].peak])) <= SMALL


def test_fig7_sinusoidal_lift_misses_the_bending_of_the_wake_curve() -> None:
    """"It does not capture the effect of nonlinearity": the peak σ differs."""
    c = fig7()
    # measured: σ_peak 1193 (min q) vs 2092 (wake)
    assert spread(np.array([c["min"].sigma_peak, c["wake"].sigma_peak])) > SMALL


# --------------------------------------------------------------------------------------------
# Fig. 8: cubic stiffness gamma; Fig. 9: vibration absorber against energy sink


def test_fig8_nonlinear_stiffness_slightly_decreases_the_peak() -> None:
    peak = values(sweep(8), "peak")   # measured: 0.7619, 0.761, 0.7601, 0.7585
    assert changes(peak, -1, visible=False), shown(peak)
    assert spread(peak) <= SMALL, shown(peak)


def test_fig8_nonlinear_stiffness_widens_the_band() -> None:
    width = values(sweep(8), "width")  # measured: 2071, 3444, 4824, 7574
    assert changes(width, +1), shown(width)


def test_fig8_peak_needs_a_window_wider_than_the_config_range() -> None:
    """Widening from the config's [-300, 300] finds the peak that the wide window finds."""
    system = load_parameter_set(PAPER / "fig8.yaml").variants()[0][1]
    narrow = measure(system, (-300.0, 300.0), points=800)
    assert narrow.window[1] > 300.0
    assert narrow.peak == pytest.approx(cached(system).peak, rel=1e-4)
    assert narrow.sigma_peak == pytest.approx(3814.0, rel=0.01)   # ε²σ ≈ 0.38


def test_fig9_energy_sink_has_a_wider_band_and_a_higher_peak() -> None:
    nva, nes = sweep(9, window=WIDE_WINDOW)
    # measured: width 4824 (NVA) vs 79696 (NES); peak 0.7601 vs 4.539
    assert nes.width >= (1.0 + VISIBLE) * nva.width
    assert nes.peak >= (1.0 + VISIBLE) * nva.peak


# --------------------------------------------------------------------------------------------
# Figs. 10-13: absorber masses, damping, linear stiffness


def test_fig10i_suspended_mass_with_damping_lowers_the_peak_and_the_band() -> None:
    m = sweep(10, "(i)")
    peak, width = values(m, "peak"), values(m, "width")
    assert changes(peak, -1), shown(peak)      # measured: 1.539, 1.203, 0.5763, 0.1492
    assert changes(width, -1), shown(width)    # measured: 9716, 6210, 1775, 242


def test_fig10ii_suspended_mass_without_damping_raises_the_peak() -> None:
    peak = values(sweep(10, "(ii)"), "peak")   # measured: 1.678, 1.684, 1.695, 1.729
    assert changes(peak, +1), shown(peak)


def test_fig11_in_span_mass_raises_the_peak_slowly_and_leaves_the_band() -> None:
    m = sweep(11)
    peak, width = values(m, "peak"), values(m, "width")
    assert changes(peak, +1, visible=False), shown(peak)   # measured: 1.2, 1.203, 1.217, 1.234
    assert spread(peak) <= SMALL, shown(peak)
    assert spread(width) <= SMALL, shown(width)            # measured: 6188 ... 6402


def test_fig12_absorber_damping_lowers_peak_nonlinearity_and_band() -> None:
    m = sweep(12)
    for name in ("peak", "sigma_peak", "width"):
        x = values(m, name)   # peak measured: 1.008, 0.5763, 0.2351, 0.0882
        assert changes(x, -1), f"{name}: {shown(x)}"


def test_fig13_linear_stiffness_raises_peak_nonlinearity_and_band() -> None:
    m = sweep(13)
    for name in ("peak", "sigma_peak", "width"):
        x = values(m, name)   # peak measured: 0.03634, 0.08897, 0.5763, 1.244
        assert changes(x, +1), f"{name}: {shown(x)}"


# --------------------------------------------------------------------------------------------
# Fig. 14: absorber position (symmetric pairs xi, 1 - xi; xi = 0.05, 0.1, 0.2, 0.3, 0.4)


def test_fig14_absorbers_nearer_midspan_lower_peak_nonlinearity_and_band() -> None:
    """Over xi = 0.05, 0.1, 0.2 (the pairs away from the midpoint)."""
    m = sweep(14)[:3]
    for name in ("peak", "sigma_peak", "width"):
        x = values(m, name)   # peak measured: 1.002, 0.5763, 0.396
        assert changes(x, -1), f"{name}: {shown(x)}"


def test_fig14_response_saturates_near_the_midpoint() -> None:
    """xi = 0.2, 0.3, 0.4: "both absorbers together act as one equivalent absorber"."""
    peak = values(sweep(14)[2:], "peak")   # measured: 0.396, 0.3972, 0.4206
    assert spread(peak) <= SMALL, shown(peak)


@pytest.mark.xfail(strict=True, reason=(
    "Fig. 14, strict reading: the peak is not monotone over the whole sweep; measured "
    "1.002, 0.5763, 0.3960, 0.3972, 0.4206 for xi = 0.05, 0.1, 0.2, 0.3, 0.4 (minimum near "
    "xi = 0.2, +6 % at xi = 0.4)"))
def test_fig14_peak_decreases_all_the_way_to_the_midpoint() -> None:
    peak = values(sweep(14), "peak")
    assert changes(peak, -1), shown(peak)


# --------------------------------------------------------------------------------------------
# Figs. 15-17: tension, stall parameter, wake-oscillator coefficient


def test_fig15_tension_lowers_peak_nonlinearity_and_band() -> None:
    m = sweep(15)
    for name in ("peak", "sigma_peak", "width"):
        x = values(m, name)   # peak measured: 1.138, 0.5763, 0.1643, 0.03039
        assert changes(x, -1), f"{name}: {shown(x)}"


def test_fig16_stall_parameter_lowers_peak_nonlinearity_and_band() -> None:
    m = sweep(16)
    for name in ("peak", "sigma_peak", "width"):
        x = values(m, name)   # peak measured: 0.8936, 0.8481, 0.5763, 0.4232
        assert changes(x, -1), f"{name}: {shown(x)}"


@pytest.mark.xfail(strict=True, reason=(
    "Fig. 17: the peak falls as G grows; measured 4.379, 3.258, 2.461, 1.762 for "
    "G = 0.1, 0.2, 0.3763, 0.8 (F* = 1.2534e4 as printed; with F* = 1.2534e2: 0.709, 0.618, "
    "0.576, 0.557)"))
def test_fig17_wake_coefficient_raises_the_peak() -> None:
    peak = values(sweep(17, window=WIDE_WINDOW), "peak")
    assert changes(peak, +1), shown(peak)


@pytest.mark.xfail(strict=True, reason=(
    "Fig. 17: the half-power band changes by 32 % (> SMALL = 10 %); measured 1.516e5, 1.268e5, "
    "1.171e5, 1.145e5 for G = 0.1, 0.2, 0.3763, 0.8"))
def test_fig17_wake_coefficient_leaves_the_band() -> None:
    width = values(sweep(17, window=WIDE_WINDOW), "width")
    assert spread(width) <= SMALL, shown(width)


# --------------------------------------------------------------------------------------------
# Resolution of the metrics


@pytest.mark.slow
@pytest.mark.parametrize(("figure", "index"), [(8, 3), (9, 1), (12, 3), (13, 0), (17, 0)])
def test_metrics_are_converged_in_the_number_of_points(figure: int, index: int) -> None:
    system = load_parameter_set(PAPER / f"fig{figure}.yaml").variants()[index][1]
    window = WIDE_WINDOW if figure in (9, 17) else WINDOW
    coarse, fine = cached(system, window), measure(system, window, points=4 * POINTS)
    assert coarse.peak == pytest.approx(fine.peak, rel=STEP / 10)
    assert coarse.width == pytest.approx(fine.width, rel=STEP / 10)
    assert coarse.sigma_peak == pytest.approx(fine.sigma_peak, rel=10 * STEP)  # flat maximum
