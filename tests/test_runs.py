"""Run folders are never half-written: interrupted runs are refused by name, resumed runs keep
their history, checkpoints come in pairs."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

from vivgym.agents.runs import MARKER, check_complete, open_run, write_marker
from vivgym.agents.train import load_agent
from vivgym.cli.main import main
from vivgym.errors import ConfigError

SLOW = "vivgym/ConductorVIVSlowFlow-v0"
QUICK_ENV = {"config": "adaptive", "episode_steps": 8, "warmup_time": 1000.0}


def test_open_run_refuses_a_used_folder_unless_told(tmp_path: Path) -> None:
    run = open_run(tmp_path / "new")
    (run / "model.zip").write_text("x")
    with pytest.raises(ConfigError, match=r"--run-dir: .*new already holds an incomplete run"):
        open_run(run)
    write_marker(run, "train")
    with pytest.raises(ConfigError, match="already holds a complete run"):
        open_run(run)
    open_run(run, resume=True)
    assert (run / "model.zip").exists() and not (run / MARKER).exists()
    open_run(run, overwrite=True)
    assert not any(run.iterdir())
    with pytest.raises(ConfigError, match="not both"):
        open_run(run, overwrite=True, resume=True)
    (tmp_path / "file").write_text("")
    with pytest.raises(ConfigError, match="is not a folder"):
        open_run(tmp_path / "file")


def test_readers_refuse_incomplete_or_foreign_runs(tmp_path: Path) -> None:
    run = tmp_path / "run"
    run.mkdir()
    (run / "config.yaml").write_text("algo: ppo\n")
    with pytest.raises(ConfigError, match=r"agent: .*run: not a complete run"):
        load_agent(run)
    write_marker(run, "main")
    with pytest.raises(ConfigError, match="a 'main' run, not a complete 'train' run"):
        check_complete(run, "train")
    with pytest.raises(ConfigError, match="no such run folder"):
        load_agent(tmp_path / "missing")
    assert main(["evaluate", "--agent", str(run), "--baselines", ""]) == 2


def _config(tmp_path: Path, timesteps: int) -> Path:
    block = {"n_envs": 2, "n_timesteps": timesteps, "env_kwargs": QUICK_ENV, "eval_freq": 128,
             "eval_episodes": 1, "checkpoint_freq": 128, "n_steps": 64, "batch_size": 64,
             "n_epochs": 1, "policy_kwargs": {"net_arch": [8]}}
    path = tmp_path / "ppo.yaml"
    path.write_text(yaml.safe_dump({"algo": "ppo", SLOW: block}))
    return path


def test_interrupted_training_is_refused_then_resumed_with_its_history(tmp_path: Path) -> None:
    config, run = _config(tmp_path, 10_000_000), tmp_path / "run"
    command = [sys.executable, "-m", "vivgym.cli.main", "train", str(config), "--run-dir",
               str(run), "--no-progress"]
    child = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 120
    while len(list((run / "checkpoints").glob("ppo_*_steps.zip"))) < 2:
        assert child.poll() is None, child.stderr.read().decode()[-2000:]
        assert time.monotonic() < deadline, "no checkpoints after 120 s"
        time.sleep(0.2)
    child.send_signal(signal.SIGTERM)  # at any moment: maybe in the middle of a checkpoint
    child.wait(timeout=60)
    with pytest.raises(ConfigError, match="not a complete run"):
        load_agent(run)
    with pytest.raises(ConfigError, match="already holds an incomplete run"):
        open_run(run)
    checkpoints = sorted((run / "checkpoints").glob("ppo_*_steps.zip"),
                         key=lambda p: int(p.stem.split("_")[1]))
    for checkpoint in checkpoints:  # every finished checkpoint has its statistics
        steps = checkpoint.stem.split("_")[1]
        assert (checkpoint.parent / f"ppo_vecnormalize_{steps}_steps.pkl").is_file()
    before = np.load(run / "eval" / "evaluations.npz")["timesteps"]
    last = checkpoints[-1]
    done = int(last.stem.split("_")[1])
    assert main(["train", str(_config(tmp_path, done + 256)), "--run-dir", str(run),
                 "--no-progress", "--resume", str(last)]) == 0
    record = check_complete(run, "train")
    assert record["timesteps"] >= done + 256
    after = np.load(run / "eval" / "evaluations.npz")["timesteps"]
    kept = before[before <= done]
    np.testing.assert_array_equal(after[:len(kept)], kept)
    assert after[-1] > done
    assert json.loads((run / "training.json").read_text())["timesteps"] == record["timesteps"]
    load_agent(run)


def test_output_paths_are_checked_before_any_compute(tmp_path: Path, capsys) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("")
    started = time.perf_counter()
    for argv in (["simulate", "paper/fig8", "--sigma", "0", "--plot", str(blocker / "x.png")],
                 ["frc", "paper/fig8", "--plot", str(blocker / "x.png")],
                 ["compare", "paper/fig8", "--sigma", "0", "--plot", str(tmp_path)],
                 ["figure", "fig8", "--out", str(blocker / "d")],
                 ["evaluate", "--baselines", "nominal", "--out", str(blocker / "d")]):
        assert main(argv) == 2, argv
        assert "--plot" in capsys.readouterr().err or "--out" in argv
    assert time.perf_counter() - started < 5.0  # nothing was computed


def test_figure_names_never_leave_the_paper_folder(tmp_path: Path, capsys) -> None:
    assert main(["figure", "../systems/fig8_one_absorber", "--out", str(tmp_path / "d")]) == 2
    assert "unknown figure" in capsys.readouterr().err
    assert not list(tmp_path.rglob("*.png"))
