"""vivgym environments in worker processes that never imported vivgym (issue 11, item 2).

This module must not import vivgym at module level: the spawned children in
:func:`test_fresh_spawned_process` import it (to unpickle their target) and check that vivgym
is not loaded before they call ``gymnasium.make``.
"""

from __future__ import annotations

import multiprocessing as mp
import os
import queue
import subprocess
import sys
from typing import Any

import gymnasium as gym
import numpy as np
import pytest

PLAIN_IDS = ("vivgym/ConductorVIV-v0", "vivgym/ConductorVIVSlowFlow-v0")
QUALIFIED_IDS = tuple(f"vivgym:{env_id}" for env_id in PLAIN_IDS)
OBS_SHAPE = (6,)  # default config: 2 absorbers, observation "sensor" (2 + 2n)
SPAWN_TIMEOUT = 120.0  # seconds; a cold numba cache compiles the ROM kernels (about 70 s)


def _fresh_child(plain_ids: tuple[str, ...], qualified_ids: tuple[str, ...],
                 results: mp.Queue) -> None:
    """Spawned-process target: plain IDs must fail, qualified IDs must make and step."""
    out: dict[str, Any] = {"vivgym_loaded_at_start": "vivgym" in sys.modules, "plain": {},
                           "qualified": {}}
    try:
        for env_id in plain_ids:
            try:
                gym.make(env_id)
            except gym.error.Error as exc:
                out["plain"][env_id] = (type(exc).__name__, str(exc))
            else:
                out["plain"][env_id] = ("no error", "")
        for env_id in qualified_ids:
            env = gym.make(env_id)
            obs0, _ = env.reset(seed=3)
            action = np.full(env.action_space.shape, 0.5, dtype=np.float32)
            obs1, reward, terminated, truncated, _ = env.step(action)
            out["qualified"][env_id] = {
                "spec_id": env.spec.id, "obs": [obs0, obs1], "reward": reward,
                "done": terminated or truncated,
                "in_space": bool(env.observation_space.contains(obs1))}
            env.close()
    except Exception as exc:  # report, so that the parent fails with the child's error
        out["error"] = f"{type(exc).__name__}: {exc}"
    results.put(out)


def test_fresh_spawned_process() -> None:
    ctx = mp.get_context("spawn")
    results = ctx.Queue()
    child = ctx.Process(target=_fresh_child, args=(PLAIN_IDS, QUALIFIED_IDS, results))
    child.start()
    try:
        out = results.get(timeout=SPAWN_TIMEOUT)
    except queue.Empty:
        child.kill()
        pytest.fail(f"the spawned child reported nothing within {SPAWN_TIMEOUT} s")
    finally:
        child.join(timeout=30)
    assert child.exitcode == 0
    assert "error" not in out, out.get("error")
    assert out["vivgym_loaded_at_start"] is False
    for env_id in PLAIN_IDS:
        name, message = out["plain"][env_id]
        assert name == "NamespaceNotFound", (env_id, name, message)
        assert "Namespace vivgym not found" in message
    for plain, env_id in zip(PLAIN_IDS, QUALIFIED_IDS, strict=True):
        got = out["qualified"][env_id]
        assert got["spec_id"] == plain
        for obs in got["obs"]:
            assert isinstance(obs, np.ndarray)
            assert obs.shape == OBS_SHAPE
            assert obs.dtype == np.float32
            assert np.all(np.isfinite(obs))
        assert np.isfinite(got["reward"])
        assert got["in_space"]
        assert not got["done"]


# ---------------------------------------------------------------------------- helper module


def test_workers_does_not_import_ray() -> None:
    code = ("import sys, vivgym.workers; "
            "assert 'ray' not in sys.modules, 'vivgym.workers imported ray'")
    import subprocess

    subprocess.run([sys.executable, "-c", code], check=True, timeout=60)


def test_qualified_id() -> None:
    from vivgym.workers import qualified_id

    for plain, qualified in zip(PLAIN_IDS, QUALIFIED_IDS, strict=True):
        assert qualified_id(plain) == qualified
        assert qualified_id(qualified) == qualified
    for bad in ("CartPole-v1", "vivgym/ConductorVIV-v1", "vivgym:CartPole-v1", ""):
        with pytest.raises(ValueError, match=r"^env_id: unknown vivgym environment"):
            qualified_id(bad)
    with pytest.raises(TypeError, match=r"^env_id: must be a str"):
        qualified_id(None)  # type: ignore[arg-type]


def test_rllib_env_creator_without_ray() -> None:
    import pickle

    from vivgym.workers import RLlibEnvCreator, rllib_env_creator

    creator = pickle.loads(pickle.dumps(rllib_env_creator(PLAIN_IDS[1], config="adaptive")))
    assert isinstance(creator, RLlibEnvCreator)
    assert creator.env_id == QUALIFIED_IDS[1]
    env = creator({"episode_steps": 7, "observation": "full"})
    assert env.unwrapped.config.episode_steps == 7
    assert env.unwrapped.config.actuation.damping_max == 1.0  # from configs/envs/adaptive.yaml
    obs, _ = env.reset(seed=0)
    assert obs.dtype == np.float32 and obs.shape == env.observation_space.shape
    assert env.observation_space.shape[0] > OBS_SHAPE[0]  # "full" adds wake entries
    assert creator(None).spec.id == PLAIN_IDS[1]
    with pytest.raises(TypeError, match=r"^env_config: must be a mapping"):
        creator("adaptive")  # type: ignore[arg-type]
    vec = creator({"num_envs": 3})  # RLlib's gym_env_vectorize_mode="vector_entry_point"
    assert isinstance(vec, gym.vector.VectorEnv) and vec.num_envs == 3
    assert vec.reset(seed=0)[0].shape == (3, *OBS_SHAPE)
    vec.close()


def test_register_rllib_envs_needs_ray(monkeypatch: pytest.MonkeyPatch) -> None:
    from vivgym.workers import register_rllib_envs

    monkeypatch.setitem(sys.modules, "ray", None)  # import ray -> ImportError
    monkeypatch.setitem(sys.modules, "ray.tune", None)
    monkeypatch.setitem(sys.modules, "ray.tune.registry", None)
    with pytest.raises(ImportError, match=r'pip install "vivgym\[ray\]"'):
        register_rllib_envs()


# ------------------------------------------------------------------------- vector envs


def _rollout(envs: gym.vector.VectorEnv, steps: int = 3) -> list[np.ndarray]:
    obs, _ = envs.reset(seed=[11, 12])
    out = [obs]
    for k in range(steps):
        actions = np.full(envs.action_space.shape, 0.3 * (-1) ** k, dtype=np.float32)
        obs, reward, terminated, truncated, _ = envs.step(actions)
        out += [obs, reward, terminated, truncated]
    envs.close()
    return out


@pytest.mark.parametrize("env_id", QUALIFIED_IDS)
def test_make_vec_async_spawn(env_id: str) -> None:
    async_envs = gym.make_vec(env_id, 2, vectorization_mode="async",
                              vector_kwargs={"context": "spawn"})
    assert isinstance(async_envs, gym.vector.AsyncVectorEnv)
    got = _rollout(async_envs)
    expected = _rollout(gym.make_vec(env_id, 2, vectorization_mode="sync"))
    assert got[0].shape == (2, *OBS_SHAPE) and got[0].dtype == np.float32
    for a, b in zip(got, expected, strict=True):
        np.testing.assert_array_equal(a, b)
    assert all(np.all(np.isfinite(a)) for a in got)


@pytest.mark.parametrize("env_id", QUALIFIED_IDS)
def test_sb3_subproc_vec_env_spawn(env_id: str) -> None:
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv

    def rollout(vec_env_cls: type, **vec_env_kwargs: Any) -> list[np.ndarray]:
        venv = make_vec_env(env_id, n_envs=2, seed=5, vec_env_cls=vec_env_cls,
                            vec_env_kwargs=vec_env_kwargs)
        out = [venv.reset()]
        actions = np.full((2, *venv.action_space.shape), -0.4, dtype=np.float32)
        for _ in range(2):
            obs, reward, done, _ = venv.step(actions)
            # DummyVecEnv keeps rewards in a float32 buffer, SubprocVecEnv returns float64
            out += [obs, reward.astype(np.float32), done]
        venv.close()
        return out

    got = rollout(SubprocVecEnv, start_method="spawn")
    expected = rollout(DummyVecEnv)
    assert got[0].shape == (2, *OBS_SHAPE)
    for a, b in zip(got, expected, strict=True):
        np.testing.assert_array_equal(a, b)


# ------------------------------------------------------------------------------- RLlib


@pytest.fixture(scope="module")
def ray_session():
    ray = pytest.importorskip("ray")
    pytest.importorskip("ray.rllib")
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False,
             configure_logging=False)
    yield ray
    ray.shutdown()


def _tiny_ppo(env: str, env_config: dict[str, Any]) -> Any:
    from ray.rllib.algorithms.ppo import PPOConfig
    from ray.rllib.core.rl_module.default_model_config import DefaultModelConfig

    return (PPOConfig()
            .environment(env, env_config=env_config)
            .env_runners(num_env_runners=1, num_envs_per_env_runner=1,
                         rollout_fragment_length=16)
            .training(train_batch_size_per_learner=32, minibatch_size=16, num_epochs=1)
            .rl_module(model_config=DefaultModelConfig(fcnet_hiddens=[16],
                                                       head_fcnet_hiddens=[]))
            .debugging(seed=0))


@pytest.mark.slow
@pytest.mark.parametrize("env_id", PLAIN_IDS)
def test_rllib_ppo_one_iteration(ray_session, env_id: str) -> None:
    from vivgym.workers import register_rllib_envs

    assert register_rllib_envs() == PLAIN_IDS
    # episode_steps 8: episodes end within the 32-step batch, so returns are reported
    algo = _tiny_ppo(env_id, {"config": "adaptive", "episode_steps": 8}).build_algo()
    try:
        assert algo.env_runner_group.num_remote_env_runners() == 1
        result = algo.train()
        runner = result["env_runners"]
        assert runner["num_env_steps_sampled"] >= 32
        assert np.isfinite(runner["episode_return_mean"])
        assert runner["episode_len_mean"] == 8
    finally:
        algo.stop()


@pytest.mark.slow
def test_rllib_qualified_string_and_plain_id_symptom(ray_session) -> None:
    from ray.tune.registry import ENV_CREATOR, _global_registry

    import vivgym  # noqa: F401  (the driver knows the plain IDs; the env runner does not)

    # The qualified ID works as a plain string too (no register_env) ...
    algo = _tiny_ppo(QUALIFIED_IDS[1], {"episode_steps": 8}).build_algo()
    try:
        assert np.isfinite(algo.train()["env_runners"]["episode_return_mean"])
    finally:
        algo.stop()
    # ... while a plain ID that Tune does not know kills the env runner (NamespaceNotFound in
    # the actor) and RLlib (2.61) reports it in the driver as an IndexError from get_spaces().
    _global_registry.unregister(ENV_CREATOR, PLAIN_IDS[1])  # undo register_rllib_envs()
    with pytest.raises((IndexError, RuntimeError, gym.error.Error)) as info:
        _tiny_ppo(PLAIN_IDS[1], {}).build_algo()
    print(f"RLlib with the plain ID {PLAIN_IDS[1]!r}: {info.type.__name__}: {info.value}")


_FORK_AFTER_KERNELS = """
import gymnasium as gym, numba, numpy as np
from stable_baselines3.common.vec_env import SubprocVecEnv
import vivgym
rom = gym.make("vivgym/ConductorVIV-v0"); rom.reset(seed=0); rom.step(rom.action_space.sample())
vec = gym.make_vec("vivgym/ConductorVIVSlowFlow-v0", 8, vectorization_mode="vector_entry_point")
vec.reset(seed=0); vec.step(vec.action_space.sample())
for env_id in vivgym.ENV_IDS:
    envs = gym.make_vec(env_id, 2, vectorization_mode="async")  # default context: fork
    obs, _ = envs.reset(seed=1)
    obs, reward, *_ = envs.step(np.zeros(envs.action_space.shape, dtype=np.float32))
    assert np.isfinite(obs).all() and np.isfinite(reward).all()
    envs.close()
sb3 = SubprocVecEnv([lambda: gym.make("vivgym/ConductorVIV-v0")] * 2, start_method="fork")
sb3.reset()
sb3.close()
print("layer", numba.threading_layer())
"""


def test_forked_workers_survive_parallel_kernels_in_the_parent() -> None:
    """After the parent ran parallel kernels (ROM env, vector env), forked workers (async
    make_vec with the default fork context, SB3 SubprocVecEnv with fork) step: vivgym asks
    numba for a fork-safe threading layer (with GNU OpenMP they abort)."""
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_THREADING_LAYER"}
    done = subprocess.run([sys.executable, "-c", _FORK_AFTER_KERNELS], capture_output=True,
                          text=True, timeout=300, env=env)
    assert done.returncode == 0, done.stderr[-2000:]
    assert "layer workqueue" in done.stdout or "layer tbb" in done.stdout
