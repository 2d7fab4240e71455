"""vivgym: Gymnasium environments for adaptive tuning of Stockbridge dampers on conductors.

Importing the package registers ``vivgym/ConductorVIV-v0`` (Galerkin ROM) and
``vivgym/ConductorVIVSlowFlow-v0`` (slow flow) with Gymnasium.
"""

from vivgym.envs import ENV_IDS, register_envs

__version__ = "0.1.0"
__all__ = ["ENV_IDS", "__version__", "register_envs"]

register_envs()
