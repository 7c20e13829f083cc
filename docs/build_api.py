"""Build the API reference ``docs/api/`` from the docstrings (pdoc, HTML).

Run ``python docs/build_api.py [OUT_DIR]`` (needs the ``docs`` extra: ``pip install pdoc``).
The modules listed in :data:`MODULES` are kverify's public Python API: the one-call functions of
:mod:`kverify.api` (also reachable as ``kverify.load``, ``kverify.classify``, ...) and the
modules they return objects from.
"""

from __future__ import annotations

import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
MODULES = ["kverify.api", "kverify.configuration", "kverify.fileformat",
           "kverify.errors", "kverify.readings", "kverify.classify", "kverify.symmetry",
           "kverify.engine", "kverify.engine.steps", "kverify.check.decide", "kverify.plot",
           "kverify.plot.config", "kverify.plot.trace_plot"]


def build(out: str = os.path.join(HERE, "api")) -> list[str]:
    """Write the HTML pages into ``out``; returns the files written (relative to ``out``)."""
    env = dict(os.environ, PYTHONPATH=ROOT + os.pathsep + os.environ.get("PYTHONPATH", ""),
               MPLBACKEND="agg")
    subprocess.run([sys.executable, "-m", "pdoc", "--no-search", "--no-show-source",
                    "--docformat", "numpy", "-o", out, *MODULES], env=env, check=True,
                   cwd=ROOT, timeout=600)
    return sorted(os.path.relpath(os.path.join(d, f), out)
                  for d, _, fs in os.walk(out) for f in fs)


if __name__ == "__main__":
    for f in build(sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "api")):
        print(f)
