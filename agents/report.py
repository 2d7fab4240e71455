"""The fixed-vs-adaptive report: Markdown, JSON and PNG from evaluation results."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from vivgym.agents.evaluate import PolicyResult
from vivgym.agents.statistics import iqm, iqm_interval, probability_of_improvement

__all__ = ["scores", "summarise", "targets", "write_report"]

SLOW, ROM = "vivgym/ConductorVIVSlowFlow-v0", "vivgym/ConductorVIV-v0"
BACKEND_NAMES = {SLOW: "slow flow", ROM: "ROM"}
BACKEND_KEYS = {SLOW: "slowflow", ROM: "rom"}


def _runs_of(entry: PolicyResult | list[PolicyResult]) -> list[PolicyResult]:
    return list(entry) if isinstance(entry, list) else [entry]


def scores(runs: list[PolicyResult]) -> NDArray:
    """Episode-mean amplitudes of a policy's runs, shape ``(runs, episodes)``."""
    return np.array([[e.mean_amplitude for e in r.episodes] for r in runs])


def summarise(runs: list[PolicyResult], reference: NDArray | None,
              statistics: dict[str, Any], training_seeds: list[int] | None = None
              ) -> dict[str, Any]:
    """A policy's numbers on one backend: the episode statistics of
    :meth:`PolicyResult.summary` over every run's episodes, and the aggregates over runs ×
    episodes (IQM, its stratified bootstrap interval, the probability of improvement over
    ``reference``, the best-fixed scores)."""
    pooled = PolicyResult(runs[0].policy, runs[0].env_id,
                          [e for r in runs for e in r.episodes])
    out = pooled.summary()
    table = scores(runs)
    level, resamples, seed = statistics["level"], statistics["resamples"], statistics["seed"]
    out.update(runs=len(runs), episodes=table.shape[1], scores=table.tolist(),
               iqm=iqm(table),
               iqm_ci=list(iqm_interval(table, level=level, resamples=resamples, seed=seed)))
    if training_seeds is not None:
        out["training_seeds"] = list(training_seeds)
        out["seeds"] = table.mean(axis=1).tolist()
    if reference is not None:
        out["probability_of_improvement_over_best_fixed"] = probability_of_improvement(
            table, reference)
    return out


def targets(summaries: dict[str, dict[str, dict[str, Any]]], agents: list[str]
            ) -> list[dict[str, Any]]:
    """The issue's checks on the IQMs (lower is better), each with its numbers and whether
    it is met; the *better* agent is the one of lower IQM on the slow flow."""
    out: list[dict[str, Any]] = []
    slow, rom = summaries.get(SLOW, {}), summaries.get(ROM, {})
    fixed, oracle = slow.get("best fixed"), slow.get("oracle adaptive")
    if not (fixed and oracle):
        return out
    gain = 1.0 - oracle["iqm"] / fixed["iqm"]
    out.append({"check": "oracle adaptive's IQM >= 25 % below best fixed (slow flow)",
                "value": f"{100 * gain:.1f} %", "met": bool(gain >= 0.25)})
    present = [a for a in agents if a in slow]
    if not present:
        return out
    better = min(present, key=lambda a: slow[a]["iqm"])
    gap = fixed["iqm"] - oracle["iqm"]
    closed = (fixed["iqm"] - slow[better]["iqm"]) / gap if gap > 0 else float("nan")
    out.append({"check": f"the better agent ({better}) closes >= 70 % of the gap between best "
                         "fixed and oracle on the IQM (slow flow)",
                "value": f"{100 * closed:.1f} % (IQM {slow[better]['iqm']:.4f}, "
                         f"best fixed {fixed['iqm']:.4f}, oracle {oracle['iqm']:.4f})",
                "met": bool(closed >= 0.70)})
    for env_id, rows in ((SLOW, slow), (ROM, rom)):
        if better in rows and "best fixed" in rows:
            high = rows[better]["iqm_ci"][1]
            level = rows[better].get("level", 0.95)
            out.append({"check": f"{better}'s IQM interval lies below best fixed "
                                 f"({BACKEND_NAMES[env_id]})",
                        "value": f"upper end {high:.4f} < {rows['best fixed']['iqm']:.4f}"
                                 if high < rows["best fixed"]["iqm"] else
                                 f"upper end {high:.4f} >= {rows['best fixed']['iqm']:.4f}",
                        "met": bool(high < rows["best fixed"]["iqm"]), "level": level})
    return out


def _table(rows: dict[str, dict[str, Any]]) -> list[str]:
    lines = ["| policy | runs × episodes | IQM A/a_ref (95 % bootstrap CI) | mean A/a_ref "
             "(95 % t-CI, episodes) | peak A/a_ref | retuning effort Σ Δs² | P(better than "
             "best fixed) | terminated |",
             "|---|---:|---:|---:|---:|---:|---:|---:|"]
    for name, s in rows.items():
        lo, hi = s["mean_amplitude_ci"]
        ilo, ihi = s["iqm_ci"]
        poi = s.get("probability_of_improvement_over_best_fixed")
        poi = "" if poi is None or name == "best fixed" else f"{poi:.2f}"
        lines.append(f"| {name} | {s['runs']} × {s['episodes']} | {s['iqm']:.4f} "
                     f"({ilo:.4f}–{ihi:.4f}) | {s['mean_amplitude']:.4f} ({lo:.4f}–{hi:.4f}) | "
                     f"{s['peak_amplitude']:.3f} | {s['effort']:.2f} | {poi} | "
                     f"{s['terminated']}/{s['runs'] * s['episodes']} |")
    return lines


def _seed_table(summaries: dict[str, dict[str, dict[str, Any]]], agents: list[str]
                ) -> list[str]:
    lines = ["| agent | training seed | " + " | ".join(
        f"{BACKEND_NAMES[e]}: mean A/a_ref over episodes" for e in summaries) + " |",
             "|---|---:|" + "---:|" * len(summaries)]
    for agent in agents:
        rows = [summaries[e][agent] for e in summaries if agent in summaries[e]]
        if not rows:
            continue
        for k, seed in enumerate(rows[0]["training_seeds"]):
            lines.append(f"| {agent} | {seed} | "
                         + " | ".join(f"{r['seeds'][k]:.4f}" for r in rows) + " |")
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


def _intervals(path: Path, summaries: dict[str, dict[str, dict[str, Any]]]) -> None:
    """Every policy's IQM with its bootstrap interval, one panel per backend."""
    from vivgym.plotting import pyplot

    plt = pyplot()
    backends = list(summaries)
    fig, axes = plt.subplots(1, len(backends), figsize=(5.2 * len(backends), 3.6),
                             squeeze=False, sharey=True)
    for ax, env_id in zip(axes[0], backends, strict=True):
        rows = summaries[env_id]
        names = list(rows)
        for y, name in enumerate(names):
            s = rows[name]
            lo, hi = s["iqm_ci"]
            color = "tab:blue" if s["runs"] > 1 else "tab:gray"
            ax.plot([lo, hi], [y, y], color=color, lw=6, alpha=0.45, solid_capstyle="butt")
            ax.plot([s["iqm"]], [y], "|", color="k", ms=14, mew=2)
            if s["runs"] > 1:
                ax.plot(s["seeds"], [y] * len(s["seeds"]), "o", ms=3, color="tab:red")
        if "best fixed" in rows:
            ax.axvline(rows["best fixed"]["iqm"], color="tab:gray", ls="--", lw=0.8)
        ax.set_yticks(range(len(names)), names)
        ax.set_xscale("log")
        ax.set_xlabel("episode-mean A / a_ref: IQM and 95 % bootstrap CI")
        ax.set_title(BACKEND_NAMES.get(env_id, env_id), fontsize=10)
        ax.invert_yaxis()
    fig.text(0.01, 0.01, "bar: interval; |: IQM; dots: per-seed means (agents); dashed: "
             "best fixed", fontsize=7)
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _learning_curves(path: Path, training: dict[str, dict[str, Any]],
                     summaries: dict[str, dict[str, dict[str, Any]]]) -> None:
    """Each agent's per-seed learning curves (training amplitude against env steps)."""
    from vivgym.plotting import pyplot

    plt = pyplot()
    fig, axes = plt.subplots(1, len(training), figsize=(5.2 * len(training), 3.6),
                             squeeze=False)
    slow = summaries.get(SLOW, {})
    for ax, (name, record) in zip(axes[0], training.items(), strict=True):
        for folder in record["folders"]:
            curve = json.loads((Path(folder) / "curve.json").read_text())
            ax.plot(curve["steps"], curve["amplitude"], lw=1.0,
                    label=Path(folder).name.replace("_", " "))
        for ref, style in (("best fixed", "--"), ("oracle adaptive", ":")):
            if ref in slow:
                ax.axhline(slow[ref]["iqm"], color="k", ls=style, lw=0.9,
                           label=f"{ref} (IQM)")
        ax.set_yscale("log")
        ax.set_xlabel("env steps per seed")
        ax.set_ylabel("training A / a_ref (exploring policy)")
        ax.set_title(f"{name} on the slow flow", fontsize=10)
        ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_report(out_dir: str | Path, results: dict[str, list], *, scenario: str,
                 context: dict[str, Any], training: dict[str, dict[str, Any]],
                 seeds: list[int], statistics: dict[str, Any], watch: Any,
                 machine: dict[str, Any]) -> Path:
    """Write ``report.md``, ``report.json``, ``episodes.png``, ``intervals.png`` and
    ``learning_curves.png``.

    Parameters
    ----------
    out_dir : path
        The folder.
    results : dict
        Environment ID → the policies' results on it (same episodes everywhere): a
        :class:`PolicyResult` per baseline, a list of them (one per training seed) per agent.
    scenario : str
        Name of the environment configuration.
    context : dict
        Extra facts for the report (best-fixed optimisation, grid check, evaluation).
    training : dict
        Agent name → its training record (``folders`` of the seeds, ``settings``, …).
    seeds : list of int
        The training seeds.
    statistics : dict
        ``level``, ``resamples`` and ``seed`` of the bootstrap.
    watch : Stopwatch
        The stages' wall times (:class:`vivgym.agents.machine.Stopwatch`).
    machine : dict
        :func:`vivgym.agents.machine.machine`.
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    agents = list(training)
    summaries: dict[str, dict[str, dict[str, Any]]] = {}
    for env_id, entries in results.items():
        runs = {_runs_of(e)[0].policy: _runs_of(e) for e in entries}
        reference = scores(runs["best fixed"]) if "best fixed" in runs else None
        summaries[env_id] = {name: summarise(r, reference, statistics,
                                             seeds if name in agents else None)
                             for name, r in runs.items()}
    checks = targets(summaries, agents)
    _plot(out / "episodes.png", {e: [_runs_of(x)[0] for x in v] for e, v in results.items()},
          scenario)
    _intervals(out / "intervals.png", summaries)
    _learning_curves(out / "learning_curves.png", training, summaries)
    policies: dict[str, dict[str, Any]] = {}
    for env_id, rows in summaries.items():
        for name, summary in rows.items():
            policies.setdefault(name, {})[BACKEND_KEYS[env_id]] = summary
    stages = {k: round(v, 1) for k, v in watch.stages.items()}
    payload = {"scenario": scenario, "runtime_s": round(watch.total, 1), "stages_s": stages,
               "machine": machine, "training_seeds": seeds, "statistics": statistics,
               "policies": policies, "targets": checks,
               "training": {n: {k: v for k, v in r.items() if k != "folders"}
                            | {"folders": [str(f) for f in r["folders"]]}
                            for n, r in training.items()},
               "context": context,
               "notes": "policies.<name>.<slowflow|rom>: scores = episode-mean A/a_ref per "
                        "run (training seed; one run for a baseline) and episode; seeds = "
                        "their mean over episodes per training seed; iqm over every score; "
                        "iqm_ci = stratified bootstrap (runs resampled within each episode, "
                        "percentile); probability_of_improvement_over_best_fixed = P(score "
                        "< best fixed's on the same episode), averaged over episodes."}
    (out / "report.json").write_text(json.dumps(payload, indent=2, default=_jsonable))
    lines = [f"# Fixed versus adaptive absorbers: `{scenario}`", "",
             f"Sensor amplitude `A/a_ref` (midspan; `a_ref` = the nominal absorbers' steady "
             f"amplitude at the reference wind), episode-mean, on the same seeded wind "
             f"episodes for every policy. Agents: {len(seeds)} training seeds {seeds} each. "
             f"Aggregates as Agarwal et al. (2021) recommend: the interquartile mean (IQM) "
             f"over runs × episodes, its {100 * statistics['level']:g} % stratified bootstrap "
             f"interval ({statistics['resamples']} resamples of the runs within each episode) "
             f"and the probability that a run beats best fixed on an episode. Effort: Σ over "
             f"the episode of the squared change of the normalised settings.", ""]
    lines += ["## Targets", ""]
    for c in checks:
        lines.append(f"- {'MET' if c['met'] else 'MISSED'}: {c['check']}: {c['value']}")
    lines.append("")
    for env_id, rows in summaries.items():
        lines += [f"## {BACKEND_NAMES.get(env_id, env_id)} (`{env_id}`)", ""]
        lines += _table(rows)
        lines.append("")
    lines += ["## Every training seed", "", *_seed_table(summaries, agents), ""]
    lines += ["## Time and machine", "", "| stage | wall time (s) |", "|---|---:|"]
    lines += [f"| {k} | {v:.1f} |" for k, v in stages.items()]
    lines += [f"| **whole job** | **{watch.total:.1f}** |", ""]
    libs = ", ".join(f"{k} {v}" for k, v in machine["libraries"].items() if v)
    lines += [f"- processor: {machine['processor']} ({machine['usable_cores']} usable of "
              f"{machine['cores']} cores, {machine['architecture']}), {machine['system']}",
              f"- Python {machine['python']}; {libs}", ""]
    lines += ["## How the numbers were made", ""]
    for name, record in training.items():
        lines.append(f"- **{name} training**: {_describe(record['settings'])}; env steps/s "
                     f"(all seeds): {record['env steps per second (all seeds)']}")
    for key, value in context.items():
        lines.append(f"- **{key}**: {_describe(value)}")
    lines += ["", "![intervals](intervals.png)", "", "![learning curves](learning_curves.png)",
              "", "![episodes](episodes.png)", ""]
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
