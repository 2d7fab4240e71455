"""Run folders that are never half-written: a completion marker, checked by every reader.

A run (``vivgym train``, ``vivgym main``) writes into its folder and, last of all, the marker
``run.json`` (atomically: written beside, then renamed). A folder without the marker is an
interrupted run, or one still running, and every reader refuses it by name. A folder that
holds anything is not written into unless asked: ``overwrite`` empties it first, ``resume``
removes the marker first (the run is incomplete until it finishes again). Checkpoints are
written as pairs: the normalisation statistics first, then the model, each to a temporary name
renamed into place, so that a checkpoint's ``.zip`` always has its statistics beside it.
"""

from __future__ import annotations

import json
import os
import shutil
import time
from pathlib import Path
from typing import Any

from vivgym.errors import ConfigError

__all__ = ["MARKER", "check_complete", "open_run", "write_atomic", "write_marker"]

MARKER = "run.json"
"""Name of the completion marker in a finished run folder."""


def write_atomic(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` by a temporary file renamed into place."""
    tmp = path.with_name(f".{path.name}.tmp-{os.getpid()}")
    with open(tmp, "w") as handle:
        handle.write(text)
        handle.flush()
        os.fsync(handle.fileno())
    os.replace(tmp, path)


def open_run(folder: str | Path, *, overwrite: bool = False, resume: bool = False,
             key: str = "--run-dir") -> Path:
    """Prepare ``folder`` for a run, before any compute; returns it.

    Parameters
    ----------
    folder : path
        The run folder (created if missing).
    overwrite : bool
        Empty a non-empty folder first.
    resume : bool
        Continue in a non-empty folder: its marker is removed first.
    key : str
        Name of the argument, for messages.

    Raises
    ------
    ConfigError
        If the folder is not empty and neither flag is given, if both are, or if it cannot be
        created or written.
    """
    run = Path(folder)
    if overwrite and resume:
        raise ConfigError(f"{key}: give --overwrite or --resume, not both")
    if run.exists() and not run.is_dir():
        raise ConfigError(f"{key}: {run} exists and is not a folder")
    if run.is_dir() and any(run.iterdir()):
        state = "a complete run" if (run / MARKER).is_file() else "an incomplete run"
        if overwrite:
            shutil.rmtree(run)
        elif resume:
            (run / MARKER).unlink(missing_ok=True)
        else:
            raise ConfigError(f"{key}: {run} already holds {state}; choose another folder, "
                              "or pass --overwrite (replace it) or --resume (continue it)")
    try:
        run.mkdir(parents=True, exist_ok=True)
        probe = run / f".write-test-{os.getpid()}"
        probe.write_text("")
        probe.unlink()
    except OSError as exc:
        raise ConfigError(f"{key}: cannot write to {run} ({exc.strerror})") from None
    return run


def write_marker(folder: str | Path, kind: str, **info: Any) -> Path:
    """Mark ``folder`` complete (last step of a run): ``run.json`` with ``kind`` and ``info``."""
    path = Path(folder) / MARKER
    record = {"complete": True, "kind": kind,
              "finished": time.strftime("%Y-%m-%dT%H:%M:%S%z"), **info}
    write_atomic(path, json.dumps(record, indent=2, default=str) + "\n")
    return path


def check_complete(folder: str | Path, kind: str, key: str = "run") -> dict[str, Any]:
    """The marker of a complete run of ``kind``, or a :class:`ConfigError` naming the folder."""
    run = Path(folder)
    if not run.is_dir():
        raise ConfigError(f"{key}: {run}: no such run folder")
    path = run / MARKER
    if not path.is_file():
        raise ConfigError(f"{key}: {run}: not a complete run (no {MARKER}: interrupted, still "
                          "running, or not a run folder); rerun with --resume or --overwrite")
    try:
        record = json.loads(path.read_text())
    except (OSError, ValueError) as exc:
        raise ConfigError(f"{key}: {path}: unreadable marker ({exc})") from None
    if record.get("kind") != kind or record.get("complete") is not True:
        raise ConfigError(f"{key}: {run}: a {record.get('kind')!r} run, not a complete "
                          f"{kind!r} run")
    return record
