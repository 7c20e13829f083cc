"""Sweeps: run an algorithm from every configuration of a small grid under many adversaries.

``kverify sweep --layout 2h --k 1 2 --grid -2:2:1,1:3:1 --out counterexamples/trace`` (the
command is :mod:`kverify.cli.cmd_sweep`; the work is :func:`sweep` over a :class:`SweepSpec`) runs every placement of ``n = k m`` robots on the grid points (those not on fixed points) that
is solvable by Theorem 3.3.1 (not ``I5`` with odd ``k``), under FSYNC, SSYNC and ``--async-seeds``
seeded ASYNC adversaries, and keeps every run that does not end final and stable or that has a
safety finding as a counterexample pair in ``--out`` (``<id>.json`` metadata and
``<id>.trace.json``, the format shared in ``counterexamples/``). A summary is printed as JSON.

Layouts are named fixed-point sets (see :data:`LAYOUTS`).
"""

from __future__ import annotations

import hashlib
import itertools
import json
import shlex
import os
import time
from dataclasses import dataclass
from typing import Any, Iterator

from ..configuration import Configuration
from ..errors import InputError
from ..fileformat import write_json_atomic
from ..geometry import Point, pt
from ..limits import MAX_SWEEP_GRID
from ..symmetry.one_axis_frame import one_axis_class
from .simulation import simulate

__all__ = ["LAYOUTS", "grid_points", "configurations", "sampled", "symmetric_sampled", "sweep",
           "SweepSpec", "KeepSpec"]

LAYOUTS: dict[str, tuple[Point, ...]] = {
    "1": (pt(0, 0),),
    "2h": (pt(-3, 0), pt(3, 0)),
    "2v": (pt(0, 0), pt(0, 6)),
    "2d": (pt(0, 0), pt(6, 3)),
    "3sym": (pt(-3, 0), pt(3, 0), pt(0, 4)),
    "3asym": (pt(-3, 0), pt(3, 0), pt(3, 4)),
    "4sym": (pt(-3, 0), pt(3, 0), pt(-3, 6), pt(3, 6)),
}
"""Fixed-point sets used by the sweeps (rational radii except where noted by ``kverify show``)."""


def grid_points(spec: str) -> list[Point]:
    """``"x0:x1:step,y0:y1:step"`` (inclusive, integers) -> the grid points.

    Raises :class:`~kverify.errors.InputError` (one line, the option named) on a malformed spec,
    a step < 1, or more than :data:`kverify.limits.MAX_SWEEP_GRID` points.

    Examples
    --------
    >>> [p.strs() for p in grid_points("0:1:1,2:2:1")]
    [['0', '2'], ['1', '2']]
    """
    parts = spec.split(",")
    axes = [part.split(":") for part in parts]
    if len(parts) != 2 or any(len(a) != 3 for a in axes) or not all(
            len(v) <= 9 and v.lstrip("-").isdigit() for a in axes for v in a):
        raise InputError(None, "--grid",
                         f"{spec[:60]!r} is not XLO:XHI:STEP,YLO:YHI:STEP (integers)")
    (x0, x1, dx), (y0, y1, dy) = ((int(v) for v in a) for a in axes)
    if dx < 1 or dy < 1:
        raise InputError(None, "--grid", f"{spec!r}: the steps must be at least 1")
    size = max(0, (x1 - x0) // dx + 1) * max(0, (y1 - y0) // dy + 1)
    if size > MAX_SWEEP_GRID:
        raise InputError(None, "--grid", f"{spec!r} has {size} points, more than "
                         f"{MAX_SWEEP_GRID} (kverify.limits.MAX_SWEEP_GRID)")
    return [pt(x, y) for x in range(x0, x1 + 1, dx) for y in range(y0, y1 + 1, dy)]


def configurations(fixed: tuple[Point, ...], k: int, grid: list[Point], n: int | None = None
                   ) -> Iterator[tuple[Configuration, str]]:
    """Every placement of ``n`` (default ``k m``) robots on the grid, with its one-axis class,
    skipping those unsolvable by Theorem 3.3.1 (class I5 with odd k)."""
    n = k * len(fixed) if n is None else n
    cells = [g for g in grid if not any(g == f for f in fixed)]
    for R in itertools.combinations(cells, n):
        c = Configuration(tuple(R), fixed, k)
        cls = one_axis_class(c)
        if cls == "I5" and k % 2 == 1:
            continue
        yield c, cls


def sampled(fixed: tuple[Point, ...], k: int, grid: list[Point], n: int, count: int, seed: int
            ) -> Iterator[tuple[Configuration, str]]:
    """``count`` distinct random solvable placements (seeded), without enumerating them all."""
    import random

    rng = random.Random(seed)
    cells = [g for g in grid if not any(g == f for f in fixed)]
    seen: set[tuple[int, ...]] = set()
    tries = 0
    while len(seen) < count and tries < 50 * count:
        tries += 1
        idx = tuple(sorted(rng.sample(range(len(cells)), n)))
        if idx in seen:
            continue
        c = Configuration(tuple(cells[i] for i in idx), fixed, k)
        cls = one_axis_class(c)
        if cls == "I5" and k % 2 == 1:
            continue
        seen.add(idx)
        yield c, cls


def symmetric_sampled(fixed: tuple[Point, ...], k: int, grid: list[Point], n: int, count: int,
                      seed: int, axis_robots: int = 0) -> Iterator[tuple[Configuration, str]]:
    """Seeded random placements symmetric about the y-axis (``F`` must be symmetric): pairs
    ``(r, phi(r))`` plus ``axis_robots`` robots on the axis. These reach the I3, I4 and I5
    branches of AgreementOneAxis, which random placements almost never do."""
    import random

    from ..symmetry.one_axis_frame import mirror, y_axis_x

    x0 = y_axis_x(fixed)
    rng = random.Random(seed)
    free = [g for g in grid if not any(g == f for f in fixed)]
    right = [g for g in free if g.x > x0]
    axis = [g for g in free if g.x == x0]
    pairs = (n - axis_robots) // 2
    if pairs * 2 + axis_robots != n or pairs > len(right) or axis_robots > len(axis):
        return
    seen: set = set()
    for _ in range(50 * count):
        if len(seen) >= count:
            break
        a = tuple(sorted(rng.sample(range(len(right)), pairs)))
        b = tuple(sorted(rng.sample(range(len(axis)), axis_robots)))
        if (a, b) in seen:
            continue
        robots = [right[i] for i in a] + [mirror(right[i], x0) for i in a] + [axis[i] for i in b]
        if any(any(r == f for f in fixed) for r in robots):
            continue
        c = Configuration(tuple(robots), fixed, k)
        cls = one_axis_class(c)
        if cls == "I5" and k % 2 == 1:
            continue
        seen.add((a, b))
        yield c, cls


def _id(c: Configuration, algorithm: str, sched: str, seed: int) -> str:
    h = hashlib.sha1(json.dumps([[p.strs() for p in c.robots], [p.strs() for p in c.fixed], c.k,
                                 algorithm, sched, seed]).encode()).hexdigest()[:10]
    return f"{algorithm}-{sched}-s{seed}-{h}"


def _claim(algorithm: str) -> str:
    return {"surplus": "thm-3.6.2", "slack": "thm-3.7.5", "kepf": "thm-3.8.3"}.get(
        algorithm, "thm-3.5.10")


def _keep(keep: KeepSpec, c: Configuration, cls: str, algorithm: str, sched: str, seed: int,
          r: Any) -> str:
    fid = _id(c, algorithm, sched, seed)
    tpath = os.path.join(keep.out, f"{fid}.trace.json")
    write_json_atomic(tpath, r.trace)
    kinds = sorted({x["kind"] for x in r.collisions})
    rel = os.path.relpath(tpath)
    meta = {"id": fid, "claim": keep.claim or _claim(algorithm), "kind": "trace",
            "found_by": shlex.join(keep.argv),
            "replay": ["replay", rel, "--json"],
            "expect": {"ok": True, "result.final": r.final, "result.stable": r.stable,
                       "result.stopped": r.stopped},
            "summary": f"{algorithm} under {sched} (seed {seed}) from a {cls} configuration "
                       f"(n={c.n}, m={c.m}, k={c.k}): stopped={r.stopped}, final={r.final}, "
                       f"safety findings={kinds or 'none'}",
            "meaning": keep.meaning or (
                "A run of the algorithm as implemented literally (docs/interpretations.md) that "
                "does not reach a stable final configuration without collision risk. See "
                "docs/findings-engine.md for the investigation of this class of runs.")}
    write_json_atomic(os.path.join(keep.out, f"{fid}.json"), meta)
    return fid


@dataclass(frozen=True)
class SweepSpec:
    """What a sweep runs: the layout, the k values, the grid, the algorithm and the adversaries.

    ``n_extra``: ``n = k m + n_extra`` (negative for AlgoSlack, positive for AlgoSurplus);
    ``sample`` > 0 runs a seeded random sample of that size; ``symmetric`` >= 0 samples
    mirror-symmetric placements with that many robots on the y-axis; ``rigid`` makes every move
    reach its destination; ``random_frames`` draws each robot's frame from the model's family.
    """

    layout: str
    ks: tuple[int, ...]
    grid: tuple[Point, ...]
    algorithm: str = "one-axis"
    async_seeds: int = 5
    max_events: int = 4000
    n_extra: int = 0
    sample: int = 0
    sample_seed: int = 0
    symmetric: int = -1
    rigid: bool = False
    random_frames: bool = True


@dataclass(frozen=True)
class KeepSpec:
    """Where and how failing runs are kept as finding pairs (``<id>.json`` + ``<id>.trace.json``)."""

    out: str
    argv: tuple[str, ...]
    keep_max: int = 20
    claim: str | None = None
    meaning: str | None = None


def sweep(spec: SweepSpec, keep: KeepSpec | None = None) -> dict[str, Any]:
    """Run the sweep and return a summary (see module docstring)."""
    fixed = LAYOUTS[spec.layout]
    runs = [("fsync", 0), ("ssync", 1)] + [("async", s) for s in range(2, 2 + spec.async_seeds)]
    summary: dict[str, Any] = {"layout": spec.layout, "algorithm": spec.algorithm, "configs": 0, "runs": 0,
                               "ok": 0, "failures": {}, "kept": [], "classes": {}}
    t0 = time.perf_counter()
    for k in spec.ks:
        n = k * len(fixed) + spec.n_extra
        grid = list(spec.grid)
        if spec.symmetric >= 0:
            todo = symmetric_sampled(fixed, k, grid, n, spec.sample or 20, spec.sample_seed,
                                     spec.symmetric)
        elif spec.sample:
            todo = sampled(fixed, k, grid, n, spec.sample, spec.sample_seed)
        else:
            todo = configurations(fixed, k, grid, n)
        for c, cls in todo:
            summary["configs"] += 1
            summary["classes"][cls] = summary["classes"].get(cls, 0) + 1
            for sched, seed in runs:
                r = simulate(c, spec.algorithm, scheduler=sched, seed=seed,
                             max_events=spec.max_events, p_reach=1.0 if spec.rigid else 0.5,
                             random_frames=spec.random_frames)
                summary["runs"] += 1
                bound = c.m * c.k * (2 * c.m - 1)
                ep = r.epochs_at_final if r.epochs_at_final is not None else r.epochs
                summary["max_epochs_to_final"] = max(summary.get("max_epochs_to_final", 0), ep)
                summary["epoch_bound_mk(2m-1)"] = bound
                if r.final_at is not None and ep > bound:
                    summary["over_epoch_bound"] = summary.get("over_epoch_bound", 0) + 1
                if r.stable and not r.collisions:
                    summary["ok"] += 1
                    continue
                key = f"{r.stopped}/{'+'.join(sorted({x['kind'] for x in r.collisions})) or '-'}"
                summary["failures"][key] = summary["failures"].get(key, 0) + 1
                if keep is not None and len(summary["kept"]) < keep.keep_max:
                    summary["kept"].append(_keep(keep, c, cls, spec.algorithm, sched, seed, r))
    summary["seconds"] = round(time.perf_counter() - t0, 1)
    return summary

