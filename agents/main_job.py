"""The main job: does an adaptive damper pay, and can an RL agent learn to be one?

``vivgym main [configs/main.yaml]``: (1) the best fixed setting on the slow flow and an
independent grid check of it, (2) PPO and SAC trained on the slow flow, (3) every policy —
fixed nominal, best fixed, oracle adaptive, random, PPO, SAC — on the same seeded wind
episodes on the slow flow and on the ROM, (4) the report (``report.md``, ``report.json``,
PNGs) in the output folder, with the resolved configuration beside it.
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
_DEFAULTS: dict[str, Any] = {
    "scenario": "adaptive", "output": "results/main", "seed": 0,
    "agents": [{"config": "ppo"}, {"config": "sac"}],
    "best_fixed": {"episodes": 16, "seed": 5000, "grid": 9, "budget": 120, "check_points": 11},
    "evaluation": {"episodes": 10, "seed": 1000},
    "oracle": {"horizon": 2000.0, "frequency_points": 17, "damping_points": 3},
}


_LIMITS: dict[str, tuple[int | float, int | float]] = {
    "seed": (0, 2**31 - 1),
    "best_fixed.episodes": (1, 1000), "best_fixed.seed": (0, 2**31 - 1),
    "best_fixed.grid": (1, 101), "best_fixed.budget": (1, 10_000),
    "best_fixed.check_points": (1, 101),
    "evaluation.episodes": (2, 10_000), "evaluation.seed": (0, 2**31 - 1),
    "oracle.horizon": (1.0, 1.0e5), "oracle.frequency_points": (1, 101),
    "oracle.damping_points": (1, 101),
}
"""Bounds of every number of the main config (counts cost time linearly, the grids
quadratically; seeds are NumPy's). ``evaluation.episodes`` starts at 2 for the intervals."""


def load_main_config(path: str | Path | None = None, **changes: Any) -> dict[str, Any]:
    """The validated main-job configuration (defaults, then the file, then ``changes``).

    Everything is checked here, before any compute: every key and number (bounds in
    :data:`_LIMITS`), the scenario (an environment config) and every agent spec, loaded with
    its overrides exactly as :func:`run_main` will train it.
    """
    from vivgym.agents.train import load_train_spec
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
        for key in ("scenario", "output"):
            if not isinstance(data[key], str) or not data[key]:
                raise ConfigError(f"{key}: expected a non-empty string, got {data[key]!r}")
        try:
            load_env_config(data["scenario"])
        except ConfigError as exc:
            raise ConfigError(f"scenario: {exc}") from None
        if not isinstance(data["agents"], list):
            raise ConfigError("agents: expected a list of {config: NAME, n_timesteps: N}")
        for i, agent in enumerate(data["agents"]):
            if not isinstance(agent, dict) or "config" not in agent \
                    or set(agent) - {"config", "n_timesteps"}:
                raise ConfigError(f"agents[{i}]: expected {{config: NAME, n_timesteps: N "
                                  f"(optional)}}")
            try:
                load_train_spec(agent["config"], SLOW_ID, **_agent_overrides(data, agent))
            except ConfigError as exc:
                raise ConfigError(f"agents[{i}]: {exc}") from None
    except ConfigError as exc:
        raise ConfigError(f"{source}: {exc}") from None
    data["source"] = str(source)
    return data


def _agent_overrides(cfg: dict[str, Any], agent: dict[str, Any]) -> dict[str, Any]:
    """The overrides :func:`run_main` applies to an agent spec."""
    overrides: dict[str, Any] = {"env_kwargs": {"config": cfg["scenario"]}}
    if "n_timesteps" in agent:
        overrides["n_timesteps"] = agent["n_timesteps"]
    return overrides


def _say(message: str) -> None:
    print(f"[{time.strftime('%H:%M:%S')}] {message}", flush=True)


def run_main(config: str | Path | None = None, *, progress: bool = True,
             argv: list[str] | None = None, overwrite: bool = False, **changes: Any) -> Path:
    """Run the main job; returns the report's path (module docstring).

    The output folder must be empty or new unless ``overwrite``; it is complete when its
    marker ``run.json`` is written, after the report (:mod:`vivgym.agents.runs`).
    """
    from tqdm import tqdm

    from vivgym.agents.baselines import (
        FixedPolicy,
        OracleAdaptive,
        RandomPolicy,
        best_fixed_setting,
        grid_check,
    )
    from vivgym.agents.evaluate import evaluate_policy
    from vivgym.agents.report import write_report
    from vivgym.agents.train import load_agent, load_train_spec, train

    cfg = load_main_config(config, **changes)
    out = open_run(cfg["output"], overwrite=overwrite, key="output")
    (out / "config.yaml").write_text(yaml.safe_dump(cfg, sort_keys=False))
    (out / "command.txt").write_text(" ".join(argv if argv is not None else sys.argv) + "\n")
    env_kwargs = {"config": cfg["scenario"]}
    context: dict[str, Any] = {"scenario file": str(resolve_config_path(cfg["scenario"],
                                                                          "envs"))}
    started = time.perf_counter()

    bf = cfg["best_fixed"]
    seeds = np.arange(bf["seed"], bf["seed"] + bf["episodes"])
    _say(f"best fixed setting on the slow flow ({bf['budget']} evaluations of "
         f"{bf['episodes']} episodes)")
    t0 = time.perf_counter()
    best = best_fixed_setting(SLOW_ID, seeds=seeds, env_kwargs=env_kwargs, grid=bf["grid"],
                              budget=bf["budget"])
    check = grid_check(SLOW_ID, best["setting"], seeds=seeds, env_kwargs=env_kwargs,
                       points=bf["check_points"])
    (out / "best_fixed.json").write_text(json.dumps({**best, "check": check}, indent=2,
                                                    default=lambda v: np.asarray(v).tolist()))
    context["best fixed"] = {"setting": np.round(best["setting"], 4).tolist(),
                             "expected cost (mean A/a_ref)": best["cost"],
                             "optimiser": best["optimiser"],
                             "evaluations": best["evaluations"],
                             "episodes per evaluation": f"{bf['episodes']} (seeds "
                                                        f"{seeds[0]}–{seeds[-1]})",
                             "seconds": round(time.perf_counter() - t0, 1)}
    context["grid check of best fixed"] = {
        "grid": f"{bf['check_points']} x {bf['check_points']} shared settings",
        "best grid setting": np.round(check["grid_setting"], 3).tolist(),
        "grid cost": check["grid_cost"], "best-fixed cost": check["best_cost"],
        "grid better by": f"{100 * check['improvement']:.2f} % (must be <= 1 %)"}
    _say(f"  best fixed {np.round(best['setting'], 3).tolist()}: cost {best['cost']:.4f}; "
         f"grid check: {100 * check['improvement']:+.2f} %")

    agents = []
    for agent in cfg["agents"]:
        spec = load_train_spec(agent["config"], SLOW_ID, **_agent_overrides(cfg, agent))
        run_dir = out / spec.algo
        _say(f"training {spec.algo.upper()} on {SLOW_ID}: {spec.n_timesteps} steps, "
             f"{spec.n_envs} envs")
        t0 = time.perf_counter()
        train(spec, run_dir, seed=int(cfg["seed"]), progress=progress)
        seconds = time.perf_counter() - t0
        context[f"{spec.algo.upper()} training"] = {
            "steps": spec.n_timesteps, "seconds": round(seconds, 1),
            "hyperparameters": spec.source, "run folder": str(run_dir)}
        _say(f"  {spec.algo.upper()} trained in {seconds / 60:.1f} min")
        agents.append(load_agent(run_dir))

    ev = cfg["evaluation"]
    episode_seeds = list(range(ev["seed"], ev["seed"] + ev["episodes"]))
    import gymnasium as gym

    import vivgym  # noqa: F401

    probe = gym.make(SLOW_ID, **env_kwargs).unwrapped
    m = probe.action_space.shape[0]
    results = {}
    for env_id in (SLOW_ID, ROM_ID):
        policies = [FixedPolicy(probe.engine.nominal_settings, name="fixed nominal"),
                    FixedPolicy(best["setting"], name="best fixed"),
                    OracleAdaptive(**cfg["oracle"]),
                    RandomPolicy(m, seed=0), *agents]
        _say(f"evaluating {len(policies)} policies on {env_id}, {len(episode_seeds)} episodes")
        bar = tqdm(total=len(policies) * len(episode_seeds), disable=not progress,
                   desc=env_id.split("/")[-1])
        results[env_id] = [evaluate_policy(p, env_id, episode_seeds, env_kwargs=env_kwargs,
                                           progress=bar.update) for p in policies]
        bar.close()
    context["evaluation"] = {"episode seeds": f"{episode_seeds[0]}–{episode_seeds[-1]}",
                             "oracle": cfg["oracle"],
                             "total minutes": round((time.perf_counter() - started) / 60, 1)}
    report = write_report(out, results, scenario=cfg["scenario"], context=context)
    write_marker(out, "main", report=report.name,
                 minutes=round((time.perf_counter() - started) / 60, 2))
    _say(f"report: {report}")
    for line in report.read_text().splitlines():
        if line.startswith(("- MET", "- MISSED")):
            print("  " + line[2:], flush=True)
    return report
