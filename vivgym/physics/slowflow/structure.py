"""The structural mode the slow flow is built about: the ROM's undamped linear mode nearest to a
frequency, and the branch-tracked structural frequency of a retuned system (the root of the
frequency function between consecutive absorber poles), compiled for the environments.
"""

from __future__ import annotations

import numba
import numpy as np
from numpy.typing import NDArray

from vivgym.physics.rom.equations import (
    A_INV_ALPHA2,
    A_K,
    A_Y,
    ABSORBER_STRIDE,
    HEAD,
    P_INV_MASS,
    P_STIFFNESS,
    RomParameters,
)

__all__ = [
    "branch_frequency",
    "structural_branch",
    "structural_mode",
]


def structural_mode(params: RomParameters, near: float) -> tuple[float, NDArray[np.float64]]:
    """Undamped linear mode of the ROM's structure (cable coordinate and suspended masses)
    whose frequency is closest to ``near``.

    Returns
    -------
    omega : float
        Its frequency ``ω_y``.
    phi : ndarray, shape (n,)
        Suspended-mass amplitudes ``φ_p`` per unit cable amplitude (``Ψ_p Y_p`` for the exact
        mode).
    """
    n = params.n_absorbers
    yp, k = params.y_absorbers, params.k
    mass = np.diag(np.concatenate([[params.modal_mass], params.alpha2]))
    stiff = np.zeros((n + 1, n + 1))
    stiff[0, 0] = params.stiffness + np.sum(k * yp ** 2)
    stiff[0, 1:] = stiff[1:, 0] = -k * yp
    stiff[1:, 1:] = np.diag(k)
    inv_sqrt = 1.0 / np.sqrt(np.diag(mass))
    w2, vectors = np.linalg.eigh(stiff * inv_sqrt[:, None] * inv_sqrt[None, :])
    omega = np.sqrt(np.clip(w2, 0.0, None))
    j = int(np.argmin(np.abs(omega - near)))
    mode = vectors[:, j] * inv_sqrt
    if abs(mode[0]) < 1e-12 * np.max(np.abs(mode)):
        raise ValueError("the mode nearest the requested frequency does not move the cable")
    return float(omega[j]), mode[1:] / mode[0]


# --- The structural mode of a ROM parameter vector, for retuned absorbers --------------------
#
# With unit cable amplitude the suspended masses move by φ_p = k_p Y_p/(k_p − α2p ω²), and the
# frequency equation of the (n+1)-DOF structure is, in λ = ω²,
#     f(λ) = K − M λ − Σ_p k_p Y_p² λ/(λ_p − λ) = 0,       λ_p = k_p/α2p,
# with f' = −M − Σ k_p Y_p² λ_p/(λ_p − λ)² < 0: between consecutive distinct poles λ_p (and
# below the first, above the last) f falls from +∞ to −∞, so each interval holds exactly one
# mode that moves the cable. A mode is therefore followed through any retuning by the index of
# its interval (its "branch"), never lost to a neighbour.


@numba.njit(cache=True)
def _distinct_poles(p: NDArray, out: NDArray) -> int:
    """Sorted distinct poles ``λ_p`` of absorbers that couple to the mode; returns their count."""
    n = (p.shape[0] - HEAD) // ABSORBER_STRIDE
    count = 0
    for j in range(n):
        base = HEAD + ABSORBER_STRIDE * j
        if p[base + A_K] > 0.0 and p[base + A_Y] != 0.0:
            lam = p[base + A_K] * p[base + A_INV_ALPHA2]
            duplicate = False
            for i in range(count):
                if abs(out[i] - lam) <= 1e-12 * lam:
                    duplicate = True
            if not duplicate:
                i = count
                while i > 0 and out[i - 1] > lam:
                    out[i] = out[i - 1]
                    i -= 1
                out[i] = lam
                count += 1
    return count


@numba.njit(cache=True)
def _frequency_function(p: NDArray, lam: float) -> tuple[float, float]:
    n = (p.shape[0] - HEAD) // ABSORBER_STRIDE
    mass = 1.0 / p[P_INV_MASS]
    f = p[P_STIFFNESS] - mass * lam
    df = -mass
    for j in range(n):
        base = HEAD + ABSORBER_STRIDE * j
        k = p[base + A_K]
        if k > 0.0:
            pole = k * p[base + A_INV_ALPHA2]
            weight = k * p[base + A_Y] * p[base + A_Y]
            inverse = 1.0 / (pole - lam)
            f -= weight * lam * inverse
            df -= weight * pole * inverse * inverse
    return f, df


@numba.njit(cache=True)
def structural_branch(p: NDArray, omega: float) -> int:
    """Index of the mode whose frequency is ``omega``: the number of distinct absorber poles
    ``sqrt(k_p/α2p)`` below it (see :func:`branch_frequency`)."""
    poles = np.empty((p.shape[0] - HEAD) // ABSORBER_STRIDE)
    count = _distinct_poles(p, poles)
    branch = 0
    for i in range(count):
        if poles[i] < omega * omega:
            branch += 1
    return branch


@numba.njit(cache=True)
def branch_frequency(p: NDArray, branch: int, guess: float) -> float:
    """Frequency ``ω_y`` of the structural mode on ``branch`` of ROM parameters ``p``.

    Safeguarded Newton iteration on the frequency equation (comment above) inside the mode's
    interval between absorber poles, started from ``guess`` (the previous frequency, when the
    absorbers are being retuned). Agrees with :func:`structural_mode` (an eigensolver) to
    round-off; returns ``nan`` if ``branch`` does not exist.
    """
    poles = np.empty((p.shape[0] - HEAD) // ABSORBER_STRIDE)
    count = _distinct_poles(p, poles)
    if branch < 0 or branch > count:
        return np.nan
    lo = 0.0 if branch == 0 else poles[branch - 1]
    if branch < count:
        hi = poles[branch]
    else:
        hi = max(2.0 * lo, 2.0 * p[P_STIFFNESS] * p[P_INV_MASS], 2.0 * guess * guess, 1e-300)
        while _frequency_function(p, hi)[0] > 0.0:
            lo = hi
            hi *= 2.0
    lam = guess * guess
    if not lo < lam < hi:
        lam = 0.5 * (lo + hi)
    for _ in range(200):
        f, df = _frequency_function(p, lam)
        step = f / df
        if abs(step) <= 1e-9 * lam:  # the error after this step is O(step²): round-off. (Tested
            lam -= step              # before the bracket, on whose end the root may land.)
            break
        if f > 0.0:
            lo = lam
        else:
            hi = lam
        new = lam - step
        if not lo < new < hi:
            new = 0.5 * (lo + hi)
        if abs(new - lam) <= 1e-15 * lam or hi - lo <= 1e-15 * hi:
            lam = new
            break
        lam = new
    return np.sqrt(lam)
