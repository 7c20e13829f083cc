"""Benchmark the exact number layer and the predicates (prints microseconds per operation).

Run: ``python benchmarks/bench_numbers.py``. Figures vary up to 2x between runs on this machine.
"""

from __future__ import annotations

import random
import time
from fractions import Fraction

from kverify.geometry import Point, compare_angles, line_circle, orient, tangent_points
from kverify.numbers import Q, arb_of, parse_number, sign, sqrt


def per_op(fn, reps: int) -> float:
    start = time.perf_counter()
    fn()
    return (time.perf_counter() - start) / reps * 1e6


def main() -> None:
    rng = random.Random(1)
    N = 20000
    ints = [(rng.randrange(1, 2**20), rng.randrange(1, 2**20)) for _ in range(N)]
    fr = [Fraction(a, b) for a, b in ints]
    mq = [Q(a, b) for a, b in ints]

    def add_mul(xs):
        def run():
            for a, b in zip(xs, xs[1:]):
                a * b + a
        return run

    t_fr = per_op(add_mul(fr), N)
    t_mq = per_op(add_mul(mq), N)
    print(f"rational add+mul   Fraction {t_fr:6.2f} us   mpq {t_mq:6.2f} us   ratio {t_mq/t_fr:.2f}")

    pts = [Point(Q(rng.randrange(-2**20, 2**20)), Q(rng.randrange(-2**20, 2**20)))
           for _ in range(3 * N // 4)]
    triples = list(zip(pts[0::3], pts[1::3], pts[2::3]))
    t_or = per_op(lambda: [orient(a, b, c) for a, b, c in triples], len(triples))
    print(f"orient2d (mpq)     {t_or:6.2f} us")

    r3 = sqrt(Q(3))
    quad = [Q(a, b) + Q(b, a) * r3 for a, b in ints[:2000]]
    t_qadd = per_op(lambda: [x + y for x, y in zip(quad, quad[1:])], len(quad) - 1)
    t_qsign = per_op(lambda: [sign(x - y) for x, y in zip(quad, quad[1:])], len(quad) - 1)
    print(f"Q(sqrt3) build a+b {t_qadd:6.2f} us   sign(x-y) {t_qsign:6.2f} us (arb filter)")

    zeros = [sqrt(Q(2)) * sqrt(Q(n)) - sqrt(Q(2 * n)) for n in (3, 5, 7, 11, 13, 17, 19, 23)]
    t_zero = per_op(lambda: [sign(z) for z in zeros], len(zeros))
    print(f"exact zero sqrt(2)sqrt(n)-sqrt(2n)  {t_zero:6.2f} us per sign (quadratic normal form)")

    nested = [parse_number(f"sqrt({n}+2*sqrt({n-1}))") - 1 - sqrt(Q(n - 1)) for n in
              (3, 4, 6, 8, 11, 12, 14)]
    t_nest = per_op(lambda: [sign(z) for z in nested], len(nested))
    print(f"nested-radical exact zero sqrt(n+2sqrt(n-1))-1-sqrt(n-1)  {t_nest/1000:6.2f} ms per sign")

    # constructions chain: tangent point, then line-circle through it, then orientation
    c, r2 = Point(Q(0), Q(0)), Q(4)
    def chain():
        p = Point(Q(7), Q(3))
        t = tangent_points(p, c, r2)[0]
        q = line_circle(t, Point(Q(1), Q(2)), Point(Q(1), Q(1)), Q(9))[0]
        return orient(p, t, q)
    t_chain = per_op(lambda: [chain() for _ in range(50)], 50)
    print(f"construction chain depth 2 + orientation  {t_chain/1000:6.2f} ms")

    u, v = Point(Q(3), Q(1)), Point(Q(1), Q(5))
    t_ang = per_op(lambda: [compare_angles(u, v, v, u) for _ in range(5000)], 5000)
    print(f"compare_angles (mpq)  {t_ang:6.2f} us")
    x = sqrt(Q(2)) + sqrt(Q(3))
    t_arb = per_op(lambda: [arb_of(x + i, 64) for i in range(2000)], 2000)
    print(f"arb 64-bit evaluation of a small DAG  {t_arb:6.2f} us")


if __name__ == "__main__":
    main()
