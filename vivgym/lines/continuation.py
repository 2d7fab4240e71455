"""Wind sweeps of the multi-mode slow flow: each steady state handed on to the next wind.

A slowly rising (or falling) wind keeps the conductor on the branch it is on for as long as
that branch exists and is stable: at each wind speed the previous state, carried over mode by
mode (a mode new to the band starts at rest), is polished by Newton
(:func:`vivgym.physics.multimode.steady.relative_equilibrium`); where the branch has ended,
the flow is integrated from it to the state it jumps to. Sweeping up and down therefore traces
both sides of the hysteresis. The first point starts from the seed of
:mod:`vivgym.lines.simulate`, and so does every point whose band moved by more than one mode
(a coarse step) or no longer holds the last state's largest mode.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import NDArray

from vivgym.lines.config import Line
from vivgym.lines.simulate import LineResponse, response_band, settled_response
from vivgym.physics.multimode.steady import SteadyState

__all__ = ["carry_over", "seeded_points", "slowflow_sweep", "sweep_rows"]


def carry_over(state: NDArray, modes_from: NDArray, modes_to: NDArray) -> NDArray:
    """A slow-flow state ``(A, B)`` (complex ``2K``) on modes ``modes_from`` mapped onto the
    modes ``modes_to``: shared modes keep their amplitudes, new ones start at zero."""
    K_from, K_to = len(modes_from), len(modes_to)
    out = np.zeros(2 * K_to, dtype=np.complex128)
    index = {int(m): i for i, m in enumerate(modes_from)}
    for j, m in enumerate(modes_to):
        i = index.get(int(m))
        if i is not None:
            out[j] = state[i]
            out[K_to + j] = state[K_from + i]
    return out


def _follows(band: NDArray, previous: NDArray | None) -> bool:
    """Whether a sweep's point on modes ``band`` may continue from the last point's modes
    ``previous`` (``None`` at the first point): the band moved by at most one mode (all
    its modes but one shared; the same mode for ``K = 1``), so that the shedding frequency
    moved by about a mode spacing or less. Otherwise it starts from the seed: a state carried
    over to a band that moved further keeps only its edge modes, which is no branch (a
    9-mode state carried onto a band that shares one of its modes ends with the cable at
    rest)."""
    if previous is None:
        return False
    return int(np.intersect1d(band, previous).size) >= max(len(band) - 1, 1)


def _held(state: NDArray | None, band: NDArray | None) -> int | None:
    """The largest cable mode of a sweep's last ``state`` on the modes ``band`` (``None``
    before the first point)."""
    if state is None or band is None:
        return None
    return int(band[int(np.argmax(np.abs(state[:len(band)])))])


def _starts_anew(line: Line, winds: NDArray, modes: int) -> list[float]:
    """The winds at which a sweep in either direction starts from the seed (:func:`_follows`
    false coming from either neighbour, or no neighbour)."""
    bands = [response_band(line, float(u), modes) for u in winds]
    last = len(winds) - 1
    return [float(u) for i, u in enumerate(winds)
            if not _follows(bands[i], bands[i - 1] if i > 0 else None)
            or not _follows(bands[i], bands[i + 1] if i < last else None)]


def _seeded_point(job: tuple[Line, float, int, float]) -> tuple[LineResponse, SteadyState]:
    line, u, modes, decays = job
    return settled_response(line, u, modes, decays=decays)


def seeded_points(line: Line, winds: NDArray, modes: int = 7, decays: float = 40.0,
                  workers: int = 1) -> dict[float, tuple[LineResponse, SteadyState]]:
    """The points of a sweep over ``winds`` that start from the seed (in either direction),
    computed ``workers`` at a time in forked processes (where the platform forks; else one
    at a time): the ``seeded`` dictionary of :func:`slowflow_sweep`. Each point is computed
    as it would be alone, so the result does not depend on ``workers``."""
    import multiprocessing

    jobs = [(line, u, modes, decays) for u in _starts_anew(line, np.asarray(winds), modes)]
    if workers > 1 and len(jobs) > 1 and "fork" in multiprocessing.get_all_start_methods():
        context = multiprocessing.get_context("fork")
        with context.Pool(min(workers, len(jobs))) as pool:
            results = pool.map(_seeded_point, jobs, chunksize=1)
    else:
        results = [_seeded_point(job) for job in jobs]
    return {job[1]: result for job, result in zip(jobs, results, strict=True)}


def slowflow_sweep(line: Line, winds: NDArray, modes: int = 7, decays: float = 40.0, *,
                   seeded: dict[float, tuple[LineResponse, SteadyState]] | None = None,
                   report: Callable[[int, float], None] | None = None) -> list[LineResponse]:
    """Steady responses along ``winds`` (in the given order: ascending for a rising wind),
    each started from the previous one (module docstring); where no stable branch is found,
    at most ``decays`` decay times are integrated (the state reported as not steady).

    A point starts from the seed unless its band moved by at most one mode from the last
    one's and still holds the last state's largest mode (:func:`_follows`); ``seeded``
    keeps the results from the seed by wind speed, so that a falling sweep given the rising
    sweep's dictionary reuses them (they do not depend on the direction). Steps of less
    than the wind that moves the shedding frequency by one mode (``D f_1/St``, 0.03 m/s on
    a 300 m Drake span) follow a branch through the hysteresis; coarser ones start anew at
    each point. ``report(i, U)``, if given, is called before each point.
    """
    seeded = {} if seeded is None else seeded
    out: list[LineResponse] = []
    state = None
    previous_modes = None
    zeta = None
    for i, u in enumerate(np.asarray(winds, dtype=float)):
        if report is not None:
            report(i, float(u))
        new_modes = response_band(line, float(u), modes)
        if not (_follows(new_modes, previous_modes) and _held(state, previous_modes) in new_modes):
            if float(u) not in seeded:
                seeded[float(u)] = settled_response(line, float(u), modes, decays=decays,
                                                    numbers=new_modes)
            response, steady = seeded[float(u)]
        else:
            start = carry_over(state, previous_modes, new_modes)
            response, steady = settled_response(line, float(u), modes, start, follow=True,
                                                damping_ratio=zeta, decays=decays,
                                                numbers=new_modes)
        state = np.concatenate([steady.a, steady.b])
        previous_modes = response.model.basis.modes
        zeta = response.model.damping_ratio
        out.append(response)
    return out


def sweep_rows(responses: list[LineResponse]) -> dict[str, list[Any]]:
    """Columns of a sweep's summaries (``vivgym line sweep --json``)."""
    rows: dict[str, list[Any]] = {}
    for r in responses:
        for key, value in r.summary().items():
            if key in ("modes", "modal_antinode_m"):
                continue
            rows.setdefault(key, []).append(value)
    return rows
