"""Train an algorithm over several seeds in lockstep and save one folder per seed.

``train_seeds("ppo", settings, [0, 1, 2, 3, 4], env_id, out)`` writes ``out/seed_<k>/`` for
each seed ``k``: ``policy.pt`` (:mod:`~vivgym.agents.lockstep.policy`), ``curve.json`` (its
learning curve), ``config.yaml`` (algorithm, settings, environment) and the completion marker
``run.json`` (:mod:`vivgym.agents.runs`), written last. A folder whose marker exists is a
finished seed: :func:`train_seeds` with ``resume`` trains only the seeds not finished.
"""

from __future__ import annotations

import dataclasses
import json
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import yaml

from vivgym.agents.lockstep.policy import save_seed_policy
from vivgym.agents.lockstep.ppo import PPOSettings, train_ppo
from vivgym.agents.lockstep.sac import SACSettings, train_sac
from vivgym.agents.runs import MARKER, write_atomic, write_marker
from vivgym.errors import ConfigError
from vivgym.validation import check_int, check_number

__all__ = ["ALGORITHMS", "LIMITS", "load_settings", "seed_folder", "train_seeds"]

ALGORITHMS: dict[str, tuple[type, Callable[..., dict[str, Any]]]] = {
    "ppo": (PPOSettings, train_ppo), "sac": (SACSettings, train_sac)}

LIMITS: dict[str, tuple[float, float]] = {
    "n_timesteps": (1, 1e8), "n_envs": (1, 4096), "n_steps": (1, 10_000),
    "n_epochs": (1, 100), "batch_size": (2, 1_000_000), "learning_rate": (1e-7, 1.0),
    "gamma": (0.0, 1.0), "gae_lambda": (0.0, 1.0), "clip_range": (1e-3, 10.0),
    "ent_coef": (0.0, 10.0), "vf_coef": (0.0, 100.0), "max_grad_norm": (1e-6, 1e6),
    "log_std_init": (-10.0, 2.0), "gradient_steps": (1, 1000),
    "learning_starts": (0, 1e8), "tau": (0.0, 1.0)}
"""Bounds of every numeric setting (inclusive); ``net_arch``: 1 to 4 layers of 1 to 1024."""


def load_settings(algo: str, block: dict[str, Any] | None, key: str = "settings"):
    """The validated settings of ``algo`` (its dataclass defaults, then ``block``);
    unknown keys and out-of-range values are :class:`ConfigError` naming ``key.name``."""
    if algo not in ALGORITHMS:
        raise ConfigError(f"{key}: algo must be one of {', '.join(ALGORITHMS)}, got {algo!r}")
    cls = ALGORITHMS[algo][0]
    fields = {f.name: f for f in dataclasses.fields(cls)}
    block = dict(block or {})
    values: dict[str, Any] = {}
    for name, value in block.items():
        if name not in fields:
            raise ConfigError(f"{key}.{name}: unknown {algo.upper()} setting (allowed: "
                              f"{', '.join(fields)})")
        default = fields[name].default
        if name == "net_arch":
            if (not isinstance(value, list) or not 1 <= len(value) <= 4
                    or not all(isinstance(w, int) and not isinstance(w, bool)
                               and 1 <= w <= 1024 for w in value)):
                raise ConfigError(f"{key}.net_arch: a list of 1 to 4 layer widths in "
                                  f"[1, 1024], got {value!r}")
        elif name == "activation":
            if value not in ("relu", "tanh"):
                raise ConfigError(f"{key}.activation: relu or tanh, got {value!r}")
        else:
            low, high = LIMITS[name]
            if isinstance(default, int):
                value = check_int(value, f"{key}.{name}", int(low), int(high))
            else:
                value = check_number(value, f"{key}.{name}", low, high)
        values[name] = value
    return cls(**values)


def seed_folder(root: str | Path, seed: int) -> Path:
    """The folder of training seed ``seed`` under an algorithm's folder."""
    return Path(root) / f"seed_{int(seed)}"


def _done(folder: Path) -> bool:
    return (folder / MARKER).is_file() and (folder / "policy.pt").is_file()


def train_seeds(algo: str, settings: Any, seeds: Sequence[int], env_id: str,
                root: str | Path, *, env_kwargs: dict[str, Any] | None = None,
                resume: bool = False, progress: Callable[[int], None] | None = None
                ) -> dict[str, Any]:
    """Train ``algo`` for every seed in lockstep and save the seeds' folders under ``root``.

    Parameters
    ----------
    algo : str
        ``ppo`` or ``sac``.
    settings : PPOSettings or SACSettings
        Hyperparameters (:func:`load_settings`).
    seeds : sequence of int
        Training seeds.
    env_id : str
        Registered ID to train on.
    root : path
        The algorithm's folder (``seed_<k>/`` are made in it).
    env_kwargs : dict, optional
        Keyword changes of the environment configuration.
    resume : bool
        Skip seeds whose folder is complete (an interrupted run trains the rest).
    progress : callable, optional
        Called with each update's env steps of all seeds together.

    Returns
    -------
    dict
        ``folders`` (every seed's, in order), ``trained`` (the seeds trained now),
        ``seconds`` and ``steps_per_second`` of this training (0 if nothing was left).
    """
    root = Path(root)
    root.mkdir(parents=True, exist_ok=True)
    folders = [seed_folder(root, s) for s in seeds]
    todo = [s for s, f in zip(seeds, folders, strict=True) if not (resume and _done(f))]
    record: dict[str, Any] = {"folders": folders, "trained": todo, "seconds": 0.0,
                              "steps_per_second": 0.0}
    if not todo:
        return record
    _, trainer = ALGORITHMS[algo]
    out = trainer(env_id, todo, settings, env_kwargs=env_kwargs, progress=progress)
    actor = out["model"].pi if algo == "ppo" else out["model"].actor
    config = {"algo": algo, "env_id": env_id, "env_kwargs": env_kwargs or {},
              "settings": settings.to_dict()}
    for k, seed in enumerate(todo):
        folder = seed_folder(root, seed)
        folder.mkdir(parents=True, exist_ok=True)
        (folder / MARKER).unlink(missing_ok=True)
        save_seed_policy(folder, actor, k, out["norm"], net_arch=settings.net_arch,
                         activation=getattr(settings, "activation", "relu"),
                         squash=algo == "sac", action_size=out["model"].action_size
                         if algo == "sac" else actor.out.weight.shape[2])
        curve = {"steps": out["curve"]["steps"],
                 "amplitude": [row[k] for row in out["curve"]["amplitude"]],
                 "meaning": "mean sensor amplitude A/a_ref of the training steps (the "
                            "exploring policy) per update, against env steps of this seed"}
        write_atomic(folder / "curve.json", json.dumps(curve, indent=1))
        write_atomic(folder / "config.yaml", yaml.safe_dump({**config, "seed": int(seed)},
                                                              sort_keys=False))
        write_marker(folder, "train-lockstep", algo=algo, env_id=env_id, seed=int(seed),
                     timesteps=int(settings.n_timesteps))
    record.update(seconds=out["seconds"], steps_per_second=out["steps_per_second"])
    return record
