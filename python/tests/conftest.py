"""Fixtures of the Python module's tests (docs/python.md): the repository, the command line of
the same build as the module, and short scenarios."""

import os
import subprocess
from pathlib import Path

import pytest

import iwdsim

REPO = Path(__file__).resolve().parents[2]
PAPER = REPO / "scenarios" / "paper-8x8-soil.yaml"
DEMO = REPO / "scenarios" / "demo-8x8-open-loop.yaml"
# The paper's scenario shortened: the same route, driver and solver, 60 m.
SHORT = {"stop.distance_m": 60}


def cli_path():
    """The iwdsim command of the module's build ($IWDSIM_EXE, else build/<preset>/src/iwdsim
    beside build/<preset>/python/iwdsim)."""
    given = os.environ.get("IWDSIM_EXE")
    if given:
        return Path(given).resolve()
    return Path(iwdsim.__file__).resolve().parents[2] / "src" / "iwdsim"


@pytest.fixture(scope="session")
def cli():
    exe = cli_path()
    if not exe.is_file():
        pytest.fail("no iwdsim command at %s: build the target iwdsim of the module's build" % exe)

    def call(*args, check=True):
        return subprocess.run([str(exe), *map(str, args)], capture_output=True, text=True,
                              check=check)

    return call


def set_args(overrides):
    out = []
    for k, v in overrides.items():
        out += ["--set", "%s=%s" % (k, v)]
    return out
