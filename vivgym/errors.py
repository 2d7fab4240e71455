"""Exceptions raised by vivgym."""

from __future__ import annotations

__all__ = ["ConfigError", "shown"]


def shown(value: object, limit: int = 60) -> str:
    """``repr(value)`` for an error message, at most about ``limit`` characters: a hostile
    value (a 5000-digit integer, a megabyte string) must not make the message itself fail or
    flood the terminal."""
    if isinstance(value, int) and not isinstance(value, bool) and value.bit_length() > 200:
        return f"<an integer of about {int(value.bit_length() * 0.30103) + 1} digits>"
    if isinstance(value, str | bytes | list | tuple | dict) and len(value) > limit:
        return f"{repr(value[:limit] if not isinstance(value, dict) else '')[:limit]}... " \
               f"({type(value).__name__} of length {len(value)})"
    try:
        text = repr(value)
    except Exception:
        return f"<{type(value).__name__}>"
    return text if len(text) <= limit else f"{text[:limit]}..."


class ConfigError(ValueError):
    """A configuration or parameter value is invalid.

    The message always starts with the dotted path of the offending key (for example
    ``absorbers[1].alpha2``) so that the user can find it in the YAML file.
    """
