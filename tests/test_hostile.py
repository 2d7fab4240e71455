"""Hostile input (issue 12): nothing hangs, nothing is lost, nothing lies.

Each hostile input runs as a real ``vivgym`` process with a time limit (20 s) and an address
space limit of 1 GiB (``RLIMIT_AS``; measured enough for the CLI's imports, numba included),
and must end with exit status 2, a one-line ``vivgym <cmd>: error: ...`` naming the problem
and no traceback. The loader and the expression evaluator are also tested in-process.
"""

from __future__ import annotations

import json
import math
import resource
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from vivgym.errors import ConfigError
from vivgym.expressions import evaluate_number
from vivgym.resources import CONFIG_ROOT
from vivgym.yamlio import MAX_YAML_BYTES, load_yaml, parse_yaml

TIMEOUT = 20
MEMORY = 1 << 30

FIG8 = load_yaml(CONFIG_ROOT / "paper" / "fig8.yaml")
BOMB_ANCHORS = 'lol0: &a0 ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]\n' + "".join(
    f"lol{i}: &a{i} [*a{i - 1}, *a{i - 1}, *a{i - 1}, *a{i - 1}, *a{i - 1}, *a{i - 1}, "
    f"*a{i - 1}, *a{i - 1}, *a{i - 1}]\n" for i in range(1, 9))


def _limits() -> None:
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY, MEMORY))


def vivgym(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "vivgym.cli.main", *args], cwd=cwd,
                          capture_output=True, text=True, timeout=TIMEOUT, preexec_fn=_limits)


def expect_error(result: subprocess.CompletedProcess[str], command: str, *needles: str) -> None:
    assert result.returncode == 2, result.stderr[-2000:]
    assert "Traceback" not in result.stderr, result.stderr[-2000:]
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr[-2000:]
    assert lines[0].startswith(f"vivgym {command}: error: "), lines[0]
    for needle in needles:
        assert needle in lines[0], lines[0]


def parameter_file(tmp_path: Path, text: str | None = None, **changes: object) -> Path:
    data = {**FIG8, **changes}
    path = tmp_path / "hostile.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False) if text is None else text)
    return path


def env_file(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "env.yaml"
    path.write_text(text)
    return path


def _fig8_text() -> str:
    return yaml.safe_dump(FIG8, sort_keys=False)


PARAMETER_CASES = {
    "alias bomb in notes": (_fig8_text() + BOMB_ANCHORS + "notes: *a8\n", ["anchors (&a0)"]),
    "alias bomb in sweep labels": (
        BOMB_ANCHORS + _fig8_text().replace("sweep:", "sweep:\n  labels: *a8", 1)
        if "sweep:" in _fig8_text() else BOMB_ANCHORS + _fig8_text(), ["anchors"]),
    "alias bomb in a number": (_fig8_text().replace("mode: 1", "mode: &m 1\nsigma: *m"),
                               ["anchors (&m)"]),
    "nesting 5000 deep": (_fig8_text() + "notes: " + "[" * 5000 + "]" * 5000 + "\n",
                          ["nested deeper than 32 levels"]),
    "duplicate keys": (_fig8_text() + "mode: 2\n", ["duplicate key 'mode'"]),
    "5000-digit integer": (_fig8_text().replace("mode: 1", "mode: " + "7" * 5000),
                           ["integer of 5000 digits"]),
    "expression of 1000 terms": (_fig8_text().replace("mu: ", "mu: " + "1+" * 1000 + "0 #"),
                                 ["cable.mu: an expression of 2001 characters"]),
    "huge power": (_fig8_text().replace("f_L: 2000", "f_L: 10**5000"),
                   ["cable.f_L: must be finite", "overflows"]),
    "s 1e300": (_fig8_text().replace("s: 2", "s: 1.0e+300", 1), ["cable.s: must be in [0, 10000]"]),
    "mode 1000000": (_fig8_text().replace("mode: 1", "mode: 1000000"),
                     ["mode: must be an integer in [1, 20]"]),
    "syntax error": (_fig8_text() + "cable: {s: 2\n", ["not valid YAML: line"]),
    "multi-MB file": (_fig8_text() + "notes: " + "x" * (3 << 20) + "\n",
                      [f"larger than {MAX_YAML_BYTES} bytes"]),
}


SUBPROCESS_PARAMETER_CASES = ("alias bomb in notes", "nesting 5000 deep", "s 1e300",
                              "5000-digit integer")


@pytest.mark.parametrize("case", sorted(PARAMETER_CASES))
def test_hostile_parameter_file(tmp_path: Path, case: str) -> None:
    """Every case in-process (fast); a representative subset also as a real process."""
    from vivgym.config import load_parameter_set

    text, needles = PARAMETER_CASES[case]
    path = parameter_file(tmp_path, text)
    started = time.perf_counter()
    with pytest.raises(ConfigError) as info:
        load_parameter_set(path)
    assert time.perf_counter() - started < 2.0
    assert str(info.value).startswith(f"{path}: ")
    assert "\n" not in str(info.value)
    for needle in needles:
        assert needle in str(info.value)
    if case in SUBPROCESS_PARAMETER_CASES:
        expect_error(vivgym("modes", str(path)), "modes", str(path), *needles)


ENV_CASES = {
    "warmup_time": ("warmup_time: 1.0e+12\n", "env.warmup_time: must be in [0, 100000]"),
    "decision_interval small": ("decision_interval: 1.0e-9\n",
                                "env.decision_interval: must be in [1, 10000]"),
    "decision_interval large": ("decision_interval: 1.0e+7\n",
                                "env.decision_interval: must be in [1, 10000]"),
    "steps_per_period": ("integrator: {steps_per_period: 10000000}\n",
                         "env.integrator.steps_per_period: must be an integer in [8, 1000]"),
    "episode_steps": ("episode_steps: 1000000000000000000000\n",
                      "env.episode_steps: must be an integer in [1, 100000]"),
    "reward amplitude": ("reward: {amplitude: 1.0e+308}\n",
                         "env.reward.amplitude: must be in [0, 1e+06]"),
    "alias bomb in description": (BOMB_ANCHORS + "description: *a8\n", "anchors"),
    "override mode": ("overrides: {mode: 1000000}\n", "mode: must be an integer in [1, 20]"),
}


@pytest.mark.parametrize("case", sorted(ENV_CASES))
def test_hostile_env_config(tmp_path: Path, case: str) -> None:
    text, needle = ENV_CASES[case]
    path = env_file(tmp_path, text)
    expect_error(vivgym("evaluate", "--scenario", str(path), "--baselines", "nominal",
                        "--out", str(tmp_path / "out")), "evaluate", str(path), needle)
    assert not (tmp_path / "out").exists()


def cli_cases(tmp: Path) -> dict[str, tuple[list[str], str, list[str]]]:
    (tmp / "empty_run").mkdir()
    (tmp / "list.yaml").write_text("- 1\n- 2\n")
    (tmp / "broken.yaml").write_text("seed: [1\n")
    (tmp / "bad_agent.yaml").write_text("algo: ppo\nvivgym/ConductorVIVSlowFlow-v0: {n_envs: [\n")
    (tmp / "main_bad_agent.yaml").write_text("agents:\n  - {algo: ppo, settings: {n_envs: [1]}}\n")
    out = str(tmp / "out")
    return {
        "modes --count 100000": (["modes", "paper/fig8", "--count", "100000"], "modes",
                                 ["--count: must be an integer in [1, 200]"]),
        "bench --repeats 0": (["bench", "rom", "--repeats", "0"], "bench",
                              ["--repeats: must be an integer in [1, 100]"]),
        "simulate --duration 1e300": (["simulate", "paper/fig8", "--sigma", "0", "--duration",
                                       "1e300"], "simulate", ["--duration: must be a number"]),
        "simulate --sigma nan": (["simulate", "paper/fig8", "--sigma", "nan"], "simulate",
                                 ["--sigma: must be a number"]),
        "evaluate --episodes 0": (["evaluate", "--episodes", "0", "--out", out], "evaluate",
                                  ["--episodes: must be an integer in [1, 10000]"]),
        "evaluate --seed -1": (["evaluate", "--seed", "-1", "--out", out], "evaluate",
                               ["--seed: must be an integer in [0, 2147483647]"]),
        "missing --best-fixed": (["evaluate", "--baselines", "best-fixed", "--best-fixed",
                                  str(tmp / "nope.json"), "--out", out], "evaluate",
                                 ["--best-fixed", "nope.json", "cannot read"]),
        "agent folder without config.yaml": (["evaluate", "--baselines", "", "--agent",
                                              str(tmp / "empty_run"), "--out", out],
                                             "evaluate", ["empty_run", "not a complete run"]),
        "missing parameter file": (["modes", str(tmp / "nope.yaml")], "modes",
                                   ["nope.yaml", "cannot read"]),
        "train --seed -1": (["train", "ppo", "--seed", "-1"], "train", ["--seed"]),
        "YAML error in agent spec": (["train", str(tmp / "bad_agent.yaml")], "train",
                                     ["bad_agent.yaml", "not valid YAML: line"]),
        "main config is a list": (["main", str(tmp / "list.yaml"), "--output", out], "main",
                                  ["list.yaml", "expected a mapping"]),
        "YAML error in main config": (["main", str(tmp / "broken.yaml"), "--output", out],
                                      "main", ["broken.yaml", "not valid YAML"]),
        "main --seeds -1": (["main", "--seeds", "0", "-1", "--output", out], "main",
                            ["--seeds: must be an integer in [0, 2147483647]"]),
        "bad agent spec in main": (["main", str(tmp / "main_bad_agent.yaml"), "--output", out],
                                   "main", ["main_bad_agent.yaml", "agents[0].settings.n_envs",
                                            "must be an integer in [1, 4096]"]),
    }


CLI_NAMES = sorted([
    "modes --count 100000", "bench --repeats 0", "simulate --duration 1e300",
    "simulate --sigma nan", "evaluate --episodes 0", "evaluate --seed -1",
    "missing --best-fixed", "agent folder without config.yaml", "missing parameter file",
    "train --seed -1", "YAML error in agent spec", "main config is a list",
    "YAML error in main config", "bad agent spec in main", "main --seeds -1"])


@pytest.mark.parametrize("case", CLI_NAMES)
def test_hostile_command_line(tmp_path: Path, case: str) -> None:
    args, command, needles = cli_cases(tmp_path)[case]
    expect_error(vivgym(*args, cwd=tmp_path), command, *needles)
    assert not (tmp_path / "out").exists()  # nothing computed, nothing written


def test_json_output_is_strict_with_a_reason(tmp_path: Path) -> None:
    path = parameter_file(tmp_path, _fig8_text().replace("f_L: 2000", "f_L: 0"))
    result = vivgym("simulate", str(path), "--sigma", "0", "--duration", "50", "--json")
    assert "Traceback" not in result.stderr
    assert "NaN" not in result.stdout
    data = json.loads(result.stdout, parse_constant=lambda c: pytest.fail(f"bare {c}"))
    assert any("not finite; written as null" in note for note in data["notes"])


def test_bad_agent_settings_in_main_fail_within_a_second(tmp_path: Path) -> None:
    from vivgym.agents.main_job import load_main_config

    load_main_config()  # imports warmed
    main = tmp_path / "main.yaml"
    main.write_text("agents:\n  - {algo: ppo}\n  - {algo: sac, settings: {n_envs: 0}}\n")
    started = time.perf_counter()
    with pytest.raises(ConfigError, match=r"agents\[1\]\.settings\.n_envs: must be an "
                                          r"integer in \[1, 4096\]"):
        load_main_config(main)
    assert time.perf_counter() - started < 1.0
    main.write_text("seeds: [0, 0]\n")
    with pytest.raises(ConfigError, match="seeds: must be distinct"):
        load_main_config(main)
    main.write_text("seeds: [-1]\n")
    with pytest.raises(ConfigError, match=r"seeds\[0\]: must be an integer"):
        load_main_config(main)
    main.write_text("agents:\n  - {algo: ppo}\n  - {algo: ppo}\n")
    with pytest.raises(ConfigError, match="each algorithm once"):
        load_main_config(main)


# ---------------------------------------------------------------- in-process: loader, numbers

@pytest.mark.parametrize(("text", "needle"), [
    ("a: &x 1\nb: *x\n", "anchors (&x)"),
    ("a: *x\n", "aliases (*x)"),                        # an undefined alias
    ("a: 1\na: 2\n", "line 2, column 1: duplicate key 'a'"),
    ("a: {b: 1, b: 2}\n", "duplicate key 'b'"),
    ("a: " + "{b: " * 40 + "1" + "}" * 40 + "\n", "nested deeper than 32"),
    ("a: " + "9" * 1001 + "\n", "integer of 1001 digits"),
    ("a: !!python/object/apply:os.system [ls]\n", "could not determine a constructor"),
    ("? [1, 2]\n: 3\n", "unhashable key"),
    ("a: [1\n", "not valid YAML: line 2"),
])
def test_loader_refuses(text: str, needle: str) -> None:
    with pytest.raises(ConfigError) as info:
        parse_yaml(text, "x.yaml")
    assert str(info.value).startswith("x.yaml: ")
    assert needle in str(info.value)


def test_loader_limits_size_and_reads_shipped_files_fast(tmp_path: Path) -> None:
    path = tmp_path / "big.yaml"
    path.write_bytes(b"a: 1\n" + b"#" * MAX_YAML_BYTES)
    with pytest.raises(ConfigError, match="larger than"):
        load_yaml(path)
    path.write_text("a:\n" + "  - 1.5\n" * 20_000)
    started = time.perf_counter()
    assert len(load_yaml(path)["a"]) == 20_000
    assert time.perf_counter() - started < 5.0
    path.write_bytes(b"a: \xff\n")
    with pytest.raises(ConfigError, match="not UTF-8"):
        load_yaml(path)
    for shipped in CONFIG_ROOT.rglob("*.yaml"):     # no shipped file uses what is refused
        load_yaml(shipped)


@pytest.mark.parametrize(("value", "needle"), [
    ("10**5000", "overflows"),
    ("9" * 5000, "an expression of 5000 characters"),
    ("+".join(["1"] * 1000), "an expression of 1999 characters"),
    ("(" * 150 + "1" + ")" * 150, "an expression of 301 characters"),
    ("-" * 199 + "1", "is not a number"),
    ("+".join(["1"] * 60), "more than 100 terms"),
    (10**5000, "an integer of about 5001 digits"),
    ("2**1023*2", "must be finite"),
    ("(-8)**(1/3)", "is not a number"),
], ids=lambda v: v[:16] if isinstance(v, str) else type(v).__name__)
def test_expressions_fail_named(value: object, needle: str) -> None:
    with pytest.raises(ConfigError) as info:
        evaluate_number(value, "cable.mu")
    assert str(info.value).startswith("cable.mu: ")
    assert needle in str(info.value)
    assert len(str(info.value)) < 300


def test_reward_bound_is_finite() -> None:
    from vivgym.envs.config import LIMITS

    worst = (LIMITS["reward.amplitude"][1] * LIMITS["amplitude_limit"][1]
             + 4.0 * LIMITS["reward.effort"][1])
    assert math.isfinite(worst) and worst < 3.4e38  # finite even in float32
