"""Start-up: ``kverify classify`` on a small rational file imports nothing it does not use.

Counts modules, never seconds (the timing is ``benchmarks/bench_startup.py``).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
HEAVY = ("numpy", "sympy", "networkx", "matplotlib", "hypothesis", "tqdm", "dask", "PIL")


def _modules_after(tmp_path, code: str) -> set[str]:
    env = dict(os.environ, PYTHONPATH=ROOT)
    r = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                       timeout=900, cwd=str(tmp_path))  # a hang guard only
    assert r.returncode == 0, r.stderr
    return set(json.loads(r.stdout.strip().splitlines()[-1]))


def test_classify_small_file_imports_no_heavy_module(tmp_path):
    cfg = tmp_path / "small.json"
    cfg.write_text(json.dumps({"k": 1, "fixed": [["0", "0"]],
                               "robots": [["1", "0"], ["0", "2"]]}))
    code = ("import sys, json; from kverify.cli import main; "
            f"main(['classify', {str(cfg)!r}, '--json']); "
            "print(json.dumps(sorted({m.split('.')[0] for m in sys.modules})))")
    mods = _modules_after(tmp_path, code)
    assert "kverify" in mods
    assert not mods & set(HEAVY), mods & set(HEAVY)


def test_import_kverify_is_cheap(tmp_path):
    code = ("import sys, json, kverify; kverify.__version__; "
            "print(json.dumps(sorted({m.split('.')[0] for m in sys.modules})))")
    mods = _modules_after(tmp_path, code)
    assert not mods & (set(HEAVY) | {"gmpy2", "flint"})
