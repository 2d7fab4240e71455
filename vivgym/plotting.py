"""Shared plotting helpers: a headless pyplot, one way of saving figures, and the drawings of
frequency-response curves and of slow flow against ROM that the CLI and the figures share."""

from __future__ import annotations

from pathlib import Path
from types import ModuleType
from typing import TYPE_CHECKING

import numpy as np

from vivgym.physics.response import harmonic_envelope

if TYPE_CHECKING:
    from vivgym.comparison import Comparison
    from vivgym.physics.slowflow import FrequencyResponse

__all__ = ["curve_values", "draw_curve", "plot_comparison", "plot_curves", "pyplot", "save_figure"]


def pyplot() -> ModuleType:
    """``matplotlib.pyplot`` on the non-interactive Agg backend (works without a display)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save_figure(fig: object, path: Path, dpi: int = 120) -> None:
    """Lay out, save (format from the suffix: PNG, PDF, SVG) and close ``fig``."""
    plt = pyplot()
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=dpi)
    plt.close(fig)


def draw_curve(ax: object, curve: FrequencyResponse, sigma: np.ndarray, value: np.ndarray,
               color: str, label: str = "") -> None:
    """Draw one curve on ``ax``: stable runs solid, unstable dashed, folds circled."""
    for branch in np.unique(curve.branch):
        sel = np.flatnonzero(curve.branch == branch)
        stable = curve.stable[sel]
        cuts = np.flatnonzero(np.diff(stable.astype(int))) + 1
        for run in np.split(np.arange(len(sel)), cuts):
            run = np.arange(max(run[0] - 1, 0), run[-1] + 1)  # runs share their end point
            ax.plot(sigma[sel][run], value[sel][run], color=color, lw=1.3,
                    ls="-" if stable[run[-1]] else "--")
    if label:  # legend entry drawn solid whatever the first segment's stability
        ax.plot([], [], color=color, lw=1.3, label=label)
    ax.plot(sigma[curve.fold], value[curve.fold], "o", mfc="none", color=color, ms=4)
    ax.set_xlabel(r"detuning $\sigma$")
    ax.grid(alpha=0.3)


def curve_values(curve: FrequencyResponse, y_midspan: float, quantity: str
                 ) -> tuple[np.ndarray, str]:
    """The plotted quantity (cable midspan amplitude, or wake amplitude ``"q"``) and its
    axis label."""
    if quantity == "q":
        return curve.q, "wake amplitude $q$"
    return abs(y_midspan) * curve.a, r"cable amplitude $|w(0.5)|$ (unscaled)"


def plot_curves(curves: list[tuple[str, FrequencyResponse, float, float]], path: Path,
                title: str = "", quantity: str = "amplitude_midspan") -> None:
    """Plot curves (label, curve, ε², Y(0.5)): stable branches solid, unstable dashed."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for index, (label, curve, eps2, y_mid) in enumerate(curves):
        value, ylabel = curve_values(curve, y_mid, quantity)
        draw_curve(ax, curve, curve.detuning / eps2, value, f"C{index}", label)
        ax.set_ylabel(ylabel)
    ax.set_title(title + "  (solid: stable, dashed: unstable, o: fold)", fontsize=9)
    if any(label for label, *_ in curves):
        ax.legend(fontsize=8)
    save_figure(fig, path)


def plot_comparison(result: Comparison, path: Path, title: str = "") -> None:
    """Envelopes of the cable (midspan) and the wake over time: ROM against slow flow."""
    plt = pyplot()
    rom = result.rom
    fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    omega = rom.omega_s
    x = rom.history
    envelope_y = abs(result.y_midspan) * harmonic_envelope(x[:, 0], x[:, 1], omega)
    envelope_q = harmonic_envelope(x[:, 2], x[:, 3], omega)
    for ax, rom_env, slow, label in (
            (axes[0], envelope_y, abs(result.y_midspan) * result.slow_a, r"$|w(0.5)|$"),
            (axes[1], envelope_q, result.slow_q, "wake $q$")):
        ax.plot(rom.history_time, rom_env, color="0.6", lw=2.5, label="ROM (envelope)")
        ax.plot(result.slow_time, slow, color="C3", lw=1.2, ls="--", label="slow flow")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="lower right")
    axes[1].set_xlabel(r"$\tau$")
    diff = result.summary()["relative_difference"]
    fig.suptitle(f"{title}  σ = {rom.sigma:g}: steady amplitude differs by "
                 f"{100 * diff['amplitude_y']:+.2f} % (cable), {100 * diff['amplitude_q']:+.2f} %"
                 f" (wake); frequency by {diff['frequency']:+.1e}", fontsize=9)
    save_figure(fig, path)
