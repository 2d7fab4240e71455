"""``vivgym figure NAME|all``: the paper's figures regenerated from ``configs/paper/``."""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from vivgym.errors import ConfigError
from vivgym.figures import available_figures, draw_figure
from vivgym.validation import check_output_dir

__all__ = ["add_parser"]


def _run(args: argparse.Namespace) -> int:
    names = available_figures() if args.name == "all" else [args.name]
    unknown = [n for n in names if n not in available_figures()]
    if unknown:
        raise ConfigError(f"figure: unknown figure {unknown[0]!r} (available: "
                          f"{', '.join(available_figures())}, all)")
    check_output_dir(args.out, "--out")
    for name in names:
        started = time.perf_counter()
        path = draw_figure(name, Path(args.out))
        print(f"{name}: {path} ({time.perf_counter() - started:.1f} s)", flush=True)
    return 0


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the ``figure`` subcommand."""
    parser = sub.add_parser("figure", help="regenerate the paper's figures",
                            description=__doc__)
    parser.add_argument("name", help="fig2 … fig17, or all")
    parser.add_argument("--out", default="results/figures",
                        help="output folder (default results/figures)")
    parser.set_defaults(run=_run)
