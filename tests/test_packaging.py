"""The distribution: one import package, every subpackage shipped, imports only downward."""

from __future__ import annotations

import ast
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest
import tomllib

ROOT = Path(__file__).resolve().parents[1]
MAPPED = {"vivgym": ROOT / "vivgym", "vivgym.agents": ROOT / "agents",
          "vivgym.configs": ROOT / "configs"}


def _modules() -> dict[str, Path]:
    """Every module of the distribution, by its import name."""
    out = {}
    for package, folder in MAPPED.items():
        for path in folder.rglob("*.py"):
            parts = path.relative_to(folder).with_suffix("").parts
            if "__pycache__" in parts:
                continue
            name = ".".join((package, *parts))
            out[name.removesuffix(".__init__")] = path
    return out


def _imports(path: Path, name: str) -> set[str]:
    """Absolute names of the vivgym modules that ``path`` imports (module or function level)."""
    tree = ast.parse(path.read_text())
    found = set()
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.rsplit(".", node.level - 1)[0] if node.level > 1 else package
                found.add(f"{base}.{node.module}" if node.module else base)
            elif node.module:
                found.add(node.module)
    return {m for m in found if m == "vivgym" or m.startswith("vivgym.")}


def test_every_package_folder_is_listed_in_pyproject() -> None:
    listed = set(tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
                 ["packages"])
    found = {name for name, path in _modules().items() if path.name == "__init__.py"}
    assert found == listed


def test_physics_imports_nothing_above_it() -> None:
    for name, path in _modules().items():
        if name.startswith("vivgym.physics"):
            above = {m for m in _imports(path, name)
                     if m.startswith(("vivgym.envs", "vivgym.agents", "vivgym.cli"))}
            assert not above, f"{path.relative_to(ROOT)} imports {sorted(above)}"


def test_nothing_outside_the_cli_imports_from_it() -> None:
    """Only the CLI and ``python -m vivgym`` (the command itself, as the console script)."""
    for name, path in _modules().items():
        if not name.startswith("vivgym.cli") and name != "vivgym.__main__":
            cli = {m for m in _imports(path, name) if m.startswith("vivgym.cli")}
            assert not cli, f"{path.relative_to(ROOT)} imports {sorted(cli)}"


def test_envs_import_nothing_from_the_agents() -> None:
    for name, path in _modules().items():
        imported = _imports(path, name)
        if name.startswith("vivgym.envs"):
            assert not {m for m in imported if m.startswith("vivgym.agents")}, name


def test_configs_resolve_from_the_package_not_the_working_directory(tmp_path, monkeypatch
                                                                   ) -> None:
    from vivgym.resources import CONFIG_ROOT, resolve_config_path

    monkeypatch.chdir(tmp_path)
    assert resolve_config_path("paper/fig8") == CONFIG_ROOT / "paper" / "fig8.yaml"
    assert resolve_config_path("configs/paper/fig8.yaml") == CONFIG_ROOT / "paper" / "fig8.yaml"
    assert resolve_config_path("adaptive", "envs") == CONFIG_ROOT / "envs" / "adaptive.yaml"


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("wheel")
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation",
                    "-q", "-w", str(out), str(ROOT)], check=True, capture_output=True)
    return next(out.glob("vivgym-*.whl"))


def test_the_wheel_has_one_top_level_name_and_ships_every_config(wheel: Path) -> None:
    names = zipfile.ZipFile(wheel).namelist()
    tops = {n.split("/")[0] for n in names if not n.split("/")[0].endswith(".dist-info")}
    assert tops == {"vivgym"}
    shipped = {n.removeprefix("vivgym/configs/") for n in names if n.endswith(".yaml")}
    configs = ROOT / "configs"
    assert shipped == {str(p.relative_to(configs)) for p in configs.rglob("*.yaml")}
    top_level = next(n for n in names if n.endswith("top_level.txt"))
    assert zipfile.ZipFile(wheel).read(top_level).decode().split() == ["vivgym"]
    modules = {n.removesuffix(".py").replace("/", ".").removesuffix(".__init__")
               for n in names if n.endswith(".py")}
    assert modules == set(_modules())
