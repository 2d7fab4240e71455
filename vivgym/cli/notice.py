"""A notice on stderr when a command runs long: numba compiles a model's kernels on its first
use (up to a minute or two for the multi-mode ones) and loads them from its disk cache after."""

from __future__ import annotations

import sys
import threading
from collections.abc import Iterator
from contextlib import contextmanager

__all__ = ["notice_if_slow"]


@contextmanager
def notice_if_slow(command: str, after: float = 5.0, enabled: bool | None = None
                   ) -> Iterator[None]:
    """Print one line on stderr if the body is still running after ``after`` seconds.

    Parameters
    ----------
    command : str
        The command's name, which starts the line.
    after : float
        Seconds of silence before the notice.
    enabled : bool, optional
        Default: stderr is a terminal (no notice in logs or pipes).
    """
    on = sys.stderr.isatty() if enabled is None else enabled

    def say() -> None:
        print(f"{command}: still running after {after:g} s (the first run of a model compiles "
              "its numba kernels, up to a minute or two, and caches them for later runs)",
              file=sys.stderr, flush=True)

    timer = threading.Timer(after, say)
    timer.daemon = True
    if on:
        timer.start()
    try:
        yield
    finally:
        timer.cancel()
