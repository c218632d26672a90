"""Paths shared by the tests: the repository's data and the CLI of this build."""

import os
import pathlib

import matplotlib
import pytest

matplotlib.use("Agg")  # no display: the tests draw into memory

ROOT = pathlib.Path(__file__).resolve().parents[3]


@pytest.fixture
def data():
    return ROOT / "data"


@pytest.fixture
def cli():
    """The `cecbs` program of the build that made the module (ctest sets CECBS_BIN)."""
    path = pathlib.Path(os.environ.get("CECBS_BIN", ROOT / "build" / "bin" / "cecbs"))
    if not path.exists():
        pytest.fail(f"the cecbs program is not at {path}; set CECBS_BIN")
    return str(path)
