"""Do the two backends agree? Episode-mean sensor amplitude under the same seeded wind and
action sequence on ``ConductorVIV-v0`` (ROM) and ``ConductorVIVSlowFlow-v0`` (slow flow).

Action sequences (drawn from their own seed, identical for both backends):

- ``nominal``: the absorbers as designed, never retuned;
- ``random``: a new uniform random action every decision;
- ``drift``: a random walk of the settings, ``a ← clip(0.9 a + 0.3 N(0, 1), −1, 1)``.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

__all__ = ["POLICIES", "SCENARIOS", "backend_agreement", "episode_mean_amplitude"]

POLICIES = ("nominal", "random", "drift")

SCENARIOS: dict[str, dict[str, Any]] = {
    "default (log-OU, 3 %)": {},
    "constant wind": {"wind": {"kind": "constant"}},
    "gust steps": {"wind": {"kind": "gusts", "gust_rate": 0.001, "gust_std": 0.02}},
    "ramp 0.97 → 1.03": {"wind": {"kind": "ramp", "speed": 0.97, "end_speed": 1.03,
                                  "ramp_time": 10000.0}},
}
"""Scenarios as keyword changes of the default configuration."""


def _actions(policy: str, env: gym.Env, seed: int, steps: int) -> np.ndarray:
    m = env.action_space.shape[0]
    rng = np.random.default_rng(seed + 10_000)
    if policy == "nominal":
        return np.tile(env.unwrapped.engine.nominal_settings, (steps, 1))
    if policy == "random":
        return rng.uniform(-1.0, 1.0, (steps, m))
    if policy == "drift":
        out, a = np.empty((steps, m)), np.zeros(m)
        for t in range(steps):
            a = np.clip(0.9 * a + 0.3 * rng.standard_normal(m), -1.0, 1.0)
            out[t] = a
        return out
    raise ValueError(f"policy: must be one of {', '.join(POLICIES)}, got {policy!r}")


def episode_mean_amplitude(env_id: str, changes: dict[str, Any], seed: int,
                           policy: str) -> float:
    """Mean physical sensor amplitude over one full episode (``info["amplitude"]``)."""
    env = gym.make(env_id, **changes)
    env.reset(seed=seed)
    steps = env.spec.max_episode_steps or env.unwrapped.config.episode_steps
    amplitudes = []
    for a in _actions(policy, env, seed, steps).astype(np.float32):
        _, _, terminated, truncated, info = env.step(a)
        amplitudes.append(info["amplitude"])
        if terminated or truncated:
            break
    return float(np.mean(amplitudes))


def backend_agreement(scenarios: dict[str, dict[str, Any]] | None = None,
                      policies: tuple[str, ...] = POLICIES, seeds: int = 3
                      ) -> list[dict[str, Any]]:
    """Per scenario and policy: the episode-mean amplitudes of both backends (averaged over
    ``seeds`` episodes) and their relative difference (slow flow − ROM)/ROM."""
    import vivgym

    rom_id, slow_id = vivgym.ENV_IDS
    rows = []
    for name, changes in (scenarios or SCENARIOS).items():
        for policy in policies:
            rom = [episode_mean_amplitude(rom_id, changes, s, policy) for s in range(seeds)]
            slow = [episode_mean_amplitude(slow_id, changes, s, policy) for s in range(seeds)]
            rom_mean, slow_mean = float(np.mean(rom)), float(np.mean(slow))
            rows.append({"scenario": name, "policy": policy, "rom": rom_mean,
                         "slow": slow_mean, "difference": slow_mean / rom_mean - 1.0,
                         "worst_episode": float(np.max(np.abs(np.array(slow) / np.array(rom)
                                                               - 1.0)))})
    return rows
