# SPDX-License-Identifier: MIT
"""Shared fixtures of the collmap package tests: the built command and the data folder, from the
environment CTest sets (COLLMAP_EXECUTABLE, COLLMAP_DATA_DIR; python/CMakeLists.txt)."""

import json
import os
import pathlib
import subprocess

import pytest


def _env_path(name: str) -> pathlib.Path:
    value = os.environ.get(name)
    if not value:
        pytest.fail(f"{name} is not set: run these tests through CTest (ctest -L python)")
    return pathlib.Path(value)


@pytest.fixture(scope="session")
def data_dir() -> pathlib.Path:
    return _env_path("COLLMAP_DATA_DIR")


@pytest.fixture(scope="session")
def run_collmap():
    """Runs the built command with arguments; returns (exit code, stdout, stderr)."""
    exe = _env_path("COLLMAP_EXECUTABLE")

    def run(*args, check=True):
        done = subprocess.run([str(exe), *map(str, args)], capture_output=True, text=True)
        if check and done.returncode != 0:
            raise AssertionError(f"collmap {' '.join(map(str, args))} exited {done.returncode}:\n"
                                 f"{done.stderr}")
        return done.returncode, done.stdout, done.stderr

    return run


def read_json(path) -> dict:
    with open(path, encoding="utf-8") as f:
        return json.load(f)
