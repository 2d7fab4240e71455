"""``vivgym train | evaluate | main | sweep``: agents, baselines and the fixed-vs-adaptive report.

The code lives in :mod:`vivgym.agents` (the checkout's ``agents/`` folder).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from vivgym.cli.args import MAX_SEED, int_in
from vivgym.errors import ConfigError
from vivgym.validation import check_output_dir

MAX_TIMESTEPS = 10**9
"""Most environment steps of one training run (days of compute already)."""

MAX_EPISODES = 10_000
"""Most evaluation episodes per policy and backend."""

MAX_CPUS_PER_TRIAL = 256
"""Most CPUs of one sweep trial (``vivgym.agents.sweep.MAX_CPUS_PER_TRIAL``)."""


def _best_fixed_setting(path: str) -> list[float]:
    """The ``setting`` of a ``best_fixed.json`` (named errors for a missing or bad file)."""
    try:
        data = json.loads(Path(path).read_text())
    except OSError as exc:
        raise ConfigError(f"--best-fixed: {path}: cannot read the file "
                          f"({exc.strerror or exc})") from None
    except ValueError as exc:
        raise ConfigError(f"--best-fixed: {path}: not valid JSON ({exc})") from None
    setting = data.get("setting") if isinstance(data, dict) else None
    if not isinstance(setting, list) or not setting or not all(
            isinstance(v, int | float) and not isinstance(v, bool) and -1.0 <= v <= 1.0
            for v in setting):
        raise ConfigError(f"--best-fixed: {path}: expected {{\"setting\": [numbers in "
                          "[-1, 1]]}")
    return setting

__all__ = ["add_parsers"]


def _train(args: argparse.Namespace) -> int:
    from vivgym.agents.train import load_train_spec, train

    overrides = {}
    if args.timesteps is not None:
        overrides["n_timesteps"] = args.timesteps
    spec = load_train_spec(args.config, args.env, **overrides)
    if args.resume is not None and not Path(args.resume).is_file():
        raise ConfigError(f"--resume: {args.resume}: no such checkpoint file")
    run_dir = Path(args.run_dir or f"results/{spec.algo}-{spec.env_id.split('/')[-1]}"
                                  f"-seed{args.seed}")
    print(f"training {spec.algo.upper()} on {spec.env_id} for {spec.n_timesteps} steps "
          f"({spec.n_envs} envs) into {run_dir}", flush=True)
    model = train(spec, run_dir, seed=args.seed, resume=args.resume,
                  progress=not args.no_progress, argv=args.argv, overwrite=args.overwrite)
    print(f"saved {model} (normalisation, config, logs beside it)")
    return 0


def _evaluate(args: argparse.Namespace) -> int:
    import gymnasium as gym
    import numpy as np

    import vivgym
    from vivgym.agents.baselines import (
        FixedPolicy,
        OracleAdaptive,
        RandomPolicy,
        best_fixed_setting,
    )
    from vivgym.agents.evaluate import evaluate_policy
    from vivgym.agents.report import write_report
    from vivgym.agents.train import check_agent_dir, load_agent
    from vivgym.envs.config import load_env_config

    load_env_config(args.scenario)  # every argument checked before any work
    names = [n.strip() for n in args.baselines.split(",") if n.strip()]
    allowed = ("nominal", "best-fixed", "oracle", "random")
    for name in names:
        if name not in allowed:
            raise ConfigError(f"--baselines: unknown baseline {name!r} (allowed: "
                              f"{', '.join(allowed)})")
    if not names and not args.agent:
        raise ConfigError("nothing to evaluate: give --baselines and/or --agent")
    given_setting = _best_fixed_setting(args.best_fixed) if args.best_fixed else None
    for run in args.agent:
        check_agent_dir(run)  # complete runs only, before any work
    check_output_dir(args.out, "--out")  # last check: it creates the folder
    env_kwargs = {"config": args.scenario}
    slow_id, rom_id = vivgym.ENV_IDS[1], vivgym.ENV_IDS[0]
    probe = gym.make(slow_id, **env_kwargs).unwrapped
    policies = []
    for name in names:
        if name == "nominal":
            policies.append(FixedPolicy(probe.engine.nominal_settings, name="fixed nominal"))
        elif name == "best-fixed":
            if given_setting is not None:
                setting = np.array(given_setting)
                if setting.shape != probe.action_space.shape:
                    raise ConfigError(f"--best-fixed: {args.best_fixed}: {setting.size} "
                                      f"settings, the scenario has "
                                      f"{probe.action_space.shape[0]}")
            else:
                print("optimising the best fixed setting on the slow flow...", flush=True)
                setting = best_fixed_setting(slow_id, seeds=np.arange(5000, 5016),
                                             env_kwargs=env_kwargs)["setting"]
            policies.append(FixedPolicy(setting, name="best fixed"))
        elif name == "oracle":
            policies.append(OracleAdaptive())
        elif name == "random":
            policies.append(RandomPolicy(probe.action_space.shape[0], seed=0))
        else:
            raise ValueError(f"--baselines: unknown baseline {name!r} (allowed: nominal, "
                             "best-fixed, oracle, random)")
    policies += [load_agent(run) for run in args.agent]
    if not policies:
        raise ValueError("nothing to evaluate: give --baselines and/or --agent")
    backends = {"slowflow": [slow_id], "rom": [rom_id], "both": [slow_id, rom_id]}[args.backend]
    seeds = list(range(args.seed, args.seed + args.episodes))
    results = {}
    for env_id in backends:
        print(f"evaluating {len(policies)} policies on {env_id} ({len(seeds)} episodes)",
              flush=True)
        results[env_id] = [evaluate_policy(p, env_id, seeds, env_kwargs=env_kwargs)
                           for p in policies]
    report = write_report(args.out, results, scenario=args.scenario,
                          context={"episode seeds": f"{seeds[0]}–{seeds[-1]}",
                                   "agents": [str(a) for a in args.agent]})
    print(report.read_text())
    return 0


def _main(args: argparse.Namespace) -> int:
    from vivgym.agents.main_job import run_main

    changes: dict = {"output": args.output} if args.output else {}
    if args.seeds is not None:
        changes["seeds"] = args.seeds
    run_main(args.config, progress=not args.no_progress, argv=args.argv,
             overwrite=args.overwrite, resume=args.resume, **changes)
    return 0


def _sweep(args: argparse.Namespace) -> int:
    from vivgym.agents.sweep import RayMissingError, SweepError, run_sweep

    try:
        reports = run_sweep(args.config, seeds=args.seeds, algos=args.algos,
                            scenarios=args.scenarios, output=args.output,
                            address=args.address, cpus_per_trial=args.cpus_per_trial,
                            progress=not args.no_progress, argv=args.argv)
    except RayMissingError as exc:
        raise ConfigError(str(exc)) from None
    except SweepError as exc:
        print(f"vivgym sweep: {exc}", file=sys.stderr)
        return 1
    for name, report in reports.items():
        print(f"{name}: {report}")
    return 0


def _add_sweep_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("sweep", help="the main job's seeds as Ray Tune trials, then its report",
                       description="Train every (scenario, algorithm, seed) as one Ray Tune "
                                   "trial on a local Ray or a cluster, then write each "
                                   "scenario's main-job report. Needs pip install "
                                   "\"vivgym[ray]\".")
    p.add_argument("config", nargs="?", default=None, help="main-job config with the "
                   "algorithms' settings (default configs/main.yaml)")
    p.add_argument("--seeds", nargs="+", type=int_in(0, MAX_SEED), default=None,
                   help="training seeds, 0 to 2**31-1 (default: the config's)")
    p.add_argument("--algos", nargs="+", default=None,
                   help="ppo and/or sac, each in the config's agents (default: the config's)")
    p.add_argument("--scenarios", nargs="+", default=None, help="environment configs "
                   "(configs/envs names or YAML files; default: the config's scenario)")
    p.add_argument("--output", default="results/sweep", help="sweep folder: new, empty or "
                   "an earlier sweep's, which is continued (default results/sweep)")
    p.add_argument("--address", default=None, help="Ray cluster address (auto, HOST:PORT); "
                   "default: a local Ray")
    p.add_argument("--cpus-per-trial", type=int_in(1, MAX_CPUS_PER_TRIAL), default=1,
                   help=f"CPUs per trial, 1 to {MAX_CPUS_PER_TRIAL} (default 1)")
    p.add_argument("--no-progress", action="store_true",
                   help="no Tune progress table, worker output or progress bars")
    p.set_defaults(run=_sweep)


def add_parsers(sub: argparse._SubParsersAction) -> None:
    """Register ``train``, ``evaluate``, ``main`` and ``sweep``."""
    p = sub.add_parser("train", help="train a PPO/SAC agent",
                       description="Train a stable-baselines3 agent from configs/agents/*.yaml.")
    p.add_argument("config", help="agent config: ppo, sac or a YAML path")
    p.add_argument("--env", default=None, help="environment ID (a block of the config)")
    p.add_argument("--timesteps", type=int_in(1, MAX_TIMESTEPS), default=None,
                   help="override n_timesteps (1 to 1e9)")
    p.add_argument("--seed", type=int_in(0, MAX_SEED), default=0, help="seed, 0 to 2**31-1")
    p.add_argument("--run-dir", default=None, help="output folder (default results/...)")
    p.add_argument("--resume", default=None, help="checkpoint .zip to continue from (into "
                   "--run-dir, which may be the checkpoint's own run)")
    p.add_argument("--overwrite", action="store_true",
                   help="replace a run already in --run-dir")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(run=_train)

    p = sub.add_parser("evaluate", help="evaluate baselines and agents, write a report",
                       description="Evaluate policies over the same seeded wind episodes.")
    p.add_argument("--scenario", default="adaptive", help="environment config (configs/envs)")
    p.add_argument("--agent", action="append", default=[], help="run folder of a trained "
                   "agent (repeatable)")
    p.add_argument("--baselines", default="nominal,best-fixed,oracle,random",
                   help="comma-separated: nominal, best-fixed, oracle, random ('' for none)")
    p.add_argument("--best-fixed", default=None, help="best_fixed.json of a main-job run "
                   "(else optimised now)")
    p.add_argument("--backend", choices=["slowflow", "rom", "both"], default="both")
    p.add_argument("--episodes", type=int_in(1, MAX_EPISODES), default=10,
                   help="episodes per policy and backend, 1 to 10000")
    p.add_argument("--seed", type=int_in(0, MAX_SEED), default=1000,
                   help="first episode seed, 0 to 2**31-1")
    p.add_argument("--out", default="results/evaluation", help="report folder")
    p.set_defaults(run=_evaluate)

    p = sub.add_parser("main", help="the main job: train, evaluate, report",
                       description="Train PPO and SAC on the slow flow, evaluate them and the "
                                   "baselines on both backends, write the report.")
    p.add_argument("config", nargs="?", default=None, help="main-job config "
                   "(default configs/main.yaml)")
    p.add_argument("--output", default=None, help="override the output folder")
    p.add_argument("--seeds", type=int_in(0, MAX_SEED), nargs="+", default=None,
                   help="override the training seeds (0 to 2**31-1 each)")
    p.add_argument("--overwrite", action="store_true",
                   help="replace a main-job run already in the output folder")
    p.add_argument("--resume", action="store_true",
                   help="continue a main-job run in the output folder: seeds already "
                        "trained there are kept, the others trained")
    p.add_argument("--no-progress", action="store_true", help="no progress bars")
    p.set_defaults(run=_main)

    _add_sweep_parser(sub)
