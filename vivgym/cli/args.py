"""Argument types with stated bounds, the one-line error parser and valid-JSON output.

Every count, seed, time and repeat of the command line goes through :func:`int_in` or
:func:`float_in`, so that a value whose cost grows without bound (``modes --count 100000``,
``simulate --duration 1e300``) is refused before any work, as ``vivgym <cmd>: error: ...`` and
exit status 2. :func:`dumps` writes strict JSON: a non-finite number becomes ``null`` and the
output gains a ``"notes"`` list saying which value it was and why.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Callable
from typing import Any, NoReturn

import numpy as np

__all__ = ["MAX_SEED", "OneLineParser", "dumps", "finite_json", "float_in", "int_in"]

MAX_SEED = 2**31 - 1
"""Largest seed accepted (NumPy and Gymnasium take seeds in ``[0, 2**32)``; a range of
episode seeds starting at ``MAX_SEED`` still fits)."""


class OneLineParser(argparse.ArgumentParser):
    """An :class:`argparse.ArgumentParser` whose errors are one line: ``prog: error: ...``
    (the usage is left out; ``--help`` still shows it), exit status 2."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: error: {message}\n")


def int_in(low: int, high: int) -> Callable[[str], int]:
    """An argparse type: an integer in ``[low, high]``."""

    def parse(text: str) -> int:
        try:
            if len(text) > 30:
                raise ValueError
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"must be an integer in [{low}, {high}], got "
                                             f"{text[:30]!r}") from None
        if not low <= value <= high:
            raise argparse.ArgumentTypeError(f"must be an integer in [{low}, {high}], got "
                                             f"{value}")
        return value

    parse.__name__ = "integer"
    return parse


def float_in(low: float, high: float, *, low_open: bool = False) -> Callable[[str], float]:
    """An argparse type: a finite number in ``[low, high]`` (``(low, high]`` if
    ``low_open``)."""
    interval = f"{'(' if low_open else '['}{low:g}, {high:g}]"

    def parse(text: str) -> float:
        try:
            if len(text) > 40:
                raise ValueError
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"must be a number in {interval}, got "
                                             f"{text[:40]!r}") from None
        if not math.isfinite(value) or value > high or value < low \
                or (low_open and value == low):
            raise argparse.ArgumentTypeError(f"must be a number in {interval}, got {text!r}")
        return value

    parse.__name__ = "number"
    return parse


def finite_json(value: Any, notes: list[str], path: str = "") -> Any:
    """``value`` as plain JSON data: NumPy scalars and arrays converted, every non-finite
    number replaced by ``None`` with a line in ``notes`` naming its path."""
    if isinstance(value, dict):
        return {str(k): finite_json(v, notes, f"{path}.{k}" if path else str(k))
                for k, v in value.items()}
    if isinstance(value, list | tuple | np.ndarray):
        return [finite_json(v, notes, f"{path}[{i}]") for i, v in enumerate(value)]
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        notes.append(f"{path or 'value'}: {value} (not finite; written as null)")
        return None
    return value


def dumps(data: dict[str, Any], **kwargs: Any) -> str:
    """Strict JSON of ``data`` (:func:`finite_json`; ``allow_nan=False``)."""
    notes: list[str] = []
    clean = finite_json(data, notes)
    if notes:
        existing = clean.get("notes")
        existing = existing if isinstance(existing, list) else [] if existing is None \
            else [existing]
        clean["notes"] = [*existing, *notes]
    return json.dumps(clean, allow_nan=False, **kwargs)


def print_json(data: dict[str, Any], **kwargs: Any) -> None:
    """Print :func:`dumps` of ``data`` to standard output."""
    print(dumps(data, **kwargs), file=sys.stdout)
