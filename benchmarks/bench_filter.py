"""Benchmark of the float filter in front of the exact predicates (kverify.geometry.predicates).

Prints CPU time per call (``time.process_time``; the machine is shared) of ``orient``,
``segments_intersect`` and ``on_segment``: the exact path (``*_exact``) against the filtered one,
on rational and ``Q(sqrt 3)`` inputs, with the filter's hit rate. Then (unless ``--no-check``)
runs the model checker on /tmp/sc/n4.json for ``--seconds`` (default 60; the checker's own
timeout, which bounds the search but not the liveness analysis after it) with and without the
filter (``KVERIFY_NO_FILTER=1`` in a subprocess) and reports states explored and CPU time, and
again with a fixed budget of ``--states`` states (default 6000), the cleaner comparison.

Usage: ``python benchmarks/bench_filter.py [--seconds S] [--states N] [--no-check]``
"""

from __future__ import annotations

import argparse
import json
import os
import random
import subprocess
import sys
import time

from gmpy2 import mpq

from kverify.geometry import predicates as P
from kverify.geometry.point import Point
from kverify.numbers import Alg, Q, sqrt
from kverify.numbers.filter import FILTER_STATS, reset_stats

N4 = {"fixed": [["-4", "0"], ["4", "0"]],
      "robots": [["1", "3"], ["-4", "1"], ["6", "-1"], ["-1", "-5"]], "k": 2}
N4_PATH = "/tmp/sc/n4.json"


def rat(rng: random.Random) -> mpq:
    return mpq(rng.randint(-10**6, 10**6), rng.randint(1, 1000))


def quad(rng: random.Random) -> object:
    return rat(rng) + rat(rng) * sqrt(Q(3))


def point(rng: random.Random, kind: str) -> Point:
    make = rat if kind == "rational" else quad
    return Point(make(rng), make(rng))  # type: ignore[arg-type]


def fresh(p: Point) -> Point:
    """A copy with new Alg objects (no cached enclosure or sign)."""
    def cp(v):
        return Alg(v.op, v.a, v.b, v.d) if isinstance(v, Alg) else v
    return Point(cp(p.x), cp(p.y))


def cases(kind: str, n: int, seed: int = 0) -> dict[str, list[tuple[Point, ...]]]:
    """Inputs: generic triples / quadruples; for ``on_segment`` collinear triples (p on line
    ab, so the orientation is an exact zero) and generic ones."""
    rng = random.Random(seed)
    gen = [tuple(point(rng, kind) for _ in range(4)) for _ in range(n)]
    col = []
    for a, b, _, _ in gen:
        t = mpq(rng.randint(-3, 6), 3)
        col.append((a + (b - a) * t, a, b))
    return {"orient": [g[:3] for g in gen], "segments_intersect": gen,
            "on_segment collinear": col, "on_segment generic": [g[:3] for g in gen]}


def per_call(fn, args: list[tuple[Point, ...]], min_cpu: float = 0.3) -> float:
    """CPU microseconds per call, repeating passes until ``min_cpu`` seconds were spent."""
    calls, t0 = 0, time.process_time()
    while True:
        for a in args:
            fn(*a)
        calls += len(args)
        spent = time.process_time() - t0
        if spent >= min_cpu:
            return spent / calls * 1e6


PAIRS = {"orient": (P.orient_exact, P.orient),
         "segments_intersect": (P.segments_intersect_exact, P.segments_intersect),
         "on_segment collinear": (P.on_segment_exact, P.on_segment),
         "on_segment generic": (P.on_segment_exact, P.on_segment)}


def micro(n: int = 500) -> None:
    print("predicate            inputs     exact us  filtered us (cold)  speed-up  filter hits")
    for kind in ("rational", "Q(sqrt3)"):
        data = cases(kind, n)
        for name, (exact, filtered) in PAIRS.items():
            args = data[name]
            te = per_call(exact, args)
            cold = [tuple(fresh(p) for p in a) for a in args]
            t0 = time.process_time()
            for a in cold:
                filtered(*a)
            tc = (time.process_time() - t0) / len(cold) * 1e6
            reset_stats()
            tf = per_call(filtered, args)
            print(f"{name:20s} {kind:9s} {te:9.2f} {tf:9.2f} ({tc:7.2f})   {te / tf:6.1f}x"
                  f"    {hit_rate()}")


def hit_rate() -> str:
    parts = []
    for key in ("orient", "dot"):
        f, e = FILTER_STATS[key + "_filter"], FILTER_STATS[key + "_exact"]
        e += FILTER_STATS["orient_zero"] if key == "orient" else 0
        q = FILTER_STATS[key + "_rational"]
        if f + e:
            parts.append(f"{key} {100 * f / (f + e):.1f}%")
        if q:
            parts.append(f"{key} all-rational {q}")
    return ", ".join(parts)


DRIVER = """
import json, sys, time
from kverify.fileformat import load
from kverify.check.decide import check_instance
from kverify.numbers.filter import FILTER_STATS, ENABLED
cfg = load(sys.argv[1])
c0 = time.process_time(); w0 = time.time()
budget = {"timeout": float(sys.argv[2])} if sys.argv[3] == "timeout" else {
    "max_states": int(sys.argv[2])}
r = check_instance(cfg, "one-axis", "async", compare=False, **budget)
print(json.dumps({"enabled": ENABLED, "outcome": r.outcome, "states": r.states,
                  "cpu": time.process_time() - c0, "wall": time.time() - w0,
                  "stats": FILTER_STATS}))
"""


def check_run(budget: float, disable: bool, kind: str = "timeout") -> dict:
    env = dict(os.environ)
    env.pop("KVERIFY_NO_FILTER", None)
    if disable:
        env["KVERIFY_NO_FILTER"] = "1"
    out = subprocess.run([sys.executable, "-c", DRIVER, N4_PATH, str(budget), kind], env=env,
                         capture_output=True, text=True, check=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def check(seconds: float, states: int) -> None:
    if not os.path.exists(N4_PATH):
        os.makedirs(os.path.dirname(N4_PATH), exist_ok=True)
        with open(N4_PATH, "w") as fh:
            json.dump(N4, fh)
    print(f"\nkverify check {N4_PATH} --algorithm one-axis --scheduler async "
          f"--timeout {seconds:g} --no-compare")
    for disable in (True, False):
        r = check_run(seconds, disable)
        label = "exact only (KVERIFY_NO_FILTER=1)" if disable else "filtered"
        s = r["stats"]
        hits = {k: s[k + "_filter"] / max(1, s[k + "_filter"] + s[k + "_exact"])
                for k in ("orient", "dot", "compare_dist", "side_of_circle")}
        print(f"{label:34s} outcome {r['outcome']}, states {r['states']}, cpu {r['cpu']:.1f} s,"
              f" wall {r['wall']:.1f} s, states per cpu-s {r['states'] / r['cpu']:.0f}")
        if not disable:
            calls = {k: s[k + "_filter"] + s[k + "_exact"] for k in hits}
            calls["orient"] += s["orient_zero"]
            hits["orient"] = s["orient_filter"] / max(1, calls["orient"])
            print("  filter hit rate: " + ", ".join(
                f"{k} {100 * hits[k]:.1f}% of {calls[k]}" for k in hits))
            print(f"  orient: {s['orient_zero']} zeros proved by equal coordinates, "
                  f"{s['orient_exact']} exact fallbacks, {s['orient_rational']} all-rational")
    print(f"\nsame check with a fixed budget of {states} states (CPU time to explore them)")
    cpu = {}
    for disable in (True, False):
        r = check_run(states, disable, "states")
        cpu[disable] = r["cpu"]
        label = "exact only (KVERIFY_NO_FILTER=1)" if disable else "filtered"
        print(f"{label:34s} states {r['states']}, cpu {r['cpu']:.1f} s")
    print(f"speed-up {cpu[True] / cpu[False]:.2f}x")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=60.0)
    ap.add_argument("--states", type=int, default=6000)
    ap.add_argument("--no-check", action="store_true")
    args = ap.parse_args()
    micro()
    if not args.no_check:
        check(args.seconds, args.states)


if __name__ == "__main__":
    main()
