"""Issue 17: ``kverify enumerate`` over processes and a Dask cluster, old and new code interleaved.

    python benchmarks/bench_enumerate_scaling.py                          # this tree only
    python benchmarks/bench_enumerate_scaling.py --base /tmp/perf-old     # old tree beside it
        [--instance 4,2,2,1 --instance 5,2,2,1] [--repeat 3] [--chunks 256] [--no-dask]
        [--dask-no-profile]

(``--base``: a checkout of the code before, e.g. ``git worktree add /tmp/perf-old 2edea5f`` or
``git archive 2edea5f | tar -x -C /tmp/perf-old``.) For every instance ``S,N,M,K`` (``kverify
enumerate --grid S --robots N --fixed M --k K``, all models, every y-axis placement) and every
round, each tree runs ``--jobs 1``, ``--jobs 2`` and ``--dask ADDRESS`` on a cluster of 2
single-threaded worker processes started for that tree (``dask.distributed.LocalCluster``):
``dask`` restarts the workers first (fresh processes, cold memos and imports, like the
forked workers of a fresh ``--jobs 2`` pool, which inherit only the parent's imports), ``daskw``
runs right after it on the same workers (warm: a cluster kept between runs). Each run is a
fresh process calling ``kverify.enumerate.execution.run`` into a fresh folder. Per run it
prints what does not depend on the machine's load:

* ``parent`` -- CPU seconds of the parent process (``getrusage``): the serial part;
* ``workers`` -- CPU seconds of the workers (the pool's children by ``getrusage``, the Dask
  workers' own ``getrusage`` before and after; for ``--jobs 1`` the chunks run in the parent);
* ``chunks`` -- CPU seconds inside the chunks (the runner's ``timing.cpu_seconds``);
* ``serial`` -- parent / (parent + workers), and ``amdahl`` = the bound
  ``1 / (serial + (1 - serial) / 2)`` on the speedup with 2 workers that this split allows;
* ``bound`` (in the summary) -- ``T1 / (parent + workers / 2)``, with ``T1`` the CPU seconds
  of ``--jobs 1`` and ``parent``, ``workers`` those of the setting: the speedup an idle
  2-core machine could give if the parent's work never overlapped the workers' (it mostly
  does, so this is a rough bound, but unlike ``amdahl`` it counts the workers' extra work:
  each worker fills its own memos, starts its own process);
* ``files`` -- bytes of the run's output files (``chunks.log`` or ``chunks.jsonl``,
  ``classes.jsonl``, ...); ``written`` -- bytes passed to ``write`` by the parent and its
  reaped children (``/proc/self/io`` ``wchar``: files and the pool's pipes) and their write
  calls; ``fsyncs`` -- the parent's ``os.fsync`` calls (counted by wrapping ``os.fsync``);

and the wall seconds of ``run`` and the sha256 of ``classes.jsonl`` (the same in every run, or
the script says so). Then per instance, tree and setting the minimum (and median) of each
figure, and the speedups over ``--jobs 1`` of the same tree by minimum wall time. Wall times
mean something only on an idle machine (``uptime`` is printed before and after).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

_RUN = r'''
import hashlib, json, os, resource, sys, tempfile, time
fsyncs = [0]
_fsync = os.fsync
def counting_fsync(fd):
    fsyncs[0] += 1
    return _fsync(fd)
os.fsync = counting_fsync
import kverify
from kverify.enumerate.execution import run
from kverify.enumerate.work import make_spec
s, n, m, k, setting, chunks, address = sys.argv[1:8]
spec = make_spec("square", int(s), int(n), int(m), int(k))
def io():
    with open("/proc/self/io") as fh:
        return {a: int(b) for a, b in (line.split(": ") for line in fh)}
def cpu(who):
    r = resource.getrusage(who)
    return r.ru_utime + r.ru_stime
def wcpu():
    return sum(client.run(lambda: (lambda r: r.ru_utime + r.ru_stime)(
        __import__("resource").getrusage(__import__("resource").RUSAGE_SELF))).values())
client = None
if setting.startswith("dask"):
    from dask.distributed import Client
    client = Client(address)
    if setting == "dask":
        client.restart()                   # fresh worker processes: cold memos
    # the state of a forked --jobs 2 worker: kverify.enumerate.execution imported, nothing else
    files = set(client.run(lambda: __import__("kverify.enumerate.execution").__file__).values())
    assert files == {kverify.__file__}, (files, kverify.__file__)
    w0 = wcpu()
out = tempfile.mkdtemp(prefix="kv-enum-bench-")
io0, p0, c0, t0 = io(), cpu(resource.RUSAGE_SELF), cpu(resource.RUSAGE_CHILDREN), time.perf_counter()
if setting.startswith("dask"):
    summary = run(spec, out, dask=address, progress=False, target_chunks=int(chunks))
else:
    summary = run(spec, out, jobs=int(setting[-1]), progress=False, target_chunks=int(chunks))
wall = time.perf_counter() - t0
parent = cpu(resource.RUSAGE_SELF) - p0
workers = cpu(resource.RUSAGE_CHILDREN) - c0
io1 = io()
if setting.startswith("dask"):
    workers = wcpu() - w0
    client.close()
with open(os.path.join(out, "classes.jsonl"), "rb") as fh:
    digest = hashlib.sha256(fh.read()).hexdigest()[:16]
sizes = {f: os.path.getsize(os.path.join(out, f)) for f in os.listdir(out)
         if os.path.isfile(os.path.join(out, f))}
import shutil
shutil.rmtree(out)
print(json.dumps({"wall": wall, "parent": parent, "workers": workers,
                  "chunks": summary["timing"]["cpu_seconds"], "classes": summary["classes"],
                  "digest": digest, "wchar": io1["wchar"] - io0["wchar"],
                  "syscw": io1["syscw"] - io0["syscw"], "fsyncs": fsyncs[0], "files": sizes}))
'''

_CLUSTER = r'''
import sys
from dask.distributed import LocalCluster
cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                       dashboard_address=None)
print(cluster.scheduler_address, flush=True)
sys.stdin.read()                            # until the benchmark closes our stdin
cluster.close()
'''


def _env(tree: str) -> dict[str, str]:
    env = dict(os.environ, PYTHONPATH=tree)
    env.pop("KVERIFY_LEGACY", None)
    return env


def _cluster(tree: str, profile: bool = True) -> tuple[subprocess.Popen, str]:
    env = _env(tree)
    if not profile:             # Dask's sampling profiler off in the workers
        env["DASK_DISTRIBUTED__WORKER__PROFILE__ENABLED"] = "False"
    proc = subprocess.Popen([sys.executable, "-c", _CLUSTER], cwd=tree, env=env,
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                            stderr=subprocess.DEVNULL, text=True)
    address = proc.stdout.readline().strip()
    if not address.startswith("tcp://"):
        proc.kill()
        raise SystemExit(f"no Dask cluster for {tree}")
    return proc, address


def _one(tree: str, inst: tuple[int, ...], setting: str, chunks: int, address: str) -> dict:
    t = time.perf_counter()
    out = subprocess.run([sys.executable, "-c", _RUN, *map(str, inst), setting, str(chunks),
                          address or "-"], cwd=tree, env=_env(tree), capture_output=True,
                         text=True, timeout=3600)
    if out.returncode != 0:
        raise SystemExit(f"{setting} failed in {tree}: {out.stderr.strip()[-600:]}")
    r = json.loads(out.stdout.strip().splitlines()[-1])
    r["process_wall"] = time.perf_counter() - t
    total = r["parent"] + r["workers"]
    r["serial"] = r["parent"] / total if setting != "jobs1" and total else 1.0
    r["amdahl"] = 1 / (r["serial"] + (1 - r["serial"]) / 2)
    r["filebytes"] = sum(r["files"].values())
    return r


def _uptime() -> str:
    return subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--base", help="the old tree, measured interleaved with this one")
    ap.add_argument("--new", help="the new tree (default: this one)")
    ap.add_argument("--instance", action="append", metavar="S,N,M,K",
                    help="grid side, robots, fixed points, k (repeatable; default 4,2,2,1 "
                         "and 5,2,2,1)")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--chunks", type=int, default=256, help="the plan's target (default 256)")
    ap.add_argument("--no-dask", action="store_true")
    ap.add_argument("--dask-no-profile", action="store_true",
                    help="start the Dask workers with their sampling profiler off "
                         "(distributed.worker.profile.enabled: False)")
    a = ap.parse_args()
    instances = [tuple(int(v) for v in x.split(",")) for x in (a.instance or
                                                                ["4,2,2,1", "5,2,2,1"])]
    trees = {"new": os.path.abspath(a.new or HERE)}
    if a.base:
        trees = {"old": os.path.abspath(a.base), **trees}
    settings = ["jobs1", "jobs2"] + ([] if a.no_dask else ["dask", "daskw"])
    print("uptime:", _uptime(), flush=True)
    clusters = {} if a.no_dask else {name: _cluster(tree, not a.dask_no_profile)
                                    for name, tree in trees.items()}
    rows: list[dict] = []
    try:
        for inst in instances:
            for _ in range(a.repeat):
                for name, tree in trees.items():
                    for st in settings:
                        addr = clusters[name][1] if st.startswith("dask") else ""
                        r = _one(tree, inst, st, a.chunks, addr)
                        r.update(tree=name, setting=st, instance=inst)
                        rows.append(r)
                        print(f"{','.join(map(str, inst))} {name:3s} {st:5s} "
                              f"wall {r['wall']:6.2f} s  parent {r['parent']:6.2f}  "
                              f"workers {r['workers']:6.2f}  chunks {r['chunks']:6.2f} CPU s  "
                              f"serial {r['serial']:4.2f} (amdahl {r['amdahl']:4.2f}x)  "
                              f"files {r['filebytes'] / 1e6:6.2f} MB, written {r['wchar'] / 1e6:6.2f} MB "
                              f"in {r['syscw']} writes, "
                              f"{r['fsyncs']} fsyncs  {r['digest']}", flush=True)
    finally:
        for proc, _ in clusters.values():
            proc.stdin.close()
            try:
                proc.wait(timeout=30)
            except subprocess.TimeoutExpired:
                proc.kill()
    print("uptime:", _uptime())
    for inst in instances:
        sel = [r for r in rows if r["instance"] == inst]
        same = len({r["digest"] for r in sel}) == 1
        print(f"== {','.join(map(str, inst))}: {sel[0]['classes']} classes; classes.jsonl "
              f"identical in every run: {same}")
        for name in trees:
            base = min(r["wall"] for r in sel if r["tree"] == name and r["setting"] == "jobs1")
            t1 = min(r["parent"] for r in sel if r["tree"] == name and r["setting"] == "jobs1")
            for st in settings:
                rs = [r for r in sel if r["tree"] == name and r["setting"] == st]

                def f(key: str) -> str:
                    v = [r[key] for r in rs]
                    return f"{min(v):.2f} ({statistics.median(v):.2f})"

                w = min(r["wall"] for r in rs)
                bound = t1 / (min(r["parent"] for r in rs)
                              + min(r["workers"] for r in rs) / 2)
                print(f"   {name:3s} {st:5s} min (median): wall {f('wall')} s, parent "
                      f"{f('parent')}, workers {f('workers')}, chunks {f('chunks')} CPU s, "
                      f"serial {f('serial')}, amdahl {f('amdahl')}x, bound {bound:.2f}x, "
                      f"files {min(r['filebytes'] for r in rs) / 1e6:.2f} MB, written "
                      f"{min(r['wchar'] for r in rs) / 1e6:.2f} MB, fsyncs "
                      f"{min(r['fsyncs'] for r in rs)}; speedup over jobs1 (min wall) "
                      f"{base / w:.2f}x", flush=True)
        if "old" in trees:
            for st in settings:
                o = min(r["wall"] for r in sel if r["tree"] == "old" and r["setting"] == st)
                n = min(r["wall"] for r in sel if r["tree"] == "new" and r["setting"] == st)
                po = min(r["parent"] for r in sel if r["tree"] == "old" and r["setting"] == st)
                pn = min(r["parent"] for r in sel if r["tree"] == "new" and r["setting"] == st)
                print(f"   {st:5s} old/new: wall {o / n:.2f}x, parent CPU {po / pn:.2f}x")


if __name__ == "__main__":
    main()
