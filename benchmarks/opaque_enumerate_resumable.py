"""Resumable, hard-bounded ``kverify check --enumerate`` for Chapter 5 (issue 14).

``kverify check --enumerate`` keeps no record of finished classes, and a class whose exact
arithmetic sits in one C call (a minimal polynomial in FLINT, docs/modelcheck.md "Chapter 5,
fourth pass") ignores ``--timeout``. This driver checks the same classes
(:func:`kverify.enumerate.instances.enumerated_instances`, ``--as-placed``) with the same work
unit (:func:`kverify.check.batch.check_one`, the record ``check --enumerate`` prints), one
class per child process under a hard kill (``--kill S``), and appends each record to
``OUT.jsonl``: run it again with the same arguments and it continues after the last class.
A killed class is recorded ``incomplete`` (reason ``killed after S s``), never verified.
``--summary`` writes ``OUT.summary.json`` with :func:`kverify.check.batch.summarize` over the
records (and the killed ones counted apart).

Example::

    python benchmarks/opaque_enumerate_resumable.py --robots 3 --fixed 3 --out \\
        counterexamples/opaque/enumerate-rigid/o2-n3m3-fsync-repair-seen --kill 45 \\
        --reading opaque2.counts=assume-seen --summary
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time

CHILD = r"""
import json, sys
import kverify.algorithms  # noqa: F401  (registers the readings)
from kverify.check.batch import check_one
from kverify.fileformat import to_dict
from kverify.enumerate.instances import enumerated_instances
from kverify.models.spec import model_spec
from kverify.numbers import parse_number
from kverify.readings import Readings
a = json.loads(sys.argv[1])
items = dict(enumerated_instances("square", a["grid"], a["robots"], a["fixed"], a["k"],
                                  orient=False))
c = items[a["name"]]
kw = {"model": model_spec(a["model"]), "readings": Readings.parse(a["readings"]),
      "force": False, "delta": parse_number(a["delta"]), "depth": None,
      "max_states": a["max_states"], "timeout": a["timeout"], "max_memory_mb": a["max_memory"],
      "symmetry": True, "compare": True, "liveness": True, "symmetric_adversary": False,
      "strategy": "bfs", "frames": "identity", "progress_measure": True, "solvability": True,
      "algorithm": a["algorithm"], "scheduler": a["scheduler"], "out": a["out"],
      "found_by": a["found_by"]}
print("RECORD " + json.dumps(check_one((a["name"], to_dict(c), kw)), default=str))
"""


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--grid", type=int, default=3)
    p.add_argument("--robots", type=int, required=True)
    p.add_argument("--fixed", type=int, required=True)
    p.add_argument("--k", type=int, default=1)
    p.add_argument("--model", default="opaque-zero-lights")
    p.add_argument("--algorithm", default="opaque-2")
    p.add_argument("--scheduler", default="fsync")
    p.add_argument("--delta", default="1000")
    p.add_argument("--max-states", type=int, default=2000)
    p.add_argument("--timeout", type=float, default=20)
    p.add_argument("--max-memory", type=int, default=1500)
    p.add_argument("--kill", type=float, default=45, help="hard kill of one class (seconds)")
    p.add_argument("--reading", action="append", default=[])
    p.add_argument("--out", required=True, help="folder of counterexample files; OUT.jsonl")
    p.add_argument("--limit", type=int, default=None, help="stop after this many classes")
    p.add_argument("--summary", action="store_true", help="write OUT.summary.json")
    a = p.parse_args(argv)
    from kverify.check.batch import summarize
    from kverify.enumerate.instances import enumerated_instances

    names = [n for n, _ in enumerated_instances("square", a.grid, a.robots, a.fixed, a.k,
                                                 orient=False)]
    log = a.out.rstrip("/") + ".jsonl"
    done: dict[str, dict] = {}
    if os.path.exists(log):
        with open(log) as fh:
            for line in fh:
                if line.strip():
                    r = json.loads(line)
                    done[r["name"]] = r
    os.makedirs(a.out, exist_ok=True)
    found_by = (f"kverify check --enumerate --grid {a.grid} --robots {a.robots} --fixed {a.fixed} "
                f"--k {a.k} --as-placed --model {a.model} --algorithm {a.algorithm} --scheduler "
                f"{a.scheduler} --frames identity --delta {a.delta} --max-states {a.max_states} "
                f"--timeout {a.timeout} " + " ".join(f"--reading {r}" for r in a.reading))
    ran = 0
    for name in names:
        if name in done:
            continue
        if a.limit is not None and ran >= a.limit:
            break
        args = {"grid": a.grid, "robots": a.robots, "fixed": a.fixed, "k": a.k, "name": name,
                "model": a.model, "algorithm": a.algorithm, "scheduler": a.scheduler,
                "delta": a.delta, "max_states": a.max_states, "timeout": a.timeout,
                "max_memory": a.max_memory, "readings": a.reading, "out": a.out,
                "found_by": found_by}
        t0 = time.time()
        try:
            cp = subprocess.run([sys.executable, "-c", CHILD, json.dumps(args)],
                                capture_output=True, text=True, timeout=a.kill)
            line = [x for x in cp.stdout.splitlines() if x.startswith("RECORD ")]
            if line:
                rec = json.loads(line[-1][7:])
            else:
                rec = {"name": name, "outcome": "incomplete", "states": 0,
                       "states_without_reduction": None,
                       "reason": f"child exited {cp.returncode}: {cp.stderr.strip()[-300:]}"}
        except subprocess.TimeoutExpired:   # subprocess.run kills the child (SIGKILL)
            rec = {"name": name, "outcome": "incomplete", "states": 0,
                   "states_without_reduction": None, "reason": f"killed after {a.kill} s"}
        rec.setdefault("seconds", round(time.time() - t0, 2))
        rec.setdefault("thesis", {"verdict": "?", "theorems": [], "class": None})
        with open(log, "a") as fh:
            fh.write(json.dumps(rec, default=str) + "\n")
        done[name] = rec
        ran += 1
        print(f"{len(done)}/{len(names)} {name}: {rec['outcome']} ({rec.get('states')} states, "
              f"{rec['seconds']} s)", flush=True)
    if a.summary:
        recs = [done[n] for n in names if n in done]
        s = summarize(recs)
        s["classes"] = len(names)
        s["killed"] = sum(1 for r in recs if str(r.get("reason", "")).startswith("killed"))
        s["found_by"] = (found_by + " (per class: benchmarks/opaque_enumerate_resumable.py "
                         f"--kill {a.kill})")
        from kverify.fileformat import write_json_atomic
        outcomes = {r.get("outcome") for r in recs}
        s["outcome"] = ("counterexample" if "counterexample" in outcomes else
                        "incomplete" if (outcomes - {"verified"}) or len(recs) < len(names)
                        else "verified")
        code = {"counterexample": 1, "incomplete": 3, "verified": 0}[s["outcome"]]
        # the shape of `kverify check --enumerate --json` (kverify.proofs.render reads "summary")
        write_json_atomic(a.out.rstrip("/") + ".summary.json",
                          {"summary": s, "instances": recs, "exit_code": code})
        print(json.dumps(s["outcomes"]), s["killed"], "killed", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
