"""Observations and rewards of the conductor environments (shared by single and vector envs).

Observation (float32), ``sensor`` layout, ``m`` = action size:

====== ================================================ ==============================
index  reading                                          range (saturation rule)
====== ================================================ ==============================
0      sensor amplitude ``A/a_ref`` at the end of the   ``[0, amplitude_limit]``; the
       last interval                                    episode terminates above it
1      measured shedding frequency,                     ``[−1, 1]``: the sensor's range
       ``(ω_meas/ω_ref − 1)/sensor.frequency_range``
2…m+1  current absorber settings (action coordinates)   ``[−1, 1]``
====== ================================================ ==============================

``full`` adds the slow state: ``q/q_free`` (wake amplitude over the uncoupled wake's, in
``[0, 10]``), ``cos Γ``, ``sin Γ`` (phase of the wake ahead of the cable) and the true detuning
``(ω̄_s − ω_y)/(2 ω_ref sensor.frequency_range)`` in ``[−1, 1]`` (clipped at the bounds).

Reward terms (``info["reward_terms"]``), summed into the reward::

    amplitude = −w_amplitude · A/a_ref
    effort    = −w_effort · mean(Δs²)       (Δs: change of the normalised settings)

A failed integration (the state is kept at its last finite value) terminates the episode with
the amplitude term at the limit, ``−w_amplitude · amplitude_limit``: never NaN.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from gymnasium import spaces
from numpy.typing import NDArray

from vivgym.envs.layout import WAKE_OBSERVATION_MAX

if TYPE_CHECKING:
    from vivgym.envs.engine import Engine

__all__ = ["WAKE_OBSERVATION_MAX", "observation_space", "observe", "rewards"]


def observation_space(engine: Engine) -> spaces.Box:
    """The observation :class:`~gymnasium.spaces.Box` of an engine's configuration."""
    cfg = engine.config
    m = engine.mapping.action_size
    low = [0.0, -1.0] + [-1.0] * m
    high = [cfg.amplitude_limit, 1.0] + [1.0] * m
    if cfg.observation == "full":
        low += [0.0, -1.0, -1.0, -1.0]
        high += [WAKE_OBSERVATION_MAX, 1.0, 1.0, 1.0]
    return spaces.Box(np.array(low, dtype=np.float32), np.array(high, dtype=np.float32),
                      dtype=np.float32)


def observe(engine: Engine) -> NDArray[np.float32]:
    """Observations of every copy, shape ``(B, obs_dim)`` (layout in the module docstring;
    :meth:`~vivgym.envs.engine.Engine.observation`)."""
    return engine.observation()


def rewards(engine: Engine) -> tuple[dict[str, NDArray], NDArray, NDArray]:
    """Reward terms, rewards and terminations of every copy after a step (computed by
    the kernels' score phase, :func:`vivgym.envs.kernels.score`;
    :meth:`~vivgym.envs.engine.Engine.rewards`).

    Returns
    -------
    terms : dict of str to ndarray, shape (B,)
        ``amplitude`` and ``effort`` (weighted, as summed).
    reward : ndarray, shape (B,)
    terminated : ndarray of bool, shape (B,)
        The amplitude exceeded ``amplitude_limit · a_ref``, or the integration failed.
    """
    return engine.rewards()
