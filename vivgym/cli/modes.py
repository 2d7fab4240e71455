"""``vivgym modes CONFIG``: natural frequencies and mode integrals of the coupled system."""

from __future__ import annotations

import argparse

from vivgym.cli.args import int_in, print_json
from vivgym.config import load_parameter_set
from vivgym.params import System
from vivgym.physics.basis import basis_at_frequency
from vivgym.physics.modes import natural_frequencies

__all__ = ["MAX_COUNT", "add_parser", "mode_table"]

MAX_COUNT = 200
"""Most modes listed: each needs a bisection and its own mode integrals (200 take about a
second)."""


def mode_table(system: System, count: int) -> dict[str, object]:
    """Frequencies and, for each mode, the Galerkin integrals (``∫Y² = 1`` normalisation)."""
    omega = natural_frequencies(system.cable.s, system.absorbers, count)
    integrals = [basis_at_frequency(system, j, float(w)).summary()
                 for j, w in enumerate(omega, start=1)]
    return {"omega": [float(w) for w in omega], "integrals": integrals,
            "s": system.cable.s, "n_absorbers": system.n_absorbers}


def _run(args: argparse.Namespace) -> int:
    system = load_parameter_set(args.config).system
    table = mode_table(system, args.count)
    if args.json:
        print_json(table, indent=2)
        return 0
    print(f"{args.config}: s = {system.cable.s:g}, {system.n_absorbers} absorber(s); "
          f"mode integrals with ∫Y² = 1")
    header = ("mode", "omega", "b2 = ∫Y'²", "b3 = ∫Y''²", "b12 = ∫Y⁴", "Y(0.5)")
    print(f"{header[0]:>4} {header[1]:>16} {header[2]:>14} {header[3]:>14} {header[4]:>10} "
          f"{header[5]:>9}  Y(ξ_p)")
    for row in table["integrals"]:
        yp = " ".join(f"{v:+.4f}" for v in row["y_absorbers"])
        print(f"{row['mode']:>4} {row['omega']:>16.10g} {row['b2']:>14.8g} {row['b3']:>14.8g} "
              f"{row['b12']:>10.6f} {row['y_midspan']:>+9.5f}  {yp}")
    return 0


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the ``modes`` subcommand."""
    parser = sub.add_parser("modes", help="natural frequencies and mode integrals",
                            description=__doc__)
    parser.add_argument("config", help="parameter YAML file (e.g. configs/paper/fig8.yaml)")
    parser.add_argument("--count", type=int_in(1, MAX_COUNT), default=5,
                        help=f"number of modes, 1 to {MAX_COUNT} (default 5)")
    parser.add_argument("--json", action="store_true", help="print JSON")
    parser.set_defaults(run=_run)
