"""Point impedances on a band of sine modes, with the modes outside the band condensed.

A damper whose branch resonates near the shedding frequency ``Ω`` pins its clamp: in the
undamped coupled modes every mode near the resonance has a near-node there, and no
combination of a narrow band of them moves the clamp as the damped branch does
(docs/lines.md §10). At one frequency the whole conductor can be kept instead. On the sine
modes ``Y_n = √2 sin nπξ`` of the bare cable, with the point impedances ``S_p(Ω)`` of the
dampers (clamp mass and branches) at ``ξ_p``, the harmonic amplitudes ``a_n`` obey::

    z_n a_n + Σ_p Y_n(ξ_p) S_p X_p = f_n,     X_p = Σ_n Y_n(ξ_p) a_n,
    z_n = ω_n² − Ω² + iΩd                      (d: the uniform damping per unit mass)

The lift acts on the band only (the wake lives on the band's modes), so the modes outside it
are driven by the dampers alone. Eliminating them exactly (``X = Y_b a_b − R S X``)::

    Z_eff = Z_b + Y_bᵀ S (I + R S)⁻¹ Y_b,     R_pq = Σ_{n ∉ band} Y_n(ξ_p) Y_n(ξ_q)/z_n

``R``, the receptance of the modes outside the band between the attachment points, is the
cable's Green's function less the band's terms. The Green's function of the pinned
tensioned beam, ``(∂⁴ − 2s²∂² − Ω²) G = δ(ξ − η)``, is closed-form: with ``a² − b² = −2s²``,
``a² b² = Ω²`` (``a`` trigonometric, ``b`` hyperbolic, complex with damping),
``1/(ω_n² − Ω²) = [1/((nπ)² − a²) − 1/((nπ)² + b²)]/(a² + b²)``, and each part is a string's
Dirichlet Green's function::

    G(ξ, η) = [sin aξ sin a(1−η)/(a sin a) − sinh bξ sinh b(1−η)/(b sinh b)]/(a² + b²),  ξ ≤ η

The condensed form is exact for the linear response at the frequency where ``S`` and ``R``
are evaluated, of the whole conductor with its dampers. ``R`` changes on the scale of the
band's spacing (through the modes just outside it), so a relative equilibrium at
``ω̄_s + ν`` is iterated until they are taken at its own frequency
(:func:`vivgym.lines.simulate.slowflow_response`). In a multi-frequency state each mode's
amplitude turns at its own rate, and column ``j`` of the term, the one that multiplies
mode ``j``'s amplitude, is taken at mode ``j``'s frequency (``frequency`` one per mode; the
rates measured over a window and iterated the same way). A first-order slope instead would
give the flow a spurious growing mode (:func:`condensed_slow_flow`).

The ROM takes the same term in the time domain (:func:`matched_rom_parameters`): on the
band, the mass, spring and dashpot matrices whose impedance ``K − Ω²M + iΩC`` equals
``Y_bᵀ S (I + R S)⁻¹ Y_b`` at ``Ω`` (:func:`matched_elements`), its stiff part a spring and
its mass-like part a mass, so that both stay passive. A spring ``1/R`` to the clamp and the
branches behind it would be the obvious time-domain chain, but ``R`` is negative
(mass-like) wherever the modes below the band outweigh those above it (4–7 m/s on Drake),
and a negative spring makes the clamp unstable.

Tests (``tests/test_condensation.py``): ``G`` and ``R`` against the sum over 4·10⁵ modes,
the condensed band against Woodbury's identity on the whole cable and against direct solves
on thousands of sine modes, and a relative equilibrium against its own frequency.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from vivgym.params import Absorber
from vivgym.physics.beam import bare_frequency
from vivgym.physics.multimode.equations import MultiModeParameters
from vivgym.physics.multimode.slowflow import (
    SlowFlowModel,
    slow_flow_model,
    suspended_stiffness,
)

__all__ = ["attachment_motion", "condensed_impedance", "condensed_slow_flow", "green_function",
           "matched_elements", "matched_rom_parameters", "out_of_band_receptance",
           "point_impedances"]


def _wavenumbers(omega_sq: complex, s: float) -> tuple[complex, complex]:
    """``(a, b)`` with ``a² = −s² + sqrt(s⁴ + Ω²)``, ``b² = s² + sqrt(s⁴ + Ω²)`` (complex ``Ω²``;
    ``a² = Ω²/b²``, without the cancellation of ``−s² + sqrt(s⁴ + Ω²)`` at high tension)."""
    b_sq = s * s + np.sqrt(complex(s) ** 4 + omega_sq)
    return np.sqrt(omega_sq / b_sq), np.sqrt(b_sq)


def _sinh_ratio(b: complex, lo: NDArray, hi: NDArray) -> NDArray[np.complex128]:
    """``sinh(b lo) sinh(b(1 − hi))/sinh b`` for ``lo ≤ hi``, without overflow at large
    ``Re b``: ``e^{−b(hi−lo)}(1 − e^{−2b lo})(1 − e^{−2b(1−hi)})/(2(1 − e^{−2b}))``."""
    return (np.exp(-b * (hi - lo)) * (1.0 - np.exp(-2.0 * b * lo))
            * (1.0 - np.exp(-2.0 * b * (1.0 - hi))) / (2.0 * (1.0 - np.exp(-2.0 * b))))


def green_function(s: float, omega_sq: complex, xi: ArrayLike, eta: ArrayLike
                   ) -> NDArray[np.complex128]:
    """``G(ξ, η)``: the harmonic response at ``ξ`` of the pinned cable (tension parameter
    ``s``) to a unit point force at ``η``, ``Σ_n Y_n(ξ) Y_n(η)/(ω_n² − Ω²)`` (module
    docstring; time unit ``T₀``, unit modal masses).

    Parameters
    ----------
    s : float
        Tension parameter ``s = L sqrt(H/(2EI))`` [-].
    omega_sq : complex
        ``Ω² − iΩd`` [-]: the squared frequency, less ``iΩ`` times a uniform damping ``d``
        per unit mass. Not a natural frequency of the bare cable.
    xi, eta : array_like
        Positions in ``[0, 1]`` (broadcast).
    """
    a, b = _wavenumbers(complex(omega_sq), float(s))
    xi, eta = np.broadcast_arrays(np.asarray(xi, dtype=float), np.asarray(eta, dtype=float))
    lo, hi = np.minimum(xi, eta), np.maximum(xi, eta)
    string = np.sin(a * lo) * np.sin(a * (1.0 - hi)) / (a * np.sin(a))
    layer = _sinh_ratio(b, lo, hi) / b
    return (string - layer) / (a * a + b * b)


def out_of_band_receptance(s: float, omega_sq: complex, points: ArrayLike,
                           band: ArrayLike) -> NDArray[np.complex128]:
    """``R_pq = G(ξ_p, ξ_q) − Σ_{n ∈ band} Y_n(ξ_p) Y_n(ξ_q)/(ω_n² − Ω²)``: the receptance of
    the sine modes outside ``band`` between the attachment points (module docstring).

    Parameters
    ----------
    s, omega_sq
        As :func:`green_function`.
    points : array_like, shape (n,)
        ``ξ_p``.
    band : array_like of int
        The band's mode numbers.
    """
    xi = np.asarray(points, dtype=float)
    n = np.asarray(band, dtype=float)
    omega_n_sq = bare_frequency(n, s) ** 2
    y = np.sqrt(2.0) * np.sin(np.pi * np.outer(xi, n))  # (n_points, K)
    inside = (y / (omega_n_sq - omega_sq)) @ y.T
    return green_function(s, omega_sq, xi[:, None], xi[None, :]) - inside


def point_impedances(omega: float, alpha1: ArrayLike, alpha2: ArrayLike, k: ArrayLike,
                     c: ArrayLike) -> NDArray[np.complex128]:
    """``S_p(Ω) = −α1p Ω² − κ_p α2p Ω²/(κ_p − α2p Ω²)``, ``κ_p = k_p + iΩc_p``: the force each
    absorber (its in-span mass and its suspended mass on spring and dashpot) applies per
    unit harmonic displacement of its attachment point, in the units of ``k_p``."""
    return (-np.asarray(alpha1, dtype=float) * omega**2
            + suspended_stiffness(omega, alpha2, k, c))


def condensed_impedance(y_band: NDArray, impedances: NDArray, receptance: NDArray
                        ) -> NDArray[np.complex128]:
    """``Y_bᵀ S (I + R S)⁻¹ Y_b``: the dampers' term of the band's impedance with the modes
    outside the band eliminated (module docstring); ``y_band`` is ``Y_n(ξ_p)``, ``(n, K)``."""
    S = np.diag(np.asarray(impedances, dtype=complex))
    n = len(impedances)
    return y_band.T @ (S @ np.linalg.solve(np.eye(n) + receptance @ S, y_band))


def condensed_slow_flow(params: MultiModeParameters, near: NDArray, band: ArrayLike, *,
                        s: float, unit: float, absorbers: Sequence[Absorber],
                        frequency: float | None = None) -> SlowFlowModel:
    """The slow flow of a cable on the sine band ``band`` with ``absorbers`` as condensed
    point impedances at ``Ω = ω̄_s`` (module docstring): the impedance form of
    :func:`~vivgym.physics.multimode.slowflow.slow_flow_model` on ``params`` (the bare
    cable's band: no absorbers, unit overlap, uniform damping) with the dampers' term
    ``Y_bᵀ S (I + R S)⁻¹ Y_b`` added to ``Z``.

    Parameters
    ----------
    params : MultiModeParameters
        The bare band, time in units of ``T₀/unit``.
    near : ndarray, shape (K,)
        The band's frequencies in that unit.
    band : array_like of int
        The band's mode numbers (``Y_n = √2 sin nπξ``).
    s : float
        Tension parameter.
    unit : float
        ``ω̄_ref``: the model's time unit is ``T₀/unit`` (``MultiModeParameters.in_time_unit``
        with ``1/unit``); ``absorbers`` are in units of ``T₀``.
    absorbers : sequence of Absorber
        Linear absorbers (``γ_p = 0``): their in-span and suspended masses, springs and
        dashpots make ``S_p``.
    frequency : float or array_like of shape (K,), optional
        Where ``S`` and ``R`` are evaluated (default the expansion frequency ``ω̄_s``); one
        per band mode for a multi-frequency state, column ``j`` of the term then at
        ``frequency[j]`` (mode ``j``'s amplitude vibrates there).

    Notes
    -----
    The flow's ``2iΩM A'`` carries the band's own frequency dependence, not the dampers'
    term's, which varies on the scale of the band's spacing through the modes just outside
    it: a relative equilibrium at ``ω̄_s + ν`` needs ``frequency = ω̄_s + ν``
    (:func:`vivgym.lines.simulate.slowflow_response` iterates to it). Its slope is left out
    on purpose: ``M − T'/(2Ω)`` in place of ``M`` gives the flow a spurious growing mode
    (at 4 m/s on Drake, a growth rate of 0.011), the first-order expansion of a term that
    is not linear over one spacing.
    """
    flow = slow_flow_model(_check_band(params, absorbers), near, form="impedance")
    at = np.broadcast_to(flow.expansion if frequency is None else
                         np.asarray(frequency, dtype=float), (params.modes,))
    if not np.all(np.isfinite(at) & (at > 0.0)):
        raise ValueError(f"frequency: must be finite and > 0, got {frequency!r}")
    term = np.empty((params.modes, params.modes), dtype=complex)
    for omega in np.unique(at):
        columns = at == omega
        term[:, columns] = _dampers_term(params, band, float(omega), s=s, unit=unit,
                                         absorbers=absorbers)[:, columns]
    return dataclasses.replace(flow, linear=flow.linear - 1j * (flow.gain @ term),
                               form="condensed")


def matched_elements(term: NDArray, omega: float
                     ) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Real symmetric ``(M, K, C)``, ``M`` and ``K`` positive semi-definite, whose impedance
    ``K − Ω²M + iΩC`` at ``Ω = omega`` equals the complex symmetric ``term``: the positive
    part of ``Re term`` as a spring, its negative part as a mass (``/Ω²``), ``Im term/Ω`` as a
    dashpot.

    Raises
    ------
    ValueError
        If ``Im term`` is not positive semi-definite (to 1e-10 of its largest entry): the
        term would supply energy, and no dashpot can.
    """
    if not omega > 0.0:
        raise ValueError(f"omega: must be > 0, got {omega!r}")
    term = np.asarray(term, dtype=complex)
    real = 0.5 * (term.real + term.real.T)
    imag = 0.5 * (term.imag + term.imag.T)
    scale = float(np.max(np.abs(term), initial=0.0))
    if np.linalg.eigvalsh(imag).min(initial=0.0) < -1e-10 * scale:
        raise ValueError("term: its imaginary part must be positive semi-definite (a "
                         "passive, dissipating damper)")
    values, vectors = np.linalg.eigh(real)
    stiffness = (vectors * np.maximum(values, 0.0)) @ vectors.T
    mass = (vectors * np.maximum(-values, 0.0)) @ vectors.T / omega**2
    return mass, stiffness, imag / omega


def matched_rom_parameters(params: MultiModeParameters, band: ArrayLike, *, s: float,
                           unit: float, absorbers: Sequence[Absorber], frequency: float
                           ) -> MultiModeParameters:
    """The ROM of the bare band ``params`` with ``absorbers`` as :func:`matched_elements`
    of their condensed term at ``frequency`` (module docstring; arguments as
    :func:`condensed_slow_flow`): exact for the linear response at ``frequency``, the
    dampers' change across the band left out, as in the slow flow. The wake, the lift and
    the stretching stay the band's."""
    _check_band(params, absorbers)
    term = _dampers_term(params, band, float(frequency), s=s, unit=unit, absorbers=absorbers)
    mass, stiffness, damping = matched_elements(term, float(frequency))
    return dataclasses.replace(params, mass=params.mass + mass,
                               stiffness=params.stiffness + stiffness,
                               damping=params.damping + damping)


def attachment_motion(params: MultiModeParameters, band: ArrayLike, a: NDArray, *, s: float,
                      unit: float, absorbers: Sequence[Absorber],
                      frequency: float | None = None) -> NDArray[np.complex128]:
    """``X = (I + R S)⁻¹ Y_b a``: the complex amplitudes of the attachment points of
    :func:`condensed_slow_flow`'s ``absorbers`` when the band vibrates with ``a`` (the
    modes outside the band included; arguments as there)."""
    _check_band(params, absorbers)
    at = params.omega_s if frequency is None else float(frequency)
    y_band, impedances, receptance = _condensed_dampers(params, band, at, s=s, unit=unit,
                                                        absorbers=absorbers)
    n = len(impedances)
    return np.linalg.solve(np.eye(n) + receptance @ np.diag(impedances),
                           y_band @ np.asarray(a, dtype=complex))


def _check_band(params: MultiModeParameters, absorbers: Sequence[Absorber]
                ) -> MultiModeParameters:
    if params.n_absorbers:
        raise ValueError("params: the band of the bare cable (the absorbers enter as "
                         "point impedances)")
    if any(a.gamma != 0.0 for a in absorbers):
        raise ValueError("absorbers: the condensed form needs linear absorbers (gamma = 0)")
    K = params.modes
    d = float(params.damping[0, 0])
    if not (np.allclose(params.overlap, np.eye(K), rtol=0.0, atol=1e-12)
            and np.allclose(params.damping, d * np.eye(K), rtol=1e-12, atol=0.0)):
        raise ValueError("params: the condensed form needs the sine band (unit overlap) "
                         "and a uniform damping")
    return params


def _dampers_term(params: MultiModeParameters, band: ArrayLike, big: float, *, s: float,
                  unit: float, absorbers: Sequence[Absorber]) -> NDArray[np.complex128]:
    """The dampers' term ``Y_bᵀ S (I + R S)⁻¹ Y_b`` at ``Ω = big``, in the model's units."""
    return condensed_impedance(*_condensed_dampers(params, band, big, s=s, unit=unit,
                                                   absorbers=absorbers))


def _condensed_dampers(params: MultiModeParameters, band: ArrayLike, big: float, *,
                       s: float, unit: float, absorbers: Sequence[Absorber]
                       ) -> tuple[NDArray, NDArray, NDArray]:
    """``Y_b`` (n, K), ``S(Ω)`` (n,) and ``R`` (n, n) at ``Ω = big``, in the model's units."""
    numbers = np.asarray(band, dtype=np.int64)
    d = float(params.damping[0, 0])
    xi = np.array([a.xi for a in absorbers], dtype=float)
    impedances = point_impedances(big, [a.alpha1 for a in absorbers],
                                  [a.alpha2 for a in absorbers],
                                  [a.k / unit**2 for a in absorbers],
                                  [a.c / unit for a in absorbers])
    # R in T₀ units at Ω² − iΩd (each scaled by unit²), then in the model's
    receptance = unit**2 * out_of_band_receptance(s, unit**2 * (big * big - 1j * big * d),
                                                  xi, numbers)
    y_band = np.sqrt(2.0) * np.sin(np.pi * np.outer(xi, numbers))
    return y_band, impedances, receptance
