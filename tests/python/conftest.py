"""Fixtures of the Python module's tests (run by ctest: tests/python/CMakeLists.txt sets
PYTHONPATH to build/python, MYOSPACE_CLI to the built command and MYOSPACE_SOURCE_ROOT)."""
import os
import shutil
import subprocess
import tempfile

import pytest


@pytest.fixture(scope="session")
def source_root():
    return os.environ.get("MYOSPACE_SOURCE_ROOT") or os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("MYOSPACE_CLI")
    if not path or not os.path.exists(path):
        pytest.skip("MYOSPACE_CLI (the built myospace command) is not set")
    return path


@pytest.fixture
def workdir():
    """A unique temporary directory, removed afterwards with everything in it."""
    path = tempfile.mkdtemp(prefix="myospace_py_")
    try:
        yield path
    finally:
        shutil.rmtree(path, ignore_errors=True)


def run_cli(cli, *args, cwd=None):
    """Runs the command line; returns stdout, failing the test with stderr on an error."""
    r = subprocess.run([cli, *args], capture_output=True, text=True, cwd=cwd)
    assert r.returncode == 0, f"myospace {' '.join(args)}: exit {r.returncode}: {r.stderr}"
    return r.stdout


def shared_path(source_root, relative):
    path = os.path.join(source_root, "..", "shared", relative)
    if not os.path.exists(path):
        pytest.skip(f"{relative} is not in ../shared/")
    return os.path.normpath(path)
