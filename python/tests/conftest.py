"""What the Python tests share: the built drivers they compare bits with, the
scenario folder, and a small helper to run a driver.

ctest runs these with PYTHONPATH=<build>/python and SAFEPATH_BUILD_DIR=<build>
(python/CMakeLists.txt). Run by hand:
    PYTHONPATH=build/python SAFEPATH_BUILD_DIR=build /usr/bin/python3 -m pytest python/tests
"""
import csv
import os
import subprocess

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))


@pytest.fixture(scope="session")
def build_dir():
    d = os.environ.get("SAFEPATH_BUILD_DIR")
    if not d:
        pytest.fail("SAFEPATH_BUILD_DIR is not set: the build folder whose drivers the tests compare with")
    return d


@pytest.fixture(scope="session")
def scenarios():
    return os.environ.get("SAFEPATH_SCENARIO_DIR", os.path.join(SOURCE, "scenarios"))


@pytest.fixture(scope="session")
def driver(build_dir):
    """driver(name, *args) runs build/bench/<name> and returns the finished
    process; a driver that is not built fails the test (it must be, for the
    comparison to mean anything)."""
    def run(name, *args, check=True):
        exe = os.path.join(build_dir, "bench", name)
        assert os.access(exe, os.X_OK), "%s is not built" % exe
        p = subprocess.run([exe] + [str(a) for a in args], capture_output=True, text=True)
        if check:
            assert p.returncode == 0, p.stderr
        return p
    return run


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))
