"""Fixtures of the crater module's tests (test_crater_*.py): the module from the build
tree (CRATER_PYTHON_DIR, which ctest's python.module sets to build/python), the crater
program (CRATER_BINARY), and a bed cache private to the session (CRATER_CACHE_DIR), so the
tests neither read nor fill the user's."""
import os
import subprocess
import sys

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))

# A bed of 150 grains and a projectile: a second or two of stepping, with contacts.
SMALL_IMPACT = """
name: small-impact
domain: {width: 0.03, height: 0.1}
bed: {count: 150, seed: 11}
projectile: {diameter: 6.0e-3, density: 7800, velocity: [0, -8], omega: 300}
time: {end: 3.0e-3}
output: {interval: 2.5e-4}
"""


@pytest.fixture(scope="session")
def crater_module(tmp_path_factory):
    path = os.path.abspath(os.environ.get("CRATER_PYTHON_DIR", os.path.join(ROOT, "build", "python")))
    if path not in sys.path:
        sys.path.insert(0, path)
    os.environ.setdefault("CRATER_CACHE_DIR", str(tmp_path_factory.mktemp("beds")))
    try:
        import crater
    except ImportError as e:
        if os.environ.get("CRATER_PYTHON_DIR"):
            raise  # ctest's run: the module was built, so it must import
        pytest.skip(f"the crater module is not built ({e})")
    return crater


@pytest.fixture(scope="session")
def crater_binary():
    binary = os.environ.get("CRATER_BINARY", os.path.join(ROOT, "build", "crater"))
    if not os.access(binary, os.X_OK):
        pytest.skip(f"no crater program at {binary}")
    return binary


def run_cli(binary, *args, cwd=None):
    """`crater ARGS`: (exit code, stdout, stderr)."""
    done = subprocess.run([binary, *args], capture_output=True, text=True, cwd=cwd, check=False)
    return done.returncode, done.stdout, done.stderr


@pytest.fixture(scope="session")
def scene_path():
    return lambda name: os.path.join(ROOT, "scenes", name)
