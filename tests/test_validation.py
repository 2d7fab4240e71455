"""The one validation module: every check names its key and states the allowed range."""

from __future__ import annotations

import dataclasses

import pytest

from vivgym.errors import ConfigError
from vivgym.params import Cable
from vivgym.validation import (
    check_choice,
    check_flag,
    check_int,
    check_keys,
    check_mapping,
    check_number,
    with_defaults,
)
from vivgym.wind import WindScenario


@pytest.mark.parametrize(("value", "bounds", "message"), [
    (2.0, {"low": 0.0, "high": 1.0}, r"^a\.b: must be in \[0, 1\], got 2\.0$"),
    (0.0, {"low": 0.0, "low_open": True}, r"^a\.b: must be in \(0, inf\), got 0\.0$"),
    (1.0, {"high": 1.0, "high_open": True}, r"^a\.b: must be in \(-inf, 1\), got 1\.0$"),
    (float("nan"), {}, r"^a\.b: must be finite"),
    (True, {}, r"^a\.b: expected a number, got True$"),
    ("2 +", {}, r"^a\.b: '2 \+' is not a number"),
    (10 ** 400, {}, r"^a\.b: must be finite"),
])
def test_check_number_names_the_key_and_the_interval(value, bounds, message) -> None:
    with pytest.raises(ConfigError, match=message):
        check_number(value, "a.b", **bounds)


def test_check_number_evaluates_expressions_only_where_allowed() -> None:
    assert check_number("pi**2", "k") == pytest.approx(9.8696044010893586)
    assert check_number(0.5, "k", 0.0, 1.0) == 0.5
    with pytest.raises(ConfigError, match="k: expected a number, got 'pi'"):
        check_number("pi", "k", expressions=False)


def test_parameter_dataclasses_refuse_strings_and_say_which_field() -> None:
    with pytest.raises(ConfigError, match=r"cable\.s: expected a number"):
        Cable(s="2", lam=1.0, mu=0.0, f_L=0.0, alpha=0.0)
    with pytest.raises(ConfigError, match=r"cable.mu: must be in \[0, inf\), got -1"):
        Cable(s=2.0, lam=1.0, mu=-1.0, f_L=0.0, alpha=0.0)


def test_wind_uses_the_same_checks() -> None:
    with pytest.raises(ConfigError, match=r"wind.speed: must be in \(0, 10\], got 0"):
        WindScenario(speed=0.0)
    with pytest.raises(ConfigError, match=r"wind.std: must be in \[0, 2\], got -0.1"):
        WindScenario(std=-0.1)


def test_integers_choices_flags_mappings_and_keys() -> None:
    assert check_int(3, "n", 1, 5) == 3
    for bad in (0, 6, 2.0, True):
        with pytest.raises(ConfigError, match=r"^n: must be an integer"):
            check_int(bad, "n", 1, 5)
    with pytest.raises(ConfigError, match="m: must be one of etd, rosenbrock, got 'rk4'"):
        check_choice("rk4", "m", ("etd", "rosenbrock"))
    with pytest.raises(ConfigError, match="f: must be true or false, got 1"):
        check_flag(1, "f")
    with pytest.raises(ConfigError, match="w: expected a mapping, got list"):
        check_mapping([1], "w")
    with pytest.raises(ConfigError, match=r"w\.x: unknown key \(allowed: a, b\)"):
        check_keys({"x": 1}, "w", ("a",), ("b",))
    with pytest.raises(ConfigError, match=r"w\.a: missing required key"):
        check_keys({"b": 1}, "w", ("a",), ("b",))


def test_with_defaults_fills_a_dataclass_and_refuses_unknown_keys() -> None:
    @dataclasses.dataclass(frozen=True)
    class Two:
        x: float = 1.0
        y: float = 2.0

    assert with_defaults(Two, {"y": 5.0}, "two") == {"x": 1.0, "y": 5.0}
    with pytest.raises(ConfigError, match=r"two\.z: unknown key"):
        with_defaults(Two, {"z": 0}, "two")


@pytest.mark.parametrize(("key", "value", "message"), [
    ("speed", 1e300, r"wind\.speed: must be in \(0, 10\]"),
    ("gust_rate", 1e300, r"wind\.gust_rate: must be in \[0, 1\]"),
    ("std", 50.0, r"wind\.std: must be in \[0, 2\]"),
    ("correlation_time", 1e12, r"wind\.correlation_time: must be in \(0, 1e\+09\]"),
])
def test_wind_values_are_bounded(key: str, value: float, message: str) -> None:
    with pytest.raises(ConfigError, match=message):
        WindScenario(kind="gusts", **{key: value})
