"""Soft actor-critic of ``S`` seeds in lockstep over the native vector environment.

The algorithm is stable-baselines3's ``SAC`` with ``MlpPolicy`` (Haarnoja et al. 2018; SB3's
defaults where a setting is not named): a squashed Gaussian actor (ReLU MLP, ``log σ``
clamped to ``[−20, 2]``, the ``tanh`` correction ``Σ log(1 − tanh² u + 1e-6)``), twin
critics with Polyak-averaged targets, the entropy coefficient learned towards the target
entropy ``−dim A`` (``log α`` started at 0), uniform random actions before
``learning_starts``, timeouts not treated as terminal (the final observation bootstraps), and
per gradient step the order ``α``, critics, actor, targets. Each seed has its own replay
buffer of raw observations, normalised when sampled with the seed's running statistics (as
SB3's replay buffer does under ``VecNormalize``).

``S`` seeds share one network call (:mod:`~vivgym.agents.lockstep.nets`) and one vector
environment of ``S × N`` copies (:mod:`~vivgym.agents.lockstep.rollout`); one vector step adds
``N`` transitions per seed and is followed by ``gradient_steps`` updates.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np
import torch
from torch import nn

from vivgym.agents.lockstep.nets import SeedMLP, seed_generators, seed_normal
from vivgym.agents.lockstep.normalize import RunningNorm
from vivgym.agents.lockstep.rollout import SeedEnvs

__all__ = ["SACSettings", "SoftActorCritic", "train_sac"]

LOG_STD_MIN, LOG_STD_MAX = -20.0, 2.0


@dataclass
class SACSettings:
    """Hyperparameters (per seed). ``n_timesteps`` counts the env steps of one seed."""

    n_timesteps: int = 40_000
    n_envs: int = 4
    gradient_steps: int = 4
    learning_starts: int = 2_000
    batch_size: int = 256
    learning_rate: float = 1.0e-3
    gamma: float = 0.98
    tau: float = 0.01
    net_arch: list[int] = field(default_factory=lambda: [64, 64])

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


class SoftActorCritic(nn.Module):
    """Actor, twin critics, their targets and ``log α`` of ``S`` seeds."""

    def __init__(self, seeds: Sequence[int], obs_size: int, action_size: int,
                 net_arch: Sequence[int]) -> None:
        super().__init__()
        g = seed_generators(seeds, stream=1)
        self.action_size = action_size
        self.actor = SeedMLP(g, obs_size, net_arch, 2 * action_size, activation="relu")
        # the twin critics of every seed as one batch of 2S networks: (q1 of every seed,
        # then q2 of every seed), so that both cost one call
        twins = seed_generators(seeds, stream=5)
        self.critic = SeedMLP([*g, *twins], obs_size + action_size, net_arch, 1,
                              activation="relu")
        self.critic_target = SeedMLP([*g, *twins], obs_size + action_size, net_arch, 1,
                                     activation="relu")
        self.critic_target.load_state_dict(self.critic.state_dict())
        for p in self.critic_target.parameters():
            p.requires_grad_(False)
        self.log_alpha = nn.Parameter(torch.zeros(len(seeds), 1))

    def sample(self, obs: torch.Tensor, noise: torch.Tensor
               ) -> tuple[torch.Tensor, torch.Tensor]:
        """Squashed actions ``tanh(μ + σ ε)`` for standard normal ``noise`` and their log
        densities, ``(S, B, m)`` and ``(S, B)``."""
        out = self.actor(obs)
        mean, log_std = out[..., : self.action_size], out[..., self.action_size:]
        std = log_std.clamp(LOG_STD_MIN, LOG_STD_MAX).exp()
        u = mean + std * noise
        log_prob = torch.distributions.Normal(mean, std).log_prob(u).sum(-1)
        action = torch.tanh(u)
        log_prob = log_prob - torch.log(1.0 - action.pow(2) + 1e-6).sum(-1)
        return action, log_prob

    @staticmethod
    def q(net: SeedMLP, obs: torch.Tensor, action: torch.Tensor) -> torch.Tensor:
        """Both critics' values ``(2, S, B)`` of ``(S, B, ·)`` observations and actions."""
        x = torch.cat([obs, action], dim=-1)
        S = x.shape[0]
        return net(torch.cat([x, x])).squeeze(-1).view(2, S, -1)


def sac_update(model: SoftActorCritic, optimisers: dict[str, torch.optim.Optimizer],
               batch: dict[str, torch.Tensor], noise: tuple[torch.Tensor, torch.Tensor],
               settings: SACSettings, target_entropy: float) -> dict[str, torch.Tensor]:
    """One gradient step of every seed on a minibatch ``(S, B, …)`` (order of SB3's
    ``SAC.train``); ``noise``: the standard normal draws of the current and next actions."""
    obs, act, nxt = batch["obs"], batch["action"], batch["next_obs"]
    actions_pi, log_prob = model.sample(obs, noise[0])
    alpha_loss = -(model.log_alpha * (log_prob + target_entropy).detach()).mean(1)
    optimisers["alpha"].zero_grad(set_to_none=True)
    alpha_loss.sum().backward()
    optimisers["alpha"].step()
    alpha = model.log_alpha.detach().exp()
    with torch.no_grad():
        next_actions, next_log_prob = model.sample(nxt, noise[1])
        q_next = model.q(model.critic_target, nxt, next_actions).min(0).values
        q_next = q_next - alpha * next_log_prob
        target = batch["reward"] + (1.0 - batch["terminated"]) * settings.gamma * q_next
    q = model.q(model.critic, obs, act)
    critic_loss = 0.5 * ((q - target) ** 2).mean(2).sum(0)
    optimisers["critic"].zero_grad(set_to_none=True)
    critic_loss.sum().backward()
    optimisers["critic"].step()
    q_pi = model.q(model.critic, obs, actions_pi).min(0).values
    actor_loss = (alpha * log_prob - q_pi).mean(1)
    optimisers["actor"].zero_grad(set_to_none=True)
    actor_loss.sum().backward()
    optimisers["actor"].step()
    with torch.no_grad():
        for p, t in zip(model.critic.parameters(), model.critic_target.parameters(),
                        strict=True):
            t.mul_(1.0 - settings.tau).add_(p, alpha=settings.tau)
    return {"critic": critic_loss, "actor": actor_loss, "alpha": alpha.squeeze(-1)}


class _Replay:
    """One replay buffer per seed (raw observations)."""

    def __init__(self, seeds: int, capacity: int, d: int, m: int) -> None:
        self.obs = np.zeros((seeds, capacity, d), dtype=np.float32)
        self.next_obs = np.zeros((seeds, capacity, d), dtype=np.float32)
        self.action = np.zeros((seeds, capacity, m), dtype=np.float32)
        self.reward = np.zeros((seeds, capacity), dtype=np.float32)
        self.terminated = np.zeros((seeds, capacity), dtype=np.float32)
        self.size = np.zeros(seeds, dtype=np.int64)
        self.capacity = capacity

    def add(self, s: int, obs, action, reward, next_obs, terminated) -> None:
        n = len(obs)
        at = (self.size[s] + np.arange(n)) % self.capacity
        self.obs[s, at], self.action[s, at], self.reward[s, at] = obs, action, reward
        self.next_obs[s, at], self.terminated[s, at] = next_obs, terminated
        self.size[s] += n

    def sample(self, generators: list[torch.Generator], batch: int, norm: RunningNorm
               ) -> dict[str, torch.Tensor]:
        idx = np.stack([torch.randint(int(min(n, self.capacity)), (batch,), generator=g).numpy()
                        for n, g in zip(self.size, generators, strict=True)])
        rows = np.arange(len(idx))[:, None]
        return {"obs": torch.from_numpy(norm(self.obs[rows, idx])),
                "next_obs": torch.from_numpy(norm(self.next_obs[rows, idx])),
                "action": torch.from_numpy(self.action[rows, idx]),
                "reward": torch.from_numpy(self.reward[rows, idx]),
                "terminated": torch.from_numpy(self.terminated[rows, idx])}


def train_sac(env_id: str, seeds: Sequence[int], settings: SACSettings, *,
              env_kwargs: dict[str, Any] | None = None,
              progress: Callable[[int], None] | None = None) -> dict[str, Any]:
    """Train one SAC agent per seed, all in lockstep (returns as
    :func:`~vivgym.agents.lockstep.ppo.train_ppo`: ``model``, ``norm``, ``curve``,
    ``seconds``, ``steps_per_second``)."""
    threads = torch.get_num_threads()
    S, N = len(seeds), settings.n_envs
    envs = SeedEnvs(env_id, seeds, N, env_kwargs)
    d, m = envs.obs_size, envs.action_size
    model = SoftActorCritic(seeds, d, m, settings.net_arch)
    lr = settings.learning_rate
    optimisers = {
        "actor": torch.optim.Adam(model.actor.parameters(), lr=lr),
        "critic": torch.optim.Adam(model.critic.parameters(), lr=lr),
        "alpha": torch.optim.Adam([model.log_alpha], lr=lr)}
    norm = RunningNorm(S, d)
    acting, sampling, updating = (seed_generators(seeds, stream=k) for k in (2, 3, 4))
    iterations = max(settings.n_timesteps // N, 1)
    replay = _Replay(S, iterations * N, d, m)
    curve: dict[str, list] = {"steps": [], "amplitude": []}
    every = max(iterations // 50, 1)
    amp, counted = np.zeros(S), np.zeros(S)
    raw = envs.reset()
    norm.update(raw)
    start = time.perf_counter()
    for it in range(iterations):
        if it * N < settings.learning_starts:
            action = np.stack([torch.rand((N, m), generator=g).numpy() * 2.0 - 1.0
                               for g in acting]).astype(np.float32)
        else:
            torch.set_num_threads(1)
            with torch.no_grad():
                action = model.sample(torch.from_numpy(norm(raw)),
                                      seed_normal(acting, (N, m)))[0].numpy()
        step = envs.step(action)
        for s in range(S):
            keep = step.valid[s]
            replay.add(s, raw[s, keep], action[s, keep], step.reward[s, keep],
                       step.obs[s, keep], step.terminated[s, keep])
        raw = step.obs
        norm.update(raw)
        amp += (step.amplitude * step.valid).sum(1)
        counted += step.valid.sum(1)
        if (it + 1) * N >= settings.learning_starts:
            torch.set_num_threads(threads)
            for _ in range(settings.gradient_steps):
                batch = replay.sample(sampling, settings.batch_size, norm)
                noise = (seed_normal(updating, (settings.batch_size, m)),
                         seed_normal(updating, (settings.batch_size, m)))
                sac_update(model, optimisers, batch, noise, settings, -float(m))
        if (it + 1) % every == 0 or it + 1 == iterations:
            curve["steps"].append((it + 1) * N)
            curve["amplitude"].append((amp / np.maximum(counted, 1)).tolist())
            amp[:], counted[:] = 0.0, 0.0
        if progress is not None:
            progress(S * N)
    seconds = time.perf_counter() - start
    envs.close()
    return {"model": model, "norm": norm, "curve": curve, "seconds": seconds,
            "steps_per_second": S * iterations * N / seconds}
