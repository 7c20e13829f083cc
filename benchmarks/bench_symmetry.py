"""Benchmark: exact automorphism group of N rational points vs one exact sort of the same points.

Run: ``python benchmarks/bench_symmetry.py [N ...]`` (default 1000 10000 100000).

Times are CPU seconds (``time.process_time``), best of 2-3 runs: the machine is shared.
Inputs: D4-symmetric sets (8 images of N/8 random integer points about the rational centre
(1/3, 2/7)), a near-miss (one coordinate of one point moved by 1/10^9) and a random asymmetric
set. The floor is one exact sort of the same points by (squared distance, exact angle key)
around their centroid using ``mpq``: any method that sorts the points exactly pays it. Also
timed: ``canonical_form`` on small configurations (the enumerator's hot path).
"""

from __future__ import annotations

import random
import sys
import time

from gmpy2 import mpq

from kverify.configuration import Configuration
from kverify.geometry import Point
from kverify.numbers import Q
from kverify.symmetry import automorphism_group, brute_force_group, canonical_form
from kverify.symmetry.automorphisms import angle_key_int


def d4_points(n: int, seed: int = 1) -> list[Point]:
    rnd = random.Random(seed)
    cx, cy = mpq(1, 3), mpq(2, 7)
    seen: set[tuple[int, int]] = set()
    while len(seen) < n // 8:
        x, y = rnd.randint(1, 10 * n), rnd.randint(0, 10 * n)
        if 0 < y < x:
            seen.add((x, y))
    pts = []
    for x, y in sorted(seen):
        for a, b in ((x, y), (-y, x), (-x, -y), (y, -x), (y, x), (-x, y), (-y, -x), (x, -y)):
            pts.append(Point(cx + a, cy + b))
    return pts


def random_points(n: int, seed: int = 2) -> list[Point]:
    rnd = random.Random(seed)
    seen = set()
    while len(seen) < n:
        seen.add((rnd.randint(-10 * n, 10 * n), rnd.randint(-10 * n, 10 * n)))
    return [Point(mpq(x, 3), mpq(y, 7)) for x, y in sorted(seen)]


def exact_sort(points: list[Point]) -> float:
    """One exact sort by (|v|^2, angle key) around the centroid, with mpq: the floor."""
    t = time.process_time()
    n = len(points)
    cx = sum((p.x for p in points), mpq(0)) / n
    cy = sum((p.y for p in points), mpq(0)) / n
    keys = []
    for p in points:
        x, y = p.x - cx, p.y - cy
        keys.append((x * x + y * y, _angle_key(x, y)))
    keys.sort()
    return time.process_time() - t


def _angle_key(x: mpq, y: mpq) -> tuple[int, mpq]:
    if x == 0 and y == 0:
        return (-1, mpq(0))
    if x > 0 and y >= 0:
        return 0, y / x
    if x <= 0 and y > 0:
        return 1, -x / y
    if x < 0 and y <= 0:
        return 2, y / x
    return 3, -x / y


def timed(f, *a):
    """CPU seconds of ``f(*a)`` (process time: robust on a shared, oversubscribed machine)."""
    t = time.process_time()
    r = f(*a)
    return time.process_time() - t, r


def best_of(reps, f, *a):
    runs = [timed(f, *a) for _ in range(reps)]
    return min(t for t, _ in runs), runs[0][1]


def bench_group(n: int) -> None:
    d4 = d4_points(n)
    near = list(d4)
    near[5] = Point(near[5].x + mpq(1, 10 ** 9), near[5].y)
    rnd = random_points(len(d4))
    reps = 3 if n <= 10000 else 2
    floor = min(exact_sort(d4) for _ in range(reps))
    for name, pts in (("D4", d4), ("near-miss", near), ("random", rnd)):
        t, g = best_of(reps, automorphism_group, pts)
        print(f"N={len(pts):>7} {name:>9}: group {t:8.3f} s  (order {g.order}, rotations "
              f"{g.rotation_order})  exact sort {floor:7.3f} s  ratio {t / floor:5.2f}")
    if n <= 1000:
        t, g = timed(brute_force_group, d4)
        print(f"N={len(d4):>7}        D4: brute-force reference {t:.3f} s (order {g.order})")


def d6_points(n: int, seed: int = 4) -> list[Point]:
    """12 images (dihedral group of order 12, exact sqrt(3)) of n/12 random integer points."""
    from kverify.strategies import symmetry_group

    rnd = random.Random(seed)
    group = symmetry_group("dih6")
    pts: dict[Point, None] = {}
    while len(pts) < n:
        p = Point(Q(rnd.randint(1, 50)), Q(rnd.randint(1, 50)))
        images = [g.apply(p) for g in group]
        if len(set(images)) == 12 and not any(q in pts for q in images):
            pts.update(dict.fromkeys(images))
    return list(pts)


def bench_algebraic(sizes=(120, 600, 3000)) -> None:
    for n in sizes:
        pts = d6_points(n)
        t, g = timed(automorphism_group, pts)
        tb, gb = timed(brute_force_group, pts)
        print(f"N={n:>7} D6 (sqrt(3) coordinates, Alg path): group {t:.3f} s, brute force "
              f"{tb:.3f} s (orders {g.order}, {gb.order})")


def bench_canonical(count: int = 20000) -> None:
    rnd = random.Random(3)
    confs = []
    while len(confs) < count:
        pts = {(rnd.randint(0, 9), rnd.randint(0, 9)) for _ in range(6)}
        if len(pts) < 6:
            continue
        pts_l = [Point(Q(x), Q(y)) for x, y in sorted(pts)]
        confs.append(Configuration(robots=tuple(pts_l[:4]), fixed=tuple(pts_l[4:]), k=2))
    t = time.process_time()
    for c in confs:
        canonical_form(c)
    dt = time.process_time() - t
    print(f"canonical_form: {count / dt:,.0f} configurations/s (n=4, m=2, 10x10 grid)")


def main(argv: list[str]) -> None:
    sizes = [int(a) for a in argv] or [1000, 10000, 100000]
    for n in sizes:
        bench_group(n)
    bench_algebraic()
    bench_canonical()


if __name__ == "__main__":
    main(sys.argv[1:])
