"""The lockstep PPO and SAC against stable-baselines3, piece by piece, and the seeds'
independence (a seed trains the same alone or beside others)."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
import torch

from vivgym.agents.lockstep.nets import SeedMLP, clip_grad_norm_per_seed, seed_generators
from vivgym.agents.lockstep.normalize import RunningNorm
from vivgym.agents.lockstep.policy import SeedPolicies
from vivgym.agents.lockstep.ppo import ActorCritic, PPOSettings, gae, ppo_losses, train_ppo
from vivgym.agents.lockstep.sac import SACSettings, SoftActorCritic, train_sac
from vivgym.agents.lockstep.train import load_settings, train_seeds
from vivgym.errors import ConfigError

SLOW = "vivgym/ConductorVIVSlowFlow-v0"
QUICK = {"config": "adaptive", "episode_steps": 20, "warmup_time": 500.0}


def test_gae_equals_stable_baselines3_with_terminations_and_truncations() -> None:
    """SB3's RolloutBuffer (same-step autoreset, truncation bootstrapped by adding γ V(final
    observation) to the reward) and :func:`gae` on the same transitions."""
    from stable_baselines3.common.buffers import RolloutBuffer

    rng = np.random.default_rng(0)
    T, n, gamma, lam = 40, 3, 0.9, 0.95
    values = rng.normal(size=(T, n)).astype(np.float32)
    rewards = rng.normal(size=(T, n)).astype(np.float32)
    final_values = rng.normal(size=(T, n)).astype(np.float32)  # V of the final observation
    last_values = rng.normal(size=n).astype(np.float32)
    terminated = rng.random((T, n)) < 0.08
    truncated = ~terminated & (rng.random((T, n)) < 0.08)
    done = terminated | truncated
    space = gym.spaces.Box(-1, 1, (2,))
    buffer = RolloutBuffer(T, space, space, gae_lambda=lam, gamma=gamma, n_envs=n)
    start = np.ones(n, dtype=bool)
    for t in range(T):
        bootstrapped = rewards[t] + gamma * final_values[t] * truncated[t]
        buffer.add(np.zeros((n, 2)), np.zeros((n, 2)), bootstrapped, start,
                   torch.as_tensor(values[t]), torch.zeros(n))
        start = done[t]
    buffer.compute_returns_and_advantage(torch.as_tensor(last_values), done[-1])
    following = np.vstack([values[1:], last_values[None]])
    next_values = np.where(truncated, final_values, following)
    ours = gae(torch.as_tensor(rewards), torch.as_tensor(values), torch.as_tensor(next_values),
               torch.as_tensor(terminated, dtype=torch.float32),
               torch.as_tensor(done, dtype=torch.float32), gamma, lam)
    np.testing.assert_allclose(ours.numpy(), buffer.advantages, rtol=1e-5, atol=1e-5)


def test_actor_critic_and_loss_equal_stable_baselines3_ppo() -> None:
    """SB3's PPO policy (ReLU MLP, separate actor and critic) with our weights copied in:
    the same values, log-probabilities and entropies, and our loss is SB3's formula."""
    from stable_baselines3 import PPO

    env = gym.make("Pendulum-v1")
    model = PPO("MlpPolicy", env, policy_kwargs={"net_arch": [16, 16],
                                                 "activation_fn": torch.nn.ReLU}, seed=0)
    ours = ActorCritic([7], 3, 1, [16, 16], log_std_init=-0.3)
    policy = model.policy
    with torch.no_grad():
        pairs = [(policy.mlp_extractor.policy_net[0], ours.pi.hidden[0]),
                 (policy.mlp_extractor.policy_net[2], ours.pi.hidden[1]),
                 (policy.action_net, ours.pi.out),
                 (policy.mlp_extractor.value_net[0], ours.vf.hidden[0]),
                 (policy.mlp_extractor.value_net[2], ours.vf.hidden[1]),
                 (policy.value_net, ours.vf.out)]
        for theirs, mine in pairs:
            theirs.weight.copy_(mine.weight[0].T)
            theirs.bias.copy_(mine.bias[0, 0])
        policy.log_std.copy_(ours.log_std[0, 0])
    g = torch.Generator().manual_seed(1)
    obs, act = torch.randn(64, 3, generator=g), torch.randn(64, 1, generator=g)
    values, log_prob, entropy = policy.evaluate_actions(obs, act)
    dist = ours.distribution(obs[None])
    np.testing.assert_allclose(ours.value(obs[None])[0].detach(), values[:, 0].detach(),
                               rtol=1e-5, atol=1e-6)
    np.testing.assert_allclose(dist.log_prob(act[None]).sum(-1)[0].detach(),
                               log_prob.detach(), rtol=1e-5, atol=1e-6)
    np.testing.assert_allclose(dist.entropy().sum(-1)[0].detach(), entropy.detach(),
                               rtol=1e-5)
    # SB3's PPO.train for one minibatch, written out with SB3's own tensors
    old = log_prob.detach() + 0.1 * torch.randn(64, generator=g)
    adv, ret = torch.randn(64, generator=g), torch.randn(64, generator=g)
    norm_adv = (adv - adv.mean()) / (adv.std() + 1e-8)
    ratio = torch.exp(log_prob - old)
    policy_loss = -torch.min(norm_adv * ratio, norm_adv * ratio.clamp(0.8, 1.2)).mean()
    value_loss = torch.nn.functional.mse_loss(ret, values.flatten())
    settings = PPOSettings(ent_coef=0.01)
    expected = policy_loss - 0.01 * entropy.mean() + 0.5 * value_loss
    losses = ppo_losses(ours, obs[None], act[None], old[None], adv[None], ret[None],
                        torch.ones(1, 64), settings)
    assert losses["loss"].item() == pytest.approx(expected.item(), rel=1e-5)


def test_masked_rows_do_not_count() -> None:
    """Rows of weight 0 (the reset steps of NEXT_STEP autoreset) change no loss."""
    ours = ActorCritic([0], 3, 2, [8])
    g = torch.Generator().manual_seed(2)
    obs, act = torch.randn(1, 10, 3, generator=g), torch.randn(1, 10, 2, generator=g)
    lp, adv, ret = (torch.randn(1, 10, generator=g) for _ in range(3))
    w = torch.ones(1, 10)
    w[0, 7:] = 0.0
    full = ppo_losses(ours, obs, act, lp, adv, ret, w, PPOSettings())
    cut = ppo_losses(ours, obs[:, :7], act[:, :7], lp[:, :7], adv[:, :7], ret[:, :7],
                     torch.ones(1, 7), PPOSettings())
    for key in ("policy", "value", "entropy"):
        assert full[key].item() == pytest.approx(cut[key].item(), rel=1e-6)


def test_gradient_clipping_is_torchs_per_seed() -> None:
    net = SeedMLP(seed_generators([0, 1, 2]), 4, [8], 2)
    x = torch.randn(3, 5, 4)
    (net(x) ** 2).sum().backward()
    grads = [p.grad.clone() for p in net.parameters()]
    norms = clip_grad_norm_per_seed(net.parameters(), 0.1)
    for s in range(3):
        alone = [torch.nn.Parameter(g[s].clone()) for g in grads]
        for p, g in zip(alone, grads, strict=True):
            p.grad = g[s].clone()
        expected = torch.nn.utils.clip_grad_norm_(alone, 0.1)
        assert norms[s].item() == pytest.approx(expected.item(), rel=1e-5)
        for p, mine in zip(alone, net.parameters(), strict=True):
            np.testing.assert_allclose(mine.grad[s], p.grad, rtol=1e-5, atol=1e-8)


def test_running_norm_equals_stable_baselines3() -> None:
    from stable_baselines3.common.running_mean_std import RunningMeanStd

    rng = np.random.default_rng(3)
    ours, theirs = RunningNorm(2, 3), [RunningMeanStd(shape=(3,)) for _ in range(2)]
    for _ in range(5):
        batch = rng.normal(2.0, 3.0, size=(2, 7, 3))
        ours.update(batch)
        for s in range(2):
            theirs[s].update(batch[s])
    for s in range(2):
        np.testing.assert_allclose(ours.mean[s], theirs[s].mean, rtol=1e-12)
        np.testing.assert_allclose(ours.var[s], theirs[s].var, rtol=1e-12)


def test_sac_log_probability_equals_stable_baselines3() -> None:
    from stable_baselines3.common.distributions import SquashedDiagGaussianDistribution

    model = SoftActorCritic([0], 3, 2, [8])
    obs, noise = torch.randn(1, 6, 3), torch.randn(1, 6, 2)
    action, log_prob = model.sample(obs, noise)
    out = model.actor(obs)
    dist = SquashedDiagGaussianDistribution(2).proba_distribution(out[0, :, :2],
                                                                  out[0, :, 2:].clamp(-20, 2))
    u = out[0, :, :2] + out[0, :, 2:].clamp(-20, 2).exp() * noise[0]
    expected = dist.log_prob(torch.tanh(u), u)
    np.testing.assert_allclose(log_prob[0].detach(), expected.detach(), rtol=1e-5, atol=1e-5)
    np.testing.assert_allclose(action[0].detach(), torch.tanh(u).detach(), rtol=1e-6)


@pytest.mark.parametrize("algo", ["ppo", "sac"])
def test_a_seed_trains_the_same_alone_or_beside_others(algo: str) -> None:
    """Seed 3 trained alone and trained beside seed 1: the same weights (to round-off)."""
    if algo == "ppo":
        settings = PPOSettings(n_timesteps=512, n_envs=4, n_steps=32, n_epochs=2,
                               batch_size=64, net_arch=[8])
        trainer, part = train_ppo, "pi"
    else:
        settings = SACSettings(n_timesteps=96, n_envs=4, learning_starts=48, batch_size=16,
                               gradient_steps=1, net_arch=[8])
        trainer, part = train_sac, "actor"
    alone = trainer(SLOW, [3], settings, env_kwargs=QUICK)
    both = trainer(SLOW, [1, 3], settings, env_kwargs=QUICK)
    a = getattr(alone["model"], part).state_dict()
    b = getattr(both["model"], part).state_dict()
    for key in a:
        np.testing.assert_allclose(b[key][1], a[key][0], rtol=1e-4, atol=1e-5)
    c = getattr(trainer(SLOW, [1], settings, env_kwargs=QUICK)["model"], part).state_dict()
    assert not np.allclose(a[next(iter(a))][0], c[next(iter(c))][0])  # seeds differ


def test_seed_folders_round_trip(tmp_path) -> None:
    """Saved seeds act exactly as the trained actor; a resumed run skips finished seeds."""
    settings = PPOSettings(n_timesteps=256, n_envs=4, n_steps=32, n_epochs=1, batch_size=64,
                           net_arch=[8])
    record = train_seeds("ppo", settings, [0, 5], SLOW, tmp_path / "ppo", env_kwargs=QUICK)
    assert [f.name for f in record["folders"]] == ["seed_0", "seed_5"]
    policies = SeedPolicies.load(record["folders"])
    obs = np.random.default_rng(0).uniform(-1, 1, (2, 3, 6)).astype(np.float32)
    again = train_ppo(SLOW, [0, 5], settings, env_kwargs=QUICK)
    with torch.no_grad():
        direct = again["model"].pi(torch.from_numpy(again["norm"](obs))).clamp(-1, 1)
    np.testing.assert_allclose(policies.act(obs), direct.numpy(), rtol=1e-5, atol=1e-6)
    again = train_seeds("ppo", settings, [0, 5, 6], SLOW, tmp_path / "ppo", env_kwargs=QUICK,
                        resume=True)
    assert again["trained"] == [6]


def test_settings_are_validated() -> None:
    assert load_settings("ppo", {"n_envs": 8}).n_envs == 8
    with pytest.raises(ConfigError, match=r"settings\.n_epoch: unknown PPO setting"):
        load_settings("ppo", {"n_epoch": 3})
    with pytest.raises(ConfigError, match=r"settings\.gamma"):
        load_settings("sac", {"gamma": 1.5})
    with pytest.raises(ConfigError, match=r"settings\.net_arch"):
        load_settings("ppo", {"net_arch": [0]})
    with pytest.raises(ConfigError, match="algo must be one of"):
        load_settings("dqn", {})


def test_ppo_folds_every_returned_observation_into_the_statistics_once() -> None:
    """SB3's VecNormalize counts the reset observations and every step's once: 1 + T·updates
    per copy."""
    settings = PPOSettings(n_timesteps=256, n_envs=4, n_steps=32, n_epochs=1, batch_size=64,
                           net_arch=[8])
    out = train_ppo(SLOW, [0, 1], settings, env_kwargs=QUICK)
    updates = 256 // (4 * 32)
    np.testing.assert_allclose(out["norm"].count, 1e-4 + 4 * (1 + 32 * updates))
