"""Regenerating the paper's figures from ``configs/paper/figN.yaml``.

A parameter set with a ``sigma_range`` is drawn as frequency-response curves of the slow flow,
one per variant (sweep value), one subplot per panel; stable branches solid, unstable dashed,
folds circled, as the paper draws them (Fig. 6 shows the wake amplitude, the others the cable).
A set with only ``sigma`` values is drawn as time responses: slow flow against the ROM for a
single variant (Figs. 2–4), ROM envelopes of every variant per detuning otherwise (Fig. 5).
"""

from __future__ import annotations

from pathlib import Path

from vivgym.comparison import compare
from vivgym.config import ParameterSet, load_parameter_set, with_override
from vivgym.curves import curve_for
from vivgym.physics.response import harmonic_envelope
from vivgym.plotting import curve_values, draw_curve, plot_comparison, pyplot, save_figure
from vivgym.resources import CONFIG_ROOT
from vivgym.simulation import simulate_steady

__all__ = ["PAPER_DIR", "available_figures", "draw_figure"]

PAPER_DIR = CONFIG_ROOT / "paper"


def available_figures() -> list[str]:
    """Names (``fig2`` …) of the paper parameter sets, in figure order."""
    return sorted((p.stem for p in PAPER_DIR.glob("fig*.yaml")), key=lambda s: int(s[3:]))


def _panels(parameter_set: ParameterSet) -> list[tuple[str, list[tuple[str, object]]]]:
    """(panel label, [(curve label, system)]) in drawing order."""
    groups: dict[str, list[tuple[str, object]]] = {}
    for label, system in parameter_set.variants():
        panel, _, curve = label.partition(": ") if ": " in label else ("", "", label)
        groups.setdefault(panel, []).append((curve, system))
    return list(groups.items())


def _frc_figure(parameter_set: ParameterSet, path: Path) -> None:
    plt = pyplot()
    panels = _panels(parameter_set)
    quantity = "q" if parameter_set.name == "fig6" else "amplitude_midspan"
    fig, axes = plt.subplots(1, len(panels), figsize=(6.5 * len(panels), 4.5), squeeze=False)
    lo, hi = parameter_set.sigma_range
    for ax, (panel, variants) in zip(axes[0], panels, strict=True):
        for index, (label, system) in enumerate(variants):
            curve, basis = curve_for(system, (lo, hi), points=2000)
            value, ylabel = curve_values(curve, basis.y_midspan, quantity)
            draw_curve(ax, curve, curve.detuning / system.scaling.epsilon ** 2, value,
                       f"C{index}", label)
            ax.set_ylabel(ylabel)
        ax.set_title(panel or parameter_set.title, fontsize=9)
        if any(label for label, _ in variants):
            ax.legend(fontsize=7)
    fig.suptitle(f"{parameter_set.title}  (slow flow; solid stable, dashed unstable, "
                 f"o fold)", fontsize=9)
    save_figure(fig, path)


def _time_figure(parameter_set: ParameterSet, path: Path) -> None:
    plt = pyplot()
    variants = parameter_set.variants()
    sigmas = parameter_set.sigma or (0.0,)
    if len(variants) == 1 and not parameter_set.panels:
        system = variants[0][1]
        title = f"{parameter_set.title}  (ε = {system.scaling.epsilon:g})"
        plot_comparison(compare(system, sigmas[0]), path, title=title)
        return
    panels = parameter_set.panels
    columns = [(p.label, p.sigma[0] if p.sigma else sigmas[0], p) for p in panels] or \
        [(f"σ = {s:g}", s, None) for s in sigmas]
    fig, axes = plt.subplots(1, len(columns), figsize=(5 * len(columns), 4), squeeze=False,
                             sharey=True)
    for ax, (title, sigma, panel) in zip(axes[0], columns, strict=True):
        base = parameter_set.system
        if panel is not None:
            for key, value in panel.overrides:
                base = with_override(base, key, value)
        sweep = (panel.sweep if panel is not None and panel.sweep else parameter_set.sweep)
        cases = [("", base)] if sweep is None else [
            (sweep.labels[i] if sweep.labels else f"{sweep.parameter} = {v}",
             with_override(base, sweep.parameter, v)) for i, v in enumerate(sweep.values)]
        for index, (label, system) in enumerate(cases):
            result = simulate_steady(system, sigma)
            x = result.history
            y_mid = result.amplitude_midspan / result.amplitude_y if result.amplitude_y else 1.0
            ax.plot(result.history_time, y_mid * x[:, 0], color=f"C{index}", lw=0.3,
                    alpha=0.6)
            ax.plot(result.history_time,
                    y_mid * harmonic_envelope(x[:, 0], x[:, 1], result.omega_s),
                    color=f"C{index}", lw=1.2, label=label or None)
        ax.set_title(title, fontsize=9)
        ax.set_xlabel(r"$\tau$")
        ax.grid(alpha=0.3)
        if len(cases) > 1:
            ax.legend(fontsize=7)
    axes[0, 0].set_ylabel(r"$w(0.5,\tau)$ and envelope (ROM)")
    fig.suptitle(parameter_set.title, fontsize=9)
    save_figure(fig, path)


def draw_figure(name: str, out: Path) -> Path:
    """Draw paper figure ``name`` (e.g. ``"fig8"``) into ``out/name.png``; return the path."""
    path_in = PAPER_DIR / f"{name}.yaml"
    if name not in available_figures():  # a name, never a path out of configs/paper
        raise ValueError(f"figure: unknown figure {name!r} (available: "
                         f"{', '.join(available_figures())}, all)")
    parameter_set = load_parameter_set(path_in)
    path = Path(out) / f"{name}.png"
    if parameter_set.sigma_range is not None:
        _frc_figure(parameter_set, path)
    else:
        _time_figure(parameter_set, path)
    return path
