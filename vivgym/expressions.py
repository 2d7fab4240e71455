"""Safe evaluation of the small arithmetic expressions allowed in YAML configs.

The paper's captions give values such as ``k_p = π⁴/2.5``; configs may write them as the
string ``"pi**4/2.5"`` so that the transcription stays exact. Only numbers, ``pi``, ``e`` and
the operators ``+ - * / **`` (with parentheses) are accepted; anything else is an error.
"""

from __future__ import annotations

import ast
import math
import operator

from vivgym.errors import ConfigError

__all__ = ["evaluate_number"]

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
        raise ConfigError(f"{key}: expected a number, got {value!r}")
    if isinstance(value, (int, float)):
        try:
            number = float(value)
        except OverflowError:
            raise ConfigError(f"{key}: must be finite, got {value!r}") from None
    elif isinstance(value, str):
        try:
            number = _eval(ast.parse(value.strip(), mode="eval"))
        except (SyntaxError, ValueError, TypeError, ZeroDivisionError, OverflowError) as exc:
            raise ConfigError(
                f"{key}: {value!r} is not a number or an arithmetic expression of numbers, "
                f"pi and e ({exc})"
            ) from None
    else:
        raise ConfigError(f"{key}: expected a number, got {type(value).__name__} {value!r}")
    if not math.isfinite(number):
        raise ConfigError(f"{key}: must be finite, got {number!r}")
    return number
