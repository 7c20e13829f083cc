"""Exact zero tests beyond the tower of square roots, old and new path interleaved (issue 14,
seventh pass).

    python benchmarks/bench_zero.py                 # rounds 1..4, 2 repetitions, 120 s cap
    python benchmarks/bench_zero.py --rounds 3 --repeat 3 --cap 60

A robot walks from ``(1/3, 2/7)`` towards ``(sqrt 2, sqrt 3 + 1/5)``, stopping at exactly
delta = 1/10 each round, its coordinates canonicalized one by one as the engine does
(``kverify.engine.exact.compact``). After ``r`` rounds two exact zeros are decided, the two
the checker met on the Chapter 5 instance o2-interior: the non-rigid rule at a stop at exactly
delta (``(delta/L)^2 L'^2 - delta^2`` with ``L'^2`` rebuilt) and the orientation of the robot
on its own path (one canonical level down). ``--real`` decides instead the orientation zero recorded from the checker's run
(``benchmarks/data/o2_interior_orient.json``: 160 nodes, 10 canonical-value nodes, 6 square
roots; rebuilt node by node, every divisor's sign decided first as :func:`div` does).
Old = ``KVERIFY_LEGACY=fraction-zero,intern``
(Calcium after the tower), new = this tree. Each measurement is a fresh subprocess killed after
``--cap`` seconds (a C call ignores SIGTERM); it prints CPU seconds (getrusage) and the signs,
which must agree. Read minima of interleaved repetitions (the machine is shared).
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys

SNIPPET = r"""
import resource, sys
from kverify.numbers import Q, sign, sqrt
from kverify.numbers.algebraic import canonical
from kverify.geometry import Point, orient
rounds = int(sys.argv[1])
delta = Q(1, 10)
D = Point(sqrt(Q(2)), sqrt(Q(3)) + Q(1, 5))
p = Point(Q(1, 3), Q(2, 7))
prev = p
for _ in range(rounds):
    v = D - p
    f = delta / sqrt(v.x * v.x + v.y * v.y)
    prev, p = p, Point(canonical(p.x + f * v.x), canonical(p.y + f * v.y))
w = D - prev
L2 = w.x * w.x + w.y * w.y
f = delta / sqrt(L2)
t0 = resource.getrusage(resource.RUSAGE_SELF)
s1 = sign(f * f * (w.x * w.x + w.y * w.y) - delta * delta)   # rebuilt L'^2: a zero
s2 = orient(prev, D, p)                                       # p on its own path: a zero
t1 = resource.getrusage(resource.RUSAGE_SELF)
cpu = (t1.ru_utime + t1.ru_stime) - (t0.ru_utime + t0.ru_stime)
print(f"{cpu:.3f} {s1} {s2}")
"""


REAL = r"""
import json, resource
from gmpy2 import mpq
from kverify.numbers import sign
from kverify.numbers.algebraic import Alg
data = json.load(open("benchmarks/data/o2_interior_orient.json"))
built = []
def operand(v):
    if v is None:
        return None
    if isinstance(v, int):
        return built[v]
    n, d = v.split("/")
    return mpq(int(n), int(d))
for op, a, b, d in data["nodes"]:
    node = Alg(op, operand(a), operand(b), d)
    if op == "div":
        sign(node.b)
    built.append(node)
x = built[-1]
t0 = resource.getrusage(resource.RUSAGE_SELF)
s = sign(x)
t1 = resource.getrusage(resource.RUSAGE_SELF)
print(f"{(t1.ru_utime + t1.ru_stime) - (t0.ru_utime + t0.ru_stime):.3f} {s}")
"""


def _run(tree: str, legacy: str, rounds: int, cap: float) -> str:
    env = dict(os.environ, PYTHONPATH=tree, KVERIFY_LEGACY=legacy)
    code = REAL if rounds < 0 else SNIPPET
    try:
        out = subprocess.run(["timeout", "-s", "KILL", str(cap), sys.executable, "-c", code,
                              str(rounds)], cwd=tree, env=env, capture_output=True, text=True,
                             timeout=cap + 10)
    except subprocess.TimeoutExpired:
        return f"> {cap:g} s (killed)"
    return out.stdout.strip() or f"> {cap:g} s (killed)"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, action="append")
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--cap", type=float, default=120.0)
    ap.add_argument("--real", action="store_true", help="the recorded o2-interior zero only")
    args = ap.parse_args()
    tree = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    for r in ([-1] if args.real else args.rounds or [1, 2, 3, 4]):
        for _ in range(args.repeat):
            old = _run(tree, "fraction-zero,intern", r, args.cap)
            new = _run(tree, "", r, args.cap)
            print(f"{'o2-interior orient' if r < 0 else f'rounds {r}'}: old {old:>22} | new {new:>22}   (CPU s of the two zero tests, signs)",
                  flush=True)


if __name__ == "__main__":
    main()
