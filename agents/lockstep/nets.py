"""Networks of ``S`` independent training seeds held in one set of tensors.

Every weight has a leading seed axis: a layer maps ``(S, B, n_in)`` to ``(S, B, n_out)`` with
one batched matrix product (:func:`torch.baddbmm`), so that five seeds cost about what one
does on a CPU, where small networks are bound by per-call overhead. The seeds share nothing
but the tensors: each is initialised from its own generator, its losses are summed (so its
gradients are its own), Adam is elementwise, and gradient clipping is per seed
(:func:`clip_grad_norm_per_seed`). Training seeds ``[a, b]`` together therefore gives seed
``b`` the parameters it gets trained alone, to round-off.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Iterable, Sequence

import torch
from torch import nn

__all__ = ["SeedLinear", "SeedMLP", "clip_grad_norm_per_seed", "seed_generators", "seed_normal"]


def seed_generators(seeds: Sequence[int], stream: int = 0) -> list[torch.Generator]:
    """One :class:`torch.Generator` per training seed (``stream`` tells apart the uses of
    one seed: initialisation, sampling, minibatches)."""
    out = []
    for seed in seeds:
        g = torch.Generator()
        g.manual_seed(int(seed) * 1_000_003 + 7919 * stream)
        out.append(g)
    return out


def seed_normal(generators: Sequence[torch.Generator], shape: tuple[int, ...]) -> torch.Tensor:
    """Standard normal draws ``(S, *shape)``, seed ``s``'s from its own generator."""
    return torch.stack([torch.randn(shape, generator=g) for g in generators])


class SeedLinear(nn.Module):
    """``S`` affine maps ``y_s = x_s W_s + b_s``, orthogonally initialised per seed
    (gain ``gain``, zero bias: stable-baselines3's initialisation of its policies).

    Parameters
    ----------
    generators : list of torch.Generator
        One per seed; its length is ``S``.
    n_in, n_out : int
        Input and output widths.
    gain : float
        Orthogonal-initialisation gain.
    """

    def __init__(self, generators: Sequence[torch.Generator], n_in: int, n_out: int,
                 gain: float = 1.0) -> None:
        super().__init__()
        weight = torch.empty(len(generators), n_in, n_out)
        for s, g in enumerate(generators):
            w = torch.empty(n_out, n_in)  # torch's (out, in) convention, then transposed
            nn.init.orthogonal_(w, gain=gain, generator=g)
            weight[s] = w.T
        self.weight = nn.Parameter(weight)
        self.bias = nn.Parameter(torch.zeros(len(generators), 1, n_out))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return torch.baddbmm(self.bias, x, self.weight)


class SeedMLP(nn.Module):
    """``S`` multilayer perceptrons ``n_in → hidden… → n_out`` with ``tanh`` (or ReLU)
    between layers; hidden layers have gain ``√2``, the last ``out_gain``."""

    def __init__(self, generators: Sequence[torch.Generator], n_in: int,
                 hidden: Sequence[int], n_out: int, *, out_gain: float = 1.0,
                 activation: str = "tanh") -> None:
        super().__init__()
        widths = [n_in, *hidden]
        self.hidden = nn.ModuleList(SeedLinear(generators, a, b, math.sqrt(2.0))
                                    for a, b in itertools.pairwise(widths))
        self.out = SeedLinear(generators, widths[-1], n_out, out_gain)
        self.activation = {"tanh": torch.tanh, "relu": torch.relu}[activation]

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        for layer in self.hidden:
            x = self.activation(layer(x))
        return self.out(x)


def clip_grad_norm_per_seed(parameters: Iterable[torch.Tensor], max_norm: float) -> torch.Tensor:
    """Scale each seed's gradients so that their joint 2-norm is at most ``max_norm``
    (:func:`torch.nn.utils.clip_grad_norm_` applied to every seed on its own). Every
    parameter must have the seed axis first. Returns the norms before clipping, shape
    ``(S,)``."""
    grads = [p.grad for p in parameters if p.grad is not None]
    squares = torch.stack([g.pow(2).flatten(1).sum(1) for g in grads]).sum(0)
    norms = squares.sqrt()
    factor = (max_norm / (norms + 1e-6)).clamp(max=1.0)
    for g in grads:
        g.mul_(factor.view(-1, *([1] * (g.dim() - 1))))
    return norms
