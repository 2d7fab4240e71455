"""Reference integration of the ROM by scipy's ``solve_ivp`` (for checks and benchmarks)."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from vivgym.physics.rom.equations import HEAD, rhs, state_size

if TYPE_CHECKING:  # scipy.integrate takes most of a second to import: only when called
    import scipy.integrate

__all__ = [
    "integrate_reference",
]


def integrate_reference(p: ArrayLike, x0: ArrayLike, t_span: tuple[float, float], *,
                        t_eval: ArrayLike | None = None, method: str = "DOP853",
                        rtol: float = 1e-10, atol: float = 1e-12) -> scipy.integrate.OdeResult:
    """Integrate the ROM with :func:`scipy.integrate.solve_ivp` (the reference).

    Parameters
    ----------
    p : array_like
        Parameter vector (:attr:`RomParameters.vector`).
    x0 : array_like
        Initial state ``(y, ẏ, q, q̇, v_1, v̇_1, …)``.
    t_span : (float, float)
        Start and end time ``τ``.
    t_eval : array_like, optional
        Output times.
    method, rtol, atol
        Passed to :func:`~scipy.integrate.solve_ivp`.
    """
    p = np.ascontiguousarray(p, dtype=float)
    x0 = np.ascontiguousarray(x0, dtype=float)
    if x0.shape != (state_size((p.shape[0] - HEAD) // 5),):
        raise ValueError(f"x0: expected shape ({state_size((p.shape[0] - HEAD) // 5)},), "
                         f"got {x0.shape}")

    def fun(_t: float, x: NDArray) -> NDArray:
        return rhs(x, p)

    import scipy.integrate

    return scipy.integrate.solve_ivp(fun, t_span, x0, method=method, rtol=rtol, atol=atol,
                                     t_eval=t_eval)
