"""The Galerkin basis of the reduced-order model: one exact coupled mode and its integrals."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from vivgym.params import System
from vivgym.physics.modes import ModeShape, mode_shape, natural_frequencies

__all__ = ["ModalBasis", "basis_at_frequency", "modal_basis"]


@dataclass(frozen=True)
class ModalBasis:
    """Mode ``Y`` of the coupled linear system and the integrals the ROM needs.

    Attributes
    ----------
    mode : int
        Mode number (1 = lowest nonzero frequency).
    omega : float
        Linear natural frequency ``ω_y`` of the coupled system [-].
    shape : ModeShape
        ``Y(ξ)`` normalised to ``∫Y² = 1``.
    b1, b2, b3, b12 : float
        ``∫Y²``, ``∫Y'²``, ``∫Y''²`` and ``∫Y⁴`` over [0, 1].
    y_absorbers : ndarray, shape (n,)
        ``Y(ξ_p)`` at the absorber positions.
    y_midspan : float
        ``Y(0.5)``.
    psi : ndarray, shape (n,)
        ``Ψ_p = k_p/(k_p − α2p ω_y²)``: the suspended mass moves as ``v_p = Ψ_p Y_p y``.
    """

    mode: int
    omega: float
    shape: ModeShape
    b1: float
    b2: float
    b3: float
    b12: float
    y_absorbers: NDArray[np.float64]
    y_midspan: float
    psi: NDArray[np.float64]

    def summary(self) -> dict[str, object]:
        """JSON-ready integrals."""
        return {"mode": self.mode, "omega": self.omega, "b1": self.b1, "b2": self.b2,
                "b3": self.b3, "b12": self.b12, "y_midspan": self.y_midspan,
                "y_absorbers": self.y_absorbers.tolist(), "psi": self.psi.tolist(),
                "residual": self.shape.residual}


def modal_basis(system: System, mode: int | None = None) -> ModalBasis:
    """Compute the exact coupled mode ``mode`` (default ``system.mode``) and its integrals.

    Only ``s`` and the absorbers' ``ξ_p, α1p, α2p, k_p`` enter; starred or physical values give
    the same basis.
    """
    mode = system.mode if mode is None else mode
    omega = float(natural_frequencies(system.cable.s, system.absorbers, mode)[-1])
    return basis_at_frequency(system, mode, omega)


def basis_at_frequency(system: System, mode: int, omega: float) -> ModalBasis:
    """The basis for a natural frequency ``omega`` already known to be mode number ``mode``."""
    s = system.cable.s
    shape = mode_shape(omega, s, system.absorbers)
    x, w = shape.quadrature()
    y0 = shape(x)
    y1 = shape.derivative(x, 1)
    y2 = shape.derivative(x, 2)
    xi = np.array([a.xi for a in system.absorbers], dtype=float)
    k = np.array([a.k for a in system.absorbers], dtype=float)
    alpha2 = np.array([a.alpha2 for a in system.absorbers], dtype=float)
    return ModalBasis(
        mode=mode,
        omega=omega,
        shape=shape,
        b1=float(np.sum(w * y0 * y0)),
        b2=float(np.sum(w * y1 * y1)),
        b3=float(np.sum(w * y2 * y2)),
        b12=float(np.sum(w * y0 ** 4)),
        y_absorbers=shape(xi),
        y_midspan=float(shape(0.5)),
        psi=k / (k - alpha2 * omega * omega),
    )
