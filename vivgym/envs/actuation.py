"""From actions to absorber settings: the documented, exposed mapping.

Each absorber ``p`` has two normalised settings in ``[−1, 1]``: ``s_f`` for its frequency and
``s_c`` for its damping. Physically::

    k_p = k_p,nom (1 + δ s_f)²                            (own frequency (1 + δ s_f) × nominal)
    c_p = c_p,nom (c_min + (c_max − c_min)(s_c + 1)/2)    (c_min, c_max: multiples of nominal)

(if the nominal ``c_p`` is 0 the multiples apply to the mean nominal damping of the set, and
to 1 if all are 0). The action ``a ∈ [−1, 1]^m`` holds ``(s_f, s_c)`` per absorber, or one pair
for all (``shared``), in that order. An actuator cannot jump, so the settings move at most
``r`` (``rate_limit``) per decision:

- ``setting`` mode: ``s ← s + clip(a − s, −r, r)`` (the action is a target);
- ``increment`` mode: ``s ← clip(s + r a, −1, 1)`` (the actuator's end stops).

These two clips are the actuator's physics, not a repair of bad input: actions outside
``[−1, 1]``, non-finite or of the wrong shape are errors.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from vivgym.envs import kernels
from vivgym.envs.config import Actuation
from vivgym.envs.layout import actuator_vector
from vivgym.params import System

__all__ = ["ActionMapping", "check_actions"]


def check_actions(action: ArrayLike, shape: tuple[int, ...]) -> NDArray[np.float64]:
    """Validate actions: real numbers (integer or floating dtype; booleans, complex numbers,
    strings and objects are refused), the exact ``shape``, finite, inside ``[−1, 1]`` (a 1e-6
    tolerance for float32 round-off); returns them as float64."""
    raw = np.asarray(action)
    if raw.dtype.kind not in "iuf":
        raise ValueError(f"action: expected real numbers, got an array of dtype {raw.dtype}")
    a = raw.astype(np.float64, copy=False)
    if a.shape != shape:
        raise ValueError(f"action: expected shape {shape}, got {a.shape}")
    fault = kernels.action_fault(a)
    if fault == 1:
        raise ValueError(f"action: every entry must be finite, got {a.tolist()}")
    if fault == 2:
        raise ValueError(f"action: every entry must be in [-1, 1], got {a.tolist()}")
    return a


@dataclass(frozen=True)
class ActionMapping:
    """Settings ↔ physical absorber parameters for one system (module docstring).

    Attributes
    ----------
    actuation : Actuation
        Ranges, mode and rate limit.
    k_nominal, c_nominal : ndarray, shape (n,)
        Physical nominal stiffness and damping (after the ε scaling).
    c_unit : ndarray, shape (n,)
        The damping that multiples ``c_min``, ``c_max`` refer to.
    """

    actuation: Actuation
    k_nominal: NDArray[np.float64]
    c_nominal: NDArray[np.float64]
    c_unit: NDArray[np.float64]

    @classmethod
    def for_system(cls, system: System, actuation: Actuation) -> ActionMapping:
        phys = system.physical()
        k = np.array([a.k for a in phys.absorbers], dtype=float)
        c = np.array([a.c for a in phys.absorbers], dtype=float)
        fallback = float(np.mean(c)) if np.any(c > 0.0) else 1.0
        unit = np.where(c > 0.0, c, fallback)
        return cls(actuation, k, c, unit)

    @property
    def n_absorbers(self) -> int:
        return len(self.k_nominal)

    @property
    def action_size(self) -> int:
        """``2`` if shared, else ``2n``."""
        return 2 if self.actuation.shared else 2 * self.n_absorbers

    @property
    def setup(self) -> NDArray[np.float64]:
        """The actuator entries of the kernels' ``setup`` vector
        (:func:`vivgym.envs.layout.actuator_vector`; the others are 0)."""
        return actuator_vector(self.actuation)

    def physical(self, settings: ArrayLike) -> tuple[NDArray, NDArray]:
        """``(k, c)`` of shape ``(..., n)`` for action-shaped settings ``(..., m)``."""
        s = np.asarray(settings, dtype=float)
        flat = np.ascontiguousarray(s.reshape(-1, self.action_size))
        k = np.empty((len(flat), self.n_absorbers))
        c = np.empty_like(k)
        kernels.absorber_settings(flat, self.k_nominal, self.c_unit, k, c, self.setup)
        return k.reshape(*s.shape[:-1], -1), c.reshape(*s.shape[:-1], -1)

    def nominal_settings(self) -> NDArray[np.float64]:
        """Settings of the absorbers as designed: frequency 0, and the damping setting of
        ``c_nom`` (clipped into the range if the range excludes it, documented)."""
        act = self.actuation
        multiple = np.where(self.c_nominal > 0.0, self.c_nominal / self.c_unit, 0.0)
        s_c = 2.0 * (multiple - act.damping_min) / (act.damping_max - act.damping_min) - 1.0
        s_c = np.clip(s_c, -1.0, 1.0)
        pairs = np.stack([np.zeros_like(s_c), s_c], axis=-1)
        if act.shared:
            return pairs.mean(axis=0)
        return pairs.ravel()

    def apply(self, settings: ArrayLike, action: ArrayLike) -> NDArray[np.float64]:
        """The settings after one decision with ``action`` (rate limit; module docstring)."""
        s = np.array(settings, dtype=float).reshape(-1, self.action_size)
        a = np.ascontiguousarray(np.broadcast_to(np.asarray(action, dtype=float), s.shape))
        kernels.move_settings(s, a, np.empty_like(s), self.setup)
        return s.reshape(np.shape(settings))
