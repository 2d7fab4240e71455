"""Proximal policy optimisation of ``S`` seeds in lockstep over the native vector environment.

The algorithm is stable-baselines3's ``PPO`` with ``MlpPolicy`` (Schulman et al. 2017; SB3's
defaults where a setting is not named): separate actor and critic MLPs with ``tanh``,
orthogonal initialisation (gains ``√2``, ``0.01`` for the action mean, ``1`` for the value),
a state-independent ``log σ`` started at 0, generalised advantage estimation with the value
of the final observation bootstrapped at truncation, advantages normalised per minibatch,
the clipped surrogate, an unclipped value loss, Adam (``eps = 1e-5``) and the gradient-norm
clip, per seed. Tests check each piece against SB3 on the same data (``tests/test_lockstep.py``).

What differs is the plumbing: ``S`` seeds are batched into one network call
(:mod:`~vivgym.agents.lockstep.nets`) and step one vector environment of ``S × N`` copies
(:mod:`~vivgym.agents.lockstep.rollout`), so a rollout step costs one kernel call and one
forward pass for every seed and copy together.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np
import torch
from torch import nn

from vivgym.agents.lockstep.nets import (
    SeedMLP,
    clip_grad_norm_per_seed,
    seed_generators,
    seed_normal,
)
from vivgym.agents.lockstep.normalize import RunningNorm
from vivgym.agents.lockstep.rollout import SeedEnvs

__all__ = ["ActorCritic", "PPOSettings", "gae", "ppo_losses", "train_ppo"]


@dataclass
class PPOSettings:
    """Hyperparameters (per seed). ``n_timesteps`` counts the env steps of one seed."""

    n_timesteps: int = 2_000_000
    n_envs: int = 128
    n_steps: int = 32
    n_epochs: int = 2
    batch_size: int = 1024
    learning_rate: float = 1.0e-3
    gamma: float = 0.9
    gae_lambda: float = 0.95
    clip_range: float = 0.2
    ent_coef: float = 0.0
    vf_coef: float = 0.5
    max_grad_norm: float = 0.5
    log_std_init: float = 0.0
    net_arch: list[int] = field(default_factory=lambda: [32, 32])
    activation: str = "relu"

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


class ActorCritic(nn.Module):
    """Gaussian actor and critic of ``S`` seeds (SB3's ``MlpPolicy`` without shared layers)."""

    def __init__(self, seeds: Sequence[int], obs_size: int, action_size: int,
                 net_arch: Sequence[int], log_std_init: float = 0.0,
                 activation: str = "relu") -> None:
        super().__init__()
        generators = seed_generators(seeds, stream=1)
        self.pi = SeedMLP(generators, obs_size, net_arch, action_size, out_gain=0.01,
                          activation=activation)
        self.vf = SeedMLP(generators, obs_size, net_arch, 1, out_gain=1.0,
                          activation=activation)
        self.log_std = nn.Parameter(torch.full((len(seeds), 1, action_size), log_std_init))

    def value(self, obs: torch.Tensor) -> torch.Tensor:
        return self.vf(obs).squeeze(-1)

    def distribution(self, obs: torch.Tensor) -> torch.distributions.Normal:
        mean = self.pi(obs)
        return torch.distributions.Normal(mean, self.log_std.exp().expand_as(mean))


def gae(rewards: torch.Tensor, values: torch.Tensor, next_values: torch.Tensor,
        terminated: torch.Tensor, done: torch.Tensor, gamma: float, lam: float
        ) -> torch.Tensor:
    """Generalised advantage estimates over a rollout (time first, any batch shape after).

    ``δ_t = r_t + γ (1 − term_t) V(o_{t+1}) − V(o_t)`` and ``Â_t = δ_t + γ λ (1 − done_t)
    Â_{t+1}``, with ``o_{t+1}`` the observation the step returned (the final one at an
    episode's end, so a truncated episode bootstraps from its last state, as SB3 does by
    adding ``γ V`` of its terminal observation to the reward) and ``done = term | trunc``.
    """
    advantages = torch.zeros_like(rewards)
    last = torch.zeros_like(rewards[0])
    for t in range(rewards.shape[0] - 1, -1, -1):
        delta = rewards[t] + gamma * (1.0 - terminated[t]) * next_values[t] - values[t]
        last = delta + gamma * lam * (1.0 - done[t]) * last
        advantages[t] = last
    return advantages


def ppo_losses(model: ActorCritic, obs: torch.Tensor, actions: torch.Tensor,
               old_log_prob: torch.Tensor, advantages: torch.Tensor, returns: torch.Tensor,
               weight: torch.Tensor, settings: PPOSettings) -> dict[str, torch.Tensor]:
    """Per-seed PPO losses on a minibatch ``(S, B, …)``; ``weight`` (0/1) masks rows that
    are not transitions. Advantages are normalised per seed over the minibatch's rows
    (SB3: ``(Â − mean)/(std + 1e-8)``, ``std`` with Bessel's correction)."""
    n = weight.sum(1).clamp(min=1.0)

    def mean(x: torch.Tensor) -> torch.Tensor:
        return (x * weight).sum(1) / n

    mu = mean(advantages)
    var = mean((advantages - mu[:, None]) ** 2) * n / (n - 1.0).clamp(min=1.0)
    adv = (advantages - mu[:, None]) / (var.sqrt()[:, None] + 1e-8)
    dist = model.distribution(obs)
    log_prob = dist.log_prob(actions).sum(-1)
    ratio = torch.exp(log_prob - old_log_prob)
    clip = settings.clip_range
    policy = -mean(torch.min(adv * ratio, adv * ratio.clamp(1.0 - clip, 1.0 + clip)))
    value = mean((returns - model.value(obs)) ** 2)
    entropy = -mean(dist.entropy().sum(-1))
    total = policy + settings.ent_coef * entropy + settings.vf_coef * value
    clipped = mean(((ratio - 1.0).abs() > clip).float())
    return {"loss": total, "policy": policy, "value": value, "entropy": entropy,
            "clip_fraction": clipped}


def train_ppo(env_id: str, seeds: Sequence[int], settings: PPOSettings, *,
              env_kwargs: dict[str, Any] | None = None,
              progress: Callable[[int], None] | None = None) -> dict[str, Any]:
    """Train one PPO agent per seed, all in lockstep; returns the trained networks.

    Parameters
    ----------
    env_id : str
        Either registered ID.
    seeds : sequence of int
        Training seeds (network initialisation, sampling, minibatches, wind of the copies).
    settings : PPOSettings
        Hyperparameters.
    env_kwargs : dict, optional
        Keyword changes of the environment configuration.
    progress : callable, optional
        Called after each update with its env steps, every seed's counted.

    Returns
    -------
    dict
        ``model`` (:class:`ActorCritic`), ``norm`` (:class:`RunningNorm`), ``curve``
        (per update: env steps per seed and each seed's mean training amplitude over
        ``a_ref``), ``seconds``, ``steps_per_second`` (env steps of all seeds).
    """
    threads = torch.get_num_threads()
    S, N, T = len(seeds), settings.n_envs, settings.n_steps
    envs = SeedEnvs(env_id, seeds, N, env_kwargs)
    d, m = envs.obs_size, envs.action_size
    model = ActorCritic(seeds, d, m, settings.net_arch, settings.log_std_init,
                        settings.activation)
    optimiser = torch.optim.Adam(model.parameters(), lr=settings.learning_rate, eps=1e-5)
    norm = RunningNorm(S, d)
    sampling = seed_generators(seeds, stream=2)
    shuffling = seed_generators(seeds, stream=3)
    updates = max(settings.n_timesteps // (N * T), 1)
    rows = N * T
    batch = min(settings.batch_size, rows)
    curve: dict[str, list] = {"steps": [], "amplitude": []}
    raw = envs.reset()
    obs_b = np.empty((T, S, N, d), dtype=np.float32)
    next_b = np.empty((T, S, N, d), dtype=np.float32)
    act_b = np.empty((T, S, N, m), dtype=np.float32)
    logp_b = np.empty((T, S, N), dtype=np.float32)
    rew_b = np.empty((T, S, N), dtype=np.float32)
    term_b = np.empty((T, S, N), dtype=np.float32)
    done_b = np.empty((T, S, N), dtype=np.float32)
    valid_b = np.empty((T, S, N), dtype=np.float32)
    amp = np.zeros(S)
    norm.update(raw)  # the first observations; every later one is folded in once, as returned
    start = time.perf_counter()
    for update in range(updates):
        amp[:] = 0.0
        counted = np.zeros(S)
        obs = norm(raw)
        torch.set_num_threads(1)  # the rollout: the environment's kernels use the cores
        with torch.no_grad():
            for t in range(T):
                dist = model.distribution(torch.from_numpy(obs))
                noise = seed_normal(sampling, (N, m))
                action = dist.loc + dist.scale * noise
                obs_b[t], act_b[t] = obs, action.numpy()
                logp_b[t] = dist.log_prob(action).sum(-1).numpy()
                step = envs.step(act_b[t])
                raw = step.obs
                norm.update(raw)  # SB3's VecNormalize: statistics of every returned obs
                obs = norm(raw)
                next_b[t] = obs
                rew_b[t], term_b[t] = step.reward, step.terminated
                done_b[t] = step.terminated | step.truncated
                valid_b[t] = step.valid
                amp += (step.amplitude * step.valid).sum(1)
                counted += step.valid.sum(1)
            o = torch.from_numpy(obs_b)
            values = model.value(o.view(T, S, N, d).permute(1, 0, 2, 3).reshape(S, rows, d))
            values = values.view(S, T, N).permute(1, 0, 2)
            nxt = torch.from_numpy(next_b).permute(1, 0, 2, 3).reshape(S, rows, d)
            next_values = model.value(nxt).view(S, T, N).permute(1, 0, 2)
            adv = gae(torch.from_numpy(rew_b), values, next_values, torch.from_numpy(term_b),
                      torch.from_numpy(done_b), settings.gamma, settings.gae_lambda)
            ret = adv + values

        def flat(x: np.ndarray | torch.Tensor) -> torch.Tensor:
            x = torch.as_tensor(x)
            return x.transpose(0, 1).reshape(S, rows, *x.shape[3:])

        torch.set_num_threads(threads)  # the update: every core for the gradients
        f_obs, f_act, f_logp = flat(obs_b), flat(act_b), flat(logp_b)
        f_adv, f_ret, f_w = flat(adv), flat(ret), flat(valid_b)
        for _ in range(settings.n_epochs):
            order = torch.stack([torch.randperm(rows, generator=g) for g in shuffling])
            for lo in range(0, rows - batch + 1, batch):
                idx = order[:, lo:lo + batch]

                def pick(x: torch.Tensor, idx: torch.Tensor = idx) -> torch.Tensor:
                    if x.dim() == 2:
                        return torch.gather(x, 1, idx)
                    return torch.gather(x, 1, idx[..., None].expand(-1, -1, x.shape[-1]))

                losses = ppo_losses(model, pick(f_obs), pick(f_act), pick(f_logp),
                                    pick(f_adv), pick(f_ret), pick(f_w), settings)
                optimiser.zero_grad(set_to_none=True)
                losses["loss"].sum().backward()
                clip_grad_norm_per_seed(model.parameters(), settings.max_grad_norm)
                optimiser.step()
        done_steps = (update + 1) * rows
        curve["steps"].append(done_steps)
        curve["amplitude"].append((amp / np.maximum(counted, 1)).tolist())
        if progress is not None:
            progress(S * rows)
    seconds = time.perf_counter() - start
    envs.close()
    return {"model": model, "norm": norm, "curve": curve, "seconds": seconds,
            "steps_per_second": S * updates * rows / seconds}
