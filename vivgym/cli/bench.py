"""``vivgym bench rom``: integrator throughput, measured in one run."""

from __future__ import annotations

import argparse
import json

from vivgym.bench import bench_rom

__all__ = ["add_parser"]


def _run(args: argparse.Namespace) -> int:
    if args.target != "rom":  # argparse choices guarantee this; kept for clarity
        raise ValueError(f"bench: unknown target {args.target!r}")
    result = bench_rom(repeats=args.repeats)
    if args.json:
        print(json.dumps(result, indent=2))
        return 0
    print(f"ROM integration throughput ({result['config']}, γ = k, simulated shedding "
          f"periods per wall-clock second, best of {args.repeats}):")
    print(f"  (a) solve_ivp RK45 rtol=1e-6      {result['naive_periods_per_s']:>14,.0f}")
    print(f"  (b) Lawson, one trajectory        {result['single_periods_per_s']:>14,.0f}"
          f"   {result['single_speedup']:8.0f}x (a)")
    print(f"  (c) Lawson, batch of {result['batch_size']:<4d} float32 "
          f"{result['batch_periods_per_s']:>14,.0f}   {result['batch_speedup']:8.0f}x (a)")
    print(f"      Lawson, batch of {result['batch_size']:<4d} float64 "
          f"{result['batch_float64_periods_per_s']:>14,.0f}   "
          f"{result['batch_float64_speedup']:8.0f}x (a)")
    return 0


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the ``bench`` subcommand."""
    parser = sub.add_parser("bench", help="benchmarks", description=__doc__)
    parser.add_argument("target", choices=["rom"], help="what to benchmark")
    parser.add_argument("--repeats", type=int, default=3, help="timed repeats (best kept)")
    parser.add_argument("--json", action="store_true", help="print JSON")
    parser.set_defaults(run=_run)
