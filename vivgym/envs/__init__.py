"""Gymnasium environments of adaptive absorber tuning (registered on ``import vivgym``)."""

from __future__ import annotations

__all__ = ["ENV_IDS", "register_envs"]

ENV_IDS = ("vivgym/ConductorVIV-v0", "vivgym/ConductorVIVSlowFlow-v0")
"""The registered environment IDs (ROM, slow flow)."""

EPISODE_STEPS = 200
"""Registered ``max_episode_steps`` (the default config's ``episode_steps``)."""


def register_envs() -> None:
    """Register both IDs with Gymnasium (idempotent)."""
    import gymnasium as gym

    targets = {
        "vivgym/ConductorVIV-v0": ("ConductorVIVEnv", "ConductorVIVVectorEnv"),
        "vivgym/ConductorVIVSlowFlow-v0": ("ConductorVIVSlowFlowEnv",
                                           "ConductorVIVSlowFlowVectorEnv"),
    }
    for env_id, (single, vector) in targets.items():
        if env_id in gym.registry:
            continue
        gym.register(id=env_id, entry_point=f"vivgym.envs.conductor:{single}",
                     vector_entry_point=f"vivgym.envs.vector:{vector}",
                     max_episode_steps=EPISODE_STEPS)
