"""Real lines in SI units: conductors (catalog), spans, their modes and lock-in.

:mod:`~vivgym.lines.catalog` (stranded conductors), :mod:`~vivgym.lines.config` (the line
file), :mod:`~vivgym.lines.modes` (natural frequencies in Hz, lock-in mode). The mapping to
the paper's dimensionless model: ``docs/lines.md``.
"""

from vivgym.lines.catalog import CONDUCTORS, Conductor, conductor
from vivgym.lines.config import Line, line_from_dict, load_line
from vivgym.lines.modes import (
    line_frequencies,
    lock_in,
    shedding_frequency,
    taut_beam_frequency,
    tension_parameter,
    time_scale,
)

__all__ = ["CONDUCTORS", "Conductor", "Line", "conductor", "line_frequencies", "line_from_dict",
           "load_line", "lock_in", "shedding_frequency", "taut_beam_frequency",
           "tension_parameter", "time_scale"]
