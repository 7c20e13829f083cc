"""Run the exhaustive small-instance enumerations and write ``docs/exhaustive.md`` (issue 5).

    python benchmarks/exhaustive_report.py [--jobs 2] [--work /tmp/kverify-exhaustive] [--quick]

Every number in the generated document is computed by this script: the counts come from
``kverify.enumerate`` runs (resumed from ``--work`` when a run with the same parameters is
already there), the independent counts from Burnside's lemma, the merged grid classes from
``congruent_images`` witnesses. Findings (disagreements between the thesis's verdict and the
obstruction check) are all written by the runner into ``WORK/<run>/counterexamples/``; for the
repository (``counterexamples/enumerate/``) one representative per signature (model, thesis
class, verdict, theorems, |Aut|) is re-classified and written with ``write_findings``. Run from
the repository root, so that replay paths are relative to it.
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import sys
import time
from typing import Any

from kverify.enumerate.burnside import burnside_count
from kverify.enumerate.convert import placement_record
from kverify.enumerate.lattice import SQUARE, TRIANGULAR, get_lattice
from kverify.enumerate.orderly import Spec, congruent_images, leaves
from kverify.enumerate.summary import command_for, run_name, write_findings
from kverify.enumerate.execution import run
from kverify.enumerate.work import make_spec
from kverify.fileformat import write_text_atomic

# (lattice, s, n, m, ks, symmetric_only[, orientations])
RUNS: list[tuple] = [
    ("square", 3, 1, 1, (1, 2), False), ("square", 3, 2, 1, (1, 2, 3), False),
    ("square", 3, 3, 1, (1, 2, 3), False), ("square", 3, 2, 2, (1, 2), False),
    ("square", 3, 4, 2, (1, 2, 3), False), ("square", 3, 3, 3, (1, 2), False),
    ("square", 4, 2, 1, (1, 2, 3), False), ("square", 4, 3, 1, (1, 2, 3), False),
    ("square", 4, 2, 2, (1, 2), False), ("square", 4, 4, 1, (2, 3, 4), False),
    ("square", 4, 3, 2, (1, 2), False), ("square", 4, 2, 3, (1,), False),
    ("square", 5, 2, 1, (1, 2), False), ("square", 5, 3, 1, (1, 3), False),
    ("square", 5, 2, 2, (1, 2), False),
    ("square", 5, 4, 2, (1, 3), True), ("square", 5, 3, 3, (1, 2), True),
    ("square", 5, 5, 2, (2, 3), True), ("square", 4, 6, 2, (3,), True),
    ("square", 4, 6, 3, (2,), True), ("square", 6, 4, 2, (2,), True),
    ("triangular", 3, 1, 1, (1, 2), False), ("triangular", 3, 2, 1, (1, 2, 3), False),
    ("triangular", 3, 3, 1, (1, 2, 3), False), ("triangular", 3, 2, 2, (1, 2), False),
    ("triangular", 3, 4, 2, (1, 2, 3), False), ("triangular", 3, 3, 3, (1, 2), False),
    ("triangular", 3, 6, 1, (3, 6), False),
    ("triangular", 4, 2, 1, (1, 2), False), ("triangular", 4, 3, 1, (1, 3), False),
    ("triangular", 4, 2, 2, (1, 2), False),
    ("triangular", 5, 4, 2, (1, 2, 3), True), ("triangular", 5, 3, 3, (1, 2), True),
    ("triangular", 4, 6, 2, (3,), True),
]
# the performance target of issue 5: all classes of (4, 2, 2) on 5 x 5. Classified as placed (the
# y-axis models in the enumerated placement only): with every axis placement it costs about 7x
# more CPU (irrational turned copies), more than this shared machine had to spare.
BIG = [("square", 5, 4, 2, (2,), False, False)]
QUICK = [r for r in RUNS if r[1] <= 3]

BURNSIDE_CASES = [(3, 2, 1, False), (4, 2, 1, False), (4, 3, 1, False), (4, 2, 2, False),
                  (5, 2, 1, False), (5, 3, 1, False), (6, 2, 1, False), (3, 2, 2, True),
                  (4, 1, 2, True), (5, 4, 2, False)]


def do_runs(runs: list, work: str, jobs: int) -> list[dict[str, Any]]:
    out = []
    for lattice, s, n, m, ks, sym, *rest in runs:
        for k in ks:
            spec = make_spec(lattice, s, n, m, k, symmetric_only=sym,
                             orientations=rest[0] if rest else True)
            folder = os.path.join(work, run_name(spec) + ("-sym" if sym else ""))
            t = time.perf_counter()
            summary = run(spec, folder, jobs=jobs,
                          resume=os.path.exists(os.path.join(folder, "manifest.json")),
                          progress=False, found_by=command_for(spec))
            summary["folder"] = folder
            print(f"{summary['name']}{' sym' if sym else ''}: {summary['classes']} classes, "
                  f"{summary['disagreements']} disagreements, {time.perf_counter() - t:.1f} s",
                  file=sys.stderr)
            out.append(summary)
    return out


# --------------------------------------------------------------------------- findings

def collect_findings(summaries: list[dict], repo_dir: str) -> list[dict[str, Any]]:
    """Group all disagreements by signature; write one representative each into ``repo_dir``."""
    from kverify.classify import classify_all
    from kverify.fileformat import load, to_dict

    groups: dict[tuple, dict[str, Any]] = {}
    for summ in summaries:
        folder = os.path.join(summ["folder"], "counterexamples")
        if not summ["disagreements"] or not os.path.isdir(folder):
            continue
        spec = summ["spec"]
        for name in sorted(os.listdir(folder)):
            if name.endswith(".config.json") or not name.endswith(".json"):
                continue
            with open(os.path.join(folder, name), encoding="utf-8") as fh:
                meta = json.load(fh)
            th = meta["thesis"]
            model = th["model"]
            sig = (spec["lattice"], model, th["class"], th["verdict"], meta["cells"].get("aut"),
                   spec["k"] % 2, _regime(spec))
            g = groups.setdefault(sig, {"signature": sig, "count": 0, "first": None,
                                        "runs": set()})
            g["count"] += 1
            g["runs"].add(summ["name"])
            if g["first"] is None:
                g["first"] = (spec, meta, model, folder)
    written = []
    for sig, g in sorted(groups.items(), key=lambda kv: str(kv[0])):
        spec, meta, model, folder = g["first"]
        config = load(os.path.join(folder, f"{meta['id']}.config.json"))
        res = classify_all(config, models=[model])["models"][model]
        g["cells"] = {key: meta["cells"][key] for key in ("robots", "fixed", "orientation")}
        if res.get("agree") is not False:  # re-classification must reproduce the disagreement
            g["reproduced"] = False
            written.append(g)
            continue
        rec = {"id": int(meta["id"].rsplit("-c", 1)[1].split("-", 1)[0]),
               "robots": meta["cells"]["robots"], "fixed": meta["cells"]["fixed"],
               "aut": meta["cells"]["aut"],
               "disagree": [{"model": model, "orientation": meta["cells"]["orientation"],
                             "index": _orientation_index(meta["id"]), "config": to_dict(config),
                             "result": res}]}
        g["finding"] = write_findings(spec, [rec], repo_dir, command_for(spec))["ids"][0]
        g["reproduced"] = True
        g["result"] = res
        written.append(g)
    return written


def _orientation_index(fid: str) -> int:
    tail = fid.rsplit("-", 1)[1]
    return int(tail[1:]) if tail.startswith("o") and tail[1:].isdigit() else 0


def _regime(spec: dict[str, Any]) -> str:
    km = spec["k"] * spec["m"]
    return "n=km" if spec["n"] == km else ("n>km" if spec["n"] > km else "n<km")


# --------------------------------------------------------------------------- document

METHOD = """\
## What is enumerated

* **Square grid**: the `s x s` patch is the set of points `(x, y)` with `0 <= x, y < s`
  (integer coordinates, rational path of kverify).
* **Triangular lattice**: points `a (1, 0) + b (1/2, sqrt(3)/2)`; the `s x s` patch is the rhombus
  `0 <= a, b < s` (angle 60 degrees). Coordinates of the configurations handed to the classifier
  are exact elements of Q(sqrt 3); the enumeration itself works on the integer pairs `(a, b)`
  (Eisenstein integers `a + b w`, `w = exp(i pi/3)`). Rotations of order 3 and 6 occur (the
  hexagon around a centre fits in the 3 x 3 rhombus).
* A **placement** is `n` robot points and `m` fixed points of the patch, distinct (unless
  `--allow-on-fixed`: then a robot may stand on a fixed point). `k` does not affect which
  placements are congruent; it only changes the verdicts.
* A **class** is a congruence class: `X ~ Y` when an isometry of the plane (translation, rotation,
  reflection) maps the robots of `X` onto the robots of `Y` and the fixed points onto the fixed
  points (the isometries of Section 4.2, seed line 1131). A class is enumerated when at least one
  of its members lies in the patch. Similar but not congruent placements are different classes
  (fat robots have a unit of length, Chapter 6).
* **Symmetric classes** (`--symmetric-only`) are those with `|Aut(C)| > 1`, where `Aut(C)` is the
  group of isometries mapping `R` to `R` and `F` to `F` (seed line 1131); a configuration with a
  single distinct position has the infinite group O(2) and counts as symmetric.

## Method and proof of correctness

Cells are coded `a s + b`; a placement is the pair `(R, F)` of sorted code tuples, ordered as
Python tuples (robots first). The enumerator accepts a placement `X` iff `X` is the smallest
member of its class among all normalized patch placements, so every class with a member in the
patch is output exactly once (classes partition placements; each finite nonempty set of
placements has one minimum). No set of seen classes is kept: memory is that of one search path.

*Which placements are congruent to `X`.* Let `p != q` be two points of `X` and `d` the squared
distance. An isometry `T` with `T(X)` in the lattice sends `q - p` to a lattice vector `w` of norm
`d`, and `T` is determined by `T(p)`, `w` and its orientation: `T(z) = T(p) + u (z - p)` or
`T(p) + u conj(z - p)` with `u = w conj(v) / d` resp. `u = w v / d` (`v = q - p`, complex
multiplication in `Z[i]` or `Z[w]`). The finitely many `w` of norm `d` (2 orientations each) give
every candidate; a candidate is kept when every image is a lattice point (exact integer
divisibility) and, after translating the image so that its minimum `a` and minimum `b` are 0,
it fits in the patch. `p` is the first point of `X` and `q` the other point whose distance from
`p` has the fewest lattice vectors; on
the square lattice, when that number is 4 (a *rigid* distance: all vectors of that norm are unit
multiples of `v`), every candidate is a lattice automorphism and grid-minimality (below)
already decides.

*The smallest member is normalized.* Translating a placement by `-(min a, min b)` lowers every
point in the lexicographic order, so it lowers the sorted tuple of robots (or of fixed points if
`n = 0`).

*Pruning is sound.* The patch group `G` (D4 for the square, D2 for the rhombus) maps the patch
onto itself, so the minimum of a class is also minimal in its `G`-orbit. For a group acting on the
cells, lexicographic minimality of a sorted tuple is hereditary: if `S` is minimal then so is `S`
minus its largest element (if `g S' < S'`, inserting `g(max S)` into `g S'` keeps it smaller
than `S`). With robots compared first, `(R, F)` minimal implies `R` minimal and, for `g` in the
stabilizer of `R`, `F` minimal; so the depth-first search (robots first, then fixed points, each
in increasing code order) discards a node as soon as its prefix is not `G`-minimal, and requires
the first fixed point to have `a = 0` when the robots have none (normalization). At a leaf it
checks grid-minimality (`G` and translations) and then congruence-minimality. Minimality for the
full congruence class is *not* hereditary (an isometry may map a prefix but not the whole
placement into the patch), so it is tested at leaves only.

*Classification.* Every class is classified with `kverify.classify.classify_all` under the eight
models. The models whose robots agree on the y-axis (`one-axis`, `fat-one-axis`) are not
invariant under rotations: their classes I1-I5 / J1-J3 are defined by symmetry about the vertical
line through `F_c`, so the same congruence class can be I5 (unsolvable) in one position and I3
(solvable) in another. These two models are classified once per essentially different placement
of the agreed axis: each line of symmetry of `F` (of `C` when `m = 1`) turned upwards, in both
directions, up to the action of `Aut(C)` on directed lines, plus one generic placement in which
no line of symmetry of `F` is vertical (`kverify.enumerate.orient`; exact turned copies,
coordinates in `Q(sqrt |d|^2)`). Their counts below are counts of (class, axis placement)
pairs; `kverify enumerate --as-placed` classifies only the enumerated placement (see
`docs/interpretations.md`, "3.2 One-axis verdicts are not congruence invariants").

*Work split.* The search tree is cut at the smallest depth with at least `4 x chunks` nodes, and
consecutive nodes form chunks. The plan depends only on the run's parameters, never on the
number of workers, so output order (generation order) and `--resume` are deterministic.

*Independent checks (tests).* `tests/test_enumerate_counts.py` pins the counts below and checks
`box`/`grid` modes against Burnside's lemma (cycle-index counts, no enumeration, next section)
and `congruence` mode against brute force (all placements deduplicated with a separate canonical
form built from the isometry invariants `<q - p, x - p>` and `det(q - p, x - p)` over all ordered
pairs). `tests/test_enumerate_lattice.py` turns every congruence and automorphism witness into an
exact Cartesian isometry and applies it to the exact points, and compares `|Aut|` with
`kverify.symmetry.configuration_group`.
"""

BURNSIDE_TEXT = """\
## Independent counts (Burnside's lemma)

Two group actions are counted independently of the enumerator:

* `box`: the patch group `G` acting on the placements inside the patch (no translations);
  `fix(g)` is the number of colourings constant on the cycles of `g` on the cells.
* `grid`: `G` acting on *translation classes* of placements that fit in the patch
  (`g [X] = [g X]`). `[X]` is fixed by `g` iff the symmetry of `X`'s bounding box with the linear
  part of `g` maps `X` onto itself, so `fix(g)` is a sum over box sizes `w x h <= s x s` of the
  invariant placements whose bounding box is exactly that box (inclusion-exclusion over the four
  sides). On the square grid this is the count "up to the grid's symmetries and translations".

`congruence` has no such formula (isometries that are not lattice symmetries, such as the rotation
with `cos = 3/5`, `sin = 4/5`, merge grid classes); it is checked against brute force in the
tests. Enumerated counts (Burnside in brackets, equal in every case):
"""

CONGRUENCE_TEXT = """\
## Congruence versus the grid's symmetries

The grid's symmetries (with translations) identify fewer placements than congruence: `(0,0)-(5,0)`
is congruent to `(0,0)-(3,4)` by a rotation with `cos = 3/5`, `sin = 4/5`, which is not a symmetry
of the square lattice. On the triangular lattice the difference is larger because the rhombus
patch keeps only 4 of the 12 lattice symmetries (the other 8 rotate the rhombus out of itself) and
rotations such as `z -> z (2 + w) / (2 + conj w)` (norm 7) are not lattice symmetries either.
The merged pairs below are computed from `congruent_images` witnesses (a grid class that is not
the minimum of its congruence class, and the smaller congruent placement it maps to):
"""


def burnside_table() -> list[str]:
    lines = ["| lattice | s | n | m | on fixed | box | grid | congruence |", "|---|---|---|---|---|---|---|---|"]
    for lat in (SQUARE, TRIANGULAR):
        for s, n, m, on in BURNSIDE_CASES:
            counts = []
            for mode in ("box", "grid", "congruence"):
                c = sum(1 for _ in leaves(Spec(lat, s, n, m, mode, on)))
                b = burnside_count(lat, s, n, m, mode, on) if mode != "congruence" else None
                if b is not None and b != c:
                    raise SystemExit(f"Burnside mismatch {lat.name} {s} {n} {m} {mode}: {c} {b}")
                counts.append(f"{c} ({b})" if b is not None else str(c))
            lines.append(f"| {lat.name} | {s} | {n} | {m} | {'yes' if on else 'no'} | "
                         + " | ".join(counts) + " |")
    return lines


def merged_examples() -> list[str]:
    from kverify.numbers import to_str

    lines = []
    for lat, s, n, m in [(SQUARE, 4, 2, 1), (SQUARE, 5, 2, 1), (SQUARE, 6, 2, 1),
                         (TRIANGULAR, 3, 2, 1)]:
        grid = Spec(lat, s, n, m, "grid")
        cong = Spec(lat, s, n, m, "congruence")
        kept = set(leaves(cong))
        lost = [x for x in leaves(grid) if x not in kept]
        lines.append(f"* {lat.name} {s}x{s}, n = {n}, m = {m}: {len(kept) + len(lost)} grid "
                     f"classes, {len(kept)} congruence classes ({len(lost)} merged)")
        for x in lost[:3]:
            y, g, p, p2 = min((t for t in congruent_images(x, cong) if t[0] < x),
                              key=lambda t: t[0])
            iso = g.to_isometry(lat, p, p2)
            kind = "reflection" if g.reflect else "rotation"
            lines.append(f"  * {placement_record(x, cong)} ~ {placement_record(y, cong)}: "
                         f"{kind} with matrix ({to_str(iso.a)}, {to_str(iso.b)}; "
                         f"{to_str(iso.c)}, {to_str(iso.d)})"
                         f"{'' if not g.is_lattice_automorphism(lat) else ' (a lattice symmetry outside the patch group)'}")
    return lines


SPEED_TEXT = """## Speed of the classification (issue 17)

Classifying a class took about 10 ms (86-96 classes per CPU second): `classify_all` ran once for
the models without an agreed axis and once more on each exactly turned copy for every y-axis
placement (about 6 calls per class on 4 x 4, n = 2, m = 2), and each call also computed the sets
U1, U2, U4 and every JSON witness, which the runner dropped: the no-axis facts, `Aut(C)` and
`Aut(F)` six times per class. `kverify.enumerate.work._classify_fast` (the default classifier
only; `KVERIFY_LEGACY=classify` selects the old path) keeps exactly the same records:

* only what a record keeps is computed (`kverify.classify.core.classify_summaries`: class,
  verdict, theorems, agree); the no-axis facts and both groups once per class;
* the y-axis placements are read off the enumerated placement with integers
  (`kverify.enumerate.orient.axis_facts`): the placement turned so that the axis direction `d`
  points up, scaled by `|d|` (no square root), gives the classes I1-I5, `F_y`, `R_y` and the
  reflection as a permutation, all invariant under similarities; the Chapter 6 preconditions
  (distances) are those of the enumerated placement, which is congruent to every turned copy;
* the obstruction's decision is memoized on what it reads (n, m, k and the group as a set of
  permutations);
* a class in which some model disagrees with the obstruction check is redone on the old path,
  so its disagreement record carries the full result and the exactly turned configuration;
* short cyclic words are encoded without numpy; the chunk log is flushed per chunk and fsynced
  every 5 s and at the end (`kverify.enumerate.execution.SYNC_SECONDS`) instead of once per chunk.

`tests/test_enumerate_fast.py` compares both paths record by record on six instances (among
them 12 disagreements and the triangular lattice) and the runner's output files.

### The keyed path (issue 17, third pass)

After the first pass the cost was spread thin (split measured on the 771 classes: the exact
`Aut(C)` of the symmetry engine about 17 %, the no-axis facts and the verdicts of the six
models without an agreed axis about 15 %, the y-axis placements about 60 %, enumeration about
10 %). What a record keeps of a model (class, verdict, theorems, agree) is a function of a few
combinatorial facts, not of coordinates, and on the square lattice all of them are integer
arithmetic on the cells. `kverify.enumerate.keyed.classify_keyed` (the default on the square
lattice; `KVERIFY_LEGACY=keyed` selects the first pass, `KVERIFY_LEGACY=classify` the old path):

* `Aut(C)` once per class: the lattice maps of `orderly.automorphisms` (exact, integer), the
  same call that gives the record's `aut` (it was computed three times per class: `aut_order`,
  and twice for the axis directions); `Aut(F)` once per fixed-point set (117 on 4 x 4);
* the models without an agreed axis read `(n, m, k)`, the class of `F`, `|Aut(F)|` and its
  rotation order, for every line of symmetry of `F` through a fixed point and every line of
  symmetry of `R u F` the fixed points and robots on it, `Aut(C)` as a set of permutations
  (the obstruction) and the failed Chapter 6 preconditions (squared distances: lattice norms).
  That tuple is the *key*; the first class with a key is classified by the exact engine
  (`classify_summaries` on the exact configuration), every other class with the key reuses
  its summaries: 771 classes have 39 keys;
* each y-axis placement reads `(n, m, k)`, I1-I5, `F_y`, `R_y`, the reflection in the axis as
  a permutation (`orient.axis_classes`, integers) and the preconditions: 47 keys for the 3,714
  placements; the directions of the placements are memoized on `F` and the linear parts of
  `Aut(C)` in lowest terms (194 entries);
* with `--as-placed` the y-axis models are classified with the others on the enumerated
  placement, and their one-axis facts join that key;
* a class where some model disagrees with the obstruction check is redone on the old path
  (full result, exactly turned copy), as before; other lattices (Q(sqrt 3)) take the first pass.

The key holds every input the verdict functions read for these four fields (their witnesses
read coordinates, and are not kept). Tests (`tests/test_enumerate_fast.py`): the records of
the keyed path with cold memos, with warm memos (every key a hit), of the first pass and of
the old path are identical on ten instances (among them `--as-placed`, robots on fixed
points, 12 disagreements, a fat and lights model set, grid mode with `--symmetric-only`, no
robots, the triangular lattice); the integer key
equals the one computed by the exact symmetry engine (`configuration_group`, `fixed_group`,
`no_axis_facts`, `aut_group`, `fat.preconditions`) for every class of five instances; the
memoized directions equal `lattice_axis_directions`. Dropping the one-axis facts from the
`--as-placed` key makes the record test fail (checked). Smaller changes: the run spec's
`Spec` (its patch group) is built once per process instead of once per chunk; the runner's
`summary.Aggregator` counts flat `(model, class, verdict, agree)` tuples while streaming and
builds the nested tables once (on 33,417 classes the parent's `_finish` went from 7.9 to 5.3
CPU s, `summary.json` identical; a test compares it with counting result by result).

`python benchmarks/bench_perf.py --base /tmp/perf-base --only enumerate` (`git worktree add
/tmp/perf-base d33f99f`) measures old and new in one run, interleaved, each in a fresh process
(`kverify enumerate --grid 4 --robots 2 --fixed 2 --k 1`, all 771 classes, all models, every
y-axis placement; CPU seconds of `run_chunk` over every chunk of the plan):

| `kverify enumerate --grid 4 --robots 2 --fixed 2 --k 1`, 771 classes | old (d33f99f) | keyed (this pass) |
|---|---|---|
| CPU s, min of 3 interleaved runs (median) | 8.10 (9.51) | 0.33 (0.40) |
| classes per CPU second, best run | 95 | 2,368 |
| peak resident memory of the process | 64 MB | 47 MB |
| records (sha256 of the JSON of all records) | 3a71831f8d5564ab | 3a71831f8d5564ab (identical) |

**24.9x fewer CPU seconds** (median 24.1x), measured 17 December 2026 16:39-16:40 UTC at load
average 9.8-10.7 on the 2-core machine (other agents' runs), old and new interleaved in the
same run, each in a fresh process (`benchmarks/results/issue17_pass3_enumerate.txt`). Other
runs of this pass, each interleaved with d33f99f: 29.4x (11.06 against 0.38 s, load 10),
21.9x (8.11 against 0.37 s, load 10.5-11.7), 17.2x (7.57 against 0.44 s, load 2-4, before the
last changes). The old code's CPU time swings by 2x with the load (5.6 to 11.5 s today), the
new one's less (0.33-0.56 s), so the ratio moves with the load; every run was above the
issue's 10x and 1,000 classes per CPU second. Against the first pass in the same tree
(`bench_perf.py --legacy keyed`, which keeps this pass's shared `Aut(C)` and cached spec, so it
is faster than the first pass was): 3.5x (1.63 against 0.46 s, median 3.3x, load 10.7-10.9).
The first pass had measured 6.9x against d33f99f (1.58 against 10.95 s, load 9-11).

The command itself, old tree and this branch one after the other (`--out` fresh, `--json`):
`classes.jsonl` byte-identical (sha256 `73531eb42750925a`); `timing.classes_per_cpu_second`
69.7 (old: 11.06 CPU s in the workers) against 1,933 (0.40 CPU s); wall 23.6 s against 0.99 s.

### `--jobs` and Dask scaling (issue 17, second pass)

`python benchmarks/bench_enumerate_scaling.py` runs `kverify enumerate --grid 4 --robots 2
--fixed 2 --k 1` (771 classes, all models, every y-axis placement; `kverify.enumerate.execution.run`)
with `--jobs 1`, `--jobs 2` and a Dask `LocalCluster` of 2 single-threaded worker processes
(`--dask ADDRESS`), interleaved, each into a fresh folder; CPU seconds = the parent's plus the
workers' (`getrusage` of the children for the pool, the workers' own `cpu_seconds` for Dask).
`classes.jsonl` was byte-identical in every run (sha256 `73531eb42750925a`).

What was slow: the plan cuts the run into 256 chunks of about 3 classes (about 5 ms of work each),
and every chunk was one task: one Dask task per chunk (the scheduler's per-task cost and the
client's result handling exceeded the work: the Dask run spent 2-3x the CPU seconds of
`--jobs 1`), one pickled round trip per chunk to a pool worker. Now the chunks go to Dask
workers in batches (`kverify.enumerate.execution.batches`: about 8 tasks per worker,
`work.run_chunks`); the plan, the chunk log and the output files are unchanged (a run folder
made before resumes). The pool was batched the same way first, and measured no better (second
table): it keeps one task per chunk.

Measured 17 December 2026, 12:55-13:00 UTC, at load average 9.6-14 on the 2-core machine (other
agents' test suites): wall times are inflated 5-10x and say nothing about an idle machine; the
CPU seconds are the useful figure. Old = the tree before (cc18150), new = this branch with pool
and Dask batched, interleaved old/new/old/new, one run of each setting per round
(`benchmarks/results/issue17_pass2_enumerate.txt`):

| setting | old: wall s (two rounds) | old: CPU s | new: wall s | new: CPU s |
|---|---|---|---|---|
| `--jobs 1` | 14.7, 15.6 | 1.64, 2.29 | 19.5, 13.1 | 2.33, 1.94 |
| `--jobs 2` | 12.1, 11.0 | 2.04, 2.26 | 13.9, 10.2 | 2.30, 1.97 |
| Dask, 2 local workers | 31.1, 30.2 | 5.31, 5.70 | 19.7, 19.3 | 3.47, 3.59 |

A second interleaved round, 13:26-13:28 UTC at load 5.3-9.9 (new = pool and Dask batched):

| setting | old: wall s | old: CPU s | new: wall s | new: CPU s |
|---|---|---|---|---|
| `--jobs 1` | 5.36, 4.26 | 2.25, 1.77 | 5.90, 3.99 | 1.98, 1.98 |
| `--jobs 2` | 3.83, 2.02 | 2.41, 1.41 | 6.87, 5.10 | 2.35, 1.81 |
| Dask, 2 local workers | 14.6, 12.3 | 5.25, 3.83 | 6.06, 7.97 | 2.43, 2.59 |

Dask: 2x less wall time and 1.5-2x fewer CPU seconds in both rounds (kept). The batched pool
was slower than the old pool in this round (5.1-6.9 s against 2.0-3.8 s; a batch of 16 chunks
holds its results until its last chunk, a possible reason), so the pool went back to one task per chunk.

Earlier the same day at load 3.5-5.6 (old code, `--chunks 256` / `16` = the plan's target):
`--jobs 1` 3.7 s wall, 1.5 CPU s (508 classes per CPU second); `--jobs 2` 4.2-5.1 s (0.87x);
Dask 6.5-13.3 s (0.56x); with 16 chunks `--jobs 1` 2.1 s, `--jobs 2` 3.0 s, Dask 4.1 s. With both batched, at load 7.5-9.5:
`--jobs 2` 1.41x over `--jobs 1` (5.7 s against 8.0 s wall), Dask equal to `--jobs 1` (8.1 s).

**Not reached / not measurable here:** the issue's `--jobs 2` >= 1.7x over `--jobs 1` and
"Dask not slower than `--jobs 2`" need an idle machine; this instance is also only about 1.5 CPU
seconds of work, so the start of the pool (fork) or of the Dask client, and the parent's serial
part (writing `classes.jsonl` and the summary: about 1.4 of 17.7 profiled seconds) bound the
speedup. The Dask overhead dropped by about a third of its CPU seconds (5.3-5.7 to 3.5-3.6) and
its wall time by a third to a half; whether Dask is slower than `--jobs 2` is within the noise
of this machine (6-20 s against 2-14 s). Classes per CPU second of the
classification itself are unchanged by this pass (330-560 at this load; see the table above
for the 6.9x of the first pass; the 10x / 1,000 per CPU second target is not reached).

#### Third pass (keyed classification), measured

`python benchmarks/bench_enumerate_scaling.py` again after the keyed path, 17 December 2026,
load average 9-12.8 on the 2-core machine (about ten other processes: a 2-process run gets no
more than its share, so this is **not** the idle-machine measurement the issue asks for).
4 x 4, n = 2, m = 2, k = 1 (771 classes), three interleaved rounds, 16:25-16:27 UTC
(`benchmarks/results/issue17_pass3_scaling_g4.txt`): the whole run is now 0.3-0.6 CPU s of
classification, so the pool's fork and the Dask client dominate:

| setting (256 chunks) | wall s (three rounds) | min wall | ratio to `--jobs 1` (min) |
|---|---|---|---|
| `--jobs 1` | 2.33, 1.66, 1.71 | 1.66 | 1 |
| `--jobs 2` | 1.03, 1.78, 3.15 | 1.03 | 1.62x (medians: 0.99x) |
| Dask, 2 local workers | 4.46, 4.50, 3.58 | 3.58 | 0.46x |

With 16 chunks: `--jobs 1` 0.67 s, `--jobs 2` 1.54 s, Dask 1.98 s (minima). A larger instance,
5 x 5, n = 3, m = 2, k = 1 (33,417 classes, `classes.jsonl` identical in every run), two
interleaved rounds 16:40-16:48 UTC (`benchmarks/results/issue17_pass3_scaling_g5n3.txt`;
the rounds before the Aggregator change, 16:27-16:35, are in
`..._g5n3_before_aggregator.txt`: `--jobs 2` 0.81x, Dask 0.69x):

| setting (256 chunks) | wall s | CPU s, all processes | CPU s in the chunks | ratio to `--jobs 1` (min wall) |
|---|---|---|---|---|
| `--jobs 1` | 66.5, 67.4 | 28.8, 29.1 | 18.8, 17.6 | 1 |
| `--jobs 2` | 73.7, 60.4 | 31.7, 28.2 | 15.2, 13.1 | 1.10x |
| Dask, 2 local workers | 79.9, 77.3 | 36.5, 37.7 | 22.1, 22.7 | 0.86x |

What bounds it: with the classification at 1,100-1,900 classes per CPU second, the parent's
serial part is now a third of a run's CPU time (about 10 of 29 CPU s on 33,417 classes: the
chunk log's JSON, reading it back, one sorted JSON line per class for `classes.jsonl`, the
summary), so even an idle machine could not give `--jobs 2` 1.7x on this runner without moving
that work into the workers (not done: the workers would have to write the log and the class
lines). **Not reached:** `--jobs 2` >= 1.7x (measured 1.10x on the large instance and 1.62x by
minima, 0.99x by medians, on the small one, at load 9-13) and Dask not slower than
`--jobs 2` (0.86x and 0.46x of `--jobs 1`, slower than `--jobs 2` in every round here).

#### Fourth pass: the workers encode, the parent appends bytes

The parent's serial part is now moved into the workers (`kverify.enumerate.chunklog`, log
format 2; the files are described in `kverify.enumerate.execution`):

* the worker that ran a chunk also encodes it (`work.run_chunk_encoded`): the `classes.jsonl`
  lines of its records without the digits of their `id` (which depends on the chunks before)
  plus the byte offset where they go, and the chunk's summary counts (`Aggregator.export`);
  the parent appends these bytes to `chunks.log` (one JSON header line per chunk, with a CRC-32
  of the lines), and at the end copies them in chunk order into `classes.jsonl`, writing each
  id in (`chunklog.class_lines`: no JSON per class in the parent) and merging the counts
  (`Aggregator.merge`); `summary.json` and the findings are unchanged (tests);
* pool tasks are batches of consecutive chunks (`POOL_TASKS_PER_WORKER = 16`, at most 2 tasks
  per worker in flight); Dask gets 8 tasks per worker, submitted at once; the parent imports
  the classifier before forking its pool (`work.prepare_worker`);
* a record's `models` is encoded once per combination of summary objects: the keyed path gives
  the classes with one key the same summary objects (`keyed._summary`), and
  `chunklog._models_json` remembers the JSON per combination (about 1,000 for 18,411 classes
  of 5 x 5, n = 3); one `json.JSONEncoder` instead of one per call;
* crash safety as before: an entry is accepted on resume only when its header parses, its
  bytes are all there and their CRC matches (a damaged or partial tail is cut and its chunks
  rerun); `classes.jsonl` is still written to a temporary file and renamed; a run folder of
  format 1 (`chunks.jsonl`) is converted when it is resumed (its chunks kept; tests
  `test_damaged_log_entry_is_cut_and_recomputed`, `test_format_1_folder_is_converted_and_resumed`;
  the plan and its fingerprint are unchanged).

`python benchmarks/bench_enumerate_scaling.py --base /tmp/perf-old` (old = 2edea5f, `git
archive 2edea5f | tar -x -C /tmp/perf-old`) runs old and new interleaved, each run in a fresh
process, 3 rounds, `--jobs 1`, `--jobs 2` and Dask (2 single-threaded worker processes,
restarted before each run: cold memos and imports). Measured 17 December 2026, 18:45-19:14 UTC,
load average 6-14 on the 2-core machine (six agents): wall times are not the idle-machine figure
the issue asks for; parent and worker CPU seconds, bytes and fsyncs do not depend on the load
(except that contention inflates every CPU second by up to ~1.5x; old and new were equally
exposed). Minima of 3 runs (`benchmarks/results/issue17_pass4_scaling.txt`); `bound` =
`T1 / (parent + workers / 2)` with `T1` the CPU seconds of `--jobs 1`: the speedup the split
allows on an idle 2-core machine, counting the workers' extra work (each fills its own memos):

| instance (classes) | setting | parent CPU s old -> new | workers CPU s old -> new | serial fraction old -> new | bound old -> new | wall s (min) old -> new |
|---|---|---|---|---|---|---|
| 4 x 4, n 2, m 2 (771) | `--jobs 1` | 0.38 -> 0.32 | - | 1 | 1 | 1.26 -> 0.39 |
| | `--jobs 2` | 0.24 -> 0.09 | 0.44 -> 0.37 | 0.35 -> 0.19 | 0.82x -> 1.17x | 1.15 -> 0.55 |
| | Dask | 0.20 -> 0.07 | 0.87 -> 0.54 | 0.19 -> 0.12 | 0.59x -> 0.93x | 1.29 -> 0.78 |
| 5 x 5, n 2, m 2 (3,731) | `--jobs 1` | 1.33 -> 1.16 | - | 1 | 1 | 1.86 -> 2.41 |
| | `--jobs 2` | 0.62 -> 0.13 | 1.25 -> 1.26 | 0.33 -> 0.08 | 1.07x -> 1.53x | 2.46 -> 2.20 |
| | Dask | 0.65 -> 0.15 | 2.13 -> 1.50 | 0.22 -> 0.09 | 0.78x -> 1.30x | 3.38 -> 2.15 |
| 5 x 5, n 3, m 2 (33,417) | `--jobs 1` | 13.59 -> 11.93 | - | 1 | 1 | 42.9 -> 26.5 |
| | `--jobs 2` | 5.77 -> 0.35 | 10.33 -> 12.60 | 0.34 -> 0.03 | 1.24x -> 1.79x | 56.3 -> 20.9 |
| | Dask | 7.07 -> 0.38 | 19.78 -> 16.06 | 0.26 -> 0.02 | 0.80x -> 1.42x | 73.6 -> 23.1 |

Per run of 5 x 5, n = 3: output files 102.5 MB old (48.4 MB `chunks.jsonl`, 54.1 MB
`classes.jsonl`) and 108.3 MB new (`chunks.log` 54.2 MB: the class lines and a header per
chunk); 6,943 write calls by the parent old, 515 new; fsyncs: 5 per run plus one per 5 s of
the run (`SYNC_SECONDS`), the same in old and new (8-20 here, with the load's wall times).
`classes.jsonl` was byte-identical in all 54 runs (sha256 `73531eb42750925a`,
`8342c3e32984967f`, `9cbd3c2e89ccc123`).

What this says: the parent's serial part of a parallel run went from a third of the CPU
seconds to 2-3 % on the large instance (5.8 to 0.35 CPU s, 16.5x) and to 8-19 % on the small
ones, which are now bounded by the workers' own overhead, not by the parent: each worker fills
its own memos (on 4 x 4 the 86 memo misses are 0.1 of 0.27 CPU s, and both workers compute most
of them) and starts its own process. On this load the wall-time ratio `--jobs 2` / `--jobs 1`
(minima) was 1.27x on 5 x 5, n = 3 (old 0.76x), 1.09x on 5 x 5, n = 2 and 0.70x on 4 x 4.

**Measured at a low load** (load average 1.2-2.3, after the session's other work stopped;
`python benchmarks/bench_enumerate_scaling.py --base <2edea5f> --instance 5,3,2,1 --repeat 2
--dask-no-profile`, `benchmarks/results/issue17_pass4_scaling_idle_5x5n3.txt`), 5 x 5, n = 3
(33,417 classes), minimum (median) wall seconds, new code: `--jobs 1` 9.50 (10.75), `--jobs 2`
5.80 (6.42), Dask with 2 local workers cold 6.16 (7.28), warm 5.68 (6.80). So `--jobs 2` is
**1.64x** over `--jobs 1` (1.67x by medians; old code 1.27x), just short of the 1.7x target;
a warm Dask cluster is not slower than `--jobs 2` (1.67x), a cold one is 6 % slower (1.54x).
Old/new at equal settings: 1.52x (`--jobs 1`), 1.97x (`--jobs 2`), 2.44x (warm Dask);
`classes.jsonl` identical in all 16 runs.

**Not reached (or not measurable here):** `--jobs 2` >= 1.7x over `--jobs 1` needs an idle
machine to measure; by the CPU split it is within reach on 5 x 5, n = 3 (bound 1.79x) and not on
4 x 4 (bound 1.17x: a run of 0.3 CPU seconds, a third of it memo misses that every worker
repeats) or 5 x 5, n = 2 (bound 1.53x). Dask: its parent is as light as the pool's (0.07-0.38
CPU s), but its workers spent 1.2-1.5x the CPU seconds of the pool's workers (fresh processes
that import and fill their memos in every run; and a chunk's CPU seconds are its process's,
which include Dask's own threads: 13.7 against 10.9 s on 5 x 5, n = 3; see the A/B below),
so a cold Dask
cluster is not yet "not slower than `--jobs 2`" by the CPU split (bound 1.42x against 1.79x);
its minimum wall times were within the noise of the pool's (23.1 against 20.9 s, 2.15 against
2.20 s, 0.78 against 0.55 s).

A second run, new tree only, 19:13-19:19 UTC at load 5-10
(`benchmarks/results/issue17_pass4_scaling_dask_warm.txt`), adds `daskw`: the same Dask
workers right after the cold run, not restarted (a cluster kept between runs: its imports and
memos warm). Minima of 3 runs; at this load the two workers of a parallel run were slowed by
contention more than one process (the pool's workers took 1.4x the CPU seconds of `--jobs 1`
on 5 x 5, n = 2, against 1.09x in the first run), so the bounds are lower than above:

| instance | setting | parent CPU s | workers CPU s | bound | wall s (min) |
|---|---|---|---|---|---|
| 4 x 4, n 2, m 2 | `--jobs 1` | 0.42 | - | 1 | 1.28 |
| | `--jobs 2` | 0.14 | 0.44 | 1.17x | 1.65 |
| | Dask, cold | 0.09 | 0.67 | 0.99x | 1.37 |
| | Dask, warm | 0.10 | 0.42 | 1.37x | 1.11 |
| 5 x 5, n 2, m 2 | `--jobs 1` | 1.37 | - | 1 | 6.27 |
| | `--jobs 2` | 0.17 | 1.93 | 1.21x | 5.85 |
| | Dask, cold | 0.23 | 2.28 | 1.00x | 5.78 |
| | Dask, warm | 0.20 | 1.80 | 1.25x | 5.01 |

A kept (warm) cluster is not slower than `--jobs 2` by the CPU split and by the minimum wall
times here; a restarted (cold) one pays each worker's imports and memo misses again. Part of
the Dask workers' extra CPU is Dask's own sampling profiler (a thread that samples the task's
stack every 10 ms): in an interleaved A/B on one worker, all 255 chunks of 5 x 5, n = 2, m = 2
in one task, four runs each, the worker process took 1.43-1.83 CPU s with the profiler and
1.22-1.72 without (minima 1.43 and 1.22), the task's own thread 1.29-1.59 and 1.19-1.54. For
long runs, start the workers with `DASK_DISTRIBUTED__WORKER__PROFILE__ENABLED=False`
(`bench_enumerate_scaling.py --dask-no-profile` measures that). Its run on 5 x 5, n = 2,
m = 2, 19:19-19:24 UTC at load 7-9 (`benchmarks/results/issue17_pass4_scaling_dask_noprofile.txt`,
minima of 3): bounds `--jobs 2` 1.50x, Dask cold 1.15x, Dask warm 1.46x; wall `--jobs 1`
3.82 s, `--jobs 2` 4.29 s, Dask cold 5.15 s, warm 4.19 s.
"""


def run_tables(summaries: list[dict]) -> list[str]:
    lines = ["## Runs", "",
             "`classes` = congruence classes reported (with *sym*: those with |Aut| > 1 only; "
             "`enumerated` = all classes), `disagree` = (class, model) pairs with "
             "`agree == false`. CPU seconds are summed over the workers' chunks (the machine was "
             "shared, so wall times say little); the runs were resumed from `--work` when the "
             "report was regenerated.", "",
             "| run | sym only | enumerated | classes | order of Aut: count | disagree | "
             "worker CPU s | classes / CPU s |", "|---|---|---|---|---|---|---|---|"]
    for s in summaries:
        t = s["timing"]
        lines.append(f"| {s['name']} | {'yes' if s['spec']['symmetric_only'] else 'no'} | "
                     f"{s['enumerated']} | {s['classes']} | "
                     + ", ".join(f"{k}: {v}" for k, v in s["by_aut"].items())
                     + f" | {s['disagreements']} | {t['cpu_seconds']} | "
                       f"{t.get('classes_per_cpu_second')} |")
    lines += ["", "## Counts per model, class and verdict", "",
              "One line per run and model: `class: verdict count, ...`; `agree/disagree/unknown` "
              "counts the comparison with the obstruction check (`unknown` = the classifier "
              "reports `agree: null`, e.g. asymmetric or open cases).", ""]
    for s in summaries:
        lines.append(f"### {s['name']}{' (symmetric only)' if s['spec']['symmetric_only'] else ''}"
                     f"{'' if s['spec'].get('orientations', True) else ' (y-axis models as placed)'}")
        lines.append("")
        for model, classes in s["by_model"].items():
            cells = "; ".join(f"{cls}: " + ", ".join(f"{v} {c}" for v, c in cell.items())
                              for cls, cell in classes.items())
            a = s["agreement"].get(model, {})
            lines.append(f"* {model}: {cells} (agree {a.get('agree', 0)}, disagree "
                         f"{a.get('disagree', 0)}, unknown {a.get('unknown', 0)})")
        lines.append("")
    return lines


def findings_section(groups: list[dict], summaries: list[dict]) -> list[str]:
    total = sum(s["disagreements"] for s in summaries)
    lines = ["## Findings", ""]
    if not total:
        return lines + ["No disagreement between the thesis's verdicts and the obstruction check "
                        "in any run above (every `agree` is true or null).", ""]
    lines += [f"{total} disagreements in total, in {len(groups)} signatures (lattice, model, "
              "thesis class, verdict, |Aut|, parity of k, regime). Every disagreement is "
              "written by the runner to `WORK/<run>/counterexamples/`; one representative per "
              "signature is re-classified and committed in `counterexamples/enumerate/` (replay: "
              "`kverify classify <config> --json`).", ""]
    for g in groups:
        lat, model, cls, verdict, aut, kpar, regime = g["signature"]
        lines.append(f"### {model}: thesis says {verdict} (class {cls}), |Aut| = {aut}, "
                     f"{lat}, k {'odd' if kpar else 'even'}, {regime}")
        lines.append("")
        lines.append(f"* occurrences: {g['count']} in runs {', '.join(sorted(g['runs']))}")
        if not g.get("reproduced"):
            lines.append("* the representative did NOT reproduce on re-classification "
                         "(classifier changed between the run and the report?)")
        else:
            res = g["result"]
            ob = res.get("obstruction") or {}
            lines.append(f"* representative: `counterexamples/enumerate/{g['finding']}.json` "
                         f"(lattice cells {g['cells']['robots']} robots, {g['cells']['fixed']} "
                         f"fixed points, y-axis placement `{g['cells']['orientation']}`)")
            lines.append(f"* thesis: {res.get('verdict')} by {res.get('theorems')}; reason: "
                         f"{res.get('reason')}")
            lines.append(f"* obstruction check: found = {ob.get('found')}; "
                         f"{ob.get('argument')}")
        lines.append("")
    return lines


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--work", default="/tmp/kverify-exhaustive")
    ap.add_argument("--quick", action="store_true", help="only the 3 x 3 runs")
    ap.add_argument("--no-big", action="store_true", help="leave out all classes of (4, 2, 2) "
                                                            "on 5 x 5")
    ap.add_argument("--big-oriented", action="store_true",
                    help="also (4, 2, 2) on 5 x 5 with every y-axis placement (long)")
    ap.add_argument("--out", default="docs/exhaustive.md")
    ap.add_argument("--findings", default=os.path.join("counterexamples", "enumerate"))
    args = ap.parse_args()
    t0 = time.perf_counter()
    runs = QUICK if args.quick else RUNS + ([] if args.no_big else BIG)
    if args.big_oriented and not args.quick:
        runs.append(("square", 5, 4, 2, (2,), False, True))
    summaries = do_runs(runs, args.work, args.jobs)
    groups = collect_findings(summaries, args.findings)
    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    doc = ["# Exhaustive small-instance checking (issue 5)", "",
           f"Generated by `python benchmarks/exhaustive_report.py` on {now} "
           f"({time.perf_counter() - t0:.0f} s, `--jobs {args.jobs}`); do not edit by hand. "
           "Reproduce one run with the `kverify enumerate` command in its findings' `found_by`, "
           "e.g. `kverify enumerate --grid 5 --robots 4 --fixed 2 --k 2 --jobs 2 --json`.", "",
           METHOD, BURNSIDE_TEXT, *burnside_table(), "", CONGRUENCE_TEXT, *merged_examples(), ""]
    doc += [SPEED_TEXT]
    doc += run_tables(summaries)
    doc += findings_section(groups, summaries)
    write_text_atomic(args.out, "\n".join(doc).rstrip() + "\n")
    print(f"wrote {args.out}: {len(summaries)} runs, {len(groups)} finding signatures",
          file=sys.stderr)


if __name__ == "__main__":
    main()
