"""Batch mode: check every small instance the enumerator produces, on processes or Dask.

The instances come from the enumerator (layer 7), so the command line does the walking
(``kverify.enumerate.instances.enumerated_instances``: each congruence class of a small grid once and,
for one-axis algorithms, every placement of the agreed y-axis). :func:`check_many` checks them
with :func:`check_one` -- a
module-level, picklable function -- serially, on a local process pool (``jobs``) or on a Dask
cluster (``dask_address``); results come back in input order, so a batch is deterministic.

Layer 6 (check).
"""

from __future__ import annotations

from typing import Any, Callable, Iterable, Iterator

from ..configuration import Configuration
from ..fileformat import from_dict, to_dict

__all__ = ["check_one", "check_many", "map_ordered", "summarize"]


def check_one(item: tuple[str, dict, dict]) -> dict:
    """Check one instance (picklable work unit): ``(name, config dict, check_instance kwargs
    plus 'out' and 'found_by')`` -> the ``--json`` record plus the thesis verdict."""
    from .counterexample import write_counterexample
    from .decide import check_instance

    name, cdict, kw = item
    kw = dict(kw)
    out, found_by = kw.pop("out", None), kw.pop("found_by", "kverify check --enumerate")
    config = from_dict(cdict, name, allow_empty_robots=True)  # enumerated, not a user file
    algorithm = kw.pop("algorithm")
    scheduler = kw.pop("scheduler", "async")
    res = check_instance(config, algorithm, scheduler, **kw)
    if res.counterexample is not None and out:
        res.counterexample_file = write_counterexample(res, out, f"{found_by} ({name})")
    d = res.to_json()
    d.pop("runs", None)
    v = res.model.system.model.thesis_verdict(config)   # the model's own criterion
    d["name"] = name
    d["thesis"] = {"verdict": v.verdict, "theorems": list(v.theorems), "class": v.cls}
    return d


def check_many(items: Iterable[tuple[str, Configuration]], kwargs: dict, jobs: int = 1,
               dask_address: str | None = None,
               progress: Callable[[dict], None] | None = None) -> list[dict]:
    """Check every instance; results in input order."""
    work = [(name, to_dict(c), kwargs) for name, c in items]
    return map_ordered(check_one, work, jobs, dask_address, progress)


def map_ordered(fn: Callable[[Any], Any], work: list, jobs: int = 1,
                dask_address: str | None = None,
                progress: Callable[[Any], None] | None = None) -> list:
    """``fn`` (a module-level, picklable function) over ``work``: here (``jobs <= 1``), on a
    local process pool or on the Dask cluster at ``dask_address``; results in input order, and
    ``progress`` called with each as it arrives (in that order)."""
    if dask_address:
        return _dask(fn, work, dask_address, progress)
    if jobs <= 1:
        out = []
        for w in work:
            out.append(fn(w))
            if progress:
                progress(out[-1])
        return out
    import os
    from concurrent.futures import ProcessPoolExecutor

    from ..util import clamp_jobs, worker_init

    # workers die with this process (kill -9 or SIGTERM of the parent leaves none behind)
    with ProcessPoolExecutor(max_workers=clamp_jobs(jobs), initializer=worker_init,
                             initargs=(os.getpid(),)) as pool:
        out = []
        for rec in pool.map(fn, work):
            out.append(rec)
            if progress:
                progress(rec)
        return out


def _dask(fn: Callable[[Any], Any], work: list, address: str,
          progress: Callable[[Any], None] | None) -> list:
    from ..errors import InputError

    try:
        from distributed import Client
    except ImportError:  # pragma: no cover
        raise InputError(None, "--dask", "dask.distributed is not installed") from None
    try:
        client = Client(address, timeout=10) if isinstance(address, str) else Client(address)
    except (OSError, TimeoutError, ValueError) as e:
        raise InputError(None, "--dask", f"cannot connect to {address!r}: {e}") from None
    try:
        futures = client.map(fn, work, pure=False)
        out = []
        for f in futures:
            out.append(f.result())
            if progress:
                progress(out[-1])
        return out
    finally:
        client.close()


def summarize(records: list[dict]) -> dict:
    """Counts of outcomes, split by the thesis verdict, and the list of counterexamples."""
    table: dict = {}
    for r in records:
        key = f"{r['thesis']['verdict']}/{r['outcome']}"
        table[key] = table.get(key, 0) + 1
    cex = [{"name": r["name"], "property": r["violation"]["property"],
            "kind": r["violation"]["kind"], "length": r["violation"]["length"],
            "thesis": r["thesis"]["verdict"], "file": r.get("counterexample")}
           for r in records if r["outcome"] == "counterexample"]
    states = sum(r["states"] for r in records)
    counted = [r["states_without_reduction"] for r in records
               if r["states_without_reduction"] is not None]
    full = sum(counted) if len(counted) == len(records) else None  # only a complete count
    return {"instances": len(records), "outcomes": table, "states": states,
            "states_without_reduction": full,
            "instances_counted_without_reduction": len(counted), "counterexamples": cex,
            "seconds": round(sum(r["seconds"] for r in records), 2)}
