"""Amplitude, lock-in mode and bending stress of a span against wind speed.

For each wind speed: the lock-in mode (:func:`vivgym.lines.modes.lock_in`), the
energy-balance amplitude, bending amplitude and stress (:mod:`vivgym.lines.energy_balance`),
and the multi-mode slow flow swept up and down the wind range, each point started from the
previous one (:mod:`vivgym.lines.continuation`: the two sweeps part where the response is
hysteretic). Optionally the ROM at each point of the rising sweep, started from the slow
flow's state there.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from vivgym.lines.config import Line
from vivgym.lines.continuation import seeded_points, slowflow_sweep, sweep_rows
from vivgym.lines.energy_balance import energy_balance
from vivgym.lines.modes import lock_in
from vivgym.lines.simulate import LineResponse, for_rom, rom_response, rom_state

__all__ = ["plot_sweeps", "wind_sweep"]


def _rom_rows(responses: list[LineResponse], decays: float,
              report: Callable[[int, float], None] | None = None) -> dict[str, list[Any]]:
    rows: dict[str, list[Any]] = {}
    for i, r in enumerate(responses):
        if report is not None:
            report(i, r.model.wind_speed)
        start = for_rom(r)
        rom, _ = rom_response(start.model, rom_state(start), decays=decays)
        for key, value in rom.summary().items():
            if key not in ("modes", "modal_antinode_m"):
                rows.setdefault(key, []).append(value)
    return rows


def wind_sweep(line: Line, wind_min: float, wind_max: float, points: int = 25, *,
               modes: int = 7, models: bool = True, rom: bool = False,
               progress: bool = False, workers: int = 1) -> dict[str, Any]:
    """The sweep over ``points`` wind speeds in ``[wind_min, wind_max]`` [m/s]: energy
    balance (for a line with dampers also with their clamps moved by the wave they reflect,
    :func:`~vivgym.lines.energy_balance.clamp_motion`), and (``models``) the slow flow on
    ``modes`` modes rising and falling, and (``rom``) the ROM from the rising sweep's
    states; ``progress`` writes the point being computed on standard error. The points the
    sweeps start from the seed are computed ``workers`` at a time
    (:func:`~vivgym.lines.continuation.seeded_points`)."""
    if not 0.0 < wind_min <= wind_max:
        raise ValueError(f"wind: need 0 < wind_min <= wind_max, got {wind_min}, {wind_max}")
    winds = np.linspace(wind_min, wind_max, points)
    rows: dict[str, list[Any]] = {"mode": [], "mode_frequency_hz": [], "shedding_hz": []}
    # the dampers' clamps on the undisturbed wave, and on the wave they reflect
    clamps = {"energy_balance": "standing_wave"}
    if line.dampers:
        clamps["energy_balance_wave_impedance"] = "wave_impedance"
    balances = {key: {"y_max_m": [], "y_max_over_d": [], "yb_m": [], "stress_pa": []}
                for key in clamps}
    for u in winds:
        lock = lock_in(line, float(u))
        rows["mode"].append(lock["mode"])
        rows["mode_frequency_hz"].append(lock["frequency_hz"])
        rows["shedding_hz"].append(lock["shedding_hz"])
        for key, clamp in clamps.items():
            ebm = energy_balance(line, float(u), clamp=clamp)
            balance = balances[key]
            balance["y_max_m"].append(ebm["y_max_m"])
            balance["y_max_over_d"].append(ebm["y_max_m"] / line.diameter)
            balance["yb_m"].append(ebm["yb_m"])
            balance["stress_pa"].append(ebm["stress_pa"])
    rows.update(balances.pop("energy_balance"))
    out: dict[str, Any] = {"wind_speed": winds.tolist(), "energy_balance": rows, **balances}
    if models:
        if progress:
            print(f"slow flow: the points that start from rest, {workers} at a time ...",
                  end="", file=sys.stderr, flush=True)
        seeded = seeded_points(line, winds, modes, workers=workers)
        up = slowflow_sweep(line, winds, modes, seeded=seeded,
                            report=_reporter("slow flow, rising wind", points, progress))
        down = slowflow_sweep(line, winds[::-1], modes, seeded=seeded,
                              report=_reporter("slow flow, falling wind", points,
                                               progress))[::-1]
        out["slowflow_rising"] = sweep_rows(up)
        out["slowflow_falling"] = sweep_rows(down)
        if rom:
            out["rom"] = _rom_rows(up, decays=20.0,
                                   report=_reporter("ROM", points, progress))
        if progress:
            print(file=sys.stderr)
    return out


def _reporter(label: str, total: int, on: bool) -> Callable[[int, float], None] | None:
    """A ``report(i, U)`` that rewrites one line of standard error (``None`` when off)."""
    if not on:
        return None

    def report(i: int, u: float) -> None:
        print(f"\r{label}: {u:.3f} m/s ({i + 1}/{total})        ", end="", file=sys.stderr,
              flush=True)

    return report


_STYLES = {"energy_balance": ("energy balance", "-", "o"),
           "energy_balance_wave_impedance": ("energy balance, clamp by wave impedance", "-.",
                                             "x"),
           "slowflow_rising": ("slow flow, rising wind", "--", "^"),
           "slowflow_falling": ("slow flow, falling wind", ":", "v"),
           "rom": ("ROM", "", "s")}


def plot_sweeps(path: Path, sweeps: dict[str, dict[str, Any]], diameter: float) -> Path:
    """Amplitude (/D) and stress against wind speed: every method of every labelled sweep."""
    from vivgym.plotting import pyplot

    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(11, 5.2))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for c, (label, sweep) in enumerate(sweeps.items()):
        u = sweep["wind_speed"]
        for key, (name, line_style, marker) in _STYLES.items():
            if key not in sweep:
                continue
            rows = sweep[key]
            style = dict(color=colours[c % len(colours)], ls=line_style or "none",
                         marker=marker, ms=3 if line_style else 5, mfc="none",
                         label=f"{label}: {name}")
            axes[0].semilogy(u, rows["y_max_over_d"], **style)
            if all(s is not None for s in rows["stress_pa"]):
                axes[1].semilogy(u, np.array(rows["stress_pa"]) / 1e6, **style)
    axes[0].set_ylabel("antinode amplitude y_max / D")
    axes[1].set_ylabel("Poffenberger–Swart stress σ_a [MPa]")
    for ax in axes:
        ax.set_xlabel("wind speed U [m/s]")
        ax.grid(True, which="both", alpha=0.3)
    handles, labels = axes[0].get_legend_handles_labels()
    legend_rows = -(-len(labels) // 3)
    fig.legend(handles, labels, loc="lower center", ncol=3, fontsize=7, frameon=False)
    fig.suptitle(f"aeolian vibration against wind (D = {1e3 * diameter:.2f} mm)", fontsize=10)
    fig.tight_layout(rect=(0.0, 0.045 * legend_rows, 1.0, 1.0))
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
