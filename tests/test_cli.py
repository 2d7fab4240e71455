"""The command line as a user runs it: ``vivgym modes | simulate | bench``."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from vivgym.bench import bench_rom
from vivgym.cli.main import main
from vivgym.physics.beam import bare_frequency

ROOT = Path(__file__).resolve().parent.parent
PAPER_CONFIGS = sorted((ROOT / "configs" / "paper").glob("fig*.yaml"))


def run_json(capsys: pytest.CaptureFixture[str], *argv: str) -> dict:
    assert main(list(argv)) == 0
    return json.loads(capsys.readouterr().out)


def test_console_script_is_installed() -> None:
    result = subprocess.run([sys.executable, "-m", "vivgym.cli.main", "--help"],
                            capture_output=True, text=True, check=True)
    assert "modes" in result.stdout and "simulate" in result.stdout


def test_a_closed_pipe_stops_quietly() -> None:
    """``vivgym ... | head``: the reader closes the pipe before the JSON is written; the
    command stops with the shell's SIGPIPE status and nothing on stderr."""
    proc = subprocess.Popen([sys.executable, "-m", "vivgym", "line", "modes", "drake_300m",
                             "--count", "300", "--json"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    proc.stdout.close()
    err = proc.stderr.read()
    assert proc.wait(timeout=120) == 141
    assert err == ""


@pytest.mark.parametrize("config", PAPER_CONFIGS, ids=lambda p: p.stem)
def test_modes_runs_on_every_paper_config(config: Path,
                                          capsys: pytest.CaptureFixture[str]) -> None:
    out = run_json(capsys, "modes", str(config), "--count", "4", "--json")
    omega = np.array(out["omega"])
    assert len(omega) == 4 and np.all(np.diff(omega) > 0)
    for row in out["integrals"]:
        assert row["b1"] == pytest.approx(1.0, rel=1e-12)
        assert row["residual"] < 1e-12
        assert len(row["y_absorbers"]) == out["n_absorbers"]


def test_modes_without_absorbers_is_the_bare_beam(tmp_path: Path,
                                                  capsys: pytest.CaptureFixture[str]) -> None:
    config = tmp_path / "bare.yaml"
    config.write_text("cable: {s: 2, lam: 1, mu: 0, f_L: 0, alpha: 0}\n"
                      "wake: {G: 0, C_L0: 0, F: 0}\n")
    out = run_json(capsys, "modes", str(config), "--count", "6", "--json")
    np.testing.assert_allclose(out["omega"], bare_frequency(np.arange(1, 7), 2.0), rtol=1e-13)
    # √2 sin jπξ: ∫Y'² = (jπ)², ∫Y⁴ = 3/2, Y(0.5) = ±√2 for odd j
    np.testing.assert_allclose([r["b2"] for r in out["integrals"]],
                               (np.arange(1, 7) * np.pi) ** 2, rtol=1e-10)
    np.testing.assert_allclose([r["b12"] for r in out["integrals"]], 1.5, rtol=1e-10)
    assert out["integrals"][0]["y_midspan"] == pytest.approx(np.sqrt(2), rel=1e-12)


@pytest.mark.parametrize("config", PAPER_CONFIGS, ids=lambda p: p.stem)
def test_simulate_runs_on_every_paper_config(config: Path,
                                             capsys: pytest.CaptureFixture[str]) -> None:
    out = run_json(capsys, "simulate", str(config), "--sigma", "10", "--duration", "300",
                   "--json")
    for key in ("amplitude_midspan", "amplitude_y", "amplitude_q", "frequency", "steady"):
        assert key in out
    assert np.isfinite(out["amplitude_midspan"]) and out["amplitude_midspan"] > 0
    assert out["frequency"] == pytest.approx(out["omega_s"], rel=0.05)
    assert out["omega_s"] == pytest.approx(out["omega_y"] + out["epsilon"] ** 2 * 10, rel=1e-14)


def test_simulate_reaches_steady_state_and_plots(tmp_path: Path,
                                                 capsys: pytest.CaptureFixture[str]) -> None:
    plot = tmp_path / "history.png"
    out = run_json(capsys, "simulate", str(ROOT / "configs/paper/fig8.yaml"), "--sigma", "0",
                   "--json", "--plot", str(plot))
    assert out["steady"] is True and out["notes"] == []
    # midspan amplitude is |Y(0.5)| times the modal amplitude
    assert out["amplitude_midspan"] == pytest.approx(1.39968 * out["amplitude_y"], rel=1e-5)
    assert plot.stat().st_size > 10_000


def test_simulate_says_when_steady_state_was_not_reached(
        capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["simulate", str(ROOT / "configs/paper/fig8.yaml"), "--sigma", "0",
                 "--duration", "50"]) == 0
    captured = capsys.readouterr()
    assert "NOT steady" in captured.out
    assert "steady state not reached" in captured.err


@pytest.mark.parametrize(("yaml_text", "message"), [
    ("cable: {s: 2, lam: 1, mu: 0, f_L: 0, alpha: 0, sx: 3}\nwake: {G: 0, C_L0: 0, F: 0}\n",
     "cable.sx: unknown key"),
    ("cable: {s: 2, lam: 1, mu: 0, f_L: 0, alpha: 0}\nwake: {G: 0, C_L0: 0, F: 0}\n"
     "absorbers: [{xi: 1.2, alpha1: 0, alpha2: 0.2, k: 1}]\n", "absorbers[0].xi"),
    ("cable: {s: 2, lam: 1, mu: 0, f_L: 0, alpha: 0}\nwake: {G: 0, C_L0: 0, F: 0}\n"
     "absorbers: [{xi: 0.5, alpha1: 0, alpha2: 0, k: 1}]\n", "absorbers[0].alpha2"),
    ("cable: {s: 2, lam: 1, mu: .nan, f_L: 0, alpha: 0}\nwake: {G: 0, C_L0: 0, F: 0}\n",
     "cable.mu: must be finite"),
])
def test_bad_configs_exit_2_naming_the_key(tmp_path: Path, yaml_text: str, message: str,
                                           capsys: pytest.CaptureFixture[str]) -> None:
    config = tmp_path / "bad.yaml"
    config.write_text(yaml_text)
    assert main(["modes", str(config)]) == 2
    assert message in capsys.readouterr().err


def test_bad_arguments_are_reported(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["modes", str(ROOT / "configs/paper/fig8.yaml"), "--count", "0"]) == 2
    assert "--count" in capsys.readouterr().err
    assert main(["simulate", str(ROOT / "configs/paper/fig8.yaml"), "--sigma", "0",
                 "--duration", "-1"]) == 2
    assert "duration" in capsys.readouterr().err
    assert main(["modes", str(ROOT / "configs/paper/missing.yaml")]) == 2
    assert "cannot read" in capsys.readouterr().err


def test_bench_reports_the_three_rates() -> None:
    result = bench_rom(naive_periods=5, single_periods=200, batch_size=16, batch_periods=20,
                       repeats=1)
    for key in ("naive_periods_per_s", "single_periods_per_s", "batch_periods_per_s"):
        assert result[key] > 0
    # even on a loaded machine the compiled integrator beats solve_ivp by a wide margin
    assert result["single_periods_per_s"] > 20 * result["naive_periods_per_s"]


def test_the_command_line_starts_without_scipy_integrate_or_optimize() -> None:
    """Both take most of a second to import: the parser does not, nor an energy balance
    (a worker of ``line sweep`` solves one for each point's first damping ratio)."""
    code = ("import sys; from vivgym.cli.main import build_parser; build_parser(); "
            "import vivgym.lines.sweep, vivgym.physics.rom; "
            "from vivgym.lines.config import load_line; "
            "from vivgym.lines.energy_balance import energy_balance; "
            "energy_balance(load_line('drake_300m_damper'), 3.0); "
            "print(sorted(m for m in ('scipy.integrate', 'scipy.optimize') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout
    assert out.strip() == "[]"


def test_benches_time_their_runs_in_turn() -> None:
    """``_best_of_each`` runs each function once per round, in turn, and keeps the best."""
    import time

    from vivgym.bench import _best_of_each

    calls: list[int] = []

    def run(i: int, pause: float):
        def go() -> None:
            calls.append(i)
            time.sleep(pause)
        return go

    best = _best_of_each([run(0, 0.05), run(1, 0.001)], 3)
    assert calls == [0, 1, 0, 1, 0, 1]
    assert best[0] >= 0.05 and best[1] >= 0.001  # each its own function's time


def test_frc_json_lists_ordered_branches_with_stability(tmp_path: Path,
                                                        capsys: pytest.CaptureFixture[str]
                                                        ) -> None:
    plot = tmp_path / "frc.png"
    out = run_json(capsys, "frc", str(ROOT / "configs/paper/fig8.yaml"), "--sigma-min", "-200",
                   "--sigma-max", "200", "--json", "--plot", str(plot))
    points = out["points"]
    assert len(points) >= 400
    keys = {"sigma", "a", "q", "amplitude_midspan", "frequency", "stable", "branch", "fold"}
    assert keys <= set(points[0])
    assert all(-200 - 1e-9 <= p["sigma"] <= 200 + 1e-9 for p in points)
    trivial = [p for p in points if p["branch"] == 0]
    assert trivial and all(p["a"] == 0 and not p["stable"] for p in trivial)
    main_branch = [p for p in points if p["branch"] == 1]
    # ordered along the branch: consecutive points are close in amplitude
    steps = np.abs(np.diff([p["a"] for p in main_branch]))
    assert steps.max() < 0.01 * max(p["a"] for p in main_branch)
    assert any(p["stable"] for p in main_branch)
    assert plot.stat().st_size > 10_000


def test_compare_reports_rom_and_slow_flow(tmp_path: Path,
                                           capsys: pytest.CaptureFixture[str]) -> None:
    plot = tmp_path / "compare.png"
    out = run_json(capsys, "compare", str(ROOT / "configs/paper/fig8.yaml"), "--sigma", "0",
                   "--json", "--plot", str(plot))
    assert out["rom"]["steady"] is True
    diff = out["relative_difference"]
    assert abs(diff["amplitude_y"]) < 0.03 and abs(diff["amplitude_q"]) < 0.01
    assert abs(diff["frequency"]) < 1e-3
    assert plot.stat().st_size > 10_000


@pytest.mark.parametrize("name", ["fig3", "fig8"])
def test_figure_draws_a_paper_figure(name: str, tmp_path: Path,
                                     capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["figure", name, "--out", str(tmp_path)]) == 0
    assert (tmp_path / f"{name}.png").stat().st_size > 20_000
    assert main(["figure", "fig99", "--out", str(tmp_path)]) == 2
    assert "unknown figure 'fig99'" in capsys.readouterr().err


@pytest.mark.slow
def test_every_paper_figure_is_drawn(tmp_path: Path) -> None:
    assert main(["figure", "all", "--out", str(tmp_path)]) == 0
    assert len(list(tmp_path.glob("fig*.png"))) == len(PAPER_CONFIGS)


def test_bench_slowflow_reports_speed_and_accuracy() -> None:
    from vivgym.bench import bench_slowflow

    result = bench_slowflow(span=2000.0, frc_points=2000, repeats=1)
    assert result["slow_flow_speedup"] > 10  # even on a loaded machine
    assert result["slow_flow_max_error"] < 1e-4
    assert result["frc_points"] >= 400 and result["frc_seconds"] < 5.0


def test_python_dash_m_runs_the_command(tmp_path):
    """``python -m vivgym`` is the ``vivgym`` command: the same JSON, and the same exit
    status 2 with the parameter named for bad input."""
    config = str(ROOT / "configs/lines/drake_300m.yaml")
    ok = subprocess.run([sys.executable, "-m", "vivgym", "line", "lockin", config, "--wind", "3",
                         "--json"], capture_output=True, text=True, cwd=tmp_path, check=False)
    assert ok.returncode == 0, ok.stderr
    out = json.loads(ok.stdout)
    assert out["mode"] == 97 and abs(out["shedding_hz"] - 0.2 * 3.0 / 0.02814) < 1e-9
    bad = subprocess.run([sys.executable, "-m", "vivgym", "line", "lockin", config, "--wind",
                          "-3"], capture_output=True, text=True, cwd=tmp_path, check=False)
    assert bad.returncode == 2 and "--wind" in bad.stderr


def test_a_long_run_says_why_once(capsys):
    """The notice of a long run comes once, after its delay, and not for a short one."""
    import time

    from vivgym.cli.notice import notice_if_slow

    with notice_if_slow("vivgym x", after=0.05, enabled=True):
        time.sleep(0.3)
    err = capsys.readouterr().err
    assert err.count("vivgym x: still running after 0.05 s") == 1 and "numba" in err
    with notice_if_slow("vivgym x", after=0.5, enabled=True):
        pass
    time.sleep(0.6)
    assert capsys.readouterr().err == ""
