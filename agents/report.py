"""The fixed-vs-adaptive report: Markdown, JSON and PNG from evaluation results."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from vivgym.agents.evaluate import PolicyResult

__all__ = ["targets", "write_report"]

BACKEND_NAMES = {"vivgym/ConductorVIVSlowFlow-v0": "slow flow",
                 "vivgym/ConductorVIV-v0": "ROM"}


def _find(summaries: list[dict[str, Any]], name: str) -> dict[str, Any] | None:
    return next((s for s in summaries if s["policy"] == name), None)


def targets(results: dict[str, list[dict[str, Any]]]) -> list[dict[str, Any]]:
    """The issue's checks, each with its numbers and whether it is met."""
    out = []
    slow = results.get("vivgym/ConductorVIVSlowFlow-v0", [])
    rom = results.get("vivgym/ConductorVIV-v0", [])
    fixed, oracle, ppo = (_find(slow, n) for n in ("best fixed", "oracle adaptive", "PPO"))
    if fixed and oracle:
        gain = 1.0 - oracle["mean_amplitude"] / fixed["mean_amplitude"]
        out.append({"check": "oracle adaptive lowers the episode-mean amplitude by >= 25 % "
                             "against best fixed (slow flow)",
                    "value": f"{100 * gain:.1f} %", "met": bool(gain >= 0.25)})
    if fixed and oracle and ppo:
        gap = fixed["mean_amplitude"] - oracle["mean_amplitude"]
        closed = (fixed["mean_amplitude"] - ppo["mean_amplitude"]) / gap if gap > 0 else np.nan
        out.append({"check": "PPO closes >= 70 % of the gap between best fixed and oracle "
                             "(slow flow)",
                    "value": f"{100 * closed:.1f} %", "met": bool(closed >= 0.70)})
    rom_fixed, rom_ppo = _find(rom, "best fixed"), _find(rom, "PPO")
    if rom_fixed and rom_ppo:
        gain = 1.0 - rom_ppo["mean_amplitude"] / rom_fixed["mean_amplitude"]
        out.append({"check": "PPO (trained on the slow flow) beats best fixed on the ROM",
                    "value": f"{100 * gain:.1f} % lower", "met": bool(gain > 0.0)})
    return out


def _table(summaries: list[dict[str, Any]]) -> list[str]:
    lines = ["| policy | episode-mean A/a_ref (95 % CI) | peak A/a_ref (95 % CI) | "
             "retuning effort Σ Δs² | terminated |",
             "|---|---:|---:|---:|---:|"]
    for s in summaries:
        lo, hi = s["mean_amplitude_ci"]
        plo, phi = s["peak_amplitude_ci"]
        lines.append(f"| {s['policy']} | {s['mean_amplitude']:.4f} ({lo:.4f}–{hi:.4f}) | "
                     f"{s['peak_amplitude']:.3f} ({plo:.3f}–{phi:.3f}) | {s['effort']:.2f} | "
                     f"{s['terminated']}/{s['episodes']} |")
    return lines


def _plot(path: Path, results: dict[str, list[PolicyResult]], scenario: str) -> None:
    from vivgym.plotting import pyplot

    plt = pyplot()
    backends = list(results)
    fig, axes = plt.subplots(4, len(backends), figsize=(6.2 * len(backends), 11),
                             squeeze=False, sharex=True)
    for col, env_id in enumerate(backends):
        runs = results[env_id]
        first = runs[0].episodes[0]
        t = np.arange(1, len(first.wind) + 1)
        axes[0, col].plot(t, first.wind, color="tab:gray")
        axes[0, col].set_ylabel("wind speed u")
        axes[0, col].set_title(f"{BACKEND_NAMES.get(env_id, env_id)}: episode seed "
                               f"{first.seed} ({scenario})", fontsize=9)
        for run in runs:
            e = run.episodes[0]
            steps = np.arange(1, len(e.amplitude) + 1)
            axes[1, col].plot(steps, e.settings[:, 0], label=run.policy, lw=1.2)
            axes[2, col].plot(steps, e.detuning, lw=1.0)
            axes[3, col].plot(steps, e.amplitude, lw=1.2)
        axes[1, col].set_ylabel("frequency setting s_f (absorber 1)")
        axes[1, col].legend(fontsize=7, ncol=3)
        axes[2, col].set_ylabel("detuning σ = (ω_s − ω_y)/ε²")
        axes[3, col].set_ylabel("sensor amplitude A / a_ref")
        axes[3, col].set_xlabel("decision")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _bars(path: Path, summaries: dict[str, list[dict[str, Any]]]) -> None:
    from vivgym.plotting import pyplot

    plt = pyplot()
    fig, ax = plt.subplots(figsize=(8, 4))
    names = [s["policy"] for s in next(iter(summaries.values()))]
    width = 0.8 / len(summaries)
    for i, (env_id, rows) in enumerate(summaries.items()):
        means = [r["mean_amplitude"] for r in rows]
        errors = np.array([[r["mean_amplitude"] - r["mean_amplitude_ci"][0],
                            r["mean_amplitude_ci"][1] - r["mean_amplitude"]] for r in rows]).T
        ax.bar(np.arange(len(rows)) + i * width, means, width, yerr=errors, capsize=3,
               label=BACKEND_NAMES.get(env_id, env_id))
    ax.set_xticks(np.arange(len(names)) + 0.4 - width / 2, names, rotation=15, fontsize=8)
    ax.set_ylabel("episode-mean A / a_ref (95 % CI)")
    ax.set_yscale("log")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_report(out_dir: str | Path, results: dict[str, list[PolicyResult]], *,
                 scenario: str, context: dict[str, Any]) -> Path:
    """Write ``report.md``, ``report.json``, ``episodes.png`` and ``summary.png``.

    Parameters
    ----------
    out_dir : path
        The folder.
    results : dict
        Environment ID → the policies' results on it (same seeds everywhere).
    scenario : str
        Name of the environment configuration.
    context : dict
        Extra facts for the report (best-fixed optimisation, grid check, training runs,
        seeds, timings).
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    summaries = {env_id: [r.summary() for r in runs] for env_id, runs in results.items()}
    checks = targets(summaries)
    payload = {"scenario": scenario, "results": summaries, "targets": checks,
               "context": context}
    (out / "report.json").write_text(json.dumps(payload, indent=2, default=_jsonable))
    _plot(out / "episodes.png", results, scenario)
    _bars(out / "summary.png", summaries)
    lines = [f"# Fixed versus adaptive absorbers: `{scenario}`", "",
             "Episode-mean and peak sensor amplitude `A/a_ref` (midspan; `a_ref` = the nominal "
             "absorbers' steady amplitude at the reference wind) over the same seeded wind "
             "episodes for every policy; 95 % t-intervals over episodes. Effort: Σ over the "
             "episode of the squared change of the normalised settings.", ""]
    lines += ["## Targets", ""]
    for c in checks:
        lines.append(f"- {'MET' if c['met'] else 'MISSED'}: {c['check']}: {c['value']}")
    if not checks:
        lines.append("(none applies: the targets compare best fixed, oracle adaptive and PPO)")
    lines.append("")
    for env_id, rows in summaries.items():
        lines += [f"## {BACKEND_NAMES.get(env_id, env_id)} (`{env_id}`)", ""]
        lines += _table(rows)
        lines.append("")
    lines += ["## How the numbers were made", ""]
    for key, value in context.items():
        lines.append(f"- **{key}**: {_describe(value)}")
    lines += ["", "![episodes](episodes.png)", "", "![summary](summary.png)", ""]
    (out / "report.md").write_text("\n".join(lines))
    return out / "report.md"


def _describe(value: Any) -> str:
    if isinstance(value, dict):
        return "; ".join(f"{k}: {_describe(v)}" for k, v in value.items())
    if isinstance(value, float):
        return f"{value:.6g}"
    if isinstance(value, np.ndarray | list | tuple):
        return "[" + ", ".join(_describe(v) for v in value) + "]"
    return str(value)


def _jsonable(value: Any) -> Any:
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    return str(value)
