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
SCENARIOS = sorted((ROOT / "scenarios").glob("*.json"))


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
    return re.sub(r'("[a-z_]*_seconds":)(-?[0-9.eE+-]+)', r"\g<1>0", text)


def load_json(path) -> dict:
    return json.loads(pathlib.Path(path).read_text())
