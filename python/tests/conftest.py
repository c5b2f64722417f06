"""Shared fixtures of the asip module's tests: small scenes (planned in about a second), the
command-line program they compare against (ASIP_BIN, set by ctest) and its runs."""
import os
import subprocess

import pytest

import asip


@pytest.fixture(scope="session")
def cli():
    """Runs `asip ARGS...` and returns the finished process (stdout and stderr as text)."""
    path = os.environ.get("ASIP_BIN")
    if not path or not os.path.exists(path):
        pytest.skip("ASIP_BIN does not name the asip program (ctest sets it)")

    def run(*args, check=True):
        done = subprocess.run([path, *map(str, args)], capture_output=True, text=True)
        if check and done.returncode != 0:
            raise AssertionError(f"asip {' '.join(map(str, args))}: {done.stderr}")
        return done

    return run


@pytest.fixture(scope="session")
def small_scene():
    """Configuration 1 at a quarter of the area: a 15 m room with a few walls."""
    return asip.generate(1, seed=3, scale=0.25)


@pytest.fixture(scope="session")
def small_plan(small_scene):
    return asip.plan(small_scene)


@pytest.fixture(scope="session")
def short_run(small_scene, small_plan):
    """The first three viewpoints of the small plan flown."""
    return asip.simulate(small_scene, small_plan, {"max_viewpoints": 3})
