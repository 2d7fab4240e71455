"""Safe evaluation of the small arithmetic expressions allowed in YAML configs.

The paper's captions give values such as ``k_p = π⁴/2.5``; configs may write them as the
string ``"pi**4/2.5"`` so that the transcription stays exact. Only numbers, ``pi``, ``e`` and
the operators ``+ - * / **`` (with parentheses) are accepted; anything else is an error.

An expression is at most :data:`MAX_EXPRESSION_LENGTH` characters and
:data:`MAX_EXPRESSION_NODES` syntax-tree nodes (numbers, names and operators) long; the
paper's longest is ``"pi**4/2.5"``. Nothing but :class:`~vivgym.errors.ConfigError` leaves
:func:`evaluate_number`: an overflowing power (``10**5000``), an overlong literal and a deep
nesting are errors naming the key.
"""

from __future__ import annotations

import ast
import math
import operator

from vivgym.errors import ConfigError, shown

__all__ = ["MAX_EXPRESSION_LENGTH", "MAX_EXPRESSION_NODES", "evaluate_number"]

MAX_EXPRESSION_LENGTH = 200
"""Longest arithmetic string accepted, in characters."""

MAX_EXPRESSION_NODES = 100
"""Most syntax-tree nodes in one expression."""

_NAMES = {"pi": math.pi, "e": math.e}
_BINARY = {
    ast.Add: operator.add,
    ast.Sub: operator.sub,
    ast.Mult: operator.mul,
    ast.Div: operator.truediv,
    ast.Pow: operator.pow,
}
_UNARY = {ast.UAdd: operator.pos, ast.USub: operator.neg}


def _eval(node: ast.AST) -> float:
    if isinstance(node, ast.Expression):
        return _eval(node.body)
    if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)):
        if isinstance(node.value, bool):
            raise ValueError("booleans are not numbers")
        return float(node.value)
    if isinstance(node, ast.Name) and node.id in _NAMES:
        return _NAMES[node.id]
    if isinstance(node, ast.BinOp) and type(node.op) in _BINARY:
        return float(_BINARY[type(node.op)](_eval(node.left), _eval(node.right)))
    if isinstance(node, ast.UnaryOp) and type(node.op) in _UNARY:
        return float(_UNARY[type(node.op)](_eval(node.operand)))
    raise ValueError(f"unsupported element {ast.dump(node)[:40]}")


def evaluate_number(value: object, key: str) -> float:
    """Return ``value`` as a finite float, evaluating an arithmetic string if needed.

    Parameters
    ----------
    value : object
        A YAML scalar: an int, a float, or a string such as ``"pi**4/2.5"`` or ``"1.2534e2"``.
    key : str
        Dotted path of the key, used in error messages.

    Returns
    -------
    float
        The finite value.

    Raises
    ------
    ConfigError
        If the value is not a number, not a valid expression, or not finite.
    """
    if isinstance(value, bool) or value is None:
        raise ConfigError(f"{key}: expected a number, got {shown(value)}")
    if isinstance(value, (int, float)):
        try:
            number = float(value)
        except OverflowError:
            raise ConfigError(f"{key}: must be finite, got {shown(value)}") from None
    elif isinstance(value, str):
        text = value.strip()
        if len(text) > MAX_EXPRESSION_LENGTH:
            raise ConfigError(f"{key}: an expression of {len(text)} characters (at most "
                              f"{MAX_EXPRESSION_LENGTH}), got {shown(text, 40)}")
        try:
            tree = ast.parse(text, mode="eval")
            if sum(1 for _ in ast.walk(tree)) > MAX_EXPRESSION_NODES:
                raise ConfigError(f"{key}: an expression of more than {MAX_EXPRESSION_NODES} "
                                  f"terms and operators, got {shown(text, 40)}")
            number = _eval(tree)
        except OverflowError:
            raise ConfigError(f"{key}: must be finite, {shown(value)} overflows") from None
        except (SyntaxError, ValueError, TypeError, ZeroDivisionError, RecursionError,
                MemoryError) as exc:
            raise ConfigError(
                f"{key}: {shown(value)} is not a number or an arithmetic expression of numbers, "
                f"pi and e ({exc})"
            ) from None
    else:
        raise ConfigError(f"{key}: expected a number, got {type(value).__name__} {shown(value)}")
    if not math.isfinite(number):
        raise ConfigError(f"{key}: must be finite, got {number!r}")
    return number
