"""Run an enumeration: chunks on a process pool or a Dask cluster, streamed to disk, resumable.

Files in the output folder ``OUT``:

``manifest.json``
    the spec, the chunk plan's fingerprint and counts (written first, atomically).
``chunks.log``
    one entry per *finished* chunk (:mod:`.chunklog`, format 2: a JSON header line with the
    chunk's counts and the class lines encoded by the worker), appended and flushed as each
    chunk completes (in completion order), fsynced every few seconds and at the end
    (:data:`SYNC_SECONDS`). An interrupted run loses at most the chunks that were running; a
    partial or damaged last entry is cut when the run is resumed. A folder of format 1 (the
    log ``chunks.jsonl``, one JSON line per chunk) is converted when it is resumed.
``classes.jsonl``
    every class in generation order (deterministic: independent of workers and interruptions),
    with its id, lattice cells, ``|Aut|`` and per-model results.
``summary.json`` / ``summary.md``
    counts per model, class and verdict; disagreements; timings.
``counterexamples/``
    one finding (metadata + configuration file) per disagreement between the thesis's verdict and
    the obstruction check (classify output ``agree == false``).

Examples
--------
>>> import tempfile
>>> from kverify.enumerate.work import make_spec
>>> out = tempfile.mkdtemp()
>>> s = run(make_spec("square", 4, 2, 1, 1, classifier=None), out, progress=False)
>>> s["classes"], s["disagreements"]
(86, 0)
"""

from __future__ import annotations

import json
import os
import tempfile
import time
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from typing import Any, Callable, Iterable, Iterator

from ..errors import InputError
from ..fileformat import write_json_atomic, write_text_atomic
from . import chunklog
from .summary import MAX_LISTED, Aggregator, markdown_summary, write_findings
from .work import plan, prepare_worker, run_chunk_encoded, run_chunks_encoded

__all__ = ["run", "read_log", "batches", "FORMAT_VERSION", "POOL_TASKS_PER_WORKER",
           "DASK_TASKS_PER_WORKER"]

FORMAT_VERSION = 2
"""2: the chunk log ``chunks.log`` of :mod:`.chunklog` (1: ``chunks.jsonl``)."""


def _manifest(spec: dict[str, Any], pl: dict[str, Any]) -> dict[str, Any]:
    return {"format": FORMAT_VERSION, "spec": spec, "depth": pl["depth"],
            "prefixes": pl["prefixes"], "chunks": len(pl["chunks"]),
            "fingerprint": pl["fingerprint"]}


def _index_v1(path: str) -> dict[int, dict[str, Any]]:
    """Index a format-1 log ``chunks.jsonl`` (one JSON line per chunk with its records):
    chunk -> byte offset of its line; a partial last line is ignored."""
    done: dict[int, dict[str, Any]] = {}
    good = 0
    with open(path, "rb") as fh:
        for line in fh:
            if not line.endswith(b"\n"):
                break
            try:
                rec = json.loads(line)
                done[rec["chunk"]] = {"offset": good}
            except (ValueError, KeyError, TypeError):
                break
            good += len(line)
    return done


def read_log(path: str) -> dict[int, dict[str, Any]]:
    """The finished chunks of ``chunks.log`` with their metadata and records (small runs and
    tests; the records as ``classes.jsonl`` has them, ids counted from 0 in each chunk)."""
    out = {}
    index = chunklog.scan(path)
    with open(path, "rb") as fh:
        for i, meta in index.items():
            header, blob = chunklog.read_entry(fh, meta)
            out[i] = dict(meta, records=chunklog.records(header, blob))
    return out


def _convert_v1(out: str, man: dict[str, Any]) -> None:
    """Convert the chunk log of a format-1 folder (``chunks.jsonl``) into ``chunks.log`` and
    mark the manifest as format 2. Crash-safe: the new log is written to a temporary file and
    renamed, then the manifest is rewritten, then the old log removed; an interruption before
    the manifest leaves a format-1 folder, converted again next time."""
    old = os.path.join(out, "chunks.jsonl")
    if os.path.exists(old):
        index = _index_v1(old)
        fd, tmp = tempfile.mkstemp(prefix=".tmp-", dir=out)
        try:
            with os.fdopen(fd, "wb") as dst, open(old, "rb") as src:
                for i in sorted(index):
                    src.seek(index[i]["offset"])
                    dst.write(chunklog.entry(json.loads(src.readline()))[1])
                dst.flush()
                os.fsync(dst.fileno())
            os.replace(tmp, os.path.join(out, chunklog.LOG_NAME))
        except BaseException:
            if os.path.exists(tmp):
                os.unlink(tmp)
            raise
    write_json_atomic(os.path.join(out, "manifest.json"), man)
    if os.path.exists(old):
        os.unlink(old)


def _prepare(spec: dict[str, Any], out: str, resume: bool, target_chunks: int
             ) -> tuple[dict[str, Any], dict[int, dict[str, Any]]]:
    os.makedirs(out, exist_ok=True)
    pl = plan(spec, target_chunks)
    man = _manifest(spec, pl)
    mpath = os.path.join(out, "manifest.json")
    log = os.path.join(out, chunklog.LOG_NAME)
    if os.path.exists(mpath):
        from ..fileformat import load_json
        from ..util import remove_stale_temps

        old = load_json(mpath)
        remove_stale_temps(out)  # left by a kill during an atomic write
        remove_stale_temps(os.path.join(out, "counterexamples"))
        for key in ("spec", "fingerprint", "chunks"):
            if not isinstance(old, dict) or old.get(key) != man[key]:
                raise InputError(mpath, key, "differs from this run's parameters: this folder "
                                             "holds another run; choose another --out (without "
                                             "--out every set of parameters has its own folder)")
        if old.get("format") != FORMAT_VERSION:
            _convert_v1(out, man)
        stale = os.path.join(out, "chunks.jsonl")   # a conversion interrupted after the manifest
        if os.path.exists(stale):
            os.unlink(stale)
        return pl, chunklog.scan(log)
    for name in (chunklog.LOG_NAME, "chunks.jsonl"):
        if os.path.exists(os.path.join(out, name)):
            os.unlink(os.path.join(out, name))
    write_json_atomic(mpath, man)
    return pl, {}


SYNC_SECONDS = 5.0
"""``chunks.log`` is fsynced at most this often (and at the end of the run); every chunk is
flushed to the operating system as it completes, so a killed process loses nothing and only a
crash of the machine can lose the last seconds (cut on resume like a partial entry)."""


class _Log:
    """The append-only chunk log: the workers' bytes appended and flushed per chunk, one fsync
    per :data:`SYNC_SECONDS` (and one at the end, :meth:`sync`)."""

    def __init__(self, fh: Any) -> None:
        self.fh = fh
        self.pos = fh.seek(0, os.SEEK_END)
        self.synced = time.monotonic()

    def append(self, data: bytes) -> tuple[int, int]:
        """Append one entry; returns its ``(offset, length)``."""
        from ..numbers.legacy import legacy

        offset = self.pos
        self.fh.write(data)
        self.fh.flush()
        self.pos += len(data)
        if legacy("classify") or time.monotonic() - self.synced >= SYNC_SECONDS:
            self.sync()
        return offset, len(data)

    def sync(self) -> None:
        self.fh.flush()
        os.fsync(self.fh.fileno())
        self.synced = time.monotonic()


def _serial(spec: dict[str, Any], todo: list[tuple[int, list]]
            ) -> Iterator[tuple[dict[str, Any], bytes]]:
    for i, chunk in todo:
        yield run_chunk_encoded(spec, i, chunk)


def batches(todo: list[tuple[int, list]], workers: int, per_worker: int = 8
            ) -> list[list[tuple[int, list]]]:
    """``todo`` cut into consecutive batches, about ``per_worker`` per worker (at least one
    chunk each): enough tasks to balance the load, few enough that each round trip to a worker
    carries real work.

    Examples
    --------
    >>> [len(b) for b in batches([(i, []) for i in range(10)], 2, per_worker=2)]
    [3, 3, 3, 1]
    """
    size = max(1, -(-len(todo) // (per_worker * max(1, workers))))
    return [todo[k:k + size] for k in range(0, len(todo), size)]


POOL_TASKS_PER_WORKER = 16
"""Tasks per pool worker (:func:`batches`): a task is a batch of consecutive chunks, so that
the parent handles a few dozen round trips instead of one per chunk; enough tasks that the
last one leaves a worker idle for a small part of the run only."""

DASK_TASKS_PER_WORKER = 8
"""Tasks per Dask worker thread (all submitted at once, results taken as they complete)."""


def _pool(spec: dict[str, Any], todo: list[tuple[int, list]], jobs: int
          ) -> Iterator[tuple[dict[str, Any], bytes]]:
    from ..util import clamp_jobs, worker_init

    jobs = clamp_jobs(jobs)
    prepare_worker(spec)            # imported once here, not in every forked worker
    # workers die with this process (kill -9 or SIGTERM of the parent leaves none behind)
    ex = ProcessPoolExecutor(max_workers=jobs, initializer=worker_init,
                             initargs=(os.getpid(),))
    try:
        pending: set = set()
        it = iter(batches(todo, jobs, POOL_TASKS_PER_WORKER))
        for batch in it:        # at most 2 tasks per worker in flight
            pending.add(ex.submit(run_chunks_encoded, spec, batch))
            if len(pending) >= 2 * jobs:
                break
        while pending:
            finished, pending = wait(pending, return_when=FIRST_COMPLETED)
            for fut in finished:
                nxt = next(it, None)
                if nxt is not None:
                    pending.add(ex.submit(run_chunks_encoded, spec, nxt))
                yield from fut.result()
        ex.shutdown(wait=True)
    finally:  # interrupted: drop queued chunks, do not wait for their results
        ex.shutdown(wait=False, cancel_futures=True)


def _dask(spec: dict[str, Any], todo: list[tuple[int, list]], address: str,
          workers_out: list[int]) -> Iterator[tuple[dict[str, Any], bytes]]:
    try:
        from dask.distributed import Client, as_completed
    except ImportError:  # pragma: no cover - dask is a declared optional dependency
        raise InputError(None, "--dask", "dask.distributed is not installed "
                                         "(pip install 'kverify[dask]')") from None
    try:
        client = Client(address, timeout=10)
    except (OSError, TimeoutError, ValueError) as e:
        raise InputError(None, "--dask", f"cannot connect to {address!r}: {e}") from None
    try:
        workers_out.append(max(1, sum(w.get("nthreads", 1) for w in
                                      client.scheduler_info()["workers"].values())))
        # few large tasks, all submitted at once; each returns its chunks encoded (bytes)
        futures = [client.submit(run_chunks_encoded, spec, batch, pure=False)
                   for batch in batches(todo, workers_out[-1], DASK_TASKS_PER_WORKER)]
        for fut in as_completed(futures):
            yield from fut.result()
    finally:
        client.close()


def _progress(total: int, initial: int, enabled: bool) -> Any:
    if not enabled:
        return None
    from tqdm import tqdm

    return tqdm(total=total, initial=initial, unit="chunk", dynamic_ncols=True,
                desc="enumerate", smoothing=0.1)


def run(spec: dict[str, Any], out: str, jobs: int = 1, dask: str | None = None,
        resume: bool = False, progress: bool = True, target_chunks: int = 256,
        found_by: list[str] | None = None, findings_dir: str | None = None,
        on_chunk: Callable[[dict[str, Any]], None] | None = None) -> dict[str, Any]:
    """Run (or resume) an enumeration into ``out`` and return the summary dictionary.

    Running again into a folder that holds the same run (same parameters) continues it where it
    stopped, or, when it is finished, returns its stored summary (``"reused": true``) without
    recomputing; a folder holding a run with other parameters is an :class:`InputError`.
    ``resume`` is accepted for compatibility (a matching run is always continued).
    """
    if isinstance(jobs, bool) or not isinstance(jobs, int) or jobs < 1:
        raise InputError(None, "--jobs", f"must be an integer >= 1, got {jobs!r}")
    pl, done = _prepare(spec, out, resume, target_chunks)
    finished = _stored_summary(out, _manifest(spec, pl))
    if finished is not None and len(done) == len(pl["chunks"]):
        finished["reused"] = True
        return finished
    todo = [(i, c) for i, c in enumerate(pl["chunks"]) if i not in done]
    workers: list[int] = []
    t0 = time.perf_counter()
    if dask:
        stream: Iterable[tuple[dict[str, Any], bytes]] = _dask(spec, todo, dask, workers)
    elif jobs > 1 and len(todo) > 1:
        stream, workers = _pool(spec, todo, jobs), [jobs]
    else:
        stream, workers = _serial(spec, todo), [1]
    bar = _progress(len(pl["chunks"]), len(done), progress)
    new_classes = 0
    try:
        with open(os.path.join(out, chunklog.LOG_NAME), "ab") as fh:
            log = _Log(fh)
            for meta, data in stream:
                meta["offset"], meta["length"] = log.append(data)
                done[meta["chunk"]] = meta
                new_classes += meta["classes"]
                if on_chunk:
                    on_chunk(meta)
                if bar is not None:
                    rate = new_classes / max(time.perf_counter() - t0, 1e-9)
                    bar.set_postfix_str(f"{new_classes} classes, {rate:.0f} classes/s")
                    bar.update(1)
            log.sync()
    finally:
        if bar is not None:
            bar.close()
        close = getattr(stream, "close", None)
        if close is not None:
            close()
    wall = time.perf_counter() - t0
    return _finish(spec, out, pl, done, wall, workers[0] if workers else 1, len(todo),
                   found_by, findings_dir)


def _stored_summary(out: str, manifest: dict[str, Any]) -> dict[str, Any] | None:
    """The summary of a finished run with this manifest in ``out`` (None otherwise)."""
    path = os.path.join(out, "summary.json")
    try:
        with open(path, encoding="utf-8") as fh:
            summary = json.load(fh)
    except (OSError, ValueError):
        return None
    return summary if isinstance(summary, dict) and summary.get("manifest") == manifest else None


def _finish(spec: dict[str, Any], out: str, pl: dict[str, Any], done: dict[int, dict],
            wall: float, workers: int, ran: int, found_by: list[str] | None,
            findings_dir: str | None) -> dict[str, Any]:
    """Copy the log's class lines in chunk order into ``classes.jsonl`` (the ids written in),
    merge the chunks' counts into the summary and write the findings."""
    ordered = [done[i] for i in range(len(pl["chunks"]))]
    fdir = findings_dir or os.path.join(out, "counterexamples")
    agg = Aggregator()
    findings: dict[str, Any] = {"dir": fdir, "count": 0, "ids": []}
    with open(os.path.join(out, chunklog.LOG_NAME), "rb") as src, \
            _AtomicLines(os.path.join(out, "classes.jsonl")) as dst:
        for meta in ordered:        # bytes in chunk order, the ids written in
            header, blob = chunklog.read_entry(src, meta)
            base = agg.classes
            dst.write(chunklog.class_lines(header, blob, base))
            agg.merge(header)
            for j, rec in header["findings"]:
                rec["id"] = base + j
                got = write_findings(spec, [rec], fdir, found_by or [])
                findings["count"] += got["count"]
                findings["ids"] = (findings["ids"] + got["ids"])[:MAX_LISTED]
    summary = agg.result(spec, sum(m["leaves"] for m in ordered))
    summary["timing"] = _timing(ordered, wall, workers, ran)
    summary["manifest"] = _manifest(spec, pl)
    summary["findings"] = findings
    write_json_atomic(os.path.join(out, "summary.json"), summary)
    write_text_atomic(os.path.join(out, "summary.md"), markdown_summary(summary))
    return summary


class _AtomicLines:
    """A file written in pieces (bytes) to a temporary name and renamed when complete."""

    def __init__(self, path: str) -> None:
        self.path = path
        folder = os.path.dirname(os.path.abspath(path))
        fd, self.tmp = tempfile.mkstemp(prefix=".tmp-", dir=folder)
        self.fh = os.fdopen(fd, "wb")

    def __enter__(self) -> "_AtomicLines":
        return self

    def write(self, data: bytes) -> None:
        self.fh.write(data)

    def __exit__(self, exc_type: Any, exc: Any, tb: Any) -> None:
        try:
            if exc_type is None:
                self.fh.flush()
                os.fsync(self.fh.fileno())
        finally:
            self.fh.close()
        if exc_type is None:
            os.replace(self.tmp, self.path)
        else:
            os.unlink(self.tmp)


def _timing(ordered: list[dict], wall: float, workers: int, ran: int) -> dict[str, Any]:
    """Wall-clock and busy (sum of chunk compute) rates; per-worker only for complete runs."""
    busy = sum(r["seconds"] for r in ordered)
    cpu = sum(r.get("cpu_seconds", 0.0) for r in ordered)
    classes = sum(r["classes"] for r in ordered)
    leaves = sum(r["leaves"] for r in ordered)
    out = {"chunks_run_now": ran, "wall_seconds": round(wall, 3), "workers": workers,
           "busy_seconds": round(busy, 3), "cpu_seconds": round(cpu, 3),
           "classes_per_busy_second": round(classes / busy, 1) if busy else None,
           "classes_per_cpu_second": round(classes / cpu, 1) if cpu else None,
           "enumerated_per_cpu_second": round(leaves / cpu, 1) if cpu else None}
    if ran == len(ordered) and wall > 0:
        out["classes_per_second"] = round(classes / wall, 1)
        out["classes_per_second_per_worker"] = round(classes / wall / workers, 1)
    return out
