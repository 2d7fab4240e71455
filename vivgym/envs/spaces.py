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

import numpy as np
from gymnasium import spaces
from numpy.typing import NDArray

from vivgym.envs import kernels
from vivgym.envs.engine import Engine

__all__ = ["observation_space", "observe", "rewards"]

WAKE_OBSERVATION_MAX = 10.0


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
    """Observations of every copy, shape ``(B, obs_dim)`` (layout in the module docstring)."""
    cfg = engine.config
    m = engine.mapping.action_size
    full = cfg.observation == "full"
    obs = np.empty((engine.batch, 2 + m + (4 if full else 0)), dtype=np.float32)
    kernels.observe_sensors(engine.amplitude, engine.settings, engine.wind, engine.noise,
                            engine.steps, obs, engine.setup)
    if full:
        _, q, gamma = engine.slow_state()
        detuning = (engine.omega_s - engine.omega_y) / (2.0 * engine.omega_ref
                                                         * cfg.sensor.frequency_range)
        obs[:, 2 + m] = np.clip(q / engine.free_wake, 0.0, WAKE_OBSERVATION_MAX)
        obs[:, 3 + m] = np.cos(gamma)
        obs[:, 4 + m] = np.sin(gamma)
        obs[:, 5 + m] = np.clip(np.nan_to_num(detuning), -1.0, 1.0)
    return obs


def rewards(engine: Engine) -> tuple[dict[str, NDArray], NDArray, NDArray]:
    """Reward terms, rewards and terminations of every copy after a step (computed by
    :func:`vivgym.envs.kernels.score`).

    Returns
    -------
    terms : dict of str to ndarray, shape (B,)
        ``amplitude`` and ``effort`` (weighted, as summed).
    reward : ndarray, shape (B,)
    terminated : ndarray of bool, shape (B,)
        The amplitude exceeded ``amplitude_limit · a_ref``, or the integration failed.
    """
    terms = {"amplitude": engine.terms[:, 0].copy(), "effort": engine.terms[:, 1].copy()}
    return terms, engine.reward.copy(), engine.terminated.copy()
