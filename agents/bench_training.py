"""Training throughput: stable-baselines3's PPO against the lockstep PPO, one run.

``vivgym bench train`` trains each for a fixed number of env steps on the slow flow and
reports env steps per second of training (every seed's steps counted), so that the ratio of
the two is measured on the same machine in the same run.
"""

from __future__ import annotations

import time
from typing import Any

__all__ = ["bench_training"]

SLOW = "vivgym/ConductorVIVSlowFlow-v0"


def _sb3_ppo(steps: int) -> float:
    """SB3 PPO as the SB3 route trains it (configs/agents/ppo.yaml: 8 copies of the single
    env in a DummyVecEnv, VecNormalize, 10 epochs of 256-sample minibatches)."""
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    import vivgym  # noqa: F401

    torch.set_num_threads(1)
    env = VecNormalize(make_vec_env(SLOW, n_envs=8, seed=0, env_kwargs={"config": "adaptive"},
                                    vec_env_cls=DummyVecEnv), norm_reward=False)
    model = PPO("MlpPolicy", env, n_steps=256, batch_size=256, n_epochs=10, gamma=0.98,
                policy_kwargs={"net_arch": [64, 64]}, seed=0, verbose=0)
    model.learn(2048)  # warm-up (first calls)
    start = time.perf_counter()
    model.learn(steps, reset_num_timesteps=False)
    seconds = time.perf_counter() - start
    env.close()
    return steps / seconds


def _lockstep_ppo(steps: int, seeds: int) -> float:
    from vivgym.agents.lockstep.ppo import PPOSettings, train_ppo

    train_ppo(SLOW, list(range(seeds)), PPOSettings(n_timesteps=8192),
              env_kwargs={"config": "adaptive"})  # warm-up
    out = train_ppo(SLOW, list(range(seeds)), PPOSettings(n_timesteps=steps),
                    env_kwargs={"config": "adaptive"})
    return out["steps_per_second"]


def bench_training(*, sb3_steps: int = 16_384, lockstep_steps: int = 262_144) -> dict[str, Any]:
    """Env steps per second of training: SB3 PPO (1 seed), lockstep PPO with 1 and 5 seeds
    (the main job's settings, :class:`~vivgym.agents.lockstep.ppo.PPOSettings`)."""
    sb3 = _sb3_ppo(sb3_steps)
    one = _lockstep_ppo(lockstep_steps, 1)
    five = _lockstep_ppo(lockstep_steps, 5)
    return {"sb3_ppo_steps_per_s": sb3, "lockstep_ppo_1_seed_steps_per_s": one,
            "lockstep_ppo_5_seeds_steps_per_s": five, "ratio_1_seed": one / sb3,
            "ratio_5_seeds": five / sb3, "sb3_steps": sb3_steps,
            "lockstep_steps_per_seed": lockstep_steps}
