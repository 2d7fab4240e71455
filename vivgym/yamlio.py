"""The one YAML reader of vivgym: every configuration file goes through :func:`load_yaml`.

A configuration is small, flat and hand-written, so the reader refuses what only a hostile or
broken file contains, before it builds any Python object:

* files larger than :data:`MAX_YAML_BYTES` (1 MiB; the largest shipped file is about 3 kB),
* nesting deeper than :data:`MAX_YAML_DEPTH` (32 levels; the shipped files use at most 4),
* anchors and aliases (``&x`` / ``*x``): none of the shipped files uses them, and an alias
  bomb ("billion laughs") expands a kilobyte into gigabytes when the value is printed,
* duplicate keys in a mapping (YAML says they are an error; PyYAML lets the last one win),
* integer literals longer than :data:`MAX_INT_DIGITS` digits,
* tags other than YAML's standard ones (the safe loader's rule).

Every refusal is a :class:`~vivgym.errors.ConfigError` whose message starts with the file and,
where known, the line (``configs/x.yaml: line 3, column 5: duplicate key 'mode'``). The
libyaml C loader is used when PyYAML has it (``yaml.CSafeLoader``), the pure-Python one
otherwise.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from vivgym.errors import ConfigError

__all__ = ["MAX_INT_DIGITS", "MAX_YAML_BYTES", "MAX_YAML_DEPTH", "load_yaml", "parse_yaml"]

MAX_YAML_BYTES = 1 << 20
"""Largest configuration file read, in bytes (1 MiB)."""

MAX_YAML_DEPTH = 32
"""Deepest nesting of mappings and sequences accepted."""

MAX_INT_DIGITS = 1000
"""Longest integer literal accepted: above any float (309 digits), below Python's
int-parsing limit (4300), so a longer literal is named here rather than failing unnamed."""

_BaseLoader: type = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def _where(mark: yaml.Mark | None) -> str:
    return "" if mark is None else f"line {mark.line + 1}, column {mark.column + 1}: "


class _RefusedError(Exception):
    """A structural refusal found by the event scan (message already formatted)."""


class _StrictLoader(_BaseLoader):  # type: ignore[misc, valid-type]
    """The safe loader with duplicate keys and huge integers refused."""

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict[Any, Any]:
        if isinstance(node, yaml.MappingNode):
            self.flatten_mapping(node)  # merge keys (<<) need aliases, which are refused
            seen: set[Any] = set()
            for key_node, _ in node.value:
                key = self.construct_object(key_node, deep=True)
                try:
                    duplicate = key in seen
                    seen.add(key)
                except TypeError:  # unhashable key: the base class reports it
                    continue
                if duplicate:
                    raise _RefusedError(f"{_where(key_node.start_mark)}duplicate key {key!r}")
        return super().construct_mapping(node, deep=deep)

    def construct_yaml_int(self, node: yaml.ScalarNode) -> int:
        digits = sum(ch.isdigit() for ch in str(node.value))
        if digits > MAX_INT_DIGITS:
            raise _RefusedError(f"{_where(node.start_mark)}an integer of {digits} digits (at most "
                           f"{MAX_INT_DIGITS})")
        return super().construct_yaml_int(node)


_StrictLoader.add_constructor("tag:yaml.org,2002:int", _StrictLoader.construct_yaml_int)
_StrictLoader.add_constructor("tag:yaml.org,2002:map", _StrictLoader.construct_yaml_map)


def _scan(text: str) -> None:
    """Refuse anchors, aliases and deep nesting from the event stream (no objects built)."""
    depth = 0
    for event in yaml.parse(text, Loader=_BaseLoader):
        if isinstance(event, yaml.AliasEvent):
            raise _RefusedError(f"{_where(event.start_mark)}aliases (*{event.anchor}) are not "
                           "allowed in vivgym configuration files")
        if isinstance(event, yaml.NodeEvent) and event.anchor is not None:
            raise _RefusedError(f"{_where(event.start_mark)}anchors (&{event.anchor}) are not "
                           "allowed in vivgym configuration files")
        if isinstance(event, yaml.CollectionStartEvent):
            depth += 1
            if depth > MAX_YAML_DEPTH:
                raise _RefusedError(f"{_where(event.start_mark)}nested deeper than "
                               f"{MAX_YAML_DEPTH} levels")
        elif isinstance(event, yaml.CollectionEndEvent):
            depth -= 1


def parse_yaml(text: str, source: str = "<string>") -> Any:
    """The data of one YAML document ``text`` under the rules of the module docstring.

    Raises
    ------
    ConfigError
        ``"{source}: ..."`` for anything refused or not valid YAML.
    """
    if len(text.encode("utf-8", "surrogatepass")) > MAX_YAML_BYTES:
        raise ConfigError(f"{source}: larger than {MAX_YAML_BYTES} bytes (the limit of a "
                          "configuration file)")
    try:
        _scan(text)
        loader = _StrictLoader(text)
        try:
            return loader.get_single_data()
        finally:
            loader.dispose()
    except _RefusedError as exc:
        raise ConfigError(f"{source}: {exc}") from None
    except yaml.MarkedYAMLError as exc:
        problem = " ".join(str(exc.problem or exc.context or "invalid").split())
        if "nesting depth" in problem:  # PyYAML >= 6.0.5 stops deep nesting while scanning
            raise ConfigError(f"{source}: {_where(exc.problem_mark)}nested deeper than "
                              f"{MAX_YAML_DEPTH} levels") from None
        raise ConfigError(f"{source}: not valid YAML: {_where(exc.problem_mark)}"
                          f"{problem}") from None
    except yaml.YAMLError as exc:
        raise ConfigError(f"{source}: not valid YAML: {' '.join(str(exc).split())}") from None
    except (ValueError, TypeError, OverflowError, RecursionError, MemoryError) as exc:
        raise ConfigError(f"{source}: not a valid configuration file "
                          f"({type(exc).__name__}: {' '.join(str(exc).split())[:200]})") from None


def load_yaml(path: str | Path) -> Any:
    """The data of the YAML file ``path`` (``None`` for an empty file).

    Raises
    ------
    ConfigError
        If the file cannot be read, is larger than :data:`MAX_YAML_BYTES`, is not UTF-8, is
        not valid YAML, or holds anchors/aliases, duplicate keys, nesting deeper than
        :data:`MAX_YAML_DEPTH` or integers longer than :data:`MAX_INT_DIGITS` digits; the
        message starts with the file and, where known, the line.
    """
    path = Path(path)
    try:
        with path.open("rb") as handle:
            raw = handle.read(MAX_YAML_BYTES + 1)
    except OSError as exc:
        raise ConfigError(f"{path}: cannot read the file ({exc.strerror or exc})") from None
    if len(raw) > MAX_YAML_BYTES:
        raise ConfigError(f"{path}: larger than {MAX_YAML_BYTES} bytes (the limit of a "
                          "configuration file)")
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ConfigError(f"{path}: not UTF-8 text (byte {exc.start})") from None
    return parse_yaml(text, str(path))
