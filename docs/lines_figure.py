"""Draw the figures of docs/lines.md (``python docs/lines_figure.py``, about 10 minutes):

- ``docs/gallery/lines_sweep.png``: Drake at 300 m, 1–7 m/s, with and without a Stockbridge
  damper, by the energy balance, the 7-mode slow flow (rising and falling wind) and the ROM;
- ``docs/gallery/lines_griffin.png``: the lock-in peak of a single-mode span against the
  Skop–Griffin parameter, with Griffin's curve and its factor-2 band.

The numbers behind both are written next to them as JSON.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from vivgym.lines.config import load_line
from vivgym.lines.griffin import griffin_amplitude, peak_amplitude
from vivgym.lines.sweep import plot_sweeps, wind_sweep
from vivgym.plotting import pyplot

GALLERY = Path(__file__).parent / "gallery"
S_G = (0.01, 0.03, 0.1, 0.3, 1.0, 3.0, 7.0, 10.0, 30.0)


def griffin_figure(path: Path) -> dict:
    line = load_line("drake_300m")
    model = [peak_amplitude(line, s) for s in S_G]
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(5.5, 4.0))
    grid = np.logspace(-2.5, 1.7, 200)
    ax.loglog(grid, griffin_amplitude(grid), "k-", label="Griffin (Blevins 1990), γ = 1.155")
    ax.fill_between(grid, 0.5 * griffin_amplitude(grid), 2.0 * griffin_amplitude(grid),
                    color="0.85", label="factor 2")
    ax.loglog(S_G, model, "o-", label="vivgym slow flow, one mode (defaults)")
    ax.set_xlabel("Skop–Griffin parameter S_G = 8π² St² m ζ/(ρD²)")
    ax.set_ylabel("peak antinode amplitude A_max / D")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return {"s_g": list(S_G), "model": model, "griffin": griffin_amplitude(S_G).tolist()}


if __name__ == "__main__":
    GALLERY.mkdir(exist_ok=True)
    sweeps = {name: wind_sweep(load_line(config), 1.0, 7.0, 25, rom=True)
              for name, config in (("no damper", "drake_300m"),
                                   ("one damper", "drake_300m_damper"))}
    print(plot_sweeps(GALLERY / "lines_sweep.png", sweeps, load_line("drake_300m").diameter))
    (GALLERY / "lines_sweep.json").write_text(json.dumps(sweeps, indent=1))
    numbers = griffin_figure(GALLERY / "lines_griffin.png")
    (GALLERY / "lines_griffin.json").write_text(json.dumps(numbers, indent=1))
    print(GALLERY / "lines_griffin.png")
