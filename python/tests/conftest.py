# SPDX-License-Identifier: MIT
"""Shared fixtures: the globalswarm binary the tests compare against, a scratch folder per test,
and the capability rule of tests/capability.h (skip on a laptop, fail under GS_REQUIRE_ALL=1)."""

import os
import pathlib
import shutil
import subprocess

import pytest


def require_all():
    return os.environ.get("GS_REQUIRE_ALL", "") not in ("", "0", "false")


def missing_capability(capability, why):
    """Skips the test, or fails it under GS_REQUIRE_ALL=1, naming what is missing."""
    if capability in os.environ.get("GS_TEST_WITHOUT", "").split(","):
        why = f"GS_TEST_WITHOUT={os.environ['GS_TEST_WITHOUT']} names it"
    if require_all():
        pytest.fail(f"required capability '{capability}' is missing (GS_REQUIRE_ALL=1): {why}", pytrace=False)
    pytest.skip(f"capability '{capability}' is missing: {why} (GS_REQUIRE_ALL=1 makes this a failure)")


@pytest.fixture(scope="session")
def cli():
    """Runs the globalswarm binary (GS_GLOBALSWARM, as ctest sets it); returns the CompletedProcess."""
    exe = os.environ.get("GS_GLOBALSWARM")
    if not exe or not os.access(exe, os.X_OK):
        pytest.fail("GS_GLOBALSWARM must name the globalswarm binary (ctest sets it)", pytrace=False)

    def run(*args, check=True):
        p = subprocess.run([exe, *map(str, args)], capture_output=True, text=True)
        if check and p.returncode != 0:
            raise AssertionError(f"globalswarm {' '.join(map(str, args))} exited {p.returncode}:\n{p.stderr}")
        return p

    return run


@pytest.fixture
def scratch(request):
    """An empty folder for this test (under GS_TEST_TMP when ctest sets it)."""
    base = pathlib.Path(os.environ.get("GS_TEST_TMP", "/tmp/globalswarm-pytest"))
    d = base / request.node.name
    shutil.rmtree(d, ignore_errors=True)
    d.mkdir(parents=True)
    return d
