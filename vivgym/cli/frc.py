"""``vivgym frc CONFIG``: the slow flow's frequency-response curve, every branch with stability."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from vivgym.config import load_parameter_set
from vivgym.params import System
from vivgym.physics.basis import ModalBasis, modal_basis
from vivgym.physics.rom import rom_parameters
from vivgym.physics.slowflow import slow_flow_coefficients
from vivgym.physics.steady import FrequencyResponse, frequency_response
from vivgym.plotting import pyplot, save_figure

__all__ = ["add_parser", "curve_for", "curve_values", "draw_curve", "plot_curves"]


def curve_for(system: System, sigma_range: tuple[float, float], points: int = 2000
              ) -> tuple[FrequencyResponse, ModalBasis]:
    """The frequency-response curve of ``system`` for ``σ`` in ``sigma_range``."""
    basis = modal_basis(system)
    params = rom_parameters(system, basis, basis.omega)
    co = slow_flow_coefficients(params, basis.omega, q0=system.physical().lift.q0)
    eps2 = system.scaling.epsilon ** 2
    curve = frequency_response(co, (eps2 * sigma_range[0], eps2 * sigma_range[1]),
                               points=points)
    return curve, basis


def _points(curve: FrequencyResponse, basis: ModalBasis, eps2: float) -> list[dict]:
    return [{"sigma": float(d / eps2), "a": float(a), "q": float(q),
             "amplitude_midspan": float(abs(basis.y_midspan) * a), "frequency": float(f),
             "stable": bool(s), "branch": int(b), "fold": bool(k)}
            for d, a, q, f, s, b, k in zip(curve.detuning, curve.a, curve.q, curve.frequency,
                                           curve.stable, curve.branch, curve.fold,
                                           strict=True)]


def draw_curve(ax: object, curve: FrequencyResponse, sigma: np.ndarray, value: np.ndarray,
               color: str, label: str = "") -> None:
    """Draw one curve on ``ax``: stable runs solid, unstable dashed, folds circled."""
    for branch in np.unique(curve.branch):
        sel = np.flatnonzero(curve.branch == branch)
        stable = curve.stable[sel]
        cuts = np.flatnonzero(np.diff(stable.astype(int))) + 1
        for run in np.split(np.arange(len(sel)), cuts):
            run = np.arange(max(run[0] - 1, 0), run[-1] + 1)  # runs share their end point
            ax.plot(sigma[sel][run], value[sel][run], color=color, lw=1.3,
                    ls="-" if stable[run[-1]] else "--")
    if label:  # legend entry drawn solid whatever the first segment's stability
        ax.plot([], [], color=color, lw=1.3, label=label)
    ax.plot(sigma[curve.fold], value[curve.fold], "o", mfc="none", color=color, ms=4)
    ax.set_xlabel(r"detuning $\sigma$")
    ax.grid(alpha=0.3)


def curve_values(curve: FrequencyResponse, y_midspan: float, quantity: str
                 ) -> tuple[np.ndarray, str]:
    """The plotted quantity (cable midspan amplitude, or wake amplitude ``"q"``) and its
    axis label."""
    if quantity == "q":
        return curve.q, "wake amplitude $q$"
    return abs(y_midspan) * curve.a, r"cable amplitude $|w(0.5)|$ (unscaled)"


def plot_curves(curves: list[tuple[str, FrequencyResponse, float, float]], path: Path,
                title: str = "", quantity: str = "amplitude_midspan") -> None:
    """Plot curves (label, curve, ε², Y(0.5)): stable branches solid, unstable dashed."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for index, (label, curve, eps2, y_mid) in enumerate(curves):
        value, ylabel = curve_values(curve, y_mid, quantity)
        draw_curve(ax, curve, curve.detuning / eps2, value, f"C{index}", label)
        ax.set_ylabel(ylabel)
    ax.set_title(title + "  (solid: stable, dashed: unstable, o: fold)", fontsize=9)
    if any(label for label, *_ in curves):
        ax.legend(fontsize=8)
    save_figure(fig, path)


def _run(args: argparse.Namespace) -> int:
    parameter_set = load_parameter_set(args.config)
    system = parameter_set.system
    default = parameter_set.sigma_range or (-300.0, 300.0)
    lo = default[0] if args.sigma_min is None else args.sigma_min
    hi = default[1] if args.sigma_max is None else args.sigma_max
    if not lo < hi:
        raise ValueError(f"--sigma-min/--sigma-max: need min < max, got {lo} and {hi}")
    curve, basis = curve_for(system, (lo, hi))
    eps2 = system.scaling.epsilon ** 2
    points = _points(curve, basis, eps2)
    if args.plot:
        plot_curves([("", curve, eps2, basis.y_midspan)], Path(args.plot),
                    title=parameter_set.name or Path(args.config).stem)
    if args.json:
        print(json.dumps({"config": str(args.config), "omega_y": basis.omega,
                          "epsilon": system.scaling.epsilon, "points": points}, indent=1))
        return 0
    nontrivial = curve.branch > 0
    print(f"{args.config}: ω_y = {basis.omega:.10g}, σ ∈ [{lo:g}, {hi:g}], "
          f"{len(points)} steady states on {len(np.unique(curve.branch))} branches "
          f"(branch 0: trivial), {int(curve.fold.sum())} fold(s)")
    if nontrivial.any():
        j = np.flatnonzero(nontrivial)[np.argmax(curve.a[nontrivial])]
        sigma_peak = curve.detuning[j] / eps2
        at_edge = min(sigma_peak - lo, hi - sigma_peak) < 0.01 * (hi - lo)
        print(f"  largest |w(0.5)| = {abs(basis.y_midspan) * curve.a[j]:.6g} at σ = "
              f"{sigma_peak:.4g} ({'stable' if curve.stable[j] else 'unstable'})"
              + ("  -- at the edge of the range: the curve still rises; widen "
                 "--sigma-min/--sigma-max to find the peak" if at_edge else ""))
    if args.plot:
        print(f"  plot: {args.plot}")
    return 0


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the ``frc`` subcommand."""
    parser = sub.add_parser("frc", help="frequency-response curve of the slow flow",
                            description=__doc__)
    parser.add_argument("config", help="parameter YAML file")
    parser.add_argument("--sigma-min", type=float, default=None,
                        help="lowest detuning σ (default: the config's sigma_range, or -300)")
    parser.add_argument("--sigma-max", type=float, default=None,
                        help="highest detuning σ (default: the config's sigma_range, or 300)")
    parser.add_argument("--json", action="store_true", help="print JSON")
    parser.add_argument("--plot", metavar="FILE", help="save the curve (PNG)")
    parser.set_defaults(run=_run)
