"""Amplitude, lock-in mode and bending stress of a span against wind speed.

For each wind speed: the lock-in mode (:func:`vivgym.lines.modes.lock_in`) and the
energy-balance amplitude, bending amplitude and stress (:mod:`vivgym.lines.energy_balance`).
The multi-mode slow flow and ROM join this sweep when they are built.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from vivgym.lines.config import Line
from vivgym.lines.energy_balance import energy_balance
from vivgym.lines.modes import lock_in

__all__ = ["plot_sweeps", "wind_sweep"]


def wind_sweep(line: Line, wind_min: float, wind_max: float, points: int = 25
               ) -> dict[str, Any]:
    """The sweep over ``points`` wind speeds in ``[wind_min, wind_max]`` [m/s]."""
    if not 0.0 < wind_min <= wind_max:
        raise ValueError(f"wind: need 0 < wind_min <= wind_max, got {wind_min}, {wind_max}")
    winds = np.linspace(wind_min, wind_max, points)
    rows = {"mode": [], "mode_frequency_hz": [], "shedding_hz": [], "y_max_m": [],
            "y_max_over_d": [], "yb_m": [], "stress_pa": []}
    for u in winds:
        lock = lock_in(line, float(u))
        ebm = energy_balance(line, float(u))
        rows["mode"].append(lock["mode"])
        rows["mode_frequency_hz"].append(lock["frequency_hz"])
        rows["shedding_hz"].append(lock["shedding_hz"])
        rows["y_max_m"].append(ebm["y_max_m"])
        rows["y_max_over_d"].append(ebm["y_max_m"] / line.diameter)
        rows["yb_m"].append(ebm["yb_m"])
        rows["stress_pa"].append(ebm["stress_pa"])
    return {"wind_speed": winds.tolist(), "energy_balance": rows,
            "models": "slow flow and ROM of real lines: not built yet"}


def plot_sweeps(path: Path, sweeps: dict[str, dict[str, Any]], diameter: float) -> Path:
    """Amplitude (/D) and stress against wind speed, one curve per labelled sweep."""
    from vivgym.plotting import pyplot

    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8))
    for label, sweep in sweeps.items():
        u, rows = sweep["wind_speed"], sweep["energy_balance"]
        axes[0].semilogy(u, rows["y_max_over_d"], "o-", ms=3, label=label)
        if all(s is not None for s in rows["stress_pa"]):
            axes[1].semilogy(u, np.array(rows["stress_pa"]) / 1e6, "o-", ms=3, label=label)
    axes[0].set_ylabel("antinode amplitude y_max / D (energy balance)")
    axes[1].set_ylabel("Poffenberger–Swart stress σ_a [MPa]")
    for ax in axes:
        ax.set_xlabel("wind speed U [m/s]")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(f"energy balance (D = {1e3 * diameter:.2f} mm)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path

