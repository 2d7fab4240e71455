"""``vivgym simulate CONFIG --sigma S``: the ROM from a small state to its steady response."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

from vivgym.cli.args import float_in, print_json
from vivgym.config import load_parameter_set
from vivgym.physics.basis import modal_basis
from vivgym.physics.response import harmonic_envelope
from vivgym.plotting import pyplot, save_figure
from vivgym.simulation import SimulationResult, simulate_steady
from vivgym.validation import check_output_file

__all__ = ["MAX_DURATION", "MAX_SIGMA", "add_parser", "plot_time_history"]

MAX_DURATION = 1.0e6
"""Longest ``--duration`` (τ): about 2·10⁶ shedding periods of the paper's first mode, some
4·10⁷ Lawson steps, tens of seconds."""

MAX_SIGMA = 1.0e5
"""Largest ``|--sigma|``: with ``ε = 0.01`` it moves ``ω_s`` by 10, already far outside any
lock-in band."""


def plot_time_history(result: SimulationResult, y_midspan: float, path: Path,
                      title: str = "") -> None:
    """Save the cable midspan deflection and the wake variable over time (PNG/PDF/SVG).

    Left: the whole run, with the measured amplitude envelope; right: the last periods.
    """
    plt = pyplot()
    fig, axes = plt.subplots(2, 2, figsize=(11, 6), sharex="col",
                             gridspec_kw={"width_ratios": [3, 1]})
    t, x = result.history_time, result.history
    wt, wx = result.window_time, result.window
    omega = result.omega_s
    rows = ((0, y_midspan, r"$w(0.5,\tau)$", "tab:blue"),
            (2, 1.0, r"wake $q(\tau)$", "tab:orange"))
    for row, (index, scale, label, color) in enumerate(rows):
        ax = axes[row, 0]
        # the decimated samples alias; the harmonic envelope sqrt(u² + (u̇/ω)²) does not
        envelope = abs(scale) * harmonic_envelope(x[:, index], x[:, index + 1], omega)
        ax.fill_between(t, -envelope, envelope, color=color, alpha=0.35, lw=0,
                        label="envelope")
        ax.plot(t, envelope, color=color, lw=0.8)
        if index == 0 and len(result.envelope_time):
            ax.plot(result.envelope_time, abs(y_midspan) * result.envelope_y, "k.",
                    ms=4, label="measured amplitude")
        ax.legend(loc="lower right", fontsize=8)
        ax.set_ylabel(label)
        zoom = axes[row, 1]
        last = max(1, len(wt) // 4)
        zoom.plot(wt[-last:], scale * wx[-last:, index], color=color, lw=1.0)
        zoom.yaxis.tick_right()
    axes[1, 0].set_xlabel(r"$\tau$")
    axes[1, 1].set_xlabel(r"$\tau$ (final periods)")
    state = "steady" if result.steady else "NOT steady"
    fig.suptitle(f"{title}  σ = {result.sigma:g}, ω_s = {result.omega_s:.6g}, "
                 f"|w(0.5)| = {result.amplitude_midspan:.4g}, ω = {result.frequency:.6g} "
                 f"({state})", fontsize=10)
    save_figure(fig, path)


def _run(args: argparse.Namespace) -> int:
    if args.plot:
        check_output_file(args.plot, "--plot")
    parameter_set = load_parameter_set(args.config)
    system = parameter_set.system
    started = time.perf_counter()
    basis = modal_basis(system)
    result = simulate_steady(system, args.sigma, duration=args.duration,
                             tolerance=args.tolerance, basis=basis)
    elapsed = time.perf_counter() - started
    if args.plot:
        plot_time_history(result, basis.y_midspan, Path(args.plot),
                          title=parameter_set.name or Path(args.config).stem)
    summary = result.summary() | {"config": str(args.config), "mode": system.mode,
                                  "epsilon": system.scaling.epsilon,
                                  "wall_time_s": round(elapsed, 3)}
    if args.json:
        print_json(summary, indent=2)
    else:
        print(f"{args.config}: mode {system.mode}, ω_y = {result.omega_y:.10g}, "
              f"σ = {result.sigma:g} → ω_s = {result.omega_s:.10g}")
        print(f"  amplitude of w(0.5, τ): {result.amplitude_midspan:.6g}   "
              f"(modal y: {result.amplitude_y:.6g}, wake q: {result.amplitude_q:.6g})")
        print(f"  response frequency:     {result.frequency:.10g}")
        print(f"  simulated τ = {result.duration:.6g} in {elapsed:.2f} s: "
              f"{'steady' if result.steady else 'NOT steady'}")
        if args.plot:
            print(f"  plot: {args.plot}")
    for note in result.notes:
        print(f"note: {note}", file=sys.stderr)
    return 0 if np.isfinite(result.amplitude_y) else 1


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the ``simulate`` subcommand."""
    parser = sub.add_parser("simulate", help="run the ROM to its steady response",
                            description=__doc__)
    parser.add_argument("config", help="parameter YAML file")
    parser.add_argument("--sigma", type=float_in(-MAX_SIGMA, MAX_SIGMA), required=True,
                        help="detuning σ: shedding frequency ω_s = ω_y + ε² σ (|σ| <= 1e5)")
    parser.add_argument("--duration", type=float_in(0.0, MAX_DURATION, low_open=True),
                        default=None, help="simulated time τ, at most 1e6 (default: until "
                        "steady, up to 400 windows)")
    parser.add_argument("--tolerance", type=float_in(0.0, 1.0, low_open=True), default=1e-4,
                        help="relative change between windows that counts as steady, (0, 1]")
    parser.add_argument("--json", action="store_true", help="print JSON")
    parser.add_argument("--plot", metavar="FILE", help="save the time history (PNG)")
    parser.set_defaults(run=_run)
