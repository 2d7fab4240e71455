"""``vivgym line modes|lockin|ebm|simulate|sweep CONFIG``: a real span in SI units
(:mod:`vivgym.lines`)."""

from __future__ import annotations

import argparse
import dataclasses
import sys

from vivgym.cli.args import float_in, int_in, print_json
from vivgym.errors import ConfigError
from vivgym.lines.config import LIMITS
from vivgym.lines.energy_balance import CLAMP_MOTIONS
from vivgym.lines.modes import MAX_MODES

__all__ = ["add_parser"]


def _line(args: argparse.Namespace, stress: bool = False):
    """The line file ``args.config`` at ``args.wind``; with ``stress``, say on standard error
    where the outer wires of a conductor given by its numbers were taken from."""
    from vivgym.lines.catalog import MATCH_DIAMETER, MATCH_MASS
    from vivgym.lines.config import load_line

    line = load_line(args.config)
    if getattr(args, "wind", None) is not None:
        line = dataclasses.replace(line, wind_speed=args.wind)
    if stress and line.wire_source.startswith("matched "):
        name = line.wire_source.removeprefix("matched ")
        print(f"vivgym line: {args.config}: conductor.wire_diameter not given; the stress uses "
              f"the outer wires of the catalog's {name} ({1e3 * line.wire_diameter:.3g} mm, "
              f"E = {line.wire_modulus / 1e9:.3g} GPa), whose diameter and mass match within "
              f"{100 * MATCH_DIAMETER:g} % and {100 * MATCH_MASS:g} % (set "
              "conductor.wire_diameter to override)", file=sys.stderr)
    return line


def _stress_text(stress: float | None) -> str:
    """``σ_a`` for the text output, or what it needs (a conductor off the catalog)."""
    if stress is None:
        return "σ_a: needs conductor.wire_diameter (the conductor matches no catalog entry)"
    return f"σ_a = {stress / 1e6:.2f} MPa"


def _modes(args: argparse.Namespace) -> int:
    from vivgym.lines.modes import line_frequencies, tension_parameter

    line = _line(args)
    f = line_frequencies(line, args.count)
    if args.json:
        print_json({"frequency_hz": [float(v) for v in f]}, indent=2)
        return 0
    print(f"{args.config}: L = {line.span:g} m, H = {line.tension:.6g} N, EI = {line.ei:.4g} "
          f"N m², m = {line.mass:g} kg/m, s = {tension_parameter(line):.5g}")
    for n, value in enumerate(f, start=1):
        print(f"{n:>5} {value:>14.8f} Hz")
    return 0


def _lockin(args: argparse.Namespace) -> int:
    from vivgym.lines.modes import lock_in

    line = _line(args)
    result = lock_in(line, band=args.band)
    if args.json:
        print_json({k: result[k] for k in ("mode", "frequency_hz", "shedding_hz")} |
                   {"band": result["band"], "wind_speed": line.wind_speed}, indent=2)
        return 0
    print(f"{args.config}: wind {line.wind_speed:g} m/s sheds at {result['shedding_hz']:.4f} "
          f"Hz (St = {line.strouhal:g}, D = {line.diameter * 1e3:.2f} mm); nearest mode "
          f"{result['mode']} at {result['frequency_hz']:.4f} Hz")
    print(f"modes within ±{100 * args.band:g} %: "
          + ", ".join(f"{m['mode']} ({m['frequency_hz']:.3f} Hz)" for m in result["band"]))
    return 0


def _ebm(args: argparse.Namespace) -> int:
    from vivgym.lines.energy_balance import energy_balance

    line = _line(args, stress=True)
    result = energy_balance(line, clamp=args.clamp)
    if args.json:
        print_json({k: result[k] for k in ("y_max_m", "yb_m", "stress_pa", "frequency_hz")}
                   | {"wind_speed": line.wind_speed, "clamp": args.clamp}, indent=2)
        return 0
    print(f"{args.config}: energy balance at {line.wind_speed:g} m/s "
          f"(f = {result['frequency_hz']:.3f} Hz): y_max = {1e3 * result['y_max_m']:.3f} mm "
          f"({result['y_max_m'] / line.diameter:.3f} D), Y_b = {1e3 * result['yb_m']:.4f} mm, "
          + _stress_text(result["stress_pa"]))
    return 0


def _simulate(args: argparse.Namespace) -> int:
    from vivgym.cli.notice import notice_if_slow
    from vivgym.lines.simulate import simulate_line

    line = _line(args, stress=True)
    with notice_if_slow("vivgym line simulate"):
        result = simulate_line(line, modes=args.modes, backend=args.backend)
    if result["band_edge"]:
        _warn_band_edge("vivgym line simulate", [line.wind_speed], len(result["modes"]))
    if args.json:
        print_json(result, indent=2)
        return 0
    print(f"{args.config}: {args.backend} on modes {result['modes'][0]}–{result['modes'][-1]} "
          f"at {line.wind_speed:g} m/s: y_max = {1e3 * result['y_max_m']:.3f} mm "
          f"({result['y_max_over_d']:.3f} D) at {result['frequency_hz']:.3f} Hz, dominant "
          f"mode {result['dominant_mode']}, Y_b = {1e3 * result['yb_m']:.4f} mm, "
          + _stress_text(result["stress_pa"])
          + f", damping ratio {result['damping_ratio']:.3g}"
          + ("" if result["steady"] else " (NOT steady: the response still changes; see "
             "docs/lines.md §8)"))
    return 0


def _warn_band_edge(command: str, winds: list[float], modes: int) -> None:
    """On standard error: the winds whose state peaks at an edge of the band of ``modes``."""
    at = ", ".join(f"{u:g}" for u in winds)
    print(f"{command}: at {at} m/s the largest mode is at an edge of the {modes}-mode band, "
          f"so the state leans on modes outside it; a wider band (--modes {modes + 4}) may "
          "settle elsewhere (docs/lines.md §10)", file=sys.stderr)


_LABELS = {"energy_balance_wave_impedance": "EBM, clamp by Z", "slowflow_rising":
           "slow flow, rising", "slowflow_falling": "slow flow, falling", "rom": "ROM"}
"""Column headings of ``vivgym line sweep``'s table."""


def _cores() -> int:
    """The cores this process may run on."""
    import os

    try:
        return max(1, min(64, len(os.sched_getaffinity(0))))
    except AttributeError:  # not on Linux
        return max(1, min(64, os.cpu_count() or 1))


def _sweep(args: argparse.Namespace) -> int:
    from pathlib import Path

    from vivgym.lines.sweep import plot_sweeps, wind_sweep

    if args.wind_min > args.wind_max:
        raise ConfigError(f"--wind-min: must be <= --wind-max ({args.wind_max:g}), got "
                          f"{args.wind_min:g}")
    line = _line(args, stress=True)
    sweep = wind_sweep(line, args.wind_min, args.wind_max, args.points, modes=args.modes,
                       models=not args.energy_balance_only, rom=args.rom,
                       progress=sys.stderr.isatty(), workers=args.workers)
    edges = sorted({u for key in ("slowflow_rising", "slowflow_falling", "rom") if key in sweep
                    for u, edge in zip(sweep["wind_speed"], sweep[key]["band_edge"],
                                       strict=True) if edge})
    if edges:
        _warn_band_edge("vivgym line sweep", edges, args.modes)
    if args.plot:
        plot_sweeps(Path(args.plot), {Path(args.config).stem: sweep}, line.diameter)
    if args.json:
        print_json(sweep, indent=2)
        return 0
    rows = sweep["energy_balance"]
    methods = [k for k in ("energy_balance_wave_impedance", "slowflow_rising",
                           "slowflow_falling", "rom") if k in sweep]
    print(f"{args.config}: amplitude against wind speed (y_max/D; energy balance"
          + "".join(f", {_LABELS[k]}" for k in methods) + "; mode: lock-in / dominant)")
    print(f"{'U [m/s]':>8} {'mode':>5} {'f_s [Hz]':>9} {'EBM y/D':>8} {'σ_a [MPa]':>10}"
          + "".join(f" {_LABELS[k]:>18}" for k in methods))
    for i, u in enumerate(sweep["wind_speed"]):
        stress = rows["stress_pa"][i]
        cells = "".join(f" {sweep[k]['y_max_over_d'][i]:>10.4f}"
                        + (f" ({sweep[k]['dominant_mode'][i]:>4})"
                           + ("  " if sweep[k]["steady"][i] else " ~")
                           if "dominant_mode" in sweep[k] else " " * 9) for k in methods)
        print(f"{u:>8.3f} {rows['mode'][i]:>5} {rows['shedding_hz'][i]:>9.3f} "
              f"{rows['y_max_over_d'][i]:>8.4f} "
              f"{'' if stress is None else f'{stress / 1e6:>10.3f}'}" + cells)
    if methods:
        print("(~: not steady within the sweep's settling time)")
    if args.plot:
        print(f"plot: {args.plot}")
    return 0


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the ``line`` subcommand and its actions."""
    parser = sub.add_parser("line", help="a real span in SI units: modes, lock-in, energy balance",
                            description=__doc__)
    actions = parser.add_subparsers(dest="action", required=True, metavar="ACTION")
    low, high = LIMITS["wind.speed"]
    p = actions.add_parser("modes", help="natural frequencies in Hz")
    p.add_argument("config", help="line file (e.g. drake_300m: configs/lines/drake_300m.yaml)")
    p.add_argument("--count", type=int_in(1, MAX_MODES), default=10,
                   help=f"number of modes, 1 to {MAX_MODES} (default 10)")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(run=_modes)
    p = actions.add_parser("lockin", help="the mode nearest to the shedding frequency")
    p.add_argument("config", help="line file")
    p.add_argument("--wind", type=float_in(low, high), default=None,
                   help=f"wind speed in m/s, {low:g} to {high:g} (default: the file's)")
    p.add_argument("--band", type=float_in(0.0, 1.0), default=0.05,
                   help="relative half-width of the listed band of modes (default 0.05)")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(run=_lockin)
    p = actions.add_parser("ebm", help="energy-balance amplitude, bending amplitude, stress")
    p.add_argument("config", help="line file")
    p.add_argument("--wind", type=float_in(low, high), default=None,
                   help=f"wind speed in m/s, {low:g} to {high:g} (default: the file's)")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.add_argument("--clamp", choices=CLAMP_MOTIONS, default=CLAMP_MOTIONS[0],
                   help="a damper's clamp moves with the undisturbed standing wave (default, "
                        "the usual form) or as the wave it reflects makes it")
    p.set_defaults(run=_ebm)
    p = actions.add_parser("simulate", help="steady vibration by the multi-mode slow flow or ROM")
    p.add_argument("config", help="line file")
    p.add_argument("--wind", type=float_in(low, high), default=None,
                   help="wind speed [m/s] (default: the line file's)")
    p.add_argument("--modes", type=int_in(1, 15), default=7,
                   help="modes around lock-in (default 7)")
    p.add_argument("--backend", choices=("slowflow", "rom"), default="slowflow",
                   help="the multi-mode slow flow (default) or the ROM")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(run=_simulate)

    p = actions.add_parser("sweep", help="lock-in mode, amplitude and stress against wind")
    p.add_argument("config", help="line file")
    p.add_argument("--wind-min", type=float_in(low, high), default=1.0,
                   help=f"lowest wind speed in m/s, {low:g} to {high:g} (default 1)")
    p.add_argument("--wind-max", type=float_in(low, high), default=7.0,
                   help=f"highest wind speed in m/s, {low:g} to {high:g} (default 7)")
    p.add_argument("--points", type=int_in(2, 1000), default=25,
                   help="wind speeds, 2 to 1000 (default 25)")
    p.add_argument("--modes", type=int_in(1, 15), default=7,
                   help="modes around lock-in of the slow flow and ROM (default 7)")
    p.add_argument("--rom", action="store_true",
                   help="add the ROM at each point, started from the rising sweep's state")
    p.add_argument("--energy-balance-only", action="store_true",
                   help="skip the dynamic models (milliseconds instead of seconds)")
    cores = _cores()
    p.add_argument("--workers", type=int_in(1, 64), default=cores,
                   help="processes for the points the slow flow starts from rest, 1 to 64 "
                        f"(default {cores}: this machine's cores)")
    p.add_argument("--plot", default=None, help="write a PNG of amplitude and stress here")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(run=_sweep)
