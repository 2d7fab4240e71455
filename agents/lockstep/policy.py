"""Trained lockstep agents as deterministic policies, saved one training seed per folder.

A seed's folder holds ``policy.pt``: the actor's weights of that seed, its observation
statistics and how to read the actor's output (PPO: the Gaussian mean; SAC: ``tanh`` of the
squashed Gaussian's mean), enough to act without the algorithm. :class:`SeedPolicies` stacks
several seeds back into one batched network for :func:`~vivgym.agents.evaluate.evaluate_groups`.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch
from numpy.typing import NDArray

from vivgym.agents.lockstep.nets import SeedMLP, seed_generators
from vivgym.agents.lockstep.normalize import RunningNorm

__all__ = ["POLICY_FILE", "SeedPolicies", "save_seed_policy"]

POLICY_FILE = "policy.pt"


def save_seed_policy(folder: Path, actor: SeedMLP, s: int, norm: RunningNorm, *,
                     net_arch: Sequence[int], activation: str, squash: bool,
                     action_size: int) -> Path:
    """Write seed ``s`` of ``actor`` (atomically) to ``folder/policy.pt``."""
    state = {name: value[s].detach().clone() for name, value in actor.state_dict().items()}
    first = actor.hidden[0].weight if len(actor.hidden) else actor.out.weight
    payload = {"format": 1, "obs_size": int(first.shape[1]), "action_size": action_size,
               "net_arch": list(net_arch), "activation": activation, "squash": squash,
               "out_size": int(actor.out.weight.shape[2]), "weights": state,
               "norm": norm.state(s)}
    path = folder / POLICY_FILE
    tmp = path.with_name(f".{path.name}.tmp")
    torch.save(payload, tmp)
    os.replace(tmp, path)
    return path


@dataclass
class SeedPolicies:
    """Deterministic actors of ``G`` seeds, each acting on its own group of copies.

    ``predict`` takes the observations of ``G·E`` copies (group ``g`` = rows ``g·E …``), as
    :func:`~vivgym.agents.evaluate.evaluate_groups` lays them out.
    """

    actor: SeedMLP
    norm: RunningNorm
    squash: bool
    action_size: int
    names: list[str]
    name: str = "agent"
    needs_engine = False

    @classmethod
    def load(cls, folders: Sequence[str | Path], name: str = "agent") -> SeedPolicies:
        payloads = [torch.load(Path(f) / POLICY_FILE, weights_only=True) for f in folders]
        if not payloads:
            raise ValueError("folders: need at least one seed folder")
        p0 = payloads[0]
        for f, p in zip(folders, payloads, strict=True):
            if (p["net_arch"], p["obs_size"], p["squash"]) != (p0["net_arch"], p0["obs_size"],
                                                               p0["squash"]):
                raise ValueError(f"{f}: another architecture than {folders[0]}")
        actor = SeedMLP(seed_generators(range(len(payloads))), p0["obs_size"],
                        p0["net_arch"], p0["out_size"], activation=p0["activation"])
        actor.load_state_dict({k: torch.stack([p["weights"][k] for p in payloads])
                               for k in p0["weights"]})
        norm = RunningNorm.stack([p["norm"] for p in payloads])
        return cls(actor, norm, bool(p0["squash"]), int(p0["action_size"]),
                   [str(f) for f in folders], name)

    @property
    def groups(self) -> int:
        return len(self.names)

    def bind(self, engine: Any) -> None:
        """Agents see only observations."""

    def act(self, obs: NDArray) -> NDArray[np.float32]:
        """Actions ``(G, E, m)`` of observations ``(G, E, d)``."""
        with torch.no_grad():
            out = self.actor(torch.from_numpy(self.norm(obs)))[..., : self.action_size]
            if self.squash:
                out = torch.tanh(out)
        return np.clip(out.numpy(), -1.0, 1.0).astype(np.float32)

    def predict(self, observation: NDArray, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[NDArray, Any]:
        obs = np.asarray(observation, dtype=np.float32)
        grouped = obs.reshape(self.groups, -1, obs.shape[-1])
        return self.act(grouped).reshape(len(obs), -1), state
