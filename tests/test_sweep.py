"""``vivgym sweep`` (issue 13, item 4): its checks without Ray, and one tiny sweep on a local Ray
(slow; ``make test-ray`` runs it in the Ray virtual environment)."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

from vivgym.cli.main import main
from vivgym.errors import ConfigError

TINY = """\
scenario: adaptive
seeds: [0, 1]
agents:
  - {algo: ppo, settings: {n_timesteps: 4096, n_envs: 16, n_steps: 32, batch_size: 256,
                           net_arch: [16, 16]}}
  - {algo: sac, settings: {n_timesteps: 600, n_envs: 4, learning_starts: 200,
                           gradient_steps: 1, batch_size: 64, net_arch: [16, 16]}}
best_fixed: {episodes: 2, grid: 3, budget: 20, check_points: 3}
evaluation: {episodes: 2}
oracle: {horizon: 500.0, frequency_points: 5, damping_points: 2}
statistics: {resamples: 200}
"""
"""A main-job config that trains in seconds (PPO: 8 updates; SAC: 600 steps)."""


@pytest.fixture
def tiny(tmp_path: Path) -> Path:
    path = tmp_path / "tiny.yaml"
    path.write_text(TINY)
    return path


def _no_ray(monkeypatch: pytest.MonkeyPatch) -> None:
    for name in ("ray", "ray.tune"):
        monkeypatch.setitem(sys.modules, name, None)  # import ray -> ImportError


@pytest.mark.parametrize(("changes", "message"), [
    ({"seeds": []}, r"^seeds: give 1 to 100"),
    ({"seeds": [3, 3]}, r"^seeds: must be distinct"),
    ({"seeds": [-1]}, r"^seeds\[0\]: must be an integer"),
    ({"algos": ["dqn"]}, r"^algos: unknown algorithm 'dqn' \(allowed: ppo, sac\)"),
    ({"algos": []}, r"^algos: give one or more"),
    ({"algos": ["ppo", "ppo"]}, r"^algos: each algorithm once"),
    ({"scenarios": ["windy"]}, r"^scenarios: unknown scenario 'windy' \(a name under "
                               r"configs/envs/: adaptive"),
    ({"scenarios": []}, r"^scenarios: give 1 to"),
    ({"scenarios": ["adaptive", "adaptive"]}, r"^scenarios: .* would share the folder"),
    ({"cpus_per_trial": 0}, r"^cpus_per_trial: must be an integer in \[1, 256\]"),
    ({"address": " "}, r"^address: expected a Ray address"),
])
def test_bad_arguments_name_the_option(tiny: Path, tmp_path: Path, changes: dict,
                                       message: str) -> None:
    from vivgym.agents.sweep import plan_sweep

    with pytest.raises(ConfigError, match=message):
        plan_sweep(tiny, output=tmp_path / "out", **changes)


def test_algo_missing_from_the_config(tmp_path: Path) -> None:
    from vivgym.agents.sweep import plan_sweep

    path = tmp_path / "ppo_only.yaml"
    path.write_text(TINY.split("  - {algo: sac")[0] + "best_fixed: {episodes: 2}\n")
    with pytest.raises(ConfigError, match=r"^algos: 'sac' has no entry in the agents of"):
        plan_sweep(path, algos=["sac"], output=tmp_path / "out")


def test_defaults_come_from_the_config(tiny: Path, tmp_path: Path) -> None:
    from vivgym.agents.sweep import plan_sweep

    plan = plan_sweep(tiny, output=tmp_path / "out")
    assert plan.seeds == [0, 1] and plan.algos == ["ppo", "sac"]
    assert plan.scenarios == {"adaptive": "adaptive"}
    assert plan.output.is_absolute() and plan.cpus_per_trial == 1
    assert [a["algo"] for a in plan.agents] == ["ppo", "sac"]
    assert len(plan.seed_folders()) == 4
    scenario = tmp_path / "calm.yaml"
    scenario.write_text("extends: adaptive\n")
    plan = plan_sweep(tiny, algos=["sac"], scenarios=[str(scenario), "default"],
                      output=tmp_path / "out")
    assert plan.scenarios == {"calm": str(scenario.resolve()), "default": "default"}
    assert plan.agents == [{"algo": "sac", "settings": plan.agents[0]["settings"]}]


def test_bad_scenario_file_is_named(tiny: Path, tmp_path: Path) -> None:
    from vivgym.agents.sweep import plan_sweep

    bad = tmp_path / "bad.yaml"
    bad.write_text("episode_steps: 0\n")
    with pytest.raises(ConfigError, match=r"^scenarios: '.*bad.yaml': .*episode_steps"):
        plan_sweep(tiny, scenarios=[str(bad)], output=tmp_path / "out")


def test_output_that_is_not_a_sweep_is_refused(tiny: Path, tmp_path: Path) -> None:
    from vivgym.agents.sweep import plan_sweep

    (tmp_path / "busy").mkdir()
    (tmp_path / "busy" / "notes.txt").write_text("mine")
    with pytest.raises(ConfigError, match=r"^output: .*busy holds files but no sweep.json"):
        plan_sweep(tiny, output=tmp_path / "busy")


def test_without_ray_the_error_says_how_to_install_it(
        tiny: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
        capsys: pytest.CaptureFixture[str]) -> None:
    from vivgym.agents.sweep import RayMissingError, run_sweep

    _no_ray(monkeypatch)
    with pytest.raises(RayMissingError, match=r'pip install "vivgym\[ray\]"'):
        run_sweep(tiny, output=tmp_path / "out")
    assert not (tmp_path / "out").exists()  # nothing written before Ray is there
    assert main(["sweep", str(tiny), "--output", str(tmp_path / "out")]) == 2
    assert 'pip install "vivgym[ray]"' in capsys.readouterr().err


def test_cli_bounds(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["sweep", "--cpus-per-trial", "0"]) == 2
    assert "--cpus-per-trial: must be an integer in [1, 256]" in capsys.readouterr().err
    assert main(["sweep", "--seeds", "x"]) == 2
    assert "--seeds: must be an integer" in capsys.readouterr().err


@pytest.mark.slow
def test_sweep_two_seeds_two_algorithms_on_local_ray(tiny: Path, tmp_path: Path) -> None:
    pytest.importorskip("ray.tune")
    out = tmp_path / "sweep"
    assert main(["sweep", str(tiny), "--seeds", "0", "1", "--algos", "ppo", "sac",
                 "--scenarios", "adaptive", "--output", str(out), "--no-progress"]) == 0
    record = json.loads((out / "sweep.json").read_text())
    assert record["seeds"] == [0, 1] and record["algos"] == ["ppo", "sac"]
    assert record["output"] == str(out) and record["ray_storage"] == str(out / "ray")
    trials = {(t["algo"], t["seed"]): t for t in record["trials"]}
    assert set(trials) == {(a, s) for a in ("ppo", "sac") for s in (0, 1)}
    assert all(t["trained"] == 1 and t["steps_per_second"] > 0 for t in trials.values())
    assert json.loads((out / "run.json").read_text())["kind"] == "sweep"
    assert any((out / "ray").iterdir())
    scenario = out / "adaptive"
    for algo in ("ppo", "sac"):
        for seed in (0, 1):
            folder = scenario / algo / f"seed_{seed}"
            for name in ("policy.pt", "curve.json", "config.yaml", "run.json"):
                assert (folder / name).is_file(), folder / name
            assert json.loads((folder / "run.json").read_text())["seed"] == seed
    report = json.loads((scenario / "report.json").read_text())
    for name in ("PPO", "SAC"):
        assert len(report["policies"][name]["slowflow"]["seeds"]) == 2
    assert report["training_seeds"] == [0, 1]
    assert json.loads((scenario / "run.json").read_text())["kind"] == "main"
