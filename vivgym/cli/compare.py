"""``vivgym compare CONFIG --sigma S``: slow flow against the ROM from the same initial state."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from vivgym.cli.args import float_in, print_json
from vivgym.cli.simulate import MAX_DURATION, MAX_SIGMA
from vivgym.comparison import compare
from vivgym.config import load_parameter_set
from vivgym.physics.basis import modal_basis
from vivgym.physics.rom import rom_parameters
from vivgym.physics.slowflow import slow_flow_coefficients
from vivgym.physics.slowflow.validity import slow_flow_validity
from vivgym.plotting import plot_comparison
from vivgym.validation import check_output_file

__all__ = ["add_parser"]


def _run(args: argparse.Namespace) -> int:
    if args.plot:
        check_output_file(args.plot, "--plot")
    parameter_set = load_parameter_set(args.config)
    result = compare(parameter_set.system, args.sigma, duration=args.duration)
    summary = result.summary()
    system = parameter_set.system
    basis = modal_basis(system)
    omega_s = system.shedding_frequency(basis.omega, args.sigma)
    co = slow_flow_coefficients(rom_parameters(system, basis, omega_s), basis.omega,
                                q0=system.physical().lift.q0)
    validity = slow_flow_validity(co, result.slow_amplitude_y)
    summary["validity"] = validity
    if validity["warning"]:
        print(f"warning: {validity['warning']}", file=sys.stderr)
    if args.plot:
        plot_comparison(result, Path(args.plot), title=parameter_set.name)
    if args.json:
        print_json(summary | {"config": str(args.config)}, indent=2)
        return 0
    rom, slow, diff = summary["rom"], summary["slow_flow"], summary["relative_difference"]
    print(f"{args.config}: σ = {args.sigma:g}, τ = {summary['duration']:.6g} "
          f"({'steady' if rom['steady'] else 'NOT steady'})")
    print(f"  {'':10s} {'ROM':>12s} {'slow flow':>12s} {'difference':>11s}")
    for key, name in (("amplitude_midspan", "|w(0.5)|"), ("amplitude_q", "wake q"),
                      ("frequency", "frequency")):
        rel = diff["amplitude_y" if key == "amplitude_midspan" else key]
        print(f"  {name:10s} {rom[key]:12.6g} {slow[key]:12.6g} {rel:+11.2e}")
    print(f"  slow-flow validity: largest slow rate / ω_y = {validity['measure']:.3g} "
          f"({validity['limiting']}; trusted up to {validity['threshold']:g})")
    if validity["warning"]:
        print(f"  WARNING: {validity['warning']}")
    if args.plot:
        print(f"  plot: {args.plot}")
    return 0


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the ``compare`` subcommand."""
    parser = sub.add_parser("compare", help="slow flow against the ROM", description=__doc__)
    parser.add_argument("config", help="parameter YAML file")
    parser.add_argument("--sigma", type=float_in(-MAX_SIGMA, MAX_SIGMA), required=True,
                        help="detuning σ (|σ| <= 1e5)")
    parser.add_argument("--duration", type=float_in(0.0, MAX_DURATION, low_open=True),
                        default=None,
                        help="simulated time τ (default: until the ROM is steady)")
    parser.add_argument("--json", action="store_true", help="print JSON")
    parser.add_argument("--plot", metavar="FILE", help="save the envelopes (PNG)")
    parser.set_defaults(run=_run)
