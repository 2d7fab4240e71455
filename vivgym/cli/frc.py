"""``vivgym frc CONFIG``: the slow flow's frequency-response curve, every branch with stability."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from vivgym.cli.args import float_in, print_json
from vivgym.cli.simulate import MAX_SIGMA
from vivgym.config import load_parameter_set
from vivgym.curves import curve_for, curve_points
from vivgym.physics.rom import rom_parameters
from vivgym.physics.slowflow import slow_flow_coefficients
from vivgym.physics.slowflow.validity import slow_flow_validity
from vivgym.plotting import plot_curves
from vivgym.validation import check_output_file

__all__ = ["add_parser"]


def _run(args: argparse.Namespace) -> int:
    if args.plot:
        check_output_file(args.plot, "--plot")
    parameter_set = load_parameter_set(args.config)
    system = parameter_set.system
    default = parameter_set.sigma_range or (-300.0, 300.0)
    lo = default[0] if args.sigma_min is None else args.sigma_min
    hi = default[1] if args.sigma_max is None else args.sigma_max
    if not lo < hi:
        raise ValueError(f"--sigma-min/--sigma-max: need min < max, got {lo} and {hi}")
    curve, basis = curve_for(system, (lo, hi))
    eps2 = system.scaling.epsilon ** 2
    points = curve_points(curve, basis, eps2)
    co = slow_flow_coefficients(rom_parameters(system, basis, basis.omega), basis.omega,
                                q0=system.physical().lift.q0)
    nontrivial = curve.branch > 0
    peak = float(curve.a[nontrivial].max()) if nontrivial.any() else None
    validity = slow_flow_validity(co, peak)
    if validity["warning"]:
        print(f"warning: {validity['warning']}", file=sys.stderr)
    if args.plot:
        plot_curves([("", curve, eps2, basis.y_midspan)], Path(args.plot),
                    title=parameter_set.name or Path(args.config).stem)
    if args.json:
        print_json({"config": str(args.config), "omega_y": basis.omega,
                    "epsilon": system.scaling.epsilon, "validity": validity,
                    "points": points}, indent=1)
        return 0
    print(f"{args.config}: ω_y = {basis.omega:.10g}, σ ∈ [{lo:g}, {hi:g}], "
          f"{len(points)} steady states on {len(np.unique(curve.branch))} branches "
          f"(branch 0: trivial), {int(curve.fold.sum())} fold(s)")
    if nontrivial.any():
        j = np.flatnonzero(nontrivial)[np.argmax(curve.a[nontrivial])]
        sigma_peak = curve.detuning[j] / eps2
        at_edge = min(sigma_peak - lo, hi - sigma_peak) < 0.01 * (hi - lo)
        print(f"  largest |w(0.5)| = {abs(basis.y_midspan) * curve.a[j]:.6g} at σ = "
              f"{sigma_peak:.4g} ({'stable' if curve.stable[j] else 'unstable'})"
              + ("  -- at the edge of the range: the curve still rises; widen "
                 "--sigma-min/--sigma-max to find the peak" if at_edge else ""))
    print(f"  slow-flow validity: largest slow rate / ω_y = {validity['measure']:.3g} "
          f"({validity['limiting']}; trusted up to {validity['threshold']:g})")
    if validity["warning"]:
        print(f"  WARNING: {validity['warning']}")
    if args.plot:
        print(f"  plot: {args.plot}")
    return 0


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the ``frc`` subcommand."""
    parser = sub.add_parser("frc", help="frequency-response curve of the slow flow",
                            description=__doc__)
    parser.add_argument("config", help="parameter YAML file")
    parser.add_argument("--sigma-min", type=float_in(-MAX_SIGMA, MAX_SIGMA), default=None,
                        help="lowest detuning σ (default: the config's sigma_range, or -300)")
    parser.add_argument("--sigma-max", type=float_in(-MAX_SIGMA, MAX_SIGMA), default=None,
                        help="highest detuning σ (default: the config's sigma_range, or 300)")
    parser.add_argument("--json", action="store_true", help="print JSON")
    parser.add_argument("--plot", metavar="FILE", help="save the curve (PNG)")
    parser.set_defaults(run=_run)
