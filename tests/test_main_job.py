"""The main job end to end on a tiny configuration: the report's numbers and schema."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from vivgym.agents.main_job import run_main
from vivgym.agents.statistics import iqm, iqm_interval, probability_of_improvement
from vivgym.errors import ConfigError

TINY = """
scenario: {scenario}
output: {output}
seeds: [3, 7]
agents:
  - {{algo: ppo, settings: {{n_timesteps: 2048, n_envs: 16, n_steps: 16, batch_size: 128,
                             net_arch: [8]}}}}
  - {{algo: sac, settings: {{n_timesteps: 96, n_envs: 8, learning_starts: 48, batch_size: 16,
                             gradient_steps: 1, net_arch: [8]}}}}
best_fixed: {{episodes: 2, grid: 2, budget: 12, check_points: 2}}
evaluation: {{episodes: 3}}
oracle: {{horizon: 200.0, frequency_points: 3, damping_points: 2}}
statistics: {{resamples: 200}}
"""


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory) -> Path:
    root = tmp_path_factory.mktemp("main")
    scenario = root / "short.yaml"
    scenario.write_text("extends: adaptive\nepisode_steps: 6\nwarmup_time: 300.0\n")
    config = root / "main.yaml"
    config.write_text(TINY.format(scenario=scenario, output=root / "out"))
    run_main(config, progress=False, argv=["test"])
    return root


def test_report_json_lets_a_reader_recompute_every_claim(tiny_run: Path) -> None:
    data = json.loads((tiny_run / "out" / "report.json").read_text())
    assert data["runtime_s"] > 0 and data["machine"]["cores"] >= 1
    assert data["machine"]["libraries"]["numpy"] == np.__version__
    assert set(data["stages_s"]) >= {"train PPO (2 seeds)", "train SAC (2 seeds)"}
    assert data["training_seeds"] == [3, 7]
    fixed = np.array(data["policies"]["best fixed"]["slowflow"]["scores"])
    assert fixed.shape == (1, 3)
    for agent in ("PPO", "SAC"):
        for backend in ("slowflow", "rom"):
            row = data["policies"][agent][backend]
            scores = np.array(row["scores"])
            assert scores.shape == (2, 3)
            np.testing.assert_allclose(row["seeds"], scores.mean(axis=1))
            assert row["iqm"] == pytest.approx(iqm(scores))
            assert row["iqm_ci"] == pytest.approx(list(iqm_interval(scores, resamples=200)))
            assert row["iqm_ci"][0] <= row["iqm"] <= row["iqm_ci"][1]
            reference = np.array(data["policies"]["best fixed"][backend]["scores"])
            assert row["probability_of_improvement_over_best_fixed"] == pytest.approx(
                probability_of_improvement(scores, reference))
    checks = [c["check"] for c in data["targets"]]
    assert any("closes >= 70 %" in c for c in checks) and len(checks) == 4


def test_every_seed_has_its_folder_and_the_plots_exist(tiny_run: Path) -> None:
    out = tiny_run / "out"
    for algo in ("ppo", "sac"):
        for seed in (3, 7):
            folder = out / algo / f"seed_{seed}"
            assert (folder / "run.json").is_file() and (folder / "policy.pt").is_file()
            curve = json.loads((folder / "curve.json").read_text())
            assert len(curve["steps"]) == len(curve["amplitude"]) >= 1
    for name in ("report.md", "intervals.png", "learning_curves.png", "episodes.png",
                 "config.yaml", "run.json"):
        assert (out / name).is_file(), name
    text = (out / "report.md").read_text()
    assert "| PPO | 7 |" in text and "whole job" in text


def test_a_resumed_job_keeps_finished_seeds(tiny_run: Path) -> None:
    out = tiny_run / "out"
    before = (out / "ppo" / "seed_3" / "policy.pt").read_bytes()
    with pytest.raises(ConfigError, match=r"--overwrite .* or --resume"):
        run_main(tiny_run / "main.yaml", progress=False, argv=["test"])
    run_main(tiny_run / "main.yaml", progress=False, argv=["test"], resume=True)
    assert (out / "ppo" / "seed_3" / "policy.pt").read_bytes() == before
    data = json.loads((out / "report.json").read_text())
    assert data["training"]["PPO"]["seeds trained now"] == []
