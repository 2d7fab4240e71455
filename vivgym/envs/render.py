"""Rendering of a conductor environment: the deflected cable with its absorbers, the wind, and
a strip of recent amplitude (matplotlib; ``rgb_array`` frames or a ``human`` window)."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from vivgym.envs.engine import Engine

__all__ = ["Renderer"]

_WIDTH, _HEIGHT, _DPI = 6.4, 4.0, 100


class Renderer:
    """Draws copy ``i`` of an engine.

    Parameters
    ----------
    engine : Engine
        The plant.
    human : bool
        Show an interactive window instead of drawing off screen.
    """

    def __init__(self, engine: Engine, *, human: bool = False) -> None:
        import matplotlib

        if not human:
            from matplotlib.backends.backend_agg import FigureCanvasAgg
            from matplotlib.figure import Figure

            self.figure = Figure(figsize=(_WIDTH, _HEIGHT), dpi=_DPI)
            FigureCanvasAgg(self.figure)
            self._pyplot = None
        else:
            import matplotlib.pyplot as plt

            plt.ion()
            self.figure = plt.figure(figsize=(_WIDTH, _HEIGHT), dpi=_DPI)
            self._pyplot = plt
        del matplotlib
        self.engine = engine
        self.xi = np.linspace(0.0, 1.0, 201)
        self.shape = engine.basis.shape.derivative(self.xi)
        self.positions = np.array([a.xi for a in engine.config.system.absorbers])
        grid = self.figure.add_gridspec(2, 1, height_ratios=(2.2, 1.0), hspace=0.45)
        self.cable_axes = self.figure.add_subplot(grid[0])
        self.strip_axes = self.figure.add_subplot(grid[1])

    def draw(self, i: int, history: list[float]) -> NDArray[np.uint8]:
        """Draw the current state of copy ``i`` with the amplitude history (``A/a_ref``)."""
        e = self.engine
        info = e.info(int(i))
        ax = self.cable_axes
        ax.clear()
        y, v = e.cable_snapshot(i)
        a, _, _ = e.slow_state()
        scale = e.amplitude_scale / e.sensor_gain  # modal y that gives a_ref at the sensor
        deflection = self.shape * y / scale
        envelope = np.abs(self.shape) * a[i] / scale
        ax.fill_between(self.xi, -envelope, envelope, color="tab:blue", alpha=0.15,
                        label="envelope")
        ax.plot(self.xi, deflection, color="tab:blue", lw=2.0, label="cable")
        at = e.basis.y_absorbers * y / scale
        for xp, wp, vp in zip(self.positions, at, v / scale, strict=True):
            ax.plot([xp, xp], [wp, vp - 0.6], color="0.3", lw=1.0)
            ax.plot(xp, vp - 0.6, "s", color="tab:red", ms=8)
        ax.plot(self.positions, at, "o", color="tab:red", ms=4, label="absorbers")
        sensor = e.config.sensor.position
        ax.axvline(sensor, color="tab:green", lw=0.8, ls=":", label="sensor")
        u = info["wind_speed"]
        for h in (-1.2, 0.0, 1.2):
            ax.annotate("", xy=(0.04 + 0.05 * u, h), xytext=(0.0, h),
                        arrowprops={"arrowstyle": "->", "color": "tab:gray"})
        limit = max(2.0, 1.2 * float(np.max(envelope)), 1.2 * float(np.max(np.abs(deflection))))
        ax.set_ylim(-limit, limit)
        ax.set_xlim(0.0, 1.0)
        ax.set_xlabel("ξ (position along the span)")
        ax.set_ylabel("w / w_ref")
        ax.set_title(f"step {int(e.decisions()[i])}   wind u = {u:.4f}   "
                     f"σ = {info['detuning']:.0f}   "
                     f"k/k_nom = {np.round(info['stiffness'] / e.mapping.k_nominal, 3).tolist()}",
                     fontsize=8)
        ax.legend(loc="upper right", fontsize=6, ncol=4)
        strip = self.strip_axes
        strip.clear()
        strip.plot(np.arange(len(history)) - len(history) + 1, history, color="tab:blue")
        strip.axhline(1.0, color="0.6", lw=0.8, ls="--")
        strip.set_xlabel("decisions (latest at 0)")
        strip.set_ylabel("A / a_ref")
        strip.set_ylim(bottom=0.0)
        self.figure.canvas.draw()
        if self._pyplot is not None:
            self._pyplot.pause(0.001)
        frame = np.asarray(self.figure.canvas.buffer_rgba())[..., :3]
        return frame.copy()

    def close(self) -> None:
        if self._pyplot is not None:
            self._pyplot.close(self.figure)
