"""The single-copy Gymnasium environments: ``vivgym/ConductorVIV-v0`` (ROM) and
``vivgym/ConductorVIVSlowFlow-v0`` (slow flow), with identical spaces."""

from __future__ import annotations

from collections import deque
from typing import Any, ClassVar

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from numpy.typing import NDArray

from vivgym.envs.actuation import check_actions
from vivgym.envs.config import EnvConfig, load_env_config
from vivgym.envs.engine import Engine, make_engine
from vivgym.envs.spaces import observation_space

__all__ = ["ConductorVIVEnv", "ConductorVIVSlowFlowEnv", "step_info"]


def step_info(engine: Engine, i: int, terms: bool = False) -> dict[str, Any]:
    """The ``info`` of copy ``i``: physical readings and, after a step, the reward terms
    (:meth:`~vivgym.envs.engine.Engine.info`)."""
    return engine.info(int(i), terms)


class _ConductorEnv(gym.Env[NDArray[np.float32], NDArray[np.float32]]):
    metadata: ClassVar[dict[str, Any]] = {"render_modes": ["rgb_array", "human"],
                                          "render_fps": 8}
    backend = ""

    def __init__(self, config: str | dict[str, Any] | EnvConfig | None = None,
                 render_mode: str | None = None, **changes: Any) -> None:
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode: must be one of "
                             f"{', '.join(self.metadata['render_modes'])} or None, "
                             f"got {render_mode!r}")
        self.config = load_env_config(config, **changes)
        self.engine = make_engine(self.backend, self.config, 1)
        m = self.engine.mapping.action_size
        self.action_space = spaces.Box(-1.0, 1.0, (m,), dtype=np.float32)
        self.observation_space = observation_space(self.engine)
        self.render_mode = render_mode
        self._rows = np.zeros(1, dtype=np.int64)
        self._shape = (m,)
        self._history: deque[float] = deque(maxlen=120)
        self._renderer = None
        self._needs_reset = True
        self._rng_list: list[np.random.Generator] = []

    @property
    def action_mapping(self):
        """The :class:`~vivgym.envs.actuation.ActionMapping` (settings ↔ ``k_p``, ``c_p``)."""
        return self.engine.mapping

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None
              ) -> tuple[NDArray[np.float32], dict[str, Any]]:
        super().reset(seed=seed)
        if options:
            raise ValueError(f"options: none are supported, got {sorted(options)}")
        self._rng_list = [self.np_random]
        self.engine.reset(self._rows, self._rng_list)
        obs, _, _, _, info = self.engine.report(0, terms=False)
        self._history.clear()
        self._history.append(info["amplitude"] / self.engine.amplitude_scale)
        self._needs_reset = False
        if self.render_mode == "human":
            self.render()
        return obs, info

    def step(self, action: NDArray[np.float32]
             ) -> tuple[NDArray[np.float32], float, bool, bool, dict[str, Any]]:
        if self._needs_reset:
            raise gym.error.ResetNeeded(
                "step: the episode has ended (or never began); call reset() first")
        a = check_actions(action, self._shape)
        engine = self.engine
        engine.step(a[None, :], self._rng_list)
        obs, reward, terminated, decisions, info = engine.report(0)
        self._history.append(info["amplitude"] / engine.amplitude_scale)
        if self.render_mode == "human":
            self.render()
        truncated = decisions >= self.config.episode_steps
        self._needs_reset = bool(terminated or truncated)
        return obs, reward, terminated, truncated, info

    def render(self) -> NDArray[np.uint8] | None:
        if self.render_mode is None:
            gym.logger.warn("render: no render_mode was given at construction")
            return None
        from vivgym.envs.render import Renderer

        if self._renderer is None:
            self._renderer = Renderer(self.engine, human=self.render_mode == "human")
        frame = self._renderer.draw(0, list(self._history))
        return frame if self.render_mode == "rgb_array" else None

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None

    def __getstate__(self) -> dict[str, Any]:
        state = self.__dict__.copy()
        state["_renderer"] = None  # a matplotlib figure does not pickle
        return state


_DOC = """{title}

    ## Description
    A tensioned conductor (pinned beam with mid-plane stretching) carries Stockbridge-type
    absorbers (mass–spring–damper–mass with cubic stiffness) and is driven by vortex shedding
    (Van der Pol wake oscillator): paper Eqs. 9, 33, 38, ``docs/model.md``. The wind speed
    ``u(τ)`` drifts (Ornstein–Uhlenbeck, ramp, gusts, replay or constant; ``wind:``) and by
    Strouhal's law sets the shedding frequency ``ω̄_s = u ω_ref``. Every ``decision_interval``
    (default ``T = 50``, about 94 periods) the agent retunes each absorber's stiffness ``k_p``
    and damping ``c_p``; retuning moves the structure's frequency ``ω_y``, hence the detuning
    ``ω̄_s − ω_y`` that decides lock-in. The goal is a small cable amplitude.
    {backend}

    ## Action Space
    ``Box(-1, 1, (m,), float32)`` with ``m = 2n`` (``(s_f, s_c)`` per absorber) or ``m = 2``
    (``actuation.shared``). Settings map to ``k_p = k_p,nom (1 + δ s_f)²`` (own frequency
    ±``δ``, default 15 %) and ``c_p`` linearly over ``[damping_min, damping_max]`` × nominal
    (default 0–3×); the action is a target approached at most ``rate_limit`` per decision
    (``mode: setting``) or a rate-limited increment (``mode: increment``). See
    :mod:`vivgym.envs.actuation` and :attr:`action_mapping`. Non-finite, out-of-range or
    wrongly shaped actions raise ``ValueError``.

    ## Observation Space
    ``Box(float32)`` of ``2 + m`` entries (``observation: sensor``): the sensor amplitude
    ``A/a_ref`` at ``sensor.position``, the noisy measured shedding frequency and the current
    settings; ``observation: full`` adds the wake amplitude, the phase ``Γ`` (as cos, sin)
    and the true detuning. Layout, bounds and saturation rules: :mod:`vivgym.envs.spaces`.

    ## Rewards
    ``−w_amplitude A/a_ref − w_effort mean(Δs²)`` (defaults 1 and 0.05); the weighted terms are
    in ``info["reward_terms"]``. ``a_ref`` (``amplitude_scale``) defaults to the nominal
    system's steady amplitude at the reference wind, so a fixed nominal absorber in a steady
    reference wind earns about −1 per step.

    ## Starting State
    Settings as designed; the wind's first value; the cable after ``warmup_time`` (default
    5000) of vibration from rest with the nominal absorbers at that wind, i.e. on the branch
    reached from small amplitude. The ROM starts in the linear mode with a random phase.
    Wind history, sensor noise and phase are drawn from ``np_random`` at reset.

    ## Episode End
    Truncation after ``episode_steps`` decisions (default 200, the registered
    ``max_episode_steps``; a shorter ``max_episode_steps`` given to ``gym.make`` also applies).
    Termination when the sensor amplitude exceeds ``amplitude_limit`` × ``a_ref`` (default
    10, the model's physical limit), or when the integration fails (``info["failure"]``; the
    state is kept finite and the amplitude term is charged at the limit).

    ## Arguments
    ``gym.make("vivgym/{name}", config=None, render_mode=None, **changes)``: ``config`` is a
    YAML file (path or a name under ``configs/envs/``), a mapping or an
    :class:`~vivgym.envs.config.EnvConfig`; keyword changes merge over it, e.g.
    ``wind={{"std": 0.05}}``, ``reward={{"effort": 0}}``, ``parameters="paper/fig9"``,
    ``observation="full"``. Keys and ranges: :class:`~vivgym.envs.config.EnvConfig`.

    >>> import gymnasium as gym, numpy as np, vivgym
    >>> env = gym.make("vivgym/{name}")
    >>> obs, info = env.reset(seed=0)
    >>> obs.shape, env.action_space.shape
    ((6,), (4,))
    >>> obs, reward, terminated, truncated, info = env.step(np.zeros(4, dtype=np.float32))
    >>> sorted(info["reward_terms"])
    ['amplitude', 'effort']

    ## Version History
    * v0: initial version.
    """


class ConductorVIVEnv(_ConductorEnv):
    backend = "rom"


class ConductorVIVSlowFlowEnv(_ConductorEnv):
    backend = "slowflow"


ConductorVIVEnv.__doc__ = _DOC.format(
    title="Adaptive absorber tuning on a conductor in drifting wind: Galerkin ROM backend.",
    name="ConductorVIV-v0",
    backend="This backend integrates the Galerkin reduced-order model (Eq. 38) between "
            "decisions with a Lawson exponential integrator (``integrator.steps_per_period``, "
            "default 20 per shedding period): the high-fidelity plant.")
ConductorVIVSlowFlowEnv.__doc__ = _DOC.format(
    title="Adaptive absorber tuning on a conductor in drifting wind: slow-flow backend.",
    name="ConductorVIVSlowFlow-v0",
    backend="This backend integrates the method-of-multiple-scales slow flow (Eq. 33) of the "
            "same ROM, with coefficients recomputed for every setting and wind (ETDRK4 with "
            "the cable's beat exact, ``integrator.method``/``step_phase``): a fast surrogate "
            "with the same spaces, accurate to the few per cent of first-order averaging "
            "(``docs/validation.md``).")
