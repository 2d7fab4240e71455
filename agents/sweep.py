"""``vivgym sweep``: the main job's training seeds as Ray Tune trials, then its own report.

``run_sweep(config, seeds=[0, 1, 2], algos=["ppo", "sac"], scenarios=["adaptive"],
output="results/sweep")`` runs every (scenario, algorithm, seed) as one Ray Tune trial: the
trial trains that one seed on the slow flow with the algorithm's settings from the main
config (:func:`vivgym.agents.lockstep.train.train_seeds`) into
``OUTPUT/<scenario>/<algo>/seed_<k>/``, the layout of the main job's output folder. When every
trial has finished, :func:`vivgym.agents.main_job.run_main` runs once per scenario into
``OUTPUT/<scenario>/`` with ``resume``: it finds every seed finished, so it trains nothing and
does the best fixed setting, the evaluation and the report, which are the main job's own.

The output folder holds ``sweep.json`` (the resolved arguments, then every trial's time and
rate), ``ray/`` (Ray Tune's storage: trial logs and results) and, last of all, the completion
marker ``run.json`` (:mod:`vivgym.agents.runs`). A rerun into the same folder trains only
the seeds whose folder is not complete.

Ray is optional (``pip install "vivgym[ray]"``); importing this module does not import it.
Local Ray by default (``ray.init()``); ``address`` joins a running cluster, whose nodes must
all have vivgym installed and see the output folder at the same path.
"""

from __future__ import annotations

import json
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from vivgym.agents.runs import MARKER, open_run, write_atomic, write_marker
from vivgym.errors import ConfigError

__all__ = [
    "ENV_ID",
    "SWEEP_FILE",
    "RayMissingError",
    "SweepError",
    "SweepPlan",
    "plan_sweep",
    "run_sweep",
    "train_trial",
]

ENV_ID = "vivgym/ConductorVIVSlowFlow-v0"
"""The environment every trial trains on (the main job's training backend)."""

SWEEP_FILE = "sweep.json"
"""The sweep's record in its output folder (arguments, then trials)."""

METRICS = ("seconds", "steps_per_second", "trained")
"""What each trial reports to Ray Tune: wall time and env steps/s of its training loop, and
whether it trained (1) or found its seed already finished (0). ``sweep.json`` adds each
trial's whole wall time (Tune's ``time_total_s``: imports, environment set-up and, with a cold
numba cache, the kernels' compilation too)."""

MAX_SCENARIOS = 20
"""Most scenarios of one sweep (each adds a main-job evaluation and report)."""

MAX_CPUS_PER_TRIAL = 256
"""Most CPUs reserved for one trial."""

_RAY_HINT = 'vivgym sweep needs Ray Tune, which is not installed: pip install "vivgym[ray]"'


class RayMissingError(ImportError):
    """Ray Tune is not installed (the message says how to install it)."""


class SweepError(RuntimeError):
    """A trial failed, or a trial's seed folder is not complete after the trials."""


@dataclass(frozen=True)
class SweepPlan:
    """The validated arguments of a sweep (:func:`plan_sweep`).

    Attributes
    ----------
    config : dict
        The main-job configuration (:func:`vivgym.agents.main_job.load_main_config`).
    seeds : list of int
        Training seeds.
    algos : list of str
        Algorithms, each with an entry in ``config["agents"]``.
    scenarios : dict
        Folder name under ``output`` -> scenario as the environments take it (a name under
        ``configs/envs/`` or an absolute path).
    output : Path
        The sweep's folder (absolute).
    address : str or None
        Ray cluster address, or ``None`` for a local Ray.
    cpus_per_trial : int
        CPUs Ray reserves for each trial (also its torch and numba threads).
    """

    config: dict[str, Any]
    seeds: list[int]
    algos: list[str]
    scenarios: dict[str, str]
    output: Path
    address: str | None
    cpus_per_trial: int

    @property
    def agents(self) -> list[dict[str, Any]]:
        """The main config's entries of :attr:`algos`, in that order."""
        entries = {agent["algo"]: agent for agent in self.config["agents"]}
        return [entries[algo] for algo in self.algos]

    def seed_folders(self) -> list[Path]:
        """Every trial's seed folder, scenario by scenario, algorithm by algorithm."""
        return [self.output / name / algo / f"seed_{seed}" for name in self.scenarios
                for algo in self.algos for seed in self.seeds]

    def to_dict(self) -> dict[str, Any]:
        """The resolved arguments as plain JSON data (for ``sweep.json``)."""
        return {"config": str(Path(self.config["source"]).resolve()), "env_id": ENV_ID,
                "seeds": self.seeds, "algos": self.algos, "scenarios": self.scenarios,
                "output": str(self.output), "ray_storage": str(self.output / "ray"),
                "address": self.address, "cpus_per_trial": self.cpus_per_trial,
                "agents": self.agents}


# -------------------------------------------------------------------------------- checks


def _check_seeds(seeds: Sequence[int]) -> list[int]:
    from vivgym.validation import check_int

    if isinstance(seeds, str | bytes) or not isinstance(seeds, Sequence) or not seeds:
        raise ConfigError(f"seeds: give 1 to 100 training seeds, got {seeds!r}")
    if len(seeds) > 100:
        raise ConfigError(f"seeds: at most 100 training seeds, got {len(seeds)}")
    out = [check_int(s, f"seeds[{i}]", 0, 2**31 - 1) for i, s in enumerate(seeds)]
    if len(set(out)) != len(out):
        raise ConfigError(f"seeds: must be distinct, got {out}")
    return out


def _check_algos(algos: Sequence[str], config: Mapping[str, Any]) -> list[str]:
    from vivgym.agents.lockstep.train import ALGORITHMS

    if isinstance(algos, str) or not isinstance(algos, Sequence) or not algos:
        raise ConfigError(f"algos: give one or more of {', '.join(ALGORITHMS)}, got {algos!r}")
    listed = [agent["algo"] for agent in config["agents"]]
    for algo in algos:
        if algo not in ALGORITHMS:
            raise ConfigError(f"algos: unknown algorithm {algo!r} (allowed: "
                              f"{', '.join(ALGORITHMS)})")
        if algo not in listed:
            raise ConfigError(f"algos: {algo!r} has no entry in the agents of "
                              f"{config['source']} (it lists {', '.join(listed) or 'none'}); "
                              f"add {{algo: {algo}}} there")
    if len(set(algos)) != len(algos):
        raise ConfigError(f"algos: each algorithm once, got {list(algos)}")
    return list(algos)


def _scenario(scenario: str) -> tuple[str, str]:
    """``(folder name, scenario for the environments)`` of one scenario, checked."""
    from vivgym.envs.config import load_env_config
    from vivgym.resources import CONFIG_ROOT, resolve_config_path

    if not isinstance(scenario, str) or not scenario.strip():
        raise ConfigError(f"scenarios: expected a scenario name, got {scenario!r}")
    try:
        resolve_config_path(scenario, "envs")
    except ConfigError:
        shipped = sorted(p.stem for p in (CONFIG_ROOT / "envs").glob("*.yaml"))
        raise ConfigError(f"scenarios: unknown scenario {scenario!r} (a name under "
                          f"configs/envs/: {', '.join(shipped)}; or a YAML file)") from None
    try:
        load_env_config(scenario)
    except ConfigError as exc:
        raise ConfigError(f"scenarios: {scenario!r}: {exc}") from None
    path = Path(scenario)
    # a file named relative to the working directory: absolute, as trials run elsewhere
    given = str(path.resolve()) if path.is_file() else scenario
    return path.stem, given


def _check_scenarios(scenarios: Sequence[str]) -> dict[str, str]:
    if isinstance(scenarios, str) or not isinstance(scenarios, Sequence) or not scenarios:
        raise ConfigError(f"scenarios: give 1 to {MAX_SCENARIOS} scenarios, got {scenarios!r}")
    if len(scenarios) > MAX_SCENARIOS:
        raise ConfigError(f"scenarios: at most {MAX_SCENARIOS}, got {len(scenarios)}")
    out: dict[str, str] = {}
    for scenario in scenarios:
        name, given = _scenario(scenario)
        if name in out:
            raise ConfigError(f"scenarios: {out[name]!r} and {scenario!r} would share the "
                              f"folder {name}/ (give each scenario once, with distinct names)")
        out[name] = given
    return out


def _check_output(output: str | Path) -> Path:
    """The sweep's folder, absolute: new, empty, or an earlier sweep's (to continue)."""
    if not isinstance(output, str | Path) or not str(output):
        raise ConfigError(f"output: expected a folder, got {output!r}")
    folder = Path(output).expanduser().resolve()
    if folder.is_dir() and any(folder.iterdir()) and not (folder / SWEEP_FILE).is_file():
        raise ConfigError(f"output: {folder} holds files but no {SWEEP_FILE}, so it is not a "
                          "sweep's folder; choose a new or empty folder")
    return folder


def plan_sweep(config: str | Path | None = None, *, seeds: Sequence[int] | None = None,
               algos: Sequence[str] | None = None, scenarios: Sequence[str] | None = None,
               output: str | Path = "results/sweep", address: str | None = None,
               cpus_per_trial: int = 1) -> SweepPlan:
    """Check every argument of a sweep, before Ray starts or anything is written.

    Parameters are those of :func:`run_sweep`. Every scenario's main job is checked too
    (:func:`~vivgym.agents.main_job.load_main_config` with its changes).

    Raises
    ------
    ConfigError
        Naming the argument: ``seeds``, ``algos``, ``scenarios``, ``output``, ``address``,
        ``cpus_per_trial`` (or the config's own key).
    """
    from vivgym.agents.main_job import load_main_config
    from vivgym.validation import check_int

    cfg = load_main_config(config)
    seeds = _check_seeds(cfg["seeds"] if seeds is None else seeds)
    algos = _check_algos([a["algo"] for a in cfg["agents"]] if algos is None else algos, cfg)
    names = _check_scenarios([cfg["scenario"]] if scenarios is None else scenarios)
    folder = _check_output(output)
    if address is not None and (not isinstance(address, str) or not address.strip()):
        raise ConfigError(f"address: expected a Ray address such as auto or HOST:6379, got "
                          f"{address!r}")
    cpus = check_int(cpus_per_trial, "cpus_per_trial", 1, MAX_CPUS_PER_TRIAL)
    plan = SweepPlan(cfg, seeds, algos, names, folder, address, cpus)
    for name, scenario in names.items():  # the main job of each scenario, as it will run
        load_main_config(config, **_main_changes(plan, name, scenario))
    return plan


def _main_changes(plan: SweepPlan, name: str, scenario: str) -> dict[str, Any]:
    """The changes of the main config for scenario ``name`` (:func:`run_main` keywords)."""
    return {"output": str(plan.output / name), "scenario": scenario, "seeds": plan.seeds,
            "agents": plan.agents}


# -------------------------------------------------------------------------------- trials


def _limit_threads(cpus: int) -> None:
    """Use the trial's CPUs only: torch's threads and numba's (for the calling thread)."""
    import numba
    import torch

    torch.set_num_threads(cpus)
    numba.set_num_threads(min(cpus, numba.config.NUMBA_NUM_THREADS))


def train_trial(params: Mapping[str, Any], *, output: str, scenarios: Mapping[str, str],
                agents: Mapping[str, Mapping[str, Any]], cpus: int) -> None:
    """The Ray Tune trainable: train one seed of one algorithm on one scenario.

    Parameters
    ----------
    params : mapping
        The trial's point of the grid: ``scenario`` (a folder name), ``algo``, ``seed``.
    output : str
        The sweep's folder (absolute: trials run in folders of their own).
    scenarios : mapping
        Folder name -> scenario (:attr:`SweepPlan.scenarios`).
    agents : mapping
        Algorithm -> its settings block of the main config.
    cpus : int
        CPUs reserved for the trial.

    Reports :data:`METRICS` once, through ``ray.tune.report``.
    """
    from ray import tune

    from vivgym.agents.lockstep.train import load_settings, train_seeds

    _limit_threads(cpus)
    name, algo, seed = params["scenario"], params["algo"], int(params["seed"])
    settings = load_settings(algo, dict(agents[algo]))
    record = train_seeds(algo, settings, [seed], ENV_ID, Path(output) / name / algo,
                         env_kwargs={"config": scenarios[name]}, resume=True)
    tune.report({"seconds": float(record["seconds"]),
                 "steps_per_second": float(record["steps_per_second"]),
                 "trained": int(bool(record["trained"]))})


def _import_ray() -> Any:
    try:
        import ray
        from ray import tune  # noqa: F401
    except ImportError as exc:
        raise RayMissingError(_RAY_HINT) from exc
    return ray


def _tuner(plan: SweepPlan, progress: bool) -> Any:
    """The Tuner of every (scenario, algorithm, seed) trial of ``plan``."""
    from ray import tune

    trainable = tune.with_parameters(
        train_trial, output=str(plan.output), scenarios=plan.scenarios,
        agents={a["algo"]: a["settings"] for a in plan.agents}, cpus=plan.cpus_per_trial)
    space = {"scenario": tune.grid_search(list(plan.scenarios)),
             "algo": tune.grid_search(plan.algos), "seed": tune.grid_search(plan.seeds)}
    run = tune.RunConfig(name=f"sweep-{time.strftime('%Y%m%d-%H%M%S')}",
                         storage_path=str(plan.output / "ray"), verbose=1 if progress else 0)
    # every trial asks for the same resources, so an actor (with its imports and compiled
    # kernels) serves one trial after another
    return tune.Tuner(tune.with_resources(trainable, {"cpu": plan.cpus_per_trial}),
                      param_space=space, tune_config=tune.TuneConfig(reuse_actors=True),
                      run_config=run)


def _run_trials(plan: SweepPlan, progress: bool) -> list[dict[str, Any]]:
    """Run the trials on a local Ray or the cluster at ``plan.address``; one row each."""
    ray = _import_ray()
    started = not ray.is_initialized()
    if started and plan.address is not None:
        ray.init(address=plan.address, log_to_driver=progress)
    elif started:
        ray.init(include_dashboard=False, log_to_driver=progress)
    try:
        grid = _tuner(plan, progress).fit()
    finally:
        if started:
            ray.shutdown()
    failed = [f"{r.config}: {type(r.error).__name__}: {r.error}" for r in grid if r.error]
    if failed:
        raise SweepError(f"{len(failed)} of {len(grid)} sweep trials failed (logs under "
                           f"{plan.output / 'ray'}):\n" + "\n".join(failed))
    return [{**{k: r.config[k] for k in ("scenario", "algo", "seed")},
             **{k: r.metrics.get(k) for k in METRICS},
             "trial_seconds": r.metrics.get("time_total_s")} for r in grid]


def _check_folders(plan: SweepPlan) -> None:
    missing = [str(f) for f in plan.seed_folders()
               if not ((f / MARKER).is_file() and (f / "policy.pt").is_file())]
    if missing:
        raise SweepError("sweep trials finished but these seed folders are not complete: "
                           + ", ".join(missing))


def _write_record(plan: SweepPlan, **extra: Any) -> None:
    import ray

    record = {**plan.to_dict(), "ray": ray.__version__, **extra}
    write_atomic(plan.output / SWEEP_FILE, json.dumps(record, indent=2, default=str) + "\n")


def run_sweep(config: str | Path | None = None, *, seeds: Sequence[int] | None = None,
              algos: Sequence[str] | None = None, scenarios: Sequence[str] | None = None,
              output: str | Path = "results/sweep", address: str | None = None,
              cpus_per_trial: int = 1, progress: bool = True,
              argv: list[str] | None = None) -> dict[str, Path]:
    """Train every (scenario, algorithm, seed) as a Ray Tune trial, then each scenario's
    main-job report (module docstring).

    Parameters
    ----------
    config : path, optional
        Main-job configuration (default ``configs/main.yaml``): the algorithms' settings and
        everything the report needs.
    seeds : sequence of int, optional
        Training seeds (default: the config's).
    algos : sequence of str, optional
        ``ppo`` and/or ``sac``, each listed in the config's agents (default: all of those).
    scenarios : sequence of str, optional
        Environment configs, names under ``configs/envs/`` or YAML files (default: the
        config's scenario); each gets the folder ``output/<name>/``.
    output : path
        The sweep's folder: new, empty, or an earlier sweep's (continued).
    address : str, optional
        Address of a running Ray cluster (``ray.init(address=...)``); default a local Ray.
        Ignored if Ray is already initialised in this process.
    cpus_per_trial : int
        CPUs reserved for each trial (and its torch and numba threads).
    progress : bool
        Tune's progress table, the workers' output and the main job's progress bars.
    argv : list of str, optional
        The command line, for the main job's ``command.txt``.

    Returns
    -------
    dict
        Scenario folder name -> path of its ``report.md``.

    Raises
    ------
    ConfigError
        For a bad argument, before any work (:func:`plan_sweep`).
    RayMissingError
        If Ray Tune is not installed (the message names ``pip install "vivgym[ray]"``).
    SweepError
        If a trial failed (the main jobs are not run then).
    """
    from vivgym.agents.main_job import run_main

    plan = plan_sweep(config, seeds=seeds, algos=algos, scenarios=scenarios, output=output,
                      address=address, cpus_per_trial=cpus_per_trial)
    _import_ray()
    open_run(plan.output, resume=True, key="output")
    start = time.perf_counter()
    _write_record(plan)
    trials = _run_trials(plan, progress)
    _check_folders(plan)
    trial_seconds = round(time.perf_counter() - start, 1)
    reports = {name: run_main(config, progress=progress, argv=argv, resume=True,
                              **_main_changes(plan, name, scenario))
               for name, scenario in plan.scenarios.items()}
    seconds = round(time.perf_counter() - start, 1)
    _write_record(plan, trials=trials, trial_seconds=trial_seconds, seconds=seconds,
                  reports={name: str(path) for name, path in reports.items()})
    write_marker(plan.output, "sweep", trials=len(trials), seconds=seconds)
    return reports
