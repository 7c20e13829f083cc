"""Work units of an enumeration run: the plan of chunks and the pure function that runs one.

A run is described by a JSON-ready *spec* (lattice, side, n, m, k, mode, filters, classifier).
:func:`plan` cuts the generation tree of :mod:`.orderly` at the smallest depth with enough
nodes and groups consecutive nodes into chunks; it depends on the spec only (never on the number
of workers), so chunk ``i`` means the same work in every run and a resumed run continues exactly.
:func:`run_chunk` is a pure module-level function (picklable for process pools and Dask): it
expands its prefixes, applies the symmetric-only filter and classifies every class.

Examples
--------
>>> sp = make_spec("square", 3, 2, 1, 1, classifier=None)
>>> p = plan(sp, target_chunks=4)
>>> len(p["chunks"]), sum(len(run_chunk(sp, i, c)["records"]) for i, c in enumerate(p["chunks"]))
(4, 23)
"""

from __future__ import annotations

import hashlib
import importlib
import json
import time
from functools import lru_cache
from typing import Any, Callable

from ..errors import InputError, KverifyError
from .convert import placement_record, summarize_model_result, to_configuration
from .lattice import get_lattice
from .orderly import MODES, Spec, automorphisms, expand, prefixes

__all__ = ["make_spec", "spec_object", "plan", "run_chunk", "run_chunk_encoded",
           "run_chunks_encoded", "prepare_worker", "resolve_classifier", "DEFAULT_CLASSIFIER",
           "summarize_model_result"]

DEFAULT_CLASSIFIER = "kverify.classify:classify_all"
_CACHE: dict[str, Callable[..., dict]] = {}


def make_spec(lattice: str, s: int, n: int, m: int, k: int, mode: str = "congruence",
              symmetric_only: bool = False, allow_on_fixed: bool = False,
              classifier: str | None = DEFAULT_CLASSIFIER,
              models: list[str] | None = None, orientations: bool = True) -> dict[str, Any]:
    """The JSON-ready description of a run (validated: InputError names the bad field)."""
    get_lattice(lattice)
    if isinstance(k, bool) or not isinstance(k, int) or k < 1:
        raise InputError(None, "k", f"must be an integer >= 1, got {k!r}")
    if mode not in MODES:
        raise InputError(None, "mode", f"unknown mode {mode!r} (choose from {', '.join(MODES)})")
    spec = {"lattice": lattice, "s": s, "n": n, "m": m, "k": k, "mode": mode,
            "symmetric_only": bool(symmetric_only), "allow_on_fixed": bool(allow_on_fixed),
            "classifier": classifier, "models": list(models) if models else None,
            "orientations": bool(orientations)}
    spec_object(spec)
    return spec


def spec_object(spec: dict[str, Any]) -> Spec:
    """The :class:`~.orderly.Spec` of a run spec (one object per process and spec: it holds
    the patch group, which every chunk would otherwise rebuild)."""
    args = (spec["lattice"], spec["s"], spec["n"], spec["m"], spec["mode"],
            spec["allow_on_fixed"])
    try:
        return _spec_object(*args)
    except TypeError:               # an unhashable field: Spec names it (InputError)
        return Spec(get_lattice(args[0]), *args[1:])


@lru_cache(maxsize=64)
def _spec_object(lattice: str, s: int, n: int, m: int, mode: str, allow_on_fixed: bool) -> Spec:
    return Spec(get_lattice(lattice), s, n, m, mode, allow_on_fixed)


def plan(spec: dict[str, Any], target_chunks: int = 256) -> dict[str, Any]:
    """Cut the tree into about ``target_chunks`` chunks of consecutive prefixes.

    The depth is the smallest one with at least ``4 * target_chunks`` prefixes (or the full
    depth). Returns ``{"depth", "prefixes", "chunks", "fingerprint"}``; ``chunks`` is a list of
    lists of prefixes (tuples of cell codes) in generation order.
    """
    sp = spec_object(spec)
    depth = 0
    nodes: list[tuple[int, ...]] = [()]
    while depth < sp.size and len(nodes) < 4 * target_chunks:
        depth += 1
        nodes = list(prefixes(sp, depth))
    count = max(1, min(target_chunks, len(nodes)))
    bounds = [len(nodes) * i // count for i in range(count + 1)]
    chunks = [nodes[bounds[i]:bounds[i + 1]] for i in range(count)]
    text = json.dumps([spec, depth, chunks], sort_keys=True)
    return {"depth": depth, "prefixes": len(nodes), "chunks": chunks,
            "fingerprint": hashlib.sha256(text.encode()).hexdigest()[:16]}


def resolve_classifier(name: str) -> Callable[..., dict]:
    """Import ``module:function`` (cached per process); KverifyError if it is not available."""
    fn = _CACHE.get(name)
    if fn is None:
        mod, _, attr = name.partition(":")
        try:
            fn = getattr(importlib.import_module(mod), attr)
        except (ImportError, AttributeError) as e:
            raise KverifyError(f"classifier {name!r} is not available ({e}); "
                               f"run with --no-classify to count classes only") from None
        _CACHE[name] = fn
    return fn


def _model_keys(spec: dict[str, Any]) -> tuple[list[str], list[str]]:
    """(models classified once per class, models classified once per y-axis placement)."""
    from ..models.keys import MODEL_KEYS, MODELS

    keys = list(spec["models"] or MODEL_KEYS)
    if not spec.get("orientations", True):
        return keys, []
    oriented = [k for k in keys if k in MODELS and MODELS[k].group == "y-reflection"]
    return [k for k in keys if k not in oriented], oriented


def _classify(fn: Callable[..., dict], spec: dict[str, Any], sp: Spec, x: Any,
              auts: Any = False) -> dict[str, Any]:
    """Per-model result lists; y-axis models once per placement of the axis (:mod:`.orient`).

    With the default classifier the keyed path (:func:`kverify.enumerate.keyed.classify_keyed`,
    square lattice) or the fast path :func:`_classify_fast` gives the same lists.
    ``KVERIFY_LEGACY=classify`` selects the old path for every class, ``KVERIFY_LEGACY=keyed``
    the first pass of issue 17 (:func:`_classify_fast`) instead of the keyed path. ``auts`` is
    ``orderly.automorphisms(x, sp)`` when the caller has it (False: not computed).
    """
    from ..numbers.legacy import legacy

    if spec.get("classifier") == DEFAULT_CLASSIFIER and not legacy("classify"):
        if not legacy("keyed"):
            from .keyed import applicable, classify_keyed

            if auts is False:
                from .orderly import automorphisms

                auts = automorphisms(x, sp)
            if applicable(sp, auts):
                plain, oriented = _model_keys(spec)
                keyed = classify_keyed(sp, x, spec["k"], plain, oriented, auts)
                if keyed is not None:
                    return keyed
        fast = _classify_fast(spec, sp, x)
        if fast is not None:
            return fast
    return _classify_old(fn, spec, sp, x)


def _classify_fast(spec: dict[str, Any], sp: Spec, x: Any) -> dict[str, Any] | None:
    """:func:`_classify_old` for ``classify_all`` with the work shared across placements.

    * only what the runner keeps is computed (:func:`kverify.classify.core.classify_summaries`:
      class, verdict, theorems, agree). ``classify_all`` also computed the sets U1, U2, U4 and
      the JSON witnesses, which the runner dropped; on every y-axis placement that meant the
      no-axis facts, ``Aut(C)`` and ``Aut(F)`` again. Now the models without an agreed axis
      are classified once per class, on the enumerated placement (as before);
    * the axis placements are similar copies (turned and scaled by ``|d|``, rational
      coordinates: :func:`.orient.similar_up`): the one-axis classes, ``y_axis_group`` and the
      obstruction are invariant under similarities; the Chapter 6 preconditions (distances)
      are computed once on the enumerated placement, which is congruent to every turned copy.

    Returns None when some model disagrees with the obstruction check: the caller then redoes
    the class on the old path, so a disagreement record carries the full result and the exactly
    turned configuration as before. ``tests/test_enumerate_fast.py`` compares both paths.
    """
    from ..classify.core import Context, classify_summaries, model_summary
    from ..models import fat
    from .orient import similar_up, axis_facts, integer_frame, lattice_axis_directions

    plain, oriented = _model_keys(spec)
    if oriented:
        c, dirs = lattice_axis_directions(x, sp, spec["k"])
    else:
        c, dirs = to_configuration(x, sp, spec["k"]), []
    models: dict[str, list] = {}
    pre = fat.preconditions(c) if any(k.startswith("fat") for k in plain + oriented) else None

    def add(name: str, results: dict[str, dict[str, Any]]) -> bool:
        for key, r in results.items():
            if r["agree"] is False:
                return False
            models.setdefault(key, []).append(summarize_model_result(r, name))
        return True

    if plain and not add("any", classify_summaries(c, plain, pre)):
        return None
    ints = integer_frame(c) if dirs else None
    for name, d in dirs:
        got = axis_facts(c, d, ints) if ints is not None else None
        if got is None:         # irrational coordinates: classify the similar copy
            results = classify_summaries(similar_up(c, d), oriented, pre)
        else:
            ctx = Context.oriented(c, got[0], got[1], pre)
            results = {key: model_summary(ctx, key) for key in oriented}
        if not add(name, results):
            return None
    return {"models": models}


def _classify_old(fn: Callable[..., dict], spec: dict[str, Any], sp: Spec, x: Any
                  ) -> dict[str, Any]:
    """Per-model result lists, one classifier call per placement (any classifier)."""
    from ..fileformat import to_dict
    from .orient import lattice_axis_placements

    c = to_configuration(x, sp, spec["k"])
    plain, oriented = _model_keys(spec)
    models: dict[str, list] = {}
    bad: list[dict[str, Any]] = []
    jobs = [("any", c, plain)] if plain else []
    if oriented:
        jobs += [(name, cc, oriented) for name, cc in lattice_axis_placements(x, sp, spec["k"])]
    for name, cc, keys in jobs:
        for key, r in fn(cc, models=keys).get("models", {}).items():
            models.setdefault(key, []).append(summarize_model_result(r, name))
            if r.get("agree") is False:
                bad.append({"model": key, "orientation": name, "index": len(models[key]) - 1,
                            "config": to_dict(cc), "result": r})
    out: dict[str, Any] = {"models": models}
    if bad:
        out["disagree"] = bad
    return out


def run_chunk(spec: dict[str, Any], index: int, chunk: list) -> dict[str, Any]:
    """Enumerate, filter and classify every class below the prefixes of one chunk.

    Returns ``{"chunk": index, "records": [...], "leaves": L, "seconds": t, "cpu_seconds": c}``
    (wall and CPU time of the worker: CPU time is the per-core cost even on a loaded machine),
    where ``L`` counts
    the classes before the symmetric-only filter and each record holds the lattice cells, the
    order of ``Aut(C)`` (``None`` = infinite) and, with a classifier, the per-model results.
    """
    t0, c0 = time.perf_counter(), time.process_time()
    sp = spec_object(spec)
    fn = resolve_classifier(spec["classifier"]) if spec.get("classifier") else None
    records, leaves = [], 0
    for prefix in chunk:
        for x in expand(tuple(prefix), sp):
            leaves += 1
            auts = automorphisms(x, sp)
            order = None if auts is None else len(auts)     # aut_order(x, sp)
            if spec["symmetric_only"] and order == 1:
                continue
            rec = placement_record(x, sp)
            rec["aut"] = order
            if fn is not None:
                rec.update(_classify(fn, spec, sp, x, auts))
            records.append(rec)
    return {"chunk": index, "records": records, "leaves": leaves,
            "seconds": time.perf_counter() - t0, "cpu_seconds": time.process_time() - c0}


def run_chunks(spec: dict[str, Any], batch: list[tuple[int, list]]) -> list[dict[str, Any]]:
    """:func:`run_chunk` on each ``(index, chunk)`` of ``batch``: one Dask task for several
    chunks, so that a small chunk does not cost a scheduler round trip of its own (issue 17: 256
    tasks of about 3 classes each cost the Dask run 2-3x the CPU seconds of one process)."""
    return [run_chunk(spec, i, chunk) for i, chunk in batch]


def run_chunk_encoded(spec: dict[str, Any], index: int, chunk: list) -> tuple[dict[str, Any], bytes]:
    """:func:`run_chunk`, encoded in the worker as a log entry
    (:func:`kverify.enumerate.chunklog.entry`: ``(meta, bytes)``), so that the parent only
    appends bytes."""
    from .chunklog import entry

    return entry(run_chunk(spec, index, chunk))


def run_chunks_encoded(spec: dict[str, Any], batch: list[tuple[int, list]]
                       ) -> list[tuple[dict[str, Any], bytes]]:
    """:func:`run_chunk_encoded` on each ``(index, chunk)`` of ``batch``: one task (a pool
    or Dask round trip) for several chunks (issue 17: 256 tasks of a few classes each cost
    the parent and the Dask scheduler more than the work)."""
    return [run_chunk_encoded(spec, i, chunk) for i, chunk in batch]


def prepare_worker(spec: dict[str, Any]) -> None:
    """Import what :func:`run_chunk` will import (the classifier and the keyed path), e.g. in
    the parent before it forks its pool, so that each worker does not import them again."""
    from . import chunklog  # noqa: F401

    if spec.get("classifier"):
        resolve_classifier(spec["classifier"])
        if spec["classifier"] == DEFAULT_CLASSIFIER:
            from ..classify import core  # noqa: F401
            from . import keyed, orient  # noqa: F401
