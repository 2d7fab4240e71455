"""Frequency-response curves of a parameter set, in the paper's units (detuning ``σ = Δ/ε²``)."""

from __future__ import annotations

from vivgym.params import System
from vivgym.physics.basis import ModalBasis, modal_basis
from vivgym.physics.rom import rom_parameters
from vivgym.physics.slowflow import FrequencyResponse, frequency_response, slow_flow_coefficients

__all__ = ["curve_for", "curve_points"]


def curve_for(system: System, sigma_range: tuple[float, float], points: int = 2000
              ) -> tuple[FrequencyResponse, ModalBasis]:
    """The frequency-response curve of ``system`` for ``σ`` in ``sigma_range``."""
    basis = modal_basis(system)
    params = rom_parameters(system, basis, basis.omega)
    co = slow_flow_coefficients(params, basis.omega, q0=system.physical().lift.q0)
    eps2 = system.scaling.epsilon ** 2
    curve = frequency_response(co, (eps2 * sigma_range[0], eps2 * sigma_range[1]),
                               points=points)
    return curve, basis


def curve_points(curve: FrequencyResponse, basis: ModalBasis, eps2: float) -> list[dict]:
    """The curve's steady states as JSON-ready records in paper units (``sigma`` = Δ/ε²,
    modal ``a``, wake ``q``, midspan amplitude, response frequency, stability, branch, fold)."""
    return [{"sigma": float(d / eps2), "a": float(a), "q": float(q),
             "amplitude_midspan": float(abs(basis.y_midspan) * a), "frequency": float(f),
             "stable": bool(s), "branch": int(b), "fold": bool(k)}
            for d, a, q, f, s, b, k in zip(curve.detuning, curve.a, curve.q, curve.frequency,
                                           curve.stable, curve.branch, curve.fold,
                                           strict=True)]
