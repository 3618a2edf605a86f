"""Shared fixtures: the source tree, the stplan program (the CLI the package
is compared with) and a helper that runs it."""
import json
import os
import pathlib
import re
import subprocess

import pytest

import stplan

ROOT = pathlib.Path(__file__).resolve().parents[2]
# Every shipped scenario, those with no plan (scenarios/negative/ on newer trees) too.
SCENARIOS = sorted((ROOT / "scenarios").rglob("*.json"))


def scenario_file(name: str) -> pathlib.Path:
    """The shipped scenario `name`, wherever below scenarios/ it is."""
    return next(p for p in SCENARIOS if p.stem == name)


@pytest.fixture(scope="session")
def cli() -> str:
    """The stplan program: $STPLAN_EXECUTABLE, else the package's copy."""
    return stplan.executable()


@pytest.fixture(scope="session")
def run_cli(cli):
    def run(*args, check=True) -> subprocess.CompletedProcess:
        done = subprocess.run([cli, *map(str, args)], capture_output=True, text=True)
        if check and done.returncode not in (0, 2, 3):
            raise AssertionError(f"stplan {' '.join(map(str, args))}: exit {done.returncode}: {done.stderr}")
        return done
    return run


def without_seconds(text: str) -> str:
    """Plan or summary text with every "*_seconds" figure (wall-clock, the only
    values that differ between identical runs) replaced by 0."""
    return re.sub(r'("[a-z_]*_seconds":\s*)(-?[0-9.eE+-]+)', r"\g<1>0", text)


def assert_close(a, b, where="") -> None:
    """The same JSON structure, numbers equal to 1e-12 (a box read back from
    its written centre and half extents may differ from the first in the last bit;
    a polytope's hull may list its vertices in another order)."""
    if isinstance(a, dict):
        assert a.keys() == b.keys(), where
        for k in a:
            x, y = (sorted(a[k]), sorted(b[k])) if k == "vertices" else (a[k], b[k])
            assert_close(x, y, f"{where}.{k}")
    elif isinstance(a, list):
        assert len(a) == len(b), where
        for i, (x, y) in enumerate(zip(a, b)):
            assert_close(x, y, f"{where}[{i}]")
    elif isinstance(a, float) or isinstance(b, float):
        assert abs(a - b) <= 1e-12, f"{where}: {a} != {b}"
    else:
        assert a == b, where


def load_json(path) -> dict:
    return json.loads(pathlib.Path(path).read_text())
