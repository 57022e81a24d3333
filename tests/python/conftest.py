"""Shared fixtures of the fuzzynav Python tests (run by ctest: tests/python/CMakeLists.txt).

The environment comes from CMake: PYTHONPATH points at the build tree's package,
FUZZYNAV_SOURCE_DIR at the repository, FUZZYNAV_CLI at the built `fuzzy` CLI,
FUZZYNAV_BINARY_DIR at this directory's build directory.
"""

import os
import pathlib

import matplotlib

matplotlib.use("Agg")

import pytest  # noqa: E402

import fuzzynav  # noqa: E402

SOURCE_DIR = pathlib.Path(os.environ.get("FUZZYNAV_SOURCE_DIR",
                                         pathlib.Path(__file__).resolve().parents[2]))
RULES_DIR = SOURCE_DIR / "rules"


def env_path(name):
    value = os.environ.get(name)
    if not value:
        pytest.fail(f"the environment variable {name} is not set (run the tests through ctest)")
    return pathlib.Path(value)


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE_DIR


@pytest.fixture(scope="session")
def cli():
    """The built `fuzzy` command-line tool."""
    return env_path("FUZZYNAV_CLI")


@pytest.fixture(scope="session")
def binary_dir():
    path = env_path("FUZZYNAV_BINARY_DIR")
    path.mkdir(parents=True, exist_ok=True)
    return path


@pytest.fixture(scope="session")
def tipper():
    return fuzzynav.Engine.load(RULES_DIR / "tipper.json")
