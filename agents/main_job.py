"""The main job: does an adaptive damper pay, and can an RL agent learn to be one?

``vivgym main [configs/main.yaml]``: (1) the best fixed setting on the slow flow and an
independent grid check of it, (2) PPO and SAC trained on the slow flow over every training
seed of ``seeds``, in lockstep (:mod:`vivgym.agents.lockstep`; one folder per agent and
seed), (3) every policy — fixed nominal, best fixed, oracle adaptive, random, and every seed
of PPO and SAC — on the same seeded wind episodes on the slow flow and on the ROM, (4) the
report (``report.md``, ``report.json``, PNGs: :mod:`vivgym.agents.report`) with the
aggregates over seeds, the wall time of each stage and the machine, in the output folder
with the resolved configuration beside it.
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from vivgym.agents.runs import open_run, write_marker
from vivgym.errors import ConfigError
from vivgym.resources import MAIN_CONFIG, resolve_config_path
from vivgym.yamlio import load_yaml

__all__ = ["MAIN_CONFIG", "load_main_config", "run_main"]

SLOW_ID, ROM_ID = "vivgym/ConductorVIVSlowFlow-v0", "vivgym/ConductorVIV-v0"
BACKENDS = {SLOW_ID: "slowflow", ROM_ID: "rom"}
_DEFAULTS: dict[str, Any] = {
    "scenario": "adaptive", "output": "results/main", "seeds": [0, 1, 2, 3, 4],
    "agents": [{"algo": "ppo"}, {"algo": "sac"}],
    "best_fixed": {"episodes": 16, "seed": 5000, "grid": 9, "budget": 120, "check_points": 11},
    "evaluation": {"episodes": 10, "seed": 1000},
    "oracle": {"horizon": 2000.0, "frequency_points": 17, "damping_points": 3},
    "statistics": {"level": 0.95, "resamples": 2000, "seed": 0},
}


_LIMITS: dict[str, tuple[int | float, int | float]] = {
    "best_fixed.episodes": (1, 1000), "best_fixed.seed": (0, 2**31 - 1),
    "best_fixed.grid": (1, 101), "best_fixed.budget": (1, 10_000),
    "best_fixed.check_points": (1, 101),
    "evaluation.episodes": (2, 10_000), "evaluation.seed": (0, 2**31 - 1),
    "oracle.horizon": (1.0, 1.0e5), "oracle.frequency_points": (1, 101),
    "oracle.damping_points": (1, 101),
    "statistics.level": (0.5, 0.999), "statistics.resamples": (100, 1_000_000),
    "statistics.seed": (0, 2**31 - 1),
}
"""Bounds of every number of the main config (counts cost time linearly, the grids
quadratically; seeds are NumPy's). ``evaluation.episodes`` starts at 2 for the intervals;
``seeds``: 1 to 100 distinct training seeds in ``[0, 2**31 - 1]``."""


def load_main_config(path: str | Path | None = None, **changes: Any) -> dict[str, Any]:
    """The validated main-job configuration (defaults, then the file, then ``changes``).

    Everything is checked here, before any compute: every key and number (bounds in
    :data:`_LIMITS`), the scenario (an environment config), the training seeds and every
    agent's settings (:func:`vivgym.agents.lockstep.train.load_settings`).
    """
    from vivgym.agents.lockstep.train import load_settings
    from vivgym.envs.config import load_env_config
    from vivgym.validation import check_int, check_number

    data: dict[str, Any] = json.loads(json.dumps(_DEFAULTS))
    source = resolve_config_path(path or MAIN_CONFIG)
    given = load_yaml(source)
    given = {} if given is None else given
    if not isinstance(given, dict):
        raise ConfigError(f"{source}: expected a mapping of keys, got {type(given).__name__}")
    try:
        for key, value in {**given, **changes}.items():
            if key not in _DEFAULTS:
                raise ConfigError(f"{key}: unknown key (allowed: {', '.join(sorted(_DEFAULTS))})")
            if isinstance(_DEFAULTS[key], dict):
                if not isinstance(value, dict):
                    raise ConfigError(f"{key}: expected a mapping")
                for sub in value:
                    if sub not in _DEFAULTS[key]:
                        raise ConfigError(f"{key}.{sub}: unknown key (allowed: "
                                          f"{', '.join(sorted(_DEFAULTS[key]))})")
                data[key].update(value)
            else:
                data[key] = value
        for name, (low, high) in _LIMITS.items():
            group, _, leaf = name.rpartition(".")
            holder = data[group] if group else data
            if isinstance(low, int):
                holder[leaf] = check_int(holder[leaf], name, low, int(high))
            else:
                holder[leaf] = check_number(holder[leaf], name, low, high)
        seeds = data["seeds"]
        if not isinstance(seeds, list) or not 1 <= len(seeds) <= 100:
            raise ConfigError(f"seeds: a list of 1 to 100 training seeds, got {seeds!r}")
        data["seeds"] = [check_int(s, f"seeds[{i}]", 0, 2**31 - 1) for i, s in enumerate(seeds)]
        if len(set(data["seeds"])) != len(seeds):
            raise ConfigError(f"seeds: must be distinct, got {seeds}")
        for key in ("scenario", "output"):
            if not isinstance(data[key], str) or not data[key]:
                raise ConfigError(f"{key}: expected a non-empty string, got {data[key]!r}")
        try:
            load_env_config(data["scenario"])
        except ConfigError as exc:
            raise ConfigError(f"scenario: {exc}") from None
        if not isinstance(data["agents"], list):
            raise ConfigError("agents: expected a list of {algo: ppo|sac, settings: {...}}")
        names = []
        for i, agent in enumerate(data["agents"]):
            if not isinstance(agent, dict) or "algo" not in agent \
                    or set(agent) - {"algo", "settings"}:
                raise ConfigError(f"agents[{i}]: expected {{algo: ppo|sac, settings: "
                                  f"{{...}} (optional)}}")
            settings = agent.get("settings") or {}
            if not isinstance(settings, dict):
                raise ConfigError(f"agents[{i}].settings: expected a mapping")
            load_settings(agent["algo"], settings, f"agents[{i}].settings")
            agent["settings"] = settings
            names.append(agent["algo"])
        if len(set(names)) != len(names):
            raise ConfigError(f"agents: each algorithm once, got {names}")
    except ConfigError as exc:
        raise ConfigError(f"{source}: {exc}") from None
    data["source"] = str(source)
    return data


def _say(message: str) -> None:
    print(f"[{time.strftime('%H:%M:%S')}] {message}", flush=True)


def _bar(total: int, desc: str, progress: bool):
    from tqdm import tqdm

    return tqdm(total=total, desc=desc, disable=not progress, unit="step", unit_scale=True,
                leave=False, mininterval=1.0)


def run_main(config: str | Path | None = None, *, progress: bool = True,
             argv: list[str] | None = None, overwrite: bool = False, resume: bool = False,
             **changes: Any) -> Path:
    """Run the main job; returns the report's path (module docstring).

    The output folder must be empty or new unless ``overwrite`` (replace it) or ``resume``
    (keep every training seed already finished there and train only the others); it is
    complete when its marker ``run.json`` is written, after the report
    (:mod:`vivgym.agents.runs`).
    """
    from vivgym.agents.baselines import (
        FixedPolicy,
        OracleAdaptive,
        RandomPolicy,
        best_fixed_setting,
        grid_check,
    )
    from vivgym.agents.evaluate import evaluate_groups
    from vivgym.agents.lockstep.policy import SeedPolicies
    from vivgym.agents.lockstep.train import load_settings, train_seeds
    from vivgym.agents.machine import Stopwatch, machine
    from vivgym.agents.report import write_report

    cfg = load_main_config(config, **changes)
    out = open_run(cfg["output"], overwrite=overwrite, resume=resume, key="output")
    watch = Stopwatch()
    (out / "config.yaml").write_text(yaml.safe_dump(cfg, sort_keys=False))
    (out / "command.txt").write_text(" ".join(argv if argv is not None else sys.argv) + "\n")
    env_kwargs = {"config": cfg["scenario"]}
    context: dict[str, Any] = {"scenario file": str(resolve_config_path(cfg["scenario"],
                                                                          "envs"))}

    bf = cfg["best_fixed"]
    seeds = np.arange(bf["seed"], bf["seed"] + bf["episodes"])
    _say(f"best fixed setting on the slow flow ({bf['budget']} evaluations of "
         f"{bf['episodes']} episodes; the first call compiles the kernels)")
    with watch("best fixed (with compilation of the slow-flow kernels)"):
        best = best_fixed_setting(SLOW_ID, seeds=seeds, env_kwargs=env_kwargs,
                                  grid=bf["grid"], budget=bf["budget"])
        check = grid_check(SLOW_ID, best["setting"], seeds=seeds, env_kwargs=env_kwargs,
                           points=bf["check_points"])
    (out / "best_fixed.json").write_text(json.dumps({**best, "check": check}, indent=2,
                                                    default=lambda v: np.asarray(v).tolist()))
    context["best fixed"] = {"setting": np.round(best["setting"], 4).tolist(),
                             "expected cost (mean A/a_ref)": best["cost"],
                             "optimiser": best["optimiser"],
                             "evaluations": best["evaluations"],
                             "episodes per evaluation": f"{bf['episodes']} (seeds "
                                                        f"{seeds[0]}–{seeds[-1]})"}
    context["grid check of best fixed"] = {
        "grid": f"{bf['check_points']} x {bf['check_points']} shared settings",
        "best grid setting": np.round(check["grid_setting"], 3).tolist(),
        "grid cost": check["grid_cost"], "best-fixed cost": check["best_cost"],
        "grid better by": f"{100 * check['improvement']:.2f} % (must be <= 1 %)"}
    _say(f"  best fixed {np.round(best['setting'], 3).tolist()}: cost {best['cost']:.4f}; "
         f"grid check: {100 * check['improvement']:+.2f} %")

    training: dict[str, dict[str, Any]] = {}
    for agent in cfg["agents"]:
        algo = agent["algo"]
        settings = load_settings(algo, agent["settings"])
        name = algo.upper()
        _say(f"training {name} on {SLOW_ID}: {len(cfg['seeds'])} seeds "
             f"{cfg['seeds']} in lockstep, {settings.n_timesteps} steps each, "
             f"{settings.n_envs} copies each")
        bar = _bar(settings.n_timesteps * len(cfg["seeds"]), name, progress)
        with watch(f"train {name} ({len(cfg['seeds'])} seeds)"):
            record = train_seeds(algo, settings, cfg["seeds"], SLOW_ID, out / algo,
                                 env_kwargs=env_kwargs, resume=resume, progress=bar.update)
        bar.close()
        training[name] = {"folders": record["folders"], "settings": settings.to_dict(),
                          "seeds trained now": record["trained"],
                          "env steps per second (all seeds)": round(record["steps_per_second"])}
        _say(f"  {name}: {len(record['trained'])} seeds trained in {record['seconds']:.0f} s "
             f"({record['steps_per_second']:,.0f} env steps/s)")

    ev = cfg["evaluation"]
    episode_seeds = list(range(ev["seed"], ev["seed"] + ev["episodes"]))
    import gymnasium as gym

    import vivgym  # noqa: F401

    probe = gym.make_vec(SLOW_ID, num_envs=1, vectorization_mode="vector_entry_point",
                         **env_kwargs).unwrapped
    nominal = probe.engine.nominal_settings
    m = probe.single_action_space.shape[0]
    results: dict[str, list] = {}
    for env_id, backend in BACKENDS.items():
        _say(f"evaluating on {env_id}: {len(episode_seeds)} episodes per policy and seed")
        stage = f"evaluate on {backend}" + (" (with compilation of the ROM kernels)"
                                            if backend == "rom" else "")
        with watch(stage):
            runs = []
            for policy in (FixedPolicy(nominal, name="fixed nominal"),
                           FixedPolicy(best["setting"], name="best fixed"),
                           OracleAdaptive(**cfg["oracle"]), RandomPolicy(m, seed=0)):
                runs += evaluate_groups(policy, env_id, episode_seeds, env_kwargs=env_kwargs)
            for name, record in training.items():
                agents = SeedPolicies.load(record["folders"], name=name)
                groups = evaluate_groups(agents, env_id, episode_seeds, groups=agents.groups,
                                         names=[name] * agents.groups, env_kwargs=env_kwargs)
                runs.append(groups)
            results[env_id] = runs
    context["evaluation"] = {"episode seeds": f"{episode_seeds[0]}–{episode_seeds[-1]}",
                             "oracle": cfg["oracle"]}
    with watch("report"):
        report = write_report(out, results, scenario=cfg["scenario"], context=context,
                              training=training, seeds=cfg["seeds"],
                              statistics=cfg["statistics"], watch=watch, machine=machine())
    write_marker(out, "main", report=report.name, seconds=round(watch.total, 1))
    _say(f"report: {report} ({watch.total:.0f} s in all)")
    for line in report.read_text().splitlines():
        if line.startswith(("- MET", "- MISSED")):
            print("  " + line[2:], flush=True)
    return report
