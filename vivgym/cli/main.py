"""The ``vivgym`` command line: ``vivgym modes | simulate | frc | compare | figure | bench |
train | evaluate | main | sweep | line``."""

from __future__ import annotations

import argparse
import contextlib
import os
import sys
from collections.abc import Sequence

from vivgym.errors import ConfigError

__all__ = ["build_parser", "main"]


def build_parser() -> argparse.ArgumentParser:
    """The argument parser with one subcommand per module of :mod:`vivgym.cli`."""
    from vivgym.cli import agents, bench, compare, figure, frc, line, modes, simulate
    from vivgym.cli.args import OneLineParser

    parser = OneLineParser(
        prog="vivgym",
        description="Conductor-absorber-wake model: linear modes, ROM simulation, "
                    "frequency-response curves, benchmarks; RL agents and baselines.")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for module in (modes, simulate, frc, compare, figure, bench, line):
        module.add_parser(sub)
    agents.add_parsers(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``vivgym`` console script; returns the exit status."""
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # a usage error (one line on stderr, see OneLineParser) or --help
        return exc.code if isinstance(exc.code, int) else 2
    args.argv = ["vivgym", *(sys.argv[1:] if argv is None else list(argv))]
    try:
        return int(args.run(args) or 0)
    except ConfigError as exc:
        print(f"vivgym {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except ValueError as exc:
        print(f"vivgym {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # the reader went away (``vivgym line modes ... | head``)
        _silence_stdout()
        return 141  # a shell's status for a writer stopped by SIGPIPE (128 + 13)
    except OSError as exc:  # a file named on the command line that cannot be read/written
        where = f"{exc.filename}: " if exc.filename else ""
        print(f"vivgym {args.command}: error: {where}{exc.strerror or exc}", file=sys.stderr)
        return 2


def _silence_stdout() -> None:
    """Point standard output at the null device, so that the interpreter's flush at exit
    does not meet the closed pipe again."""
    # no file descriptor to point (a test's capture): nothing to flush there either
    with contextlib.suppress(OSError, ValueError, AttributeError):
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
