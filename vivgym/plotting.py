"""Shared plotting helpers: a headless pyplot and one way of saving figures."""

from __future__ import annotations

from pathlib import Path
from types import ModuleType

__all__ = ["pyplot", "save_figure"]


def pyplot() -> ModuleType:
    """``matplotlib.pyplot`` on the non-interactive Agg backend (works without a display)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save_figure(fig: object, path: Path, dpi: int = 120) -> None:
    """Lay out, save (format from the suffix: PNG, PDF, SVG) and close ``fig``."""
    plt = pyplot()
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
