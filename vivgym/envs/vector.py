"""Vector environments: ``N`` copies in one engine, stepped by one batched kernel call.

Made by ``gym.make_vec("vivgym/ConductorVIV-v0", num_envs=N,
vectorization_mode="vector_entry_point")`` (or the SlowFlow ID). Copy ``i`` reset with
``seed=s`` is the single environment reset with ``seed=s + i`` (the convention of
:class:`gymnasium.vector.SyncVectorEnv`), and steps the same, to round-off. Autoreset
follows Gymnasium 1.x's ``NEXT_STEP`` mode: the step after a copy's episode ends resets it,
ignores its action and returns its first observation with reward 0 and no termination or
truncation.
"""

from __future__ import annotations

from typing import Any, ClassVar

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from gymnasium.utils import seeding
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space
from numpy.typing import NDArray

from vivgym.envs.actuation import check_actions
from vivgym.envs.conductor import ConductorVIVEnv, ConductorVIVSlowFlowEnv
from vivgym.envs.config import EnvConfig, load_env_config
from vivgym.envs.engine import make_engine
from vivgym.envs.spaces import observation_space, observe, rewards

__all__ = ["ConductorVIVSlowFlowVectorEnv", "ConductorVIVVectorEnv"]


class _ConductorVectorEnv(VectorEnv):
    metadata: ClassVar[dict[str, Any]] = {"autoreset_mode": AutoresetMode.NEXT_STEP,
                                          "render_modes": []}
    backend = ""

    def __init__(self, num_envs: int = 1, config: str | dict[str, Any] | EnvConfig | None = None,
                 max_episode_steps: int | None = None, render_mode: str | None = None,
                 **changes: Any) -> None:
        if not isinstance(num_envs, int) or num_envs < 1:
            raise ValueError(f"num_envs: must be an integer >= 1, got {num_envs!r}")
        if render_mode is not None:
            raise ValueError("render_mode: vector environments do not render; render a single "
                             "environment instead")
        if max_episode_steps is not None and max_episode_steps < 1:
            raise ValueError(f"max_episode_steps: must be >= 1 or None, got {max_episode_steps}")
        self.config = load_env_config(config, **changes)
        self.num_envs = num_envs
        self.engine = make_engine(self.backend, self.config, num_envs, parallel=num_envs > 1)
        m = self.engine.mapping.action_size
        self.single_action_space = spaces.Box(-1.0, 1.0, (m,), dtype=np.float32)
        self.single_observation_space = observation_space(self.engine)
        self.action_space = batch_space(self.single_action_space, num_envs)
        self.observation_space = batch_space(self.single_observation_space, num_envs)
        self.max_episode_steps = max_episode_steps
        self.render_mode = None
        self._rngs = [seeding.np_random()[0] for _ in range(num_envs)]
        self._done = np.zeros(num_envs, dtype=bool)
        self._all = np.arange(num_envs)
        self._shape = (num_envs, m)
        self._started = False

    @property
    def action_mapping(self):
        """The :class:`~vivgym.envs.actuation.ActionMapping` shared by every copy."""
        return self.engine.mapping

    def reset(self, *, seed: int | list[int | None] | None = None,
              options: dict[str, Any] | None = None) -> tuple[NDArray, dict[str, Any]]:
        if options:
            raise ValueError(f"options: none are supported, got {sorted(options)}")
        if seed is not None:
            seeds = ([seed + i for i in range(self.num_envs)] if isinstance(seed, int)
                     else list(seed))
            if len(seeds) != self.num_envs:
                raise ValueError(f"seed: expected {self.num_envs} seeds, got {len(seeds)}")
            for i, s in enumerate(seeds):
                if s is not None:
                    self._rngs[i] = seeding.np_random(s)[0]
        self.engine.reset(self._all, self._rngs)
        self._done[:] = False
        self._started = True
        return observe(self.engine), self._info(None)

    def step(self, actions: NDArray) -> tuple[NDArray, NDArray, NDArray, NDArray,
                                              dict[str, Any]]:
        if not self._started:
            raise gym.error.ResetNeeded("step: call reset() first")
        a = check_actions(actions, self._shape)
        resetting = np.flatnonzero(self._done)
        if len(resetting):
            a = a.copy()
            a[resetting] = self.engine.settings_of(resetting)  # ignored: these copies reset
        self.engine.step(a, self._rngs, ~self._done)
        terms, reward, terminated = rewards(self.engine)
        limit = self.config.episode_steps
        if self.max_episode_steps is not None:
            limit = min(limit, self.max_episode_steps)
        truncated = self.engine.decisions() >= limit
        if len(resetting):
            self.engine.reset(resetting, self._rngs)
            reward[resetting] = 0.0
            terminated[resetting] = False
            truncated[resetting] = False
            for value in terms.values():
                value[resetting] = 0.0
        self._done = terminated | truncated
        return observe(self.engine), reward, terminated, truncated, self._info(terms)

    def _info(self, terms: dict[str, NDArray] | None) -> dict[str, Any]:
        """The engine's ``info`` of every copy (:meth:`~vivgym.envs.engine.Engine.info`) with
        Gymnasium's ``_key`` masks; ``terms``: this step's reward terms."""
        every = np.ones(self.num_envs, dtype=bool)
        info = self.engine.info()
        if terms is not None:
            info["reward_terms"] = {**terms, **{f"_{k}": every for k in terms}}
        info.update({f"_{k}": every for k in list(info)})
        return info


_VECTOR_DOC = """{kind} of ``num_envs`` copies of :class:`{single}` in one batched engine.

    Same spaces (batched), configuration keywords and physics as the single environment
    (whose docstring documents them); episodes truncate after ``episode_steps`` decisions, or
    after ``max_episode_steps`` if that is shorter (the registration passes its value).
    Seeding and autoreset: :mod:`vivgym.envs.vector`. ``info`` holds arrays
    (with Gymnasium's ``_key`` masks): ``amplitude``, ``wind_speed``, ``shedding_frequency``,
    ``structure_frequency``, ``detuning``, ``stiffness``, ``damping``, ``failure`` (strings,
    ``""`` where the integration did not fail), ``reward_terms``: the single environment's
    keys (:meth:`vivgym.envs.engine.Engine.info`).
    """


class ConductorVIVVectorEnv(_ConductorVectorEnv):
    backend = "rom"


class ConductorVIVSlowFlowVectorEnv(_ConductorVectorEnv):
    backend = "slowflow"


ConductorVIVVectorEnv.__doc__ = _VECTOR_DOC.format(
    kind="ROM vector environment", single=f"{ConductorVIVEnv.__module__}.ConductorVIVEnv")
ConductorVIVSlowFlowVectorEnv.__doc__ = _VECTOR_DOC.format(
    kind="Slow-flow vector environment",
    single=f"{ConductorVIVSlowFlowEnv.__module__}.ConductorVIVSlowFlowEnv")
