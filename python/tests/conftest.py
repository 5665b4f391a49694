"""Shared fixtures of the Python tests (run by ctest, one entry per file: python.test_<file>; PYTHONPATH = the build's module dir)."""
import os
import pathlib

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("QUADCERT_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
S2 = SOURCE_DIR / "configs" / "paper_s2.yaml"


@pytest.fixture
def s2_path():
    return str(S2)


@pytest.fixture
def quadcert_exe():
    exe = os.environ.get("QUADCERT_EXE")
    if not exe:
        pytest.skip("QUADCERT_EXE not set (run through ctest)")
    return exe
