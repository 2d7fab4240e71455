"""Exceptions raised by vivgym."""

from __future__ import annotations

__all__ = ["ConfigError"]


class ConfigError(ValueError):
    """A configuration or parameter value is invalid.

    The message always starts with the dotted path of the offending key (for example
    ``absorbers[1].alpha2``) so that the user can find it in the YAML file.
    """
