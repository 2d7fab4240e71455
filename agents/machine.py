"""Where a run ran and how long each stage took: the facts every report states."""

from __future__ import annotations

import os
import platform
import time
from collections.abc import Iterator
from contextlib import contextmanager
from importlib import metadata
from typing import Any

__all__ = ["LIBRARIES", "Stopwatch", "machine"]

LIBRARIES = ("vivgym", "numpy", "scipy", "numba", "torch", "gymnasium", "stable-baselines3")


def _processor() -> str:
    try:
        with open("/proc/cpuinfo") as handle:
            for line in handle:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def machine() -> dict[str, Any]:
    """Processor, core counts, operating system, Python and library versions."""
    versions = {}
    for name in LIBRARIES:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = None
    try:
        usable = len(os.sched_getaffinity(0))
    except AttributeError:
        usable = os.cpu_count()
    return {"processor": _processor(), "architecture": platform.machine(),
            "cores": os.cpu_count(), "usable_cores": usable,
            "system": f"{platform.system()} {platform.release()}",
            "python": platform.python_version(), "libraries": versions}


class Stopwatch:
    """Wall time of named stages (``with watch("train PPO"): ...``) and of the whole."""

    def __init__(self) -> None:
        self.started = time.perf_counter()
        self.stages: dict[str, float] = {}

    @contextmanager
    def __call__(self, stage: str) -> Iterator[None]:
        t0 = time.perf_counter()
        try:
            yield
        finally:
            self.stages[stage] = self.stages.get(stage, 0.0) + time.perf_counter() - t0

    @property
    def total(self) -> float:
        return time.perf_counter() - self.started
