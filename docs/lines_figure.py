"""Draw docs/gallery/lines_energy_balance.png: Drake at 300 m, 1–7 m/s, with and without a
Stockbridge damper, by the energy balance (``python docs/lines_figure.py``)."""

from __future__ import annotations

from pathlib import Path

from vivgym.lines.config import load_line
from vivgym.lines.sweep import plot_sweeps, wind_sweep

OUT = Path(__file__).parent / "gallery" / "lines_energy_balance.png"

if __name__ == "__main__":
    sweeps = {name: wind_sweep(load_line(config), 1.0, 7.0, 49)
              for name, config in (("Drake 300 m, no damper", "drake_300m"),
                                   ("with one Stockbridge damper", "drake_300m_damper"))}
    print(plot_sweeps(OUT, sweeps, load_line("drake_300m").diameter))
