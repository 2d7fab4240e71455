"""Agents, baselines, evaluator and report: smoke runs through the real commands."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import yaml

from vivgym.agents.baselines import FixedPolicy, OracleAdaptive, RandomPolicy, fixed_setting_cost
from vivgym.agents.evaluate import evaluate_policy, interval
from vivgym.agents.report import targets
from vivgym.agents.train import load_agent, load_train_spec
from vivgym.cli.main import main
from vivgym.errors import ConfigError

SLOW, ROM = "vivgym/ConductorVIVSlowFlow-v0", "vivgym/ConductorVIV-v0"
QUICK_ENV = {"config": "adaptive", "episode_steps": 8, "warmup_time": 1000.0}


def small_config(tmp_path: Path, algo: str) -> Path:
    block = {"n_envs": 2, "n_timesteps": 256, "env_kwargs": QUICK_ENV, "eval_freq": 128,
             "eval_episodes": 1, "checkpoint_freq": 128,
             "policy_kwargs": {"net_arch": [16, 16]}}
    if algo == "ppo":
        block.update({"n_steps": 64, "batch_size": 64, "n_epochs": 2})
    else:
        block.update({"learning_starts": 32, "batch_size": 32, "buffer_size": 1000})
    path = tmp_path / f"{algo}.yaml"
    path.write_text(yaml.safe_dump({"algo": algo, SLOW: block}))
    return path


@pytest.mark.parametrize("algo", ["ppo", "sac"])
def test_train_command_saves_model_config_and_resumes(tmp_path: Path, algo: str) -> None:
    config = small_config(tmp_path, algo)
    run = tmp_path / "run"
    assert main(["train", str(config), "--run-dir", str(run), "--no-progress"]) == 0
    for name in ("model.zip", "vecnormalize.pkl", "config.yaml", "args.json", "command.txt",
                 "training.json"):
        assert (run / name).exists(), name
    saved = yaml.safe_load((run / "config.yaml").read_text())
    assert saved["env_id"] == SLOW and saved["env_config"]["actuation"]["frequency_range"] == 0.08
    assert "vivgym train" in (run / "command.txt").read_text()
    assert any((run / "tb").iterdir())
    assert (run / "eval" / "evaluations.npz").exists()
    checkpoints = sorted((run / "checkpoints").glob(f"{algo}_*_steps.zip"))
    assert checkpoints
    # save/load round trip: the loaded agent acts like the trained model
    agent = load_agent(run)
    obs = np.zeros(6, dtype=np.float32)
    a1, _ = agent.predict(obs)
    a2, _ = load_agent(run).predict(obs)
    np.testing.assert_array_equal(a1, a2)
    assert a1.shape == (4,) and np.all(np.abs(a1) <= 1.0)
    # resume from a checkpoint up to 512 steps in total
    resumed = tmp_path / "resumed"
    assert main(["train", str(config), "--run-dir", str(resumed), "--no-progress",
                 "--resume", str(checkpoints[0]), "--timesteps", "512"]) == 0
    assert json.loads((resumed / "training.json").read_text())["timesteps"] >= 512


def test_bad_agent_config_is_an_error_naming_the_key(tmp_path: Path) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump({"algo": "ppo", SLOW: {"n_stepz": 64}}))
    with pytest.raises(ConfigError, match="n_stepz: unknown key"):
        load_train_spec(path)
    path.write_text(yaml.safe_dump({"algo": "ppo", SLOW: {"env_kwargs": {"windy": 1}}}))
    with pytest.raises(ConfigError, match="windy: unknown key"):
        load_train_spec(path)


def test_linear_schedules_in_agent_configs(tmp_path: Path) -> None:
    spec = load_train_spec("ppo", learning_rate="lin_3e-4", clip_range="lin_0.2")
    rate = spec.hyperparams["learning_rate"]
    assert rate(1.0) == pytest.approx(3e-4) and rate(0.25) == pytest.approx(7.5e-5)
    assert spec.to_dict()["hyperparams"]["clip_range"] == "lin_0.2"  # as written in config.yaml
    for bad in ("lin_x", "exp_3e-4", "lin_-1"):
        with pytest.raises(ConfigError, match="learning_rate"):
            load_train_spec("ppo", learning_rate=bad)


def test_evaluator_on_the_baselines() -> None:
    seeds = [1, 2]
    policies = [FixedPolicy(np.array([-1.0, 1.0, -1.0, 1.0]), name="best fixed"),
                OracleAdaptive(horizon=500.0, frequency_points=5, damping_points=2),
                RandomPolicy(4, seed=0)]
    results = {env_id: [evaluate_policy(p, env_id, seeds, env_kwargs=QUICK_ENV)
                        for p in policies] for env_id in (SLOW, ROM)}
    first = results[SLOW][0]
    assert [e.seed for e in first.episodes] == seeds
    assert len(first.episodes[0].amplitude) == 8
    # the fixed policy moves at the rate limit (0.25 per decision) and then holds
    s = first.episodes[0].settings[:, 0]
    np.testing.assert_allclose(s[:4], [-0.25, -0.5, -0.75, -1.0])
    # effort: frequency settings move 0.25 four times; the damping settings start at the
    # top of their 0..1x range (nominal) and stay
    assert first.episodes[0].effort == pytest.approx(2 * 4 * 0.25 ** 2, rel=1e-9)
    oracle = results[ROM][1]
    assert oracle.policy == "oracle adaptive"
    assert all(np.all(np.isfinite(e.amplitude)) for e in oracle.episodes)


@pytest.mark.parametrize("env_id", [SLOW, ROM])
def test_the_oracle_plans_a_batch_of_copies_as_each_alone(env_id: str) -> None:
    """Planning every copy of a vector env in one batch gives each copy the plan it gets
    alone (the candidates of different copies never mix)."""
    oracle = OracleAdaptive(horizon=500.0, frequency_points=5, damping_points=2)
    both = evaluate_policy(oracle, env_id, [3, 4], env_kwargs=QUICK_ENV)
    for episode in both.episodes:
        alone = evaluate_policy(oracle, env_id, [episode.seed], env_kwargs=QUICK_ENV)
        np.testing.assert_array_equal(alone.episodes[0].settings, episode.settings)
        np.testing.assert_allclose(alone.episodes[0].amplitude, episode.amplitude,
                                   rtol=1e-12)
    assert not np.array_equal(both.episodes[0].settings, both.episodes[1].settings)


def test_fixed_cost_equals_the_evaluated_episode_mean() -> None:
    """Two routes to one number: the vector-env cost of a fixed setting and the evaluator."""
    setting = np.array([0.5, 0.0, 0.5, 0.0])
    cost = fixed_setting_cost(SLOW, setting, seeds=np.array([3, 4]), env_kwargs=QUICK_ENV)
    result = evaluate_policy(FixedPolicy(setting), SLOW, [3, 4], env_kwargs=QUICK_ENV)
    assert cost == pytest.approx(np.mean([e.mean_amplitude for e in result.episodes]),
                                 rel=1e-12)


def test_interval_and_targets_arithmetic() -> None:
    mean, _, hi = interval(np.array([1.0, 2.0, 3.0]))
    assert mean == 2.0 and hi - mean == pytest.approx(4.302653 / np.sqrt(3), rel=1e-6)
    rows = {SLOW: {"best fixed": {"iqm": 0.2}, "oracle adaptive": {"iqm": 0.1},
                   "PPO": {"iqm": 0.125, "iqm_ci": [0.11, 0.19]},
                   "SAC": {"iqm": 0.15, "iqm_ci": [0.12, 0.16]}},
            ROM: {"best fixed": {"iqm": 0.2}, "PPO": {"iqm": 0.19, "iqm_ci": [0.15, 0.21]}}}
    checks = targets(rows, ["PPO", "SAC"])
    assert [c["met"] for c in checks] == [True, True, True, False]
    assert checks[0]["value"] == "50.0 %"
    assert checks[1]["value"].startswith("75.0 %") and "(PPO)" in checks[1]["check"]
    assert checks[3]["value"] == "upper end 0.2100 >= 0.2000"


@pytest.mark.slow
def test_best_fixed_beats_a_per_absorber_grid() -> None:
    """The optimiser's best fixed setting against a 5⁴ grid over per-absorber settings (on 8
    of the 16 episodes the optimiser used): nothing on the grid is better by more than 1 %."""
    import itertools

    from vivgym.agents.baselines import FixedCost, best_fixed_setting

    seeds = np.arange(5000, 5008)
    kw = {"config": "adaptive"}
    best = best_fixed_setting(SLOW, seeds=seeds, env_kwargs=kw)
    values = np.linspace(-1.0, 1.0, 5)
    cost = FixedCost(SLOW, seeds, kw)
    grid = min(cost(np.array(s)) for s in itertools.product(values, values, values, values))
    assert grid >= 0.99 * best["cost"], (grid, best)
