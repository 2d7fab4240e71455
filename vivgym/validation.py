"""Validation at the boundary: one set of checks for every configuration and argument.

Every check raises :class:`~vivgym.errors.ConfigError` with a message that starts with the
dotted key (``"env.actuation.rate_limit: must be in (0, 1], got 2"``), so that a user knows
which line to fix. Parameter sets, environment configurations, wind scenarios, training specs
and the main job all validate through these functions.
"""

from __future__ import annotations

import math
import os
from collections.abc import Mapping, Sequence
from dataclasses import asdict
from pathlib import Path
from typing import Any

from vivgym.errors import ConfigError, shown
from vivgym.expressions import evaluate_number

__all__ = [
    "check_choice",
    "check_flag",
    "check_int",
    "check_keys",
    "check_mapping",
    "check_number",
    "check_output_dir",
    "check_output_file",
    "interval_text",
    "with_defaults",
]


def interval_text(low: float | None, high: float | None, *, low_open: bool = False,
                  high_open: bool = False) -> str:
    """The interval ``[low, high]`` as text (``None``: unbounded, open)."""
    def text(x: float) -> str:
        return str(x) if isinstance(x, int) else f"{x:g}"

    left = "-inf" if low is None else text(low)
    right = "inf" if high is None else text(high)
    return (f"{'(' if low is None or low_open else '['}{left}, {right}"
            f"{')' if high is None or high_open else ']'}")


def check_number(value: object, key: str, low: float | None = None, high: float | None = None,
                 *, low_open: bool = False, high_open: bool = False,
                 expressions: bool = True) -> float:
    """``value`` as a finite float in the interval, else a :class:`ConfigError` naming ``key``.

    Parameters
    ----------
    value : object
        A number, or an arithmetic string of numbers, ``pi`` and ``e``
        (:func:`vivgym.expressions.evaluate_number`); booleans are refused.
    key : str
        Dotted path of the key, for the message.
    low, high : float, optional
        Bounds (``None``: unbounded).
    low_open, high_open : bool
        Whether the bound itself is excluded.
    expressions : bool
        Accept arithmetic strings (configuration files); ``False`` for values already parsed
        (a dataclass field must hold a number).
    """
    if not expressions and isinstance(value, str):
        raise ConfigError(f"{key}: expected a number, got {shown(value)}")
    number = evaluate_number(value, key)
    if not math.isfinite(number):
        raise ConfigError(f"{key}: must be finite, got {shown(value)}")
    bad_low = low is not None and (number <= low if low_open else number < low)
    bad_high = high is not None and (number >= high if high_open else number > high)
    if bad_low or bad_high:
        interval = interval_text(low, high, low_open=low_open, high_open=high_open)
        raise ConfigError(f"{key}: must be in {interval}, got {shown(value)}")
    return number


def check_int(value: object, key: str, low: int = 1, high: int | None = None) -> int:
    """``value`` as an integer in ``[low, high]`` (booleans and floats are refused)."""
    allowed = f"in {interval_text(low, high)}" if high is not None else f">= {low}"
    if isinstance(value, bool) or not isinstance(value, int):
        raise ConfigError(f"{key}: must be an integer {allowed}, got {shown(value)}")
    if value < low or (high is not None and value > high):
        raise ConfigError(f"{key}: must be an integer {allowed}, got {shown(value)}")
    return value


def check_choice(value: object, key: str, allowed: Sequence[str]) -> str:
    """``value`` if it is one of ``allowed``."""
    if value not in allowed:
        raise ConfigError(f"{key}: must be one of {', '.join(allowed)}, got {shown(value)}")
    return str(value)


def check_flag(value: object, key: str) -> bool:
    """``value`` if it is a boolean (YAML ``true``/``false``)."""
    if not isinstance(value, bool):
        raise ConfigError(f"{key}: must be true or false, got {shown(value)}")
    return value


def check_mapping(data: object, key: str) -> Mapping[str, Any]:
    """``data`` if it is a mapping (a YAML block)."""
    if not isinstance(data, Mapping):
        raise ConfigError(f"{key}: expected a mapping, got {type(data).__name__}")
    return data


def check_keys(data: Mapping[str, Any], key: str, required: Sequence[str] = (),
               optional: Sequence[str] = ()) -> None:
    """Unknown keys of ``data`` and missing required ones are errors (``key``: its path)."""
    allowed = set(required) | set(optional)
    prefix = f"{key}." if key else ""
    for name in data:
        if name not in allowed:
            raise ConfigError(f"{prefix}{name}: unknown key (allowed: "
                              f"{', '.join(sorted(allowed))})")
    for name in required:
        if name not in data:
            raise ConfigError(f"{prefix}{name}: missing required key")


def with_defaults(cls: type, data: Mapping[str, Any], key: str) -> dict[str, Any]:
    """``data`` over the dataclass ``cls``'s defaults; unknown keys are errors."""
    check_keys(data, key, optional=tuple(cls.__dataclass_fields__))
    return {**asdict(cls()), **data}


def check_output_dir(path: str | Path, key: str) -> Path:
    """A folder that outputs can be written to: created if missing (before any compute, so that
    a bad path fails at once, not after the work)."""
    folder = Path(path)
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ConfigError(f"{key}: cannot create {folder} ({exc.strerror})") from None
    if not folder.is_dir() or not os.access(folder, os.W_OK | os.X_OK):
        raise ConfigError(f"{key}: {folder} is not a writable folder")
    return folder


def check_output_file(path: str | Path, key: str) -> Path:
    """A file path whose folder is writable (created if missing) and that is not a folder."""
    file = Path(path)
    if file.is_dir():
        raise ConfigError(f"{key}: {file} is a folder, expected a file name")
    if file.exists() and not os.access(file, os.W_OK):
        raise ConfigError(f"{key}: {file} exists and is not writable")
    check_output_dir(file.parent, key)
    return file
