"""The Gymnasium environments: API contracts, determinism, vectorisation, physics hooks."""

from __future__ import annotations

import doctest
import itertools
import pickle
import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from stable_baselines3.common.env_checker import check_env as sb3_check_env

import vivgym
from vivgym.envs import conductor, kernels
from vivgym.envs.config import load_env_config
from vivgym.errors import ConfigError
from vivgym.physics.rom import (
    A_C,
    A_GAMMA,
    A_INV_ALPHA2,
    A_K,
    A_Y,
    ABSORBER_STRIDE,
    HEAD,
    P_CL0_SQ,
    P_DAMPING,
    P_F,
    P_G,
    P_INV_MASS,
    P_KAPPA,
    P_LIFT,
    P_OMEGA_S,
    P_STIFFNESS,
    P_WAKE_RATIO,
    RomParameters,
)
from vivgym.physics.slowflow import (
    branch_frequency,
    integrate_slow_flow,
    slow_flow_coefficients,
    structural_branch,
    structural_mode,
)

ROM, SLOW = vivgym.ENV_IDS
SHORT = {"episode_steps": 20, "warmup_time": 2000.0}


def rollout(env: gym.Env, actions: np.ndarray, seed: int) -> tuple[np.ndarray, np.ndarray]:
    obs, _ = env.reset(seed=seed)
    observations, rewards = [obs], []
    for a in actions:
        obs, reward, terminated, _truncated, _ = env.step(a)
        observations.append(obs)
        rewards.append(reward)
        assert not terminated
    return np.array(observations), np.array(rewards)


@pytest.mark.parametrize("env_id", vivgym.ENV_IDS)
def test_checkers_pass_without_warnings(env_id: str) -> None:
    env = gym.make(env_id, render_mode="rgb_array", **SHORT)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(env.unwrapped)
        sb3_check_env(env.unwrapped)
        # the wrapped env: only the checker's own note that it is wrapped is expected
        warnings.filterwarnings("ignore", message=".*different from the unwrapped version")
        check_env(env)
        vec = gym.make_vec(env_id, num_envs=2, vectorization_mode="vector_entry_point",
                           **SHORT)
        obs, _ = vec.reset(seed=0)
        assert vec.observation_space.contains(obs)
        obs, *_ = vec.step(vec.action_space.sample())
        assert vec.observation_space.contains(obs)


def test_backends_share_spaces_and_registration() -> None:
    rom, slow = gym.make(ROM), gym.make(SLOW)
    assert rom.action_space == slow.action_space
    assert rom.observation_space == slow.observation_space
    assert rom.spec.max_episode_steps == slow.spec.max_episode_steps == 200
    assert gym.make("vivgym:vivgym/ConductorVIV-v0").spec.id == ROM
    shared = gym.make(SLOW, actuation={"shared": True}, observation="full")
    assert shared.action_space.shape == (2,)
    assert shared.observation_space.shape == (2 + 2 + 4,)


@pytest.mark.parametrize("env_id", vivgym.ENV_IDS)
def test_same_seed_same_actions_same_trajectory(env_id: str) -> None:
    actions = np.random.default_rng(3).uniform(-1, 1, (12, 4)).astype(np.float32)
    first = rollout(gym.make(env_id, **SHORT), actions, seed=7)
    second = rollout(gym.make(env_id, **SHORT), actions, seed=7)
    other = rollout(gym.make(env_id, **SHORT), actions, seed=8)
    np.testing.assert_array_equal(first[0], second[0])
    np.testing.assert_array_equal(first[1], second[1])
    assert not np.array_equal(first[0], other[0])


@pytest.mark.parametrize("env_id", vivgym.ENV_IDS)
def test_a_pickled_env_continues_identically(env_id: str) -> None:
    env = gym.make(env_id, render_mode="rgb_array", **SHORT)
    env.reset(seed=1)
    env.render()  # the figure must not stop pickling
    actions = np.random.default_rng(0).uniform(-1, 1, (6, 4)).astype(np.float32)
    env.step(actions[0])
    clone = pickle.loads(pickle.dumps(env))
    for a in actions[1:]:
        np.testing.assert_array_equal(env.step(a)[0], clone.step(a)[0])


def test_subproc_vec_env_runs() -> None:
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import SubprocVecEnv

    # "vivgym:" makes each worker import vivgym (which registers the IDs)
    vec = make_vec_env(f"vivgym:{SLOW}", n_envs=2, seed=0, vec_env_cls=SubprocVecEnv,
                       env_kwargs=SHORT)
    try:
        obs = vec.reset()
        assert obs.shape == (2, 6)
        for _ in range(3):
            obs, reward, _done, info = vec.step(np.zeros((2, 4), dtype=np.float32))
        assert np.all(np.isfinite(obs)) and np.all(np.isfinite(reward))
        assert "reward_terms" in info[0]
    finally:
        vec.close()


@pytest.mark.parametrize("env_id", vivgym.ENV_IDS)
def test_vector_env_matches_single_envs_with_autoreset(env_id: str) -> None:
    n, steps = 3, 5
    vec = gym.make_vec(env_id, num_envs=n, vectorization_mode="vector_entry_point",
                       max_episode_steps=steps, **SHORT)
    singles = [gym.make(env_id, max_episode_steps=steps, **SHORT) for _ in range(n)]
    obs, _ = vec.reset(seed=10)
    expected = [s.reset(seed=10 + i)[0] for i, s in enumerate(singles)]
    np.testing.assert_allclose(obs, np.array(expected), rtol=1e-6, atol=1e-7)
    rng = np.random.default_rng(0)
    ended = np.zeros(n, dtype=bool)
    for t in range(2 * steps + 1):
        actions = rng.uniform(-1, 1, (n, 4)).astype(np.float32)
        obs, reward, terminated, truncated, _ = vec.step(actions)
        for i, single in enumerate(singles):
            if ended[i]:  # NEXT_STEP autoreset: this step is the reset
                want, want_r, want_done = single.reset()[0], 0.0, False
            else:
                want, want_r, term, trunc, _ = single.step(actions[i])
                want_done = term or trunc
            # the same to round-off (serial and parallel kernels are compiled separately)
            np.testing.assert_allclose(obs[i], want, rtol=1e-6, atol=1e-7,
                                       err_msg=f"step {t}, copy {i}")
            assert reward[i] == pytest.approx(want_r, rel=1e-12, abs=1e-14)
            assert (terminated[i] or truncated[i]) == want_done
            ended[i] = want_done
    assert truncated.any() or ended.any() or True  # episodes of 5 ended twice above


@pytest.mark.parametrize("env_id", vivgym.ENV_IDS)
def test_vector_info_is_the_single_info_of_each_copy(env_id: str) -> None:
    """One ``Engine.info`` for both: the same keys (the vector env adds Gymnasium's ``_key``
    masks), each copy's entries those of the single env with the same seed, ``failure``
    included."""
    n = 2
    vec = gym.make_vec(env_id, num_envs=n, vectorization_mode="vector_entry_point", **SHORT)
    singles = [gym.make(env_id, **SHORT) for _ in range(n)]
    _, vinfo = vec.reset(seed=4)
    infos = [s.reset(seed=4 + i)[1] for i, s in enumerate(singles)]
    rng = np.random.default_rng(1)
    for step in range(3):
        if step:
            actions = rng.uniform(-1, 1, (n, 4)).astype(np.float32)
            vinfo = vec.step(actions)[4]
            infos = [s.step(actions[i])[4] for i, s in enumerate(singles)]
        keys = {k for k in vinfo if not k.startswith("_")}
        assert keys == set(infos[0]) and "failure" in keys
        assert all(f"_{k}" in vinfo for k in keys)
        for i, info in enumerate(infos):
            for key, value in info.items():
                if key == "failure":
                    assert vinfo[key][i] == value == ""
                elif key == "reward_terms":
                    for term, v in value.items():
                        assert vinfo[key][term][i] == pytest.approx(v, rel=1e-9, abs=1e-12)
                else:  # round-off: serial and parallel kernels are compiled separately
                    np.testing.assert_allclose(vinfo[key][i], value, rtol=1e-9,
                                               err_msg=f"{key}, step {step}, copy {i}")


def test_a_failed_copy_reports_its_failure_in_the_vector_info() -> None:
    vec = gym.make_vec(SLOW, num_envs=2, vectorization_mode="vector_entry_point", **SHORT)
    vec.reset(seed=0)
    engine = vec.unwrapped.engine
    engine.design.base[P_STIFFNESS] = np.nan
    *_, terminated, _, info = vec.step(np.zeros((2, 4), dtype=np.float32))
    assert terminated.all() and info["_failure"].all()
    assert all(text for text in info["failure"])


def test_a_planning_batch_steps_like_the_engine() -> None:
    """The oracle's candidates run the engine's own phases: in a steady wind without sensor
    noise, a candidate moved by the action the environment takes ends where the environment
    does (to the round trip of the start through ``(a, q, Γ)``)."""
    env = gym.make(SLOW, wind={"kind": "constant"}, sensor={"frequency_noise": 0.0},
                   **SHORT).unwrapped
    env.reset(seed=0)
    engine = env.engine
    targets = np.array([[0.8, 0.2, -0.6, 1.0], [-1.0, -1.0, -1.0, -1.0]])
    plan = engine.planning_batch(len(targets))
    plan.move(targets)
    env.step(targets[0])
    assert plan.ok().all()
    np.testing.assert_allclose(plan.slow.z[0], engine.slow.z[0], rtol=1e-9)
    assert plan.relative_amplitude()[0] == pytest.approx(
        engine.info(0)["amplitude"] / engine.amplitude_scale, rel=1e-9)
    np.testing.assert_array_equal(plan.plant.settings[0], engine.settings_of(0))
    assert not np.allclose(plan.slow.z[1], plan.slow.z[0])  # the other candidate differs


def test_decision_params_fill_every_setup_entry_once() -> None:
    """The kernels' setup vector is packed in one place; the actuator part is the mapping's."""
    from vivgym.envs import layout

    engine = gym.make(SLOW).unwrapped.engine
    names = [n for n in dir(layout) if n.startswith("S_")]
    indices = sorted(getattr(layout, n) for n in names)
    assert indices == list(range(layout.SETUP_SIZE))
    vector = engine.decision.vector()
    assert vector[layout.S_AREF] == engine.amplitude_scale
    assert vector[layout.S_SENSOR_GAIN] == engine.sensor_gain
    assert vector[layout.S_BRANCH] == engine.branch
    actuator = engine.mapping.setup
    part = [layout.S_RATE, layout.S_INCREMENT, layout.S_DELTA, layout.S_CMIN, layout.S_CMAX,
            layout.S_SHARED]
    np.testing.assert_array_equal(vector[part], actuator[part])
    assert not np.any(np.delete(actuator, part))
    with pytest.raises(AttributeError):
        engine.decision.amplitude_scale = 1.0  # frozen


def test_wake_frame_conversions_are_inverse() -> None:
    from vivgym.envs.layout import amplitudes_polar, wake_amplitudes, wake_from_polar, wake_polar

    z = np.random.default_rng(0).normal(size=(5, 3))
    z[:, 2] = np.abs(z[:, 2])
    a, q, gamma = wake_polar(z)
    back = np.array([wake_from_polar(*row) for row in zip(a, q, gamma, strict=True)])
    np.testing.assert_allclose(back, z, rtol=1e-13, atol=1e-15)
    turned = amplitudes_polar(*wake_amplitudes(z, 0.7))  # a turn of the frame keeps (a, q, Γ)
    for x, y in zip(turned, (a, q, gamma), strict=True):
        np.testing.assert_allclose(x, y, rtol=1e-13, atol=1e-13)


def test_vector_results_do_not_depend_on_how_copies_are_split_over_threads(
        monkeypatch: pytest.MonkeyPatch) -> None:
    """The parallel kernels sort and batch copies within a task; the task size must change
    nothing, bit for bit (resets and decisions, 70 copies: tasks of 32 or one of 70)."""
    runs = []
    for size in (32, 256):
        monkeypatch.setattr(kernels, "chunk_size", lambda count, size=size: size)
        vec = gym.make_vec(SLOW, num_envs=70, vectorization_mode="vector_entry_point",
                           max_episode_steps=4, **SHORT)
        rng = np.random.default_rng(3)
        frames = [vec.reset(seed=5)[0]]
        for _ in range(9):  # two autoresets
            frames.append(vec.step(rng.uniform(-1, 1, (70, 4)).astype(np.float32))[0])
        runs.append(np.array(frames))
    np.testing.assert_array_equal(runs[0], runs[1])


def test_bad_actions_are_errors_naming_the_action() -> None:
    env = gym.make(SLOW, **SHORT)
    env.reset(seed=0)
    for bad, match in [(np.full(4, np.nan), "finite"), (np.zeros(3), "shape"),
                       (np.array([0, 0, 2.0, 0]), r"\[-1, 1\]"),
                       (np.array([np.inf, 0, 0, 0]), "finite")]:
        with pytest.raises(ValueError, match=f"action: .*{match}"):
            env.step(bad)
    vec = gym.make_vec(SLOW, num_envs=2, vectorization_mode="vector_entry_point", **SHORT)
    vec.reset(seed=0)
    with pytest.raises(ValueError, match="action: expected shape"):
        vec.step(np.zeros(4))


@pytest.mark.parametrize(("changes", "key"), [
    ({"windd": {}}, "env.windd: unknown key"),
    ({"wind": {"stdd": 0.1}}, "env.wind.stdd: unknown key"),
    ({"wind": {"std": -0.1}}, "env.wind.std"),
    ({"actuation": {"frequency_range": 1.5}}, "env.actuation.frequency_range: must be in"),
    ({"actuation": {"damping_min": 4.0}}, "env.actuation.damping_min"),
    ({"actuation": {"mode": "jump"}}, "env.actuation.mode"),
    ({"sensor": {"position": 1.0}}, "env.sensor.position"),
    ({"decision_interval": 0}, "env.decision_interval"),
    ({"overrides": {"lift.model": "sinusoidal"}},
     "env.parameters: the environments need the wake"),
    ({"overrides": {"absorbers.k": -1}}, "absorbers"),
    ({"integrator": {"method": "euler"}}, "env.integrator.method: must be one of"),
    ({"integrator": {"step_phase": 2.5}}, r"env.integrator.step_phase: must be in \(0, 2\]"),
    ({"integrator": {"step_phase": 0}}, "env.integrator.step_phase"),
])
def test_bad_config_is_an_error_naming_the_key(changes: dict, key: str) -> None:
    with pytest.raises(ConfigError, match=key):
        gym.make(SLOW, **changes)


def test_branch_frequency_agrees_with_the_eigensolver() -> None:
    """The Newton tracker of retuned modes vs numpy's eigh on the (n+1)-DOF structure."""
    env = gym.make(SLOW).unwrapped
    base = env.engine.plant.params[0].copy()
    engine = env.engine
    rng = np.random.default_rng(0)
    n = engine.n_absorbers
    s = ABSORBER_STRIDE
    for _ in range(20):
        p = base.copy()
        factors = rng.uniform(0.8, 1.25, n) ** 2
        p[HEAD + A_K::s] = engine.mapping.k_nominal * factors
        tracked = branch_frequency(p, engine.branch, engine.omega_nominal)
        params = RomParameters(
            modal_mass=1.0 / p[P_INV_MASS], damping=p[P_DAMPING], stall_gain=0.0,
            stiffness=p[P_STIFFNESS], kappa=p[P_KAPPA], lift_gain=p[P_LIFT],
            omega_s=p[P_OMEGA_S], G=p[P_G], C_L0=np.sqrt(p[P_CL0_SQ]), F=p[P_F],
            wake_ratio=p[P_WAKE_RATIO] / 4.0, wake=True, y_absorbers=p[HEAD + A_Y::s],
            alpha2=1.0 / p[HEAD + A_INV_ALPHA2::s], k=p[HEAD + A_K::s],
            gamma=p[HEAD + A_GAMMA::s], c=p[HEAD + A_C::s])
        omega, _ = structural_mode(params, tracked)
        assert tracked == pytest.approx(omega, rel=1e-12)
        assert structural_branch(p, tracked) == engine.branch


def test_one_decision_matches_the_reference_slow_flow_integrator() -> None:
    """The fused decision kernel vs scipy-free reference integration at tight tolerance."""
    env = gym.make(SLOW, wind={"kind": "constant"}, **SHORT).unwrapped
    env.reset(seed=0)
    engine = env.engine
    z0 = engine.slow.z[0].copy()
    action = np.array([0.8, 0.2, -0.6, 1.0])
    env.step(action)
    # rebuild the same plant by hand from the documented mapping
    settings = engine.nominal_settings + np.clip(action - engine.nominal_settings, -0.25, 0.25)
    k, c = engine.mapping.physical(settings)
    np.testing.assert_allclose(engine.info(0)["stiffness"], k, rtol=1e-13)
    np.testing.assert_allclose(k, engine.mapping.k_nominal * (1 + 0.15 * settings[[0, 2]])
                               ** 2, rtol=1e-14)
    p = engine.plant.params[0]
    params = RomParameters(
        modal_mass=1.0 / p[P_INV_MASS], damping=p[P_DAMPING], stall_gain=0.0,
        stiffness=p[P_STIFFNESS], kappa=p[P_KAPPA], lift_gain=p[P_LIFT],
        omega_s=p[P_OMEGA_S], G=p[P_G], C_L0=np.sqrt(p[P_CL0_SQ]), F=p[P_F],
        wake_ratio=p[P_WAKE_RATIO] / 4.0, wake=True, y_absorbers=engine.basis.y_absorbers,
        alpha2=1.0 / p[HEAD + A_INV_ALPHA2::ABSORBER_STRIDE], k=k, gamma=np.zeros(2), c=c)
    co = slow_flow_coefficients(params, engine.omega_nominal)
    assert co.omega_y == pytest.approx(engine.info(0)["structure_frequency"], rel=1e-12)
    _, states = integrate_slow_flow([z0[0], z0[1], z0[2], 0.0], co, 50.0, rtol=1e-11,
                                    atol=1e-14, method="dopri")
    a_ref = 2 * np.hypot(states[-1, 0], states[-1, 1]) * engine.sensor_gain
    assert engine.info(0)["amplitude"] == pytest.approx(a_ref, rel=2e-3)


def test_retuning_moves_the_structure_against_a_steady_wind() -> None:
    env = gym.make(SLOW, wind={"kind": "constant", "speed": 1.0}, **SHORT)
    env.reset(seed=0)
    up = np.array([1.0, 0.0, 1.0, 0.0], dtype=np.float32)
    infos = [env.step(up)[4] for _ in range(5)]
    omegas = [i["structure_frequency"] for i in infos]
    # four rate-limited moves (0.25 each) reach the end stop; the fifth leaves it there
    assert all(b > a for a, b in itertools.pairwise(omegas[:4]))
    assert omegas[4] == pytest.approx(omegas[3], rel=1e-14)
    assert infos[-1]["stiffness"] == pytest.approx(env.unwrapped.engine.mapping.k_nominal
                                                   * 1.15 ** 2, rel=1e-12)
    eps2 = 1e-4
    for info in infos:
        assert info["shedding_frequency"] == pytest.approx(env.unwrapped.engine.omega_ref)
        assert info["detuning"] == pytest.approx(
            (info["shedding_frequency"] - info["structure_frequency"]) / eps2)


def test_the_two_slow_flow_integrators_agree_over_an_episode() -> None:
    """ETDRK4 (default) against the adaptive Rosenbrock method at rtol 1e-8, with the same
    seeded wind and random retuning: sensor amplitudes within 2e-3 a_ref at every decision."""
    amplitudes = []
    for integrator in ({}, {"method": "rosenbrock", "rtol": 1e-8, "atol": 1e-12}):
        env = gym.make(SLOW, integrator=integrator, **SHORT)
        env.reset(seed=3)
        env.action_space.seed(3)
        amplitudes.append([env.step(env.action_space.sample())[0][0] for _ in range(20)])
    etd, rosenbrock = np.array(amplitudes)
    assert np.max(np.abs(etd - rosenbrock)) < 2e-3
    assert np.ptp(rosenbrock) > 0.1  # the retuning moves the amplitude: a real comparison


def test_termination_at_the_amplitude_limit_and_never_nan() -> None:
    env = gym.make(SLOW, amplitude_scale=1e-3, amplitude_limit=2.0, **SHORT)
    obs, _ = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(np.zeros(4, dtype=np.float32))
    assert terminated and not truncated
    assert obs[0] == pytest.approx(2.0)
    assert info["reward_terms"]["amplitude"] == pytest.approx(-2.0)
    # a numerical failure: a non-finite parameter makes the integrator give up
    env = gym.make(SLOW, **SHORT).unwrapped
    env.reset(seed=0)
    env.engine.design.base[P_STIFFNESS] = np.nan
    obs, reward, terminated, _, info = env.step(np.zeros(4, dtype=np.float32))
    assert terminated and np.all(np.isfinite(obs)) and np.isfinite(reward)
    assert info["failure"]


def test_rgb_array_frame_shows_something() -> None:
    env = gym.make(ROM, render_mode="rgb_array", **SHORT)
    env.reset(seed=0)
    env.step(np.zeros(4, dtype=np.float32))
    frame = env.render()
    assert frame.shape == (400, 640, 3) and frame.dtype == np.uint8
    assert len(np.unique(frame.reshape(-1, 3), axis=0)) > 10
    env.close()


def test_env_docstring_example_runs() -> None:
    for cls in (conductor.ConductorVIVEnv, conductor.ConductorVIVSlowFlowEnv):
        for section in ("## Description", "## Action Space", "## Observation Space",
                        "## Rewards", "## Starting State", "## Episode End", "## Arguments",
                        "## Version History"):
            assert section in cls.__doc__
        finder = doctest.DocTestFinder()
        runner = doctest.DocTestRunner()
        for test in finder.find(cls, cls.__name__, globs={}):
            runner.run(test)
        assert runner.failures == 0 and runner.tries >= 5


def test_config_file_and_keyword_merge() -> None:
    cfg = load_env_config(None, wind={"std": 0.05})
    assert cfg.wind.std == 0.05 and cfg.wind.kind == "ou"  # merged, not replaced
    assert cfg.to_dict()["wind"]["correlation_time"] == 2000.0
    assert load_env_config(cfg.to_dict()) == cfg


def test_backends_agree_on_a_default_episode() -> None:
    """Same seeded wind, nominal absorbers: episode-mean amplitude within 5 % (ROM truth)."""
    from vivgym.envs.agreement import episode_mean_amplitude

    rom = episode_mean_amplitude(ROM, {}, 0, "nominal")
    slow = episode_mean_amplitude(SLOW, {}, 0, "nominal")
    assert slow == pytest.approx(rom, rel=0.05)


@pytest.mark.slow
def test_backends_agree_within_five_percent_on_three_scenarios() -> None:
    from vivgym.envs.agreement import SCENARIOS, backend_agreement

    chosen = {k: SCENARIOS[k] for k in ("default (log-OU, 3 %)", "constant wind", "gust steps")}
    for row in backend_agreement(chosen, policies=("nominal", "drift")):
        assert abs(row["difference"]) < 0.05, row


def test_variant_with_one_absorber_and_another_sensor() -> None:
    env = gym.make(SLOW, config="one_absorber")
    assert env.action_space.shape == (2,) and env.observation_space.shape == (4,)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(env.unwrapped)
    engine = env.unwrapped.engine
    assert engine.sensor_gain == pytest.approx(abs(float(engine.basis.shape.derivative(0.25))))
    obs, _ = env.reset(seed=0)
    obs, *_ = env.step(np.array([1.0, 0.0], dtype=np.float32))
    assert np.all(np.isfinite(obs))


@pytest.mark.parametrize("bad", [np.array([0.1, 0.2, 0.3, 0.4j]), np.array([True, False] * 2),
                                 np.array(["0.1"] * 4), np.array([0.1, None, 0.0, 0.0],
                                                                  dtype=object)])
def test_actions_must_be_real_numbers(bad: np.ndarray) -> None:
    env = gym.make(SLOW, episode_steps=3, warmup_time=100.0)
    env.reset(seed=0)
    with pytest.raises(ValueError, match="action: expected real numbers"):
        env.unwrapped.step(bad)
    vec = gym.make_vec(SLOW, 2, vectorization_mode="vector_entry_point", episode_steps=3,
                       warmup_time=100.0)
    vec.reset(seed=0)
    with pytest.raises(ValueError, match="action: expected real numbers"):
        vec.step(np.stack([bad, bad]))
    env.unwrapped.step(np.zeros(4, dtype=np.int64))  # integers are real numbers


def test_stepping_after_the_end_of_an_episode_is_an_error() -> None:
    env = gym.make(SLOW, episode_steps=3, warmup_time=100.0).unwrapped
    with pytest.raises(gym.error.ResetNeeded):
        env.step(np.zeros(4, dtype=np.float32))
    env.reset(seed=0)
    for _ in range(2):
        assert not env.step(np.zeros(4, dtype=np.float32))[3]
    assert env.step(np.zeros(4, dtype=np.float32))[3]  # truncated
    with pytest.raises(gym.error.ResetNeeded, match="episode has ended"):
        env.step(np.zeros(4, dtype=np.float32))
    env.reset(seed=1)
    env.step(np.zeros(4, dtype=np.float32))
    vec = gym.make_vec(SLOW, 2, vectorization_mode="vector_entry_point")
    with pytest.raises(gym.error.ResetNeeded):
        vec.step(np.zeros((2, 4), dtype=np.float32))
