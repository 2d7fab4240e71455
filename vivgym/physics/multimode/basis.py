"""The Galerkin basis of the multi-mode model: ``K`` exact coupled modes and their integrals.

With ``w = Σ_j Y_j(ξ) y_j`` and the wake projected on the same shapes, ``Q = Σ_j Y_j q_j``,
the model needs (``../shared/physics.md`` §7)::

    overlap    B_ij   = ∫ Y_i Y_j                      (wake mass, lift)
    slope      S_ij   = ∫ Y_i' Y_j'                    (tension, mid-plane stretching)
    curvature  C_ij   = ∫ Y_i'' Y_j''                  (bending)
    quartic    W_ijkl = ∫ Y_i Y_j Y_k Y_l              (Van der Pol saturation of the wake)
    y_absorbers Y_j(ξ_p)

Each shape is an exact coupled mode of :mod:`vivgym.physics.modes` (the cable with its
absorbers), normalised to ``∫Y² = 1``, so each mode's exact frequency is an eigenvalue of the
linear model (the mode lies in the trial space). The integrals are Gauss–Legendre sums on
panels that resolve the highest mode of the set and the boundary layers at every joint
(:meth:`vivgym.physics.modes.ModeShape.quadrature`); ``Y'''`` jumps at the absorbers, ``Y''``
does not, so every integrand is smooth on every panel. Without absorbers the shapes are
``√2 sin jπξ`` and :func:`sine_integrals` gives the same integrals in closed form (to 1e-13 of
the quadrature, ``tests/test_multimode.py``), which :func:`multimode_basis` then uses: they are
faster and their zeros are exact zeros, which the kernels skip.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property, lru_cache

import numpy as np
from numpy.typing import NDArray

from vivgym.params import Absorber
from vivgym.physics.modes import ModeShape, mode_shape, natural_frequencies, sine_mode

__all__ = ["MultiModeBasis", "multimode_basis", "sine_integrals"]


@dataclass(frozen=True)
class MultiModeBasis:
    """``K`` coupled modes and the integrals the multi-mode model needs.

    Attributes
    ----------
    modes : ndarray of int, shape (K,)
        Mode numbers (1 = lowest nonzero frequency of the coupled system), ascending.
    omegas : ndarray, shape (K,)
        Their exact frequencies ``ω_j`` [-] (time unit ``T₀ = L² sqrt(m/EI)``).
    shapes : tuple of ModeShape
        ``Y_j(ξ)``, each normalised to ``∫Y_j² = 1``.
    overlap, slope, curvature : ndarray, shape (K, K)
        ``∫Y_iY_j``, ``∫Y_i'Y_j'``, ``∫Y_i''Y_j''``.
    quartic : ndarray, shape (K, K, K, K)
        ``∫Y_iY_jY_kY_l`` (fully symmetric).
    y_absorbers : ndarray, shape (n, K)
        ``Y_j(ξ_p)``.
    """

    modes: NDArray[np.int64]
    omegas: NDArray[np.float64]
    shapes: tuple[ModeShape, ...]
    overlap: NDArray[np.float64]
    slope: NDArray[np.float64]
    curvature: NDArray[np.float64]
    quartic: NDArray[np.float64]
    y_absorbers: NDArray[np.float64]

    @property
    def size(self) -> int:
        """Number of modes ``K``."""
        return len(self.modes)

    @cached_property
    def sampled(self) -> NDArray[np.float64]:
        """The shapes on a uniform grid of the span, 32 points per half wave of the highest
        mode (``(N, K)``, made once): where amplitudes over the span are read."""
        xi = np.linspace(0.0, 1.0, 32 * int(self.modes[-1]) + 1)
        return np.stack([shape(xi) for shape in self.shapes], axis=-1)

    def displacement(self, xi: NDArray, y: NDArray) -> NDArray[np.float64]:
        """``w(ξ) = Σ_j Y_j(ξ) y_j`` for modal coordinates ``y`` of shape ``(..., K)``."""
        shapes = np.stack([shape(xi) for shape in self.shapes], axis=-1)  # (len(xi), K)
        return np.asarray(y, dtype=float) @ shapes.T


@lru_cache(maxsize=512)
def _coupled_mode(omega: float, s: float, absorbers: tuple[Absorber, ...]) -> ModeShape:
    """:func:`mode_shape`, remembered: a wind sweep meets the same modes again and again."""
    return mode_shape(omega, s, absorbers)


def multimode_basis(s: float, absorbers: Sequence[Absorber], modes: Sequence[int], *,
                    integrals: str = "auto") -> MultiModeBasis:
    """The exact coupled modes ``modes`` of a cable with tension parameter ``s`` and
    ``absorbers``, and their integrals (module docstring).

    Parameters
    ----------
    s : float
        Tension parameter ``s = L sqrt(H/(2EI))`` [-].
    absorbers : sequence of Absorber
        The absorbers (``ξ_p, α1p, α2p, k_p`` shape the modes).
    modes : sequence of int
        Distinct mode numbers ``≥ 1``.
    integrals : {"auto", "quadrature"}
        ``"auto"``: the closed forms of :func:`sine_integrals` when there are no absorbers,
        else quadrature; ``"quadrature"``: quadrature always (the closed forms' check).
    """
    if integrals not in ("auto", "quadrature"):
        raise ValueError(f"integrals: must be 'auto' or 'quadrature', got {integrals!r}")
    numbers = np.array(sorted(int(m) for m in modes), dtype=np.int64)
    if len(numbers) == 0 or numbers[0] < 1 or len(set(numbers.tolist())) != len(numbers):
        raise ValueError(f"modes: need distinct mode numbers >= 1, got {list(modes)}")
    absorbers = tuple(absorbers)
    if not absorbers and integrals == "auto":
        shapes = tuple(sine_mode(int(n), s) for n in numbers)
        return MultiModeBasis(modes=numbers, omegas=np.array([y.omega for y in shapes]),
                              shapes=shapes, y_absorbers=np.zeros((0, len(numbers))),
                              **sine_integrals(numbers))
    omegas = natural_frequencies(s, absorbers, int(numbers[-1]))[numbers - 1]
    shapes = tuple(_coupled_mode(float(w), float(s), absorbers) for w in omegas)
    x, w = shapes[-1].quadrature()  # the highest mode's panels resolve every lower one
    values = np.stack([shape(x) for shape in shapes])  # (K, N)
    first = np.stack([shape.derivative(x, 1) for shape in shapes])
    second = np.stack([shape.derivative(x, 2) for shape in shapes])
    weighted = values * w
    xi = np.array([a.xi for a in absorbers], dtype=float)
    return MultiModeBasis(
        modes=numbers,
        omegas=np.asarray(omegas, dtype=float),
        shapes=shapes,
        overlap=weighted @ values.T,
        slope=(first * w) @ first.T,
        curvature=(second * w) @ second.T,
        quartic=np.einsum("in,jn,kn,ln->ijkl", weighted, values, values, values,
                          optimize=True),
        y_absorbers=np.stack([shape(xi) for shape in shapes], axis=-1).reshape(len(xi),
                                                                              len(shapes)),
    )


def sine_integrals(modes: Sequence[int]) -> dict[str, NDArray[np.float64]]:
    """Closed-form integrals of the sine basis ``Y_j = √2 sin jπξ`` (modes of the bare cable).

    ``∫Y_iY_j = δ_ij``, ``∫Y_i'Y_j' = (iπ)² δ_ij``, ``∫Y_i''Y_j'' = (iπ)⁴ δ_ij`` and, from
    ``4 sin a sin b sin c sin d = Σ ± cos`` and ``∫₀¹ cos mπξ dξ = δ_m0``,
    ``∫Y_iY_jY_kY_l = ½ [δ(i+j−k−l) + δ(i−j+k−l) + δ(i−j−k+l) − δ(i+j+k−l) − δ(i+j−k+l)
    − δ(i−j+k+l) − δ(−i+j+k+l)]``, δ of an integer being 1 at 0.
    """
    n = np.array([int(m) for m in modes], dtype=np.int64)
    i, j, k, m = np.ix_(n, n, n, n)
    plus = (i + j == k + m).astype(int) + (i + k == j + m) + (i + m == j + k)
    minus = ((i + j + k == m).astype(int) + (i + j + m == k) + (i + k + m == j)
             + (j + k + m == i))
    q = 0.5 * (plus - minus).astype(float)
    return {"overlap": np.eye(len(n)), "slope": np.diag((np.pi * n) ** 2),
            "curvature": np.diag((np.pi * n) ** 4), "quartic": q}
