"""Type hints are checked: mypy on the whole package, and ``mypy --strict`` on the lower layers.

The strict run covers the layers numbers, geometry and symmetry and the layer-0 modules they
import (issue 19); it goes through ``mypy.api.run`` in this process, so its work is bounded by
the files it reads, not by time.
"""

from __future__ import annotations

import importlib.util
import os
import shutil
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CHECKED = ["kverify"]
STRICT = ["kverify/numbers", "kverify/geometry", "kverify/symmetry", "kverify/errors.py",
          "kverify/limits.py", "kverify/readings.py", "kverify/vocabulary.py"]
"""The packages and modules held to ``mypy --strict``."""

HAVE_MYPY = importlib.util.find_spec("mypy") is not None


@pytest.mark.skipif(shutil.which("mypy") is None and
                    subprocess.run([sys.executable, "-m", "mypy", "--version"],
                                   capture_output=True).returncode != 0,
                    reason="mypy not installed (pip install -e '.[test]')")
def test_mypy_package():
    r = subprocess.run([sys.executable, "-m", "mypy", *CHECKED], capture_output=True, text=True,
                       cwd=ROOT)
    assert r.returncode == 0, r.stdout + r.stderr


@pytest.mark.skipif(not HAVE_MYPY, reason="mypy not installed (pip install -e '.[test]')")
def test_mypy_strict_lower_layers():
    from mypy import api

    old = os.getcwd()
    os.chdir(ROOT)                      # the [tool.mypy] section of pyproject.toml applies
    try:
        out, err, status = api.run(["--strict", "--no-incremental", "--cache-dir", os.devnull,
                                    *STRICT])
    finally:
        os.chdir(old)
    assert status == 0 and "Success: no issues found" in out, out + err
