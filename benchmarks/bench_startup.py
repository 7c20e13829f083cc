"""Benchmark: the start-up cost of ``kverify classify`` on a small rational file.

Compares, as the median of ``--repeat`` fresh interpreter runs (wall clock):

* ``python -c pass`` (the interpreter alone);
* ``python -c "import gmpy2, flint"`` (the exact-arithmetic libraries every command needs: the
  floor of any kverify command);
* ``python -m kverify classify SMALL.json`` (2 robots, 1 fixed point, rational);
* ``python -m kverify --help``.

and lists the heavy modules ``kverify classify`` must not import (numpy, sympy, networkx,
matplotlib, hypothesis, tqdm): ``python -X importtime`` of the classify run. The target of issue
18 is classify within 3x the gmpy2+flint floor. Run from the repository root::

    python benchmarks/bench_startup.py [--repeat 7] [--json]

The machine's load moves every number; the ratio is what to compare.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

# BENCH_ROOT: measure another checkout (e.g. the commit before a change)
ROOT = os.environ.get("BENCH_ROOT") or os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SMALL = {"k": 1, "fixed": [["0", "0"]], "robots": [["1", "0"], ["0", "2"]]}
HEAVY = ("numpy", "sympy", "networkx", "matplotlib", "hypothesis", "tqdm", "dask", "PIL")


def _time(argv: list[str], repeat: int, env: dict, cwd: str) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        subprocess.run(argv, env=env, check=True, stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL, timeout=120, cwd=cwd)
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def heavy_imports(path: str, env: dict) -> list[str]:
    """Top-level packages among :data:`HEAVY` that ``kverify classify`` imports."""
    r = subprocess.run([sys.executable, "-X", "importtime", "-m", "kverify", "classify", path],
                       env=env, capture_output=True, text=True, timeout=120, check=True,
                       cwd=os.path.dirname(path))
    seen = set()
    for line in r.stderr.splitlines():
        if "|" in line:
            mod = line.rsplit("|", 1)[1].strip().split(".")[0]
            if mod in HEAVY:
                seen.add(mod)
    return sorted(seen)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repeat", type=int, default=7)
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    env = dict(os.environ, PYTHONPATH=ROOT + os.pathsep + os.environ.get("PYTHONPATH", ""))
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "small.json")
        with open(path, "w", encoding="utf-8") as fh:
            json.dump(SMALL, fh)
        py = sys.executable
        # warm the byte-code caches once
        subprocess.run([py, "-m", "kverify", "classify", path], env=env, check=True,
                       stdout=subprocess.DEVNULL, timeout=120, cwd=d)
        res = {"pass": _time([py, "-c", "pass"], a.repeat, env, d),
               "gmpy2+flint": _time([py, "-c", "import gmpy2, flint"], a.repeat, env, d),
               "classify": _time([py, "-m", "kverify", "classify", path], a.repeat, env, d),
               "help": _time([py, "-m", "kverify", "--help"], a.repeat, env, d)}
        res["ratio_classify_to_floor"] = round(res["classify"] / res["gmpy2+flint"], 2)
        res["heavy_imports"] = heavy_imports(path, env)
    if a.json:
        print(json.dumps({k: (round(v, 4) if isinstance(v, float) else v)
                          for k, v in res.items()}, indent=2))
        return
    for key in ("pass", "gmpy2+flint", "classify", "help"):
        print(f"{key:>12}: {res[key] * 1000:8.1f} ms (median of {a.repeat})")
    print(f"classify / (gmpy2+flint) = {res['ratio_classify_to_floor']} (target <= 3)")
    print("heavy modules imported by classify: " + (", ".join(res["heavy_imports"]) or "none"))


if __name__ == "__main__":
    main()
