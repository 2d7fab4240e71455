"""Making vivgym environments in worker processes (subprocess vector envs, Ray RLlib).

Gymnasium 1.x no longer loads plugin entry points, so a process that never ran
``import vivgym`` knows no ``vivgym/`` IDs. Worker processes started with ``spawn`` or
``forkserver`` (SB3 ``SubprocVecEnv``, ``gymnasium.vector.AsyncVectorEnv`` with
``context="spawn"``) and Ray RLlib env runners are such processes: a plain ID fails there with
``gymnasium.error.NamespaceNotFound: Namespace vivgym not found``.

The fix is the module-qualified ID ``"vivgym:vivgym/ConductorVIV-v0"``: Gymnasium imports the
module before the part after the colon is looked up, and importing ``vivgym`` registers both
IDs. Use it wherever a worker makes the environment::

    import gymnasium as gym
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import SubprocVecEnv

    envs = gym.make_vec("vivgym:vivgym/ConductorVIV-v0", 2, vectorization_mode="async")
    venv = make_vec_env("vivgym:vivgym/ConductorVIV-v0", n_envs=4, vec_env_cls=SubprocVecEnv,
                        vec_env_kwargs={"start_method": "spawn"})

Ray RLlib
---------
With a plain ID in ``config.environment("vivgym/ConductorVIV-v0")`` the env runner actors
die with ``NamespaceNotFound`` and ``build_algo()`` in the driver then fails with an unhelpful
``IndexError: list index out of range`` (raised in ``EnvRunnerGroup.get_spaces``; the
``NamespaceNotFound`` is only in the actor's log above it). Write either the qualified
ID, ``config.environment("vivgym:vivgym/ConductorVIV-v0", env_config={...})``, or register an
env creator from this module::

    from vivgym.workers import register_rllib_envs

    register_rllib_envs()  # both IDs, under their plain names
    config = PPOConfig().environment("vivgym/ConductorVIV-v0", env_config={"config": "adaptive"})

Ray is optional (``pip install "vivgym[ray]"``): importing this module does not import it.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import TYPE_CHECKING, Any

from vivgym.envs import ENV_IDS

if TYPE_CHECKING:
    import gymnasium as gym

__all__ = [
    "MODULE",
    "RLlibEnvCreator",
    "qualified_id",
    "register_rllib_envs",
    "rllib_env_creator",
]

MODULE = "vivgym"
"""The module Gymnasium imports for a qualified ID (``"vivgym:<ID>"``)."""

_RAY_HINT = 'Ray RLlib is not installed; install it with: pip install "vivgym[ray]"'


def qualified_id(env_id: str) -> str:
    """The module-qualified form of a vivgym environment ID.

    Parameters
    ----------
    env_id : str
        A registered vivgym ID, plain (``"vivgym/ConductorVIV-v0"``) or already qualified
        (``"vivgym:vivgym/ConductorVIV-v0"``, returned unchanged).

    Returns
    -------
    str
        ``"vivgym:" + plain ID``; ``gymnasium.make`` and ``gymnasium.make_vec`` import
        ``vivgym`` before looking it up, so it works in a process that never imported vivgym.

    Raises
    ------
    TypeError
        If ``env_id`` is not a string.
    ValueError
        If ``env_id`` is not one of :data:`vivgym.ENV_IDS` (with or without the prefix).

    Examples
    --------
    >>> qualified_id("vivgym/ConductorVIV-v0")
    'vivgym:vivgym/ConductorVIV-v0'
    >>> qualified_id("vivgym:vivgym/ConductorVIVSlowFlow-v0")
    'vivgym:vivgym/ConductorVIVSlowFlow-v0'
    """
    if not isinstance(env_id, str):
        raise TypeError(f"env_id: must be a str, got {type(env_id).__name__}")
    plain = env_id.removeprefix(f"{MODULE}:")
    if plain not in ENV_IDS:
        raise ValueError(f"env_id: unknown vivgym environment {env_id!r}; expected one of "
                         f"{', '.join(ENV_IDS)} (optionally prefixed with '{MODULE}:')")
    return f"{MODULE}:{plain}"


class RLlibEnvCreator:
    """A picklable env creator for ``ray.tune.registry.register_env`` (one vivgym ID).

    Calling it in any process (an RLlib env runner included) imports vivgym there and
    returns ``gymnasium.make(qualified_id, **kwargs)``, with ``kwargs`` the creator's
    ``defaults`` updated by RLlib's ``env_config`` (an ``EnvContext``, i.e. a dict). Its keys
    are ``gymnasium.make`` keywords: ``config`` (a YAML file or a name under
    ``configs/envs/``, e.g. ``"adaptive"``), ``render_mode``, ``max_episode_steps``, or any
    environment keyword change such as ``wind={"std": 0.05}`` or ``observation="full"``.
    Observations are ``float32`` NumPy arrays in a ``Box`` space, as RLlib expects.

    If the config holds ``num_envs`` (RLlib adds it when ``gym_env_vectorize_mode`` is
    ``"vector_entry_point"``), the native batched vector env is returned instead:
    ``gymnasium.make_vec(qualified_id, num_envs, vectorization_mode="vector_entry_point",
    **kwargs)``.

    Parameters
    ----------
    env_id : str
        A vivgym ID, plain or qualified (see :func:`qualified_id`).
    **defaults
        ``gymnasium.make`` keywords applied before ``env_config``.

    Examples
    --------
    >>> creator = RLlibEnvCreator("vivgym/ConductorVIVSlowFlow-v0")
    >>> env = creator({"config": "adaptive"})
    >>> env.spec.id
    'vivgym/ConductorVIVSlowFlow-v0'
    """

    def __init__(self, env_id: str, **defaults: Any) -> None:
        self.env_id = qualified_id(env_id)
        self.defaults = dict(defaults)

    def __call__(self, env_config: Mapping[str, Any] | None = None
                 ) -> gym.Env[Any, Any] | gym.vector.VectorEnv[Any, Any, Any]:
        """Make the environment from RLlib's ``env_config`` (``None`` or a mapping)."""
        import gymnasium as gym

        import vivgym  # noqa: F401  (registers the IDs in this worker process)

        if env_config is not None and not isinstance(env_config, Mapping):
            raise TypeError(f"env_config: must be a mapping or None, "
                            f"got {type(env_config).__name__}")
        kwargs = {**self.defaults, **dict(env_config or {})}
        num_envs = kwargs.pop("num_envs", None)
        if num_envs is not None:
            return gym.make_vec(self.env_id, num_envs=int(num_envs),
                                vectorization_mode="vector_entry_point", **kwargs)
        return gym.make(self.env_id, **kwargs)

    def __repr__(self) -> str:
        extra = "".join(f", {k}={v!r}" for k, v in self.defaults.items())
        return f"{type(self).__name__}({self.env_id!r}{extra})"


def rllib_env_creator(env_id: str, **defaults: Any) -> RLlibEnvCreator:
    """An env creator for ``ray.tune.registry.register_env(name, creator)``.

    Does not need Ray itself (the creator is a plain picklable callable).

    Parameters
    ----------
    env_id : str
        A vivgym ID, plain or qualified.
    **defaults
        ``gymnasium.make`` keywords applied before RLlib's ``env_config``.

    Returns
    -------
    RLlibEnvCreator
        ``creator(env_config) -> gymnasium.Env``; see :class:`RLlibEnvCreator`.

    Examples
    --------
    >>> from ray.tune.registry import register_env  # doctest: +SKIP
    >>> register_env("viv-adaptive", rllib_env_creator("vivgym/ConductorVIV-v0",
    ...                                                config="adaptive"))  # doctest: +SKIP
    """
    return RLlibEnvCreator(env_id, **defaults)


def register_rllib_envs(env_ids: Iterable[str] = ENV_IDS) -> tuple[str, ...]:
    """Register vivgym IDs with Ray Tune's env registry, each under its plain ID.

    After this, ``PPOConfig().environment("vivgym/ConductorVIV-v0", env_config={...})``
    works with remote env runners: RLlib finds the name in Tune's registry (shared with the
    workers through the Ray cluster) and calls the :class:`RLlibEnvCreator` there, instead
    of ``gymnasium.make_vec`` on a plain ID that the worker does not know (which kills the
    env runners with ``NamespaceNotFound`` and fails ``build_algo()`` with ``IndexError``).
    Call it in the driver, before ``build_algo()`` or ``tune.Tuner(...)``.

    Parameters
    ----------
    env_ids : iterable of str
        vivgym IDs, plain or qualified; both environments by default.

    Returns
    -------
    tuple of str
        The registered names (plain IDs), in order.

    Raises
    ------
    ImportError
        If Ray is not installed (``pip install "vivgym[ray]"``).
    ValueError
        If an ID is unknown.
    """
    ids = [qualified_id(env_id) for env_id in env_ids]
    try:
        from ray.tune.registry import register_env
    except ImportError as exc:
        raise ImportError(_RAY_HINT) from exc
    names = []
    for env_id in ids:
        name = env_id.removeprefix(f"{MODULE}:")
        register_env(name, RLlibEnvCreator(env_id))
        names.append(name)
    return tuple(names)
