"""``vivgym compare CONFIG --sigma S``: slow flow against the ROM from the same initial state."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from vivgym.comparison import Comparison, compare
from vivgym.config import load_parameter_set
from vivgym.physics.response import harmonic_envelope
from vivgym.plotting import pyplot, save_figure

__all__ = ["add_parser", "plot_comparison"]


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


def _run(args: argparse.Namespace) -> int:
    parameter_set = load_parameter_set(args.config)
    result = compare(parameter_set.system, args.sigma, duration=args.duration)
    summary = result.summary()
    if args.plot:
        plot_comparison(result, Path(args.plot), title=parameter_set.name)
    if args.json:
        print(json.dumps(summary | {"config": str(args.config)}, indent=2))
        return 0
    rom, slow, diff = summary["rom"], summary["slow_flow"], summary["relative_difference"]
    print(f"{args.config}: σ = {args.sigma:g}, τ = {summary['duration']:.6g} "
          f"({'steady' if rom['steady'] else 'NOT steady'})")
    print(f"  {'':10s} {'ROM':>12s} {'slow flow':>12s} {'difference':>11s}")
    for key, name in (("amplitude_midspan", "|w(0.5)|"), ("amplitude_q", "wake q"),
                      ("frequency", "frequency")):
        rel = diff["amplitude_y" if key == "amplitude_midspan" else key]
        print(f"  {name:10s} {rom[key]:12.6g} {slow[key]:12.6g} {rel:+11.2e}")
    if args.plot:
        print(f"  plot: {args.plot}")
    return 0


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the ``compare`` subcommand."""
    parser = sub.add_parser("compare", help="slow flow against the ROM", description=__doc__)
    parser.add_argument("config", help="parameter YAML file")
    parser.add_argument("--sigma", type=float, required=True, help="detuning σ")
    parser.add_argument("--duration", type=float, default=None,
                        help="simulated time τ (default: until the ROM is steady)")
    parser.add_argument("--json", action="store_true", help="print JSON")
    parser.add_argument("--plot", metavar="FILE", help="save the envelopes (PNG)")
    parser.set_defaults(run=_run)
