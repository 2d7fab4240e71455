"""Gymnasium environments of adaptive absorber tuning (registered on ``import vivgym``)."""

from __future__ import annotations

__all__ = ["ENV_IDS", "register_envs"]

ENV_IDS = ("vivgym/ConductorVIV-v0", "vivgym/ConductorVIVSlowFlow-v0")
"""The registered environment IDs (ROM, slow flow)."""

def register_envs() -> None:
    """Register both IDs with Gymnasium (idempotent); ``max_episode_steps`` is the default
    configuration's ``episode_steps``."""
    import gymnasium as gym

    from vivgym.resources import DEFAULT_ENV_CONFIG
    from vivgym.yamlio import load_yaml

    episode_steps = int(load_yaml(DEFAULT_ENV_CONFIG)["episode_steps"])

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
                     max_episode_steps=episode_steps)
