"""Regenerate the slow-flow-against-ROM tables of ``docs/validation.md``.

Run: ``python docs/validation_table.py`` (about a minute on 2 cores). For the Fig. 8 parameter
set at σ ∈ {−200, −100, −50, 0, 50, 100, 200} and every swept γ, the ROM is run from a small
state to steady state (``vivgym.simulation.simulate_steady``) and compared with the stable
slow-flow steady state at the same σ that the ROM settled on (the nearest in amplitude, where
the curve is multivalued). A second table keeps the starred parameters fixed and shrinks ``ε``:
the first-order slow flow's error should shrink with it. The tables replace the block between
the markers ``<!-- slowflow-table:start -->`` and ``<!-- slowflow-table:end -->``. Both the
default slow flow (second-order wake frequency term) and the first-order one are compared with
the same ROM runs.
"""

from __future__ import annotations

import dataclasses
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from vivgym.config import load_parameter_set  # noqa: E402
from vivgym.params import System  # noqa: E402
from vivgym.physics.basis import modal_basis  # noqa: E402
from vivgym.physics.rom import rom_parameters  # noqa: E402
from vivgym.physics.slowflow import (  # noqa: E402
    frequency_response,
    slow_flow_coefficients,
    states_at,
)
from vivgym.simulation import simulate_steady  # noqa: E402

SIGMAS = (-200.0, -100.0, -50.0, 0.0, 50.0, 100.0, 200.0)
START, END = "<!-- slowflow-table:start -->", "<!-- slowflow-table:end -->"


def _matching_state(co, sigma: float, eps2: float, rom_a: float) -> dict[str, float] | None:
    curve = frequency_response(co, (eps2 * (sigma - 5.0), eps2 * (sigma + 5.0)),
                               points=4000, include_trivial=False)
    stable = [s for s in states_at(curve, eps2 * sigma) if s["stable"]]
    if not stable:
        return None
    return min(stable, key=lambda s: abs(s["a"] - rom_a))  # where the ROM settled


def compare_point(system: System, sigma: float) -> dict[str, float]:
    """ROM steady state and the matching stable slow-flow steady state at ``sigma``, for the
    corrected (second-order wake) slow flow (``da``, ``df``) and the first-order one
    (``da1``, ``df1``) and the steady form of the wake term (``das``, ``dfs``)."""
    basis = modal_basis(system)
    eps2 = system.scaling.epsilon ** 2
    rom = simulate_steady(system, sigma, basis=basis)
    co = slow_flow_coefficients(rom_parameters(system, basis, basis.omega), basis.omega)
    out: dict[str, float] = {"rom_a": rom.amplitude_y, "steady": rom.steady}
    for suffix, coeffs in (("", co), ("1", co.first_order),
                           ("s", dataclasses.replace(co, wake_form="steady"))):
        best = _matching_state(coeffs, sigma, eps2, rom.amplitude_y)
        if best is None:
            out |= {f"slow_a{suffix}": np.nan, f"da{suffix}": np.nan, f"df{suffix}": np.nan}
        else:
            out |= {f"slow_a{suffix}": best["a"], f"da{suffix}": best["a"] / rom.amplitude_y - 1,
                    f"df{suffix}": best["frequency"] / rom.frequency - 1.0}
    return out


def _stats(values: list[float]) -> str:
    v = 100 * np.abs(values)
    return f"{v.max():.2f} % / {v.mean():.2f} %"


def sweep_table() -> list[str]:
    parameter_set = load_parameter_set(ROOT / "configs" / "paper" / "fig8.yaml")
    lines = ["### Slow flow against long ROM runs: Fig. 8 set, stable branches",
             "",
             "Steady cable amplitude `a` (modal, unscaled) and response frequency; `Δa` and `Δω` "
             "are (slow flow − ROM)/ROM, for the slow flow with the wake's second-order Van der "
             "Pol frequency term (the default, docs/model.md §7b) and, in the columns marked "
             "¹, the first-order slow flow (`SlowFlowCoefficients.first_order`). Issue 12 "
             "targets for γ ∈ {0, k/2, k}: worst |Δa| ≤ 1.5 %, mean ≤ 0.75 %. The summary "
             "also gives the `wake_form=\"steady\"` variant (ˢ).",
             "",
             "| γ | σ | ROM a | slow-flow a | Δa | Δω | Δa¹ | Δω¹ | ROM steady |",
             "|---|---:|---:|---:|---:|---:|---:|---:|---|"]
    per_gamma: dict[str, dict[str, list[float]]] = {}
    for label, system in parameter_set.variants():
        gamma = label.split('=')[-1].split('(')[0].strip()
        acc = per_gamma.setdefault(gamma, {"da": [], "da1": [], "das": [], "df": [],
                                           "df1": [], "dfs": []})
        for sigma in SIGMAS:
            r = compare_point(system, sigma)
            for key in acc:
                acc[key].append(r[key])
            lines.append(f"| {gamma} | {sigma:g} | {r['rom_a']:.5f} | {r['slow_a']:.5f} | "
                         f"{100 * r['da']:+.2f} % | {r['df']:+.1e} | {100 * r['da1']:+.2f} % | "
                         f"{r['df1']:+.1e} | {'yes' if r['steady'] else 'no'} |")
            print(lines[-1], flush=True)
    lines += ["", "Worst / mean |Δa| over σ, and worst |Δω|:", "",
              "| γ | Δa corrected | Δa¹ first order | Δaˢ steady form | Δω | Δω¹ | Δωˢ |",
              "|---|---:|---:|---:|---:|---:|---:|"]

    def worst(values: list[float]) -> str:
        return f"{np.max(np.abs(values)):.1e}"

    for gamma, acc in per_gamma.items():
        lines.append(f"| {gamma} | {_stats(acc['da'])} | {_stats(acc['da1'])} | "
                     f"{_stats(acc['das'])} | {worst(acc['df'])} | {worst(acc['df1'])} | "
                     f"{worst(acc['dfs'])} |")
    target = [g for g in per_gamma if g in ("0", "k/2", "k")]
    both = {key: [v for g in target for v in per_gamma[g][key]]
            for key in ("da", "da1", "das", "df", "df1", "dfs")}
    lines += [f"| 0, k/2, k | {_stats(both['da'])} | {_stats(both['da1'])} | "
              f"{_stats(both['das'])} | {worst(both['df'])} | {worst(both['df1'])} | "
              f"{worst(both['dfs'])} |", ""]
    print("\n".join(lines[-8:]), flush=True)
    return lines


def epsilon_table() -> list[str]:
    parameter_set = load_parameter_set(ROOT / "configs" / "paper" / "fig8.yaml")
    base = parameter_set.system
    lines = ["### The error shrinks with the small terms (starred values fixed, ε → 0)",
             "",
             "Fig. 8 set, γ = 0, σ = 0 and σ = 100. Amplitudes scale like ε, so the table "
             "shows a/ε (¹: first-order slow flow).",
             "",
             "| ε | σ | ROM a/ε | slow-flow a/ε | Δa | Δω | Δa¹ | Δω¹ |",
             "|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for eps in (0.02, 0.01, 0.005):
        system = dataclasses.replace(base, scaling=dataclasses.replace(base.scaling,
                                                                       epsilon=eps))
        for sigma in (0.0, 100.0):
            r = compare_point(system, sigma)
            lines.append(f"| {eps:g} | {sigma:g} | {r['rom_a'] / eps:.4f} | "
                         f"{r['slow_a'] / eps:.4f} | {100 * r['da']:+.2f} % | "
                         f"{r['df']:+.1e} | {100 * r['da1']:+.2f} % | {r['df1']:+.1e} |")
            print(lines[-1], flush=True)
    lines.append("")
    return lines


def main() -> None:
    block = "\n".join([START, "", "Generated by `python docs/validation_table.py`.", "",
                       *sweep_table(), *epsilon_table(), END])
    path = ROOT / "docs" / "validation.md"
    text = path.read_text() if path.exists() else f"{START}\n{END}\n"
    if START not in text or END not in text:
        text = f"{START}\n{END}\n\n" + text
    head, rest = text.split(START, 1)
    _, tail = rest.split(END, 1)
    path.write_text(head + block + tail)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
