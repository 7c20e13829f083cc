"""Process helpers: worker processes that die with their parent, temporary-file cleanup.

Layer 0 (imports nothing from kverify but :mod:`kverify.limits`).

* :func:`worker_init` is the ``initializer`` of every process pool kverify starts: on Linux the
  kernel sends the worker ``SIGKILL`` when its parent dies (``prctl(PR_SET_PDEATHSIG)`` via
  ``ctypes``), and everywhere a daemon thread polls ``os.getppid()`` once a second and exits
  when the parent is gone; ``SIGINT`` is ignored in workers (the parent handles Ctrl-C and
  shuts the pool down), so a kill -9 or SIGTERM of the parent never leaves workers under init.
* :func:`clamp_jobs` caps a worker count at :data:`kverify.limits.MAX_JOBS`.
* :func:`remove_stale_temps` deletes the ``.tmp-*`` files an interrupted atomic write left in a
  folder (called when a run is resumed).

Examples
--------
>>> clamp_jobs(1000), clamp_jobs(3), clamp_jobs(0) == min(os.cpu_count() or 1, 64)
(64, 3, True)
"""

from __future__ import annotations

import os
import signal
import sys
import threading
import time

from .limits import MAX_JOBS

__all__ = ["worker_init", "clamp_jobs", "remove_stale_temps", "PR_SET_PDEATHSIG"]

PR_SET_PDEATHSIG = 1


def clamp_jobs(jobs: int | None) -> int:
    """``jobs`` within ``1 .. MAX_JOBS`` (None or 0: one per CPU, capped)."""
    if not jobs:
        jobs = os.cpu_count() or 1
    return max(1, min(int(jobs), MAX_JOBS))


def _pdeathsig() -> bool:
    if not sys.platform.startswith("linux"):
        return False
    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        return libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0) == 0
    except (OSError, AttributeError):
        return False


def _watch_parent(parent: int, every: float = 1.0) -> None:
    while True:
        time.sleep(every)
        if os.getppid() != parent:
            os._exit(1)


def worker_init(parent: int | None = None) -> None:
    """Initializer of a pool worker: die with the parent; leave Ctrl-C to the parent."""
    parent = os.getppid() if parent is None else parent
    try:
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        signal.signal(signal.SIGTERM, signal.SIG_DFL)  # not the parent's handler (forked)
    except ValueError:  # not the main thread of the worker
        pass
    _pdeathsig()
    if os.getppid() != parent:  # the parent died before the death signal was armed
        os._exit(1)
    threading.Thread(target=_watch_parent, args=(parent,), daemon=True,
                     name="kverify-parent-watch").start()


def remove_stale_temps(folder: str, prefix: str = ".tmp-") -> list[str]:
    """Delete ``prefix*`` files in ``folder`` (left by an interrupted atomic write)."""
    removed: list[str] = []
    try:
        names = os.listdir(folder)
    except OSError:
        return removed
    for name in names:
        path = os.path.join(folder, name)
        if name.startswith(prefix) and os.path.isfile(path) and not os.path.islink(path):
            try:
                os.unlink(path)
                removed.append(name)
            except OSError:
                pass
    return removed
