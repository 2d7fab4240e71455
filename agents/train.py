"""Training of stable-baselines3 agents (PPO, SAC) on the vivgym environments.

Hyperparameters live in ``configs/agents/{ppo,sac}.yaml``, keyed by environment ID in the
style of rl-baselines3-zoo::

    algo: ppo
    vivgym/ConductorVIVSlowFlow-v0:
      n_envs: 8                 # parallel copies (DummyVecEnv of single envs)
      n_timesteps: 300000
      policy: MlpPolicy
      normalize: true           # VecNormalize on observations (saved with the model)
      env_kwargs: {}            # passed to gym.make (merged over configs/envs/default.yaml)
      eval_freq: 20000          # env steps between evaluations (0: none)
      eval_episodes: 5
      checkpoint_freq: 50000    # env steps between checkpoints (0: none)
      learning_rate: 3.0e-4     # everything else goes to the algorithm's constructor;
                                # learning_rate, clip_range: also lin_<x> (linear decay to 0)
      ...

A run directory receives ``model.zip``, ``vecnormalize.pkl``, ``config.yaml`` (the resolved
hyperparameters and environment configuration), ``args.json``, ``command.txt``, TensorBoard
logs (``tb/``), evaluations (``eval/``) and checkpoints (``checkpoints/``). ``resume``
continues a checkpoint with its normalisation statistics.
"""

from __future__ import annotations

import inspect
import json
import os
import shlex
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from vivgym.agents.runs import check_complete, open_run, write_marker
from vivgym.envs.config import load_env_config
from vivgym.errors import ConfigError
from vivgym.resources import resolve_config_path
from vivgym.validation import check_int
from vivgym.yamlio import load_yaml

__all__ = ["ALGORITHMS", "LinearSchedule", "TrainSpec", "check_agent_dir", "load_agent",
           "load_train_spec", "train"]

ALGORITHMS = ("ppo", "sac")
_OWN_KEYS = ("n_envs", "n_timesteps", "policy", "normalize", "env_kwargs", "eval_freq",
             "eval_episodes", "checkpoint_freq")


def _algorithm_class(name: str):
    import stable_baselines3

    return {"ppo": stable_baselines3.PPO, "sac": stable_baselines3.SAC}[name]


@dataclass
class TrainSpec:
    """A validated training specification for one algorithm and environment."""

    algo: str
    env_id: str
    n_envs: int = 8
    n_timesteps: int = 100_000
    policy: str = "MlpPolicy"
    normalize: bool = True
    env_kwargs: dict[str, Any] = field(default_factory=dict)
    eval_freq: int = 20_000
    eval_episodes: int = 5
    checkpoint_freq: int = 50_000
    hyperparams: dict[str, Any] = field(default_factory=dict)
    source: str = ""

    def to_dict(self) -> dict[str, Any]:
        out = {k: getattr(self, k) for k in ("algo", "env_id", *_OWN_KEYS)}
        out["hyperparams"] = {k: repr(v) if isinstance(v, LinearSchedule) else v
                              for k, v in self.hyperparams.items()}
        out["source"] = self.source
        out["env_config"] = _env_config(self.env_kwargs).to_dict()
        return out


def _env_config(env_kwargs: dict[str, Any]):
    """The environment configuration ``gym.make(id, **env_kwargs)`` builds."""
    rest = dict(env_kwargs)
    return load_env_config(rest.pop("config", None), **rest)


class LinearSchedule:
    """``initial · progress_remaining``: SB3's schedule convention, decaying linearly to 0
    over training (written ``lin_<initial>`` in a config, as in rl-baselines3-zoo)."""

    def __init__(self, initial: float) -> None:
        self.initial = initial

    def __call__(self, progress_remaining: float) -> float:
        return self.initial * progress_remaining

    def __repr__(self) -> str:
        return f"lin_{self.initial:g}"


_SCHEDULED = ("learning_rate", "clip_range")


def _schedules(block: dict[str, Any], key: str) -> dict[str, Any]:
    """``block`` with ``lin_<x>`` values of the schedulable keys turned into schedules."""
    out = dict(block)
    for name in _SCHEDULED:
        value = out.get(name)
        if isinstance(value, str):
            try:
                if not value.startswith("lin_"):
                    raise ValueError
                initial = float(value[4:])
            except ValueError:
                raise ConfigError(f"{key}.{name}: a number or 'lin_<number>' (linear decay "
                                  f"to 0), got {value!r}") from None
            if not initial > 0.0:
                raise ConfigError(f"{key}.{name}: the initial value must be > 0, got {value!r}")
            out[name] = LinearSchedule(initial)
    return out


_MAX_COUNT = {"n_envs": 256, "eval_episodes": 1000}
"""Upper bounds of the spec's counts; steps and frequencies (n_timesteps, eval_freq,
checkpoint_freq) are at most 1e9."""


def _positive_int(value: object, key: str, *, zero: bool = False) -> int:
    return check_int(value, key, 0 if zero else 1,
                     _MAX_COUNT.get(key.rpartition(".")[2], 10**9))


def load_train_spec(config: str | Path, env_id: str | None = None,
                    **overrides: Any) -> TrainSpec:
    """Read ``configs/agents/<algo>.yaml`` (or a path) and pick the block of ``env_id``
    (default: the file's only or first environment). ``overrides`` replace keys of the block
    (``n_timesteps=1000``). Unknown keys are errors naming the key."""
    path = resolve_config_path(config, "agents")
    data = load_yaml(path)
    data = {} if data is None else data
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: expected a mapping")
    algo = data.get("algo")
    if algo not in ALGORITHMS:
        raise ConfigError(f"{path}: algo: must be one of {', '.join(ALGORITHMS)}, got {algo!r}")
    blocks = {k: v for k, v in data.items() if k != "algo"}
    if not blocks:
        raise ConfigError(f"{path}: no environment block (keys are environment IDs)")
    env_id = env_id or next(iter(blocks))
    if env_id not in blocks:
        raise ConfigError(f"{path}: no block for {env_id!r} (have: {', '.join(blocks)})")
    block = dict(blocks[env_id] or {})
    block.update(overrides)
    key = f"{path}: {env_id}"
    own = {k: block.pop(k) for k in list(block) if k in _OWN_KEYS}
    cls = _algorithm_class(algo)
    allowed = set(inspect.signature(cls.__init__).parameters) - {"self", "policy", "env"}
    for name in block:
        if name not in allowed:
            raise ConfigError(f"{key}.{name}: unknown key (not a {cls.__name__} argument nor "
                              f"one of {', '.join(_OWN_KEYS)})")
    env_kwargs = own.get("env_kwargs", {}) or {}
    if not isinstance(env_kwargs, dict):
        raise ConfigError(f"{key}.env_kwargs: expected a mapping")
    try:
        _env_config(env_kwargs)  # validate now, not after an hour of training
    except ConfigError as exc:
        raise ConfigError(f"{key}.env_kwargs: {exc}") from None
    return TrainSpec(
        algo=algo, env_id=env_id,
        n_envs=_positive_int(own.get("n_envs", 8), f"{key}.n_envs"),
        n_timesteps=_positive_int(own.get("n_timesteps", 100_000), f"{key}.n_timesteps"),
        policy=str(own.get("policy", "MlpPolicy")),
        normalize=bool(own.get("normalize", True)),
        env_kwargs=env_kwargs,
        eval_freq=_positive_int(own.get("eval_freq", 20_000), f"{key}.eval_freq", zero=True),
        eval_episodes=_positive_int(own.get("eval_episodes", 5), f"{key}.eval_episodes"),
        checkpoint_freq=_positive_int(own.get("checkpoint_freq", 50_000),
                                      f"{key}.checkpoint_freq", zero=True),
        hyperparams=_schedules(block, key), source=str(path))


def _make_env(spec: TrainSpec, seed: int, n_envs: int):
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import DummyVecEnv

    import vivgym  # noqa: F401  (registers the IDs)

    return make_vec_env(spec.env_id, n_envs=n_envs, seed=seed, env_kwargs=spec.env_kwargs,
                        vec_env_cls=DummyVecEnv)


def _paired_checkpoints(save_freq: int, path: Path, prefix: str):
    """SB3's CheckpointCallback, writing each checkpoint as a pair atomically: the
    VecNormalize statistics first, then the model, each to a temporary name renamed into
    place (so that an interrupted save leaves the previous checkpoints intact and every
    ``<prefix>_<n>_steps.zip`` has its ``<prefix>_vecnormalize_<n>_steps.pkl``)."""
    from stable_baselines3.common.callbacks import CheckpointCallback

    class PairedCheckpoint(CheckpointCallback):
        def _on_step(self) -> bool:
            if self.n_calls % self.save_freq == 0:
                normalizer = self.model.get_vec_normalize_env()
                if normalizer is not None:
                    stats = Path(self._checkpoint_path("vecnormalize_", extension="pkl"))
                    tmp = stats.with_name(f".{stats.name}.tmp")
                    normalizer.save(str(tmp))
                    os.replace(tmp, stats)
                model = Path(self._checkpoint_path(extension="zip"))
                tmp = model.with_name(f".{model.stem}.tmp.zip")
                self.model.save(str(tmp))
                os.replace(tmp, model)
            return True

    return PairedCheckpoint(save_freq=save_freq, save_path=str(path), name_prefix=prefix)


def _previous_evaluations(checkpoint: Path, timesteps: int) -> dict[str, list] | None:
    """The evaluation history of the run a checkpoint belongs to (``RUN/eval/evaluations.npz``
    beside ``RUN/checkpoints/``), up to the checkpoint's ``timesteps``."""
    path = checkpoint.parent.parent / "eval" / "evaluations.npz"
    if not path.is_file():
        return None
    with np.load(path) as data:
        keep = data["timesteps"] <= timesteps
        return {"evaluations_timesteps": data["timesteps"][keep].tolist(),
                "evaluations_results": data["results"][keep].tolist(),
                "evaluations_length": data["ep_lengths"][keep].tolist()}


def train(spec: TrainSpec, run_dir: str | Path, *, seed: int = 0,
          resume: str | Path | None = None, progress: bool = True,
          argv: list[str] | None = None, overwrite: bool = False) -> Path:
    """Train ``spec`` into ``run_dir``; returns the path of the saved model.

    Parameters
    ----------
    spec : TrainSpec
        What to train.
    run_dir : path
        Output folder (created). A folder that holds anything is refused unless
        ``overwrite`` (emptied first) or ``resume`` (continued); the run is complete when
        its marker ``run.json`` is written, last (:mod:`vivgym.agents.runs`).
    seed : int
        Seed of the algorithm, the training envs (``seed + i``) and the evaluation envs
        (``seed + 10_000 + i``).
    resume : path, optional
        A checkpoint (``.zip``) to continue; its ``vecnormalize`` file beside it is loaded too.
        Training continues until ``spec.n_timesteps`` in total; the evaluation history of
        the checkpoint's run up to the checkpoint is kept.
    progress : bool
        Show SB3's progress bar.
    argv : list of str, optional
        The command line, saved in ``command.txt``.
    overwrite : bool
        Replace a run already in ``run_dir``.
    """
    import torch
    from stable_baselines3.common.callbacks import CallbackList, EvalCallback
    from stable_baselines3.common.vec_env import VecNormalize

    if resume is not None and not Path(resume).is_file():
        raise ConfigError(f"--resume: {resume}: no such checkpoint")
    run = open_run(run_dir, overwrite=overwrite, resume=resume is not None)
    torch.set_num_threads(1)  # two small MLPs: threads only fight the environments
    (run / "config.yaml").write_text(yaml.safe_dump(spec.to_dict(), sort_keys=False))
    (run / "args.json").write_text(json.dumps({"seed": seed, "resume": str(resume or ""),
                                               "run_dir": str(run)}, indent=2))
    (run / "command.txt").write_text(shlex.join(argv if argv is not None else sys.argv) + "\n")
    env = _make_env(spec, seed, spec.n_envs)
    eval_env = _make_env(spec, seed + 10_000, 1)
    cls = _algorithm_class(spec.algo)
    if resume is not None:
        resume = Path(resume)
        stats = _checkpoint_stats(resume)
        if spec.normalize:
            if stats is None:
                raise FileNotFoundError(f"resume: no VecNormalize statistics beside {resume}")
            env = VecNormalize.load(str(stats), env)
            env.training = True
        model = cls.load(str(resume), env=env, tensorboard_log=str(run / "tb"))
        done = model.num_timesteps
    else:
        if spec.normalize:
            env = VecNormalize(env, norm_obs=True, norm_reward=False)
        model = cls(spec.policy, env, seed=seed, tensorboard_log=str(run / "tb"), verbose=0,
                    **spec.hyperparams)
        done = 0
    if spec.normalize:
        eval_env = VecNormalize(eval_env, norm_obs=True, norm_reward=False, training=False)
    callbacks = []
    if spec.eval_freq:
        evaluation = EvalCallback(eval_env, n_eval_episodes=spec.eval_episodes,
                                  eval_freq=max(spec.eval_freq // spec.n_envs, 1),
                                  log_path=str(run / "eval"), best_model_save_path=None,
                                  deterministic=True, verbose=0)
        history = _previous_evaluations(Path(resume), done) if resume is not None else None
        for name, values in (history or {}).items():
            setattr(evaluation, name, values)
        callbacks.append(evaluation)
    if spec.checkpoint_freq:
        callbacks.append(_paired_checkpoints(max(spec.checkpoint_freq // spec.n_envs, 1),
                                             run / "checkpoints", spec.algo))
    remaining = max(spec.n_timesteps - done, 0)
    start = time.perf_counter()
    model.learn(total_timesteps=remaining, callback=CallbackList(callbacks),
                progress_bar=progress, reset_num_timesteps=resume is None,
                tb_log_name=spec.algo)
    seconds = time.perf_counter() - start
    if spec.normalize:
        env.save(str(run / ".vecnormalize.tmp.pkl"))
        os.replace(run / ".vecnormalize.tmp.pkl", run / "vecnormalize.pkl")
    model.save(str(run / ".model.tmp.zip"))
    os.replace(run / ".model.tmp.zip", run / "model.zip")
    rate = remaining / seconds if seconds > 0 else None
    (run / "training.json").write_text(json.dumps(
        {"timesteps": int(model.num_timesteps), "seconds": seconds,
         "steps_per_second": rate}, indent=2))
    env.close()
    eval_env.close()
    write_marker(run, "train", algo=spec.algo, env_id=spec.env_id,
                 timesteps=int(model.num_timesteps), seed=seed)
    return run / "model.zip"


def _checkpoint_stats(checkpoint: Path) -> Path | None:
    """The VecNormalize file SB3's CheckpointCallback writes beside ``<prefix>_<n>_steps.zip``
    (or ``vecnormalize.pkl`` beside a final model)."""
    stem = checkpoint.name.removesuffix(".zip")
    if stem.endswith("_steps"):
        prefix, steps = stem[: -len("_steps")].rsplit("_", 1)
        candidate = checkpoint.with_name(f"{prefix}_vecnormalize_{steps}_steps.pkl")
        if candidate.exists():
            return candidate
    candidate = checkpoint.with_name("vecnormalize.pkl")
    return candidate if candidate.exists() else None


def check_agent_dir(run_dir: str | Path) -> dict[str, Any]:
    """The saved ``config.yaml`` of a run folder, checked without loading the model: the
    folder must be a complete training run (its marker, :mod:`vivgym.agents.runs`), its
    ``config.yaml`` (a mapping with ``algo``, ``env_id``, ``env_kwargs``),
    ``model.zip`` and, if normalised, ``vecnormalize.pkl`` must exist. Raises
    :class:`ConfigError` naming the folder and what is missing."""
    run = Path(run_dir)
    check_complete(run, "train", key="agent")
    if not (run / "config.yaml").is_file():
        raise ConfigError(f"{run}: not an agent run folder (no config.yaml; train one with "
                          "'vivgym train')")
    config = load_yaml(run / "config.yaml")
    source = run / "config.yaml"
    if not isinstance(config, dict):
        raise ConfigError(f"{source}: expected a mapping, got {type(config).__name__}")
    if config.get("algo") not in ALGORITHMS:
        raise ConfigError(f"{source}: algo: must be one of {', '.join(ALGORITHMS)}, got "
                          f"{config.get('algo')!r}")
    if not isinstance(config.get("env_id"), str):
        raise ConfigError(f"{source}: env_id: missing or not a string")
    if not isinstance(config.get("env_kwargs", {}) or {}, dict):
        raise ConfigError(f"{source}: env_kwargs: expected a mapping")
    config["env_kwargs"] = config.get("env_kwargs", {}) or {}
    needed = ["model.zip"] + (["vecnormalize.pkl"] if config.get("normalize", True) else [])
    for name in needed:
        if not (run / name).is_file():
            raise ConfigError(f"{run}: {name}: missing (an unfinished or damaged run?)")
    return config


def load_agent(run_dir: str | Path):
    """A trained agent as a policy with ``predict`` (observations normalised as in training).

    Raises
    ------
    ConfigError
        If ``run_dir`` is not a complete training run (no marker: interrupted or running).
    """
    from stable_baselines3.common.vec_env import VecNormalize

    run = Path(run_dir)
    config = check_agent_dir(run)
    cls = _algorithm_class(config["algo"])
    model = cls.load(str(run / "model.zip"), device="cpu")
    stats = None
    if config.get("normalize", True):
        stats = VecNormalize.load(str(run / "vecnormalize.pkl"),
                                  _make_env(TrainSpec(algo=config["algo"],
                                                      env_id=config["env_id"],
                                                      env_kwargs=config["env_kwargs"]), 0, 1))
        stats.training = False
    return AgentPolicy(model=model, stats=stats, name=config["algo"].upper())


@dataclass
class AgentPolicy:
    """A trained SB3 model behind the baselines' ``predict`` interface."""

    model: Any
    stats: Any = None
    name: str = "agent"
    needs_engine = False

    def bind(self, engine: Any) -> None:
        """Agents see only observations."""

    def predict(self, observation: np.ndarray, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[np.ndarray, Any]:
        obs = np.asarray(observation, dtype=np.float32)
        if self.stats is not None:
            obs = self.stats.normalize_obs(obs).astype(np.float32)
        action, state = self.model.predict(obs, state=state, episode_start=episode_start,
                                           deterministic=deterministic)
        return np.clip(action, -1.0, 1.0).astype(np.float32), state
