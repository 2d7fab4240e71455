"""The training environment of ``S`` seeds: one native vector environment of ``S × N`` copies.

Rows are seed-major (copy ``i`` of seed ``s`` is row ``s·N + i``); every copy has its own wind
seed, drawn from ``numpy.random.SeedSequence((seed, copy))``, so that a seed's copies are the
same whether it trains alone or beside others. The vector environment autoresets in
Gymnasium's ``NEXT_STEP`` mode: the step after an episode ends only resets the copy, so that
step is *not a transition* (``valid`` false) and is left out of every loss and statistic.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

__all__ = ["SeedEnvs", "StepBatch", "copy_seed"]


def copy_seed(seed: int, copy: int) -> int:
    """Wind seed of copy ``copy`` of training seed ``seed``."""
    return int(np.random.SeedSequence((int(seed), int(copy))).generate_state(1)[0])


@dataclass
class StepBatch:
    """One step of every copy, shaped ``(S, N, …)``."""

    obs: NDArray  #: observations after the step (the final one where an episode ended)
    reward: NDArray
    terminated: NDArray
    truncated: NDArray
    valid: NDArray  #: false where the step only reset the copy (no transition)
    amplitude: NDArray  #: sensor amplitude over ``a_ref`` after the step


class SeedEnvs:
    """``len(seeds) × n_envs`` copies of ``env_id`` in one vector environment.

    Parameters
    ----------
    env_id : str
        Either registered ID.
    seeds : sequence of int
        Training seeds ``S``.
    n_envs : int
        Copies per seed ``N``.
    env_kwargs : dict, optional
        Keyword changes of the environment configuration.
    """

    def __init__(self, env_id: str, seeds: Sequence[int], n_envs: int,
                 env_kwargs: dict[str, Any] | None = None) -> None:
        import gymnasium as gym

        import vivgym  # noqa: F401  (registers the IDs)

        self.seeds = [int(s) for s in seeds]
        self.shape = (len(self.seeds), int(n_envs))
        self.env = gym.make_vec(env_id, num_envs=self.shape[0] * self.shape[1],
                                vectorization_mode="vector_entry_point", **(env_kwargs or {}))
        self.engine = self.env.unwrapped.engine
        self.obs_size = self.env.single_observation_space.shape[0]
        self.action_size = self.env.single_action_space.shape[0]
        self._resetting = np.zeros(self.shape, dtype=bool)

    def reset(self) -> NDArray:
        """Reset every copy with its own wind seed; observations ``(S, N, d)``."""
        wind = [copy_seed(s, i) for s in self.seeds for i in range(self.shape[1])]
        obs, _ = self.env.reset(seed=wind)
        self._resetting[:] = False
        return obs.reshape(*self.shape, -1)

    def step(self, actions: NDArray) -> StepBatch:
        """Step every copy with ``actions`` ``(S, N, m)`` (clipped to the action box)."""
        a = np.clip(np.asarray(actions, dtype=np.float32), -1.0, 1.0)
        obs, reward, terminated, truncated, info = self.env.step(a.reshape(-1, a.shape[-1]))
        valid = ~self._resetting
        terminated = terminated.reshape(self.shape)
        truncated = truncated.reshape(self.shape)
        self._resetting = terminated | truncated
        amplitude = np.asarray(info["amplitude"]).reshape(self.shape) / self.engine.amplitude_scale
        return StepBatch(obs.reshape(*self.shape, -1), reward.reshape(self.shape),
                         terminated, truncated, valid, amplitude)

    def close(self) -> None:
        self.env.close()
