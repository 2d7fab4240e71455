"""vivgym: Gymnasium environments for adaptive tuning of Stockbridge dampers on conductors.

Importing the package registers ``vivgym/ConductorVIV-v0`` (Galerkin ROM) and
``vivgym/ConductorVIVSlowFlow-v0`` (slow flow) with Gymnasium.

It also asks numba for a fork-safe threading layer (``"forksafe"``: TBB, a dependency on
x86-64, else numba's own ``workqueue``), unless ``NUMBA_THREADING_LAYER`` is set: with GNU
OpenMP, a process that forks after any ``parallel=True`` kernel ran (a ROM env, a vector env)
gets workers that abort (``fork() called from a process already using GNU OpenMP``). The choice
holds if vivgym is imported before the process runs its first parallel numba kernel. TBB is as
fast as OpenMP here; ``workqueue`` costs about 20 % on the 1024-copy slow-flow vector env and
is not safe for parallel kernels launched from several Python threads at once.
"""

import os as _os

import numba as _numba

if "NUMBA_THREADING_LAYER" not in _os.environ:
    _numba.config.THREADING_LAYER = "forksafe"

from vivgym.envs import ENV_IDS, register_envs  # after the threading layer is chosen

__version__ = "0.1.0"
__all__ = ["ENV_IDS", "__version__", "register_envs"]

register_envs()
