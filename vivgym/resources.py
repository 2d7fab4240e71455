"""Where the shipped configurations live, and how a configuration name becomes a file.

The YAML files of the checkout's ``configs/`` folder are installed as the package data of
``vivgym.configs`` (``pyproject.toml`` maps the folder into the ``vivgym`` namespace), so a
wheel, an editable install and a checkout all find them through :mod:`importlib.resources`,
whatever the working directory.
"""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path

from vivgym.errors import ConfigError

__all__ = ["CONFIG_ROOT", "DEFAULT_ENV_CONFIG", "MAIN_CONFIG", "resolve_config_path"]


def _config_root() -> Path:
    root = files("vivgym.configs")
    if not isinstance(root, Path):  # pragma: no cover (zip imports are not supported)
        raise ImportError("vivgym.configs must be installed as files on disk, not in a zip")
    return root


CONFIG_ROOT: Path = _config_root()
"""The installed configurations (the checkout's ``configs/`` folder)."""

DEFAULT_ENV_CONFIG: Path = CONFIG_ROOT / "envs" / "default.yaml"
"""The environment configuration used when none is given."""

MAIN_CONFIG: Path = CONFIG_ROOT / "main.yaml"
"""The main job's default configuration."""


def resolve_config_path(name: str | Path, folder: str = "") -> Path:
    """Find a YAML file: an existing path as given, else a shipped configuration.

    Parameters
    ----------
    name : str or Path
        A path (absolute or relative to the working directory), or the name of a shipped
        file relative to ``configs/<folder>/`` or ``configs/``, with or without ``.yaml``:
        ``"paper/fig8"``, ``"paper/fig8.yaml"`` and ``"configs/paper/fig8.yaml"`` (from a
        checkout) all name the same file; with ``folder="envs"``, ``"adaptive"`` names
        ``configs/envs/adaptive.yaml``.
    folder : str
        Subfolder of ``configs/`` searched first.

    Raises
    ------
    ConfigError
        If no such file exists (the message says where it looked).
    """
    path = Path(name)
    candidates = [path]
    if not path.is_absolute():
        shipped = Path(*path.parts[1:]) if path.parts[:1] == ("configs",) else path
        candidates += [CONFIG_ROOT / folder / shipped, CONFIG_ROOT / shipped]
    candidates += [c.with_suffix(".yaml") for c in candidates if c.suffix != ".yaml"]
    for candidate in candidates:
        if candidate.is_file():
            return candidate
    raise ConfigError(f"{name}: no such configuration file (looked in the working directory "
                      f"and under {CONFIG_ROOT / folder})")
