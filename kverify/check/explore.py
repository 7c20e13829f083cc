"""Breadth-first and depth-first exploration with depth bound, state budget, timeout, interrupt.

:func:`check` explores a :class:`~kverify.check.protocol.TransitionSystem` and returns a
:class:`~kverify.check.outcome.CheckResult`. Breadth-first search (the default) reports the
shortest counterexample to an ``always`` or ``transition`` property first. With
``symmetry=True`` the visited set is keyed by ``model.representative(state)``; every stored state
is still a concrete state reached by a concrete run (the first member of its class met), so the
breadth-first tree path to a stored state replays exactly.

``eventually`` properties (termination, Theorem 3.5.10) are decided on the explored graph after
the search (:mod:`kverify.check.liveness`): a run that never satisfies the property either
deadlocks or enters a fair strongly connected component of states that do not satisfy it.
Under symmetry reduction the graph is a quotient: an acyclic region proves the property, and a
quotient cycle is lifted to a concrete one or left undecided
(:func:`~kverify.check.liveness.analyse_eventually_quotient`).

Examples
--------
>>> from kverify.check.toy import TwoPhaseCommit
>>> r = check(TwoPhaseCommit(3))
>>> r.outcome.name, r.states
('verified', 288)
"""

from __future__ import annotations

import gc
import threading
import time
from collections import deque
from dataclasses import dataclass, replace
from typing import Any, Callable, Hashable

from .graph import Graph, SuccRows, path_to
from .liveness import analyse_eventually, analyse_eventually_quotient
from .protocol import ALWAYS, EVENTUALLY, SOMETIMES, TRANSITION, Property, as_system
from .outcome import (HOLDS, HOLDS_WITHIN_BOUND, NOT_APPLICABLE, NOT_WITNESSED, UNCHECKED,
                      UNKNOWN, VIOLATED,
                      WITNESSED, CheckResult, Counterexample, Incomplete, Step, Verified)

__all__ = ["check", "Options", "Graph", "path_to"]


@dataclass(frozen=True)
class Options:
    """Search options (builder options of stateright's checker); frozen: derive variants with
    :func:`dataclasses.replace` (``check(model, opts, symmetry=True)`` does that, it never
    changes the caller's options).

    Attributes
    ----------
    strategy : str
        ``'bfs'`` (shortest counterexamples first) or ``'dfs'``.
    symmetry : bool
        Merge states with equal ``model.representative(state)``.
    max_depth, max_states : int or None
        Depth bound (states at this depth are not expanded) and state budget.
    timeout : float or None
        Seconds: of wall-clock time (``clock='wall'``) or of this process's CPU time
        (``clock='cpu'``: user + system, as :func:`time.process_time`; a loaded machine does
        not shorten it, so the same budget decides the same states).
    clock : str
        ``'wall'`` (default) or ``'cpu'``: what ``timeout`` counts.
    max_memory_mb : float or None
        Stop (``Incomplete('max-memory')``) once the process's peak resident memory exceeds
        this many MiB (polled every 1024 states).
    stop_on_first : bool
        Stop at the first violation (else collect one per property).
    progress : callable or None
        Called with a dict of counters every ``progress_every`` new states.
    should_stop : callable or None
        Polled; when it returns a true value the run stops as ``Incomplete('interrupted')``.
    checkpoint : callable or None
        Called with a snapshot of the search (a dict, see :meth:`_Search.snapshot`) every
        ``checkpoint_every`` new states or ``checkpoint_seconds`` seconds, between two
        expansions, and once more when a budget or an interruption stops the run
        (:mod:`kverify.check.checkpoint` writes it atomically).
    resume : dict or None
        A snapshot to continue from instead of the initial states (same model and options).
    """

    strategy: str = "bfs"
    symmetry: bool = False
    max_depth: int | None = None
    max_states: int | None = None
    timeout: float | None = None
    clock: str = "wall"
    max_memory_mb: float | None = None
    stop_on_first: bool = True
    progress: Callable[[dict], None] | None = None
    progress_every: int = 1000
    should_stop: Callable[[], Any] | None = None
    checkpoint: Callable[[dict], None] | None = None
    checkpoint_every: int = 20_000
    checkpoint_seconds: float = 30.0
    resume: dict | None = None


_STOP_ALL = threading.Event()


def stop_all() -> None:
    """Ask every exploration of this process to stop: the one in flight stops at its next poll
    (as ``Incomplete('interrupted')``) and any later one stops before its first expansion.

    The CLI calls it on SIGTERM/SIGINT, so that a claims run whose check explores a whole family
    of instances does not go on with the family's next instance after a ``kill``.
    :func:`clear_stop_all` re-arms the process (tests, long-lived callers).
    """
    _STOP_ALL.set()


def clear_stop_all() -> None:
    """Undo :func:`stop_all`."""
    _STOP_ALL.clear()


class _Stop(BaseException):
    """Ends a search (a BaseException, so that no ``except Exception`` on the way swallows it)."""

    def __init__(self, reason: str) -> None:
        self.reason = reason


class _Search:
    def __init__(self, model: Any, opts: Options) -> None:
        self.model = model  # what property tests receive
        self.ts = ts = as_system(model)  # the hooks (defaults where the model has none)
        self.opts = opts
        props = list(ts.properties())
        self.always = [p for p in props if p.kind == ALWAYS]
        self.sometimes = [p for p in props if p.kind == SOMETIMES]
        self.eventually = [p for p in props if p.kind == EVENTUALLY]
        self.unchecked: list[Property] = []
        self.undecided: set[str] = set()
        # why the termination analysis did not run or did not finish (None: it decided)
        self.analysis_stopped: str | None = None
        self.transition = [p for p in props if p.kind == TRANSITION]
        unknown = [p.kind for p in props if p.kind not in (ALWAYS, SOMETIMES, EVENTUALLY,
                                                              TRANSITION)]
        if unknown:
            raise ValueError(f"unknown property kind={unknown[0]!r}")
        self.key: Callable[[Any], Hashable] = (
            ts.representative if opts.symmetry and ts.has_representative else ts.key)
        self.intern: Callable[[Any], Any] = ts.intern
        self.encode: Callable[[Any], Any] = ts.encode
        self.graph = Graph(record_edges=bool(self.eventually), decode=ts.decode)
        self.ev_sat: list[list[bool]] = [[] for _ in self.eventually]
        self.cex: list[Counterexample] = []
        self.failed: set[str] = set()
        self.witness: dict[str, tuple] = {}
        self.open_states: dict[str, int] = {}
        self.generated = 0
        self.frontier = 0
        self.now = clock_of(opts.clock)
        self.deadline = None if opts.timeout is None else self.now() + opts.timeout
        self.start = time.monotonic()
        self.pending: Any = None      # the BFS queue / DFS stack (for checkpoints)
        self.current: int | None = None  # the state being expanded
        self.last_ckpt = (0, self.start)
        self.ckpt_cost = 0.0
        self.resumed: list[int] | None = None
        self.resumed_current: int | None = None
        if opts.resume is not None:
            self.restore(opts.resume)

    # -- checkpoints -------------------------------------------------------------------------
    _GRAPH = ("states", "parent", "via", "depth", "expanded", "inside", "succ", "inits")

    def snapshot(self) -> dict:
        """Everything needed to continue the search (the keys are recomputed on resume:
        symmetry representatives number records per model, so they are not stored)."""
        g = self.graph
        n = len(g)
        cur = self.current if self.current is not None and self.current < n else None
        graph = {name: getattr(g, name) for name in self._GRAPH}
        if isinstance(g.succ, SuccRows):  # plain dicts in the file (SuccRows on resume)
            graph["succ"] = list(g.succ)
        for name in ("parent", "depth", "expanded", "inside"):  # plain containers in the file
            graph[name] = [bool(x) for x in graph[name]] if name in ("expanded", "inside") \
                else list(graph[name])
        graph["states"] = [g.state(i) for i in range(n)]  # stored codes index this model's tables
        return {"graph": graph,
                "ev_sat": self.ev_sat, "failed": set(self.failed), "witness": dict(self.witness),
                "cex": list(self.cex), "generated": self.generated, "frontier": self.frontier,
                "pending": [i for i in (self.pending or ()) if i < n], "current": cur,
                "states": n}

    def restore(self, snap: dict) -> None:
        """Continue from :meth:`snapshot` (re-keys and re-interns every stored state)."""
        g = self.graph
        compact = isinstance(g.succ, SuccRows)
        for name in self._GRAPH:
            setattr(g, name, snap["graph"][name])
        if compact and g.succ is not None:
            rows = g.succ
            g.succ = SuccRows(rows)
            for u, done in enumerate(g.expanded):
                if done:
                    g.succ.freeze(u)
        for i, s in enumerate(g.states):
            s = self.intern(s)
            g.states[i] = self.encode(s)
            g.index[self.key(s)] = i
        self.ev_sat = snap["ev_sat"]
        self.failed, self.witness = set(snap["failed"]), dict(snap["witness"])
        self.cex = list(snap["cex"])
        self.generated, self.frontier = snap["generated"], snap["frontier"]
        self.resumed = list(snap["pending"])
        self.resumed_current = snap["current"]
        self.last_ckpt = (len(g), time.monotonic())

    def _maybe_checkpoint(self) -> None:
        """Write a checkpoint when due: ``checkpoint_every`` new states (at least a tenth of the
        graph) or ``checkpoint_seconds`` (at least ten times the last write), so that writing
        costs a bounded fraction of the search however large the graph grows."""
        o = self.opts
        if o.checkpoint is None:
            return
        n, t = self.last_ckpt
        size = len(self.graph)
        now = time.monotonic()
        if size - n >= max(o.checkpoint_every, n // 10) or (
                size > n and now - t >= max(o.checkpoint_seconds, 10 * self.ckpt_cost)):
            o.checkpoint(self.snapshot())
            done = time.monotonic()
            self.ckpt_cost = done - now
            self.last_ckpt = (size, done)

    # -- bookkeeping -------------------------------------------------------------------------
    def _poll(self) -> None:
        n = len(self.graph)
        o = self.opts
        if _STOP_ALL.is_set():
            raise _Stop("interrupted")
        if o.max_states is not None and n >= o.max_states:
            raise _Stop("max-states")
        if n % 64 == 0:
            if self.deadline is not None and self.now() > self.deadline:
                raise _Stop("timeout")
            if o.max_memory_mb is not None and n % 1024 == 0 and _peak_mb() > o.max_memory_mb:
                raise _Stop("max-memory")
            if o.should_stop is not None and o.should_stop():
                raise _Stop("interrupted")
        if o.progress is not None and n % o.progress_every == 0:
            o.progress({"states": n, "generated": self.generated,
                        "depth": self.graph.depth[-1] if n else 0,
                        "seconds": time.monotonic() - self.start})

    def _fail(self, prop: Property, kind: str, path: tuple, reason: Any,
              cycle_start: int | None = None) -> None:
        if prop.name in self.failed:
            return
        self.failed.add(prop.name)
        why = reason if isinstance(reason, str) else ""
        self.cex.append(Counterexample(prop.name, kind, path, cycle_start, why, prop.claim))
        # tree paths are concrete runs even under symmetry reduction (see module docstring)
        if self.opts.stop_on_first:
            raise _Stop("violation")

    # -- checks ------------------------------------------------------------------------------
    def _check_state(self, i: int, s: Any) -> None:
        for p in self.always:
            if p.name not in self.failed:
                r = p.test(self.model, s)
                if r is not True and not (r and not isinstance(r, str)):
                    self._fail(p, "always", path_to(self.graph, i), r)
        for p in self.sometimes:
            if p.name not in self.witness and _truth(p.test(self.model, s)):
                self.witness[p.name] = path_to(self.graph, i)
        for j, p in enumerate(self.eventually):
            self.ev_sat[j].append(_truth(p.test(self.model, s)))

    def _check_step(self, u: int, s: Any, action: Any, t: Any) -> None:
        for p in self.transition:
            if p.name not in self.failed:
                r = p.test(self.model, s, action, t)
                if not _truth(r):
                    path = path_to(self.graph, u) + (Step(action, t),)
                    self._fail(p, "transition", path, r)

    # -- exploration -------------------------------------------------------------------------
    def _visit(self, state: Any, parent: int, action: Any, depth: int) -> tuple[int, bool]:
        key = self.key(state)
        g = self.graph
        i = g.index.get(key)
        if i is not None:
            return i, False
        self._poll()
        state = self.intern(state)
        i = g.add(key, self.encode(state), parent, action, depth)
        if not self.ts.within_boundary(state):
            g.inside[i] = False
            for j in range(len(self.eventually)):
                self.ev_sat[j].append(False)
            return i, False
        self._check_state(i, state)
        return i, True

    def _successors(self, u: int):
        g = self.graph
        ts = self.ts
        s = g.state(u)
        for a in ts.actions(s):
            t = ts.next_state(s, a)
            if t is None:
                continue
            self.generated += 1
            self._check_step(u, s, a, t)
            v, new = self._visit(t, u, a, g.depth[u] + 1)
            if g.succ is not None:
                g.edge(u, v, a, frozenset(ts.fairness_labels(s, a)))
            yield v, new
        g.expanded[u] = True  # only once every successor is recorded (a stop may come first)
        g.done(u)

    def _can_expand(self, u: int) -> bool:
        g = self.graph
        if not g.inside[u]:
            return False
        md = self.opts.max_depth
        if md is not None and g.depth[u] >= md:
            self.frontier += 1
            return False
        return True

    def _inits(self) -> list[int]:
        out = []
        for s in self.ts.init_states():
            i, new = self._visit(s, -1, None, 0)
            if new or i not in self.graph.inits:
                self.graph.inits.append(i)
                out.append(i)
        return out

    def bfs(self) -> None:
        if self.resumed is not None:  # the state being expanded when it stopped comes first
            cur = [self.resumed_current] if self.resumed_current is not None else []
            queue = self.pending = deque(cur + self.resumed)
        else:
            queue = self.pending = deque(self._inits())
        while queue:
            self._maybe_checkpoint()
            u = self.current = queue.popleft()
            if not self._can_expand(u):
                self.current = None
                continue
            for v, new in self._successors(u):
                if new:
                    queue.append(v)
            self.current = None
        self.current = None

    def dfs(self) -> None:
        g = self.graph
        if self.resumed is not None:  # the state being expanded when it stopped comes first
            cur = [self.resumed_current] if self.resumed_current is not None else []
            stack = self.pending = self.resumed + cur
        else:
            stack = self.pending = list(reversed(self._inits()))
        while stack:
            self._maybe_checkpoint()
            u = self.current = stack.pop()
            if g.expanded[u] or not self._can_expand(u):
                self.current = None
                continue
            for v, new in self._successors(u):
                if new:
                    stack.append(v)
                elif self.opts.max_depth is not None and g.depth[u] + 1 < g.depth[v]:
                    self._reparent(u, v, stack)
            self.current = None
        self.current = None

    def _reparent(self, u: int, v: int, stack: list) -> None:
        """Depth-bounded DFS: a state met again at a smaller depth is expanded again."""
        g = self.graph
        d = g.depth[u] + 1
        s = g.state(u)
        for a in self.ts.actions(s):
            t = self.ts.next_state(s, a)
            if t is not None and self.key(t) == self.key(g.state(v)):
                g.states[v] = self.encode(self.intern(t))
                g.parent[v], g.via[v], g.depth[v] = u, a, d
                break
        if not g.expanded[v]:
            self.frontier -= 1
        g.expanded[v] = False
        stack.append(v)


def _peak_mb() -> float:
    """Peak resident memory of this process in MiB (``ru_maxrss``: KiB on Linux)."""
    import resource
    import sys

    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return peak / (1024 * 1024) if sys.platform == "darwin" else peak / 1024


def _truth(r: Any) -> bool:
    return r is True or (bool(r) and not isinstance(r, str))


def check(model: Any, options: Options | None = None, **kw: Any) -> CheckResult:
    """Explore ``model`` and check its properties.

    Parameters
    ----------
    model : TransitionSystem
    options : Options, optional
    **kw
        Overrides of :class:`Options` fields (``symmetry=True``, ``max_depth=5``...), applied
        to a copy (:func:`dataclasses.replace`): ``options`` itself is never changed.

    Returns
    -------
    CheckResult
        ``outcome`` is :class:`Counterexample` (first violation; shortest with BFS),
        :class:`Incomplete` (a budget ran out first) or :class:`Verified` (with the bound).

    Notes
    -----
    ``eventually`` properties are decided only on the explored graph: a run cut off by the depth
    bound is "holds-within-bound", never "holds". When a budget runs out the liveness analysis
    still runs on what was explored, and any deadlock or fair cycle it finds is a real
    counterexample (the explored part is a genuine part of the state graph).
    """
    opts = options or Options()
    for name, value in kw.items():
        if name not in Options.__dataclass_fields__:
            raise TypeError(f"unknown option {name}={value!r}")
    if kw:
        opts = replace(opts, **kw)
    if opts.strategy not in ("bfs", "dfs"):
        raise ValueError(f"strategy={opts.strategy!r} is not 'bfs' or 'dfs'")
    search = _Search(model, opts)
    stopped = None
    alarm = _Alarm(opts.timeout, opts.clock)
    try:
        if _STOP_ALL.is_set():
            raise _Stop("interrupted")
        with alarm:
            search.bfs() if opts.strategy == "bfs" else search.dfs()
    except _Stop as e:
        stopped = e.reason
    except KeyboardInterrupt:
        stopped = "interrupted"
    if stopped is not None and stopped != "violation" and opts.checkpoint is not None:
        _consistent(search)
        try:
            opts.checkpoint(search.snapshot())  # what a resumed run continues from
        except (OSError, _Stop, KeyboardInterrupt):
            pass
    return _finish(search, stopped)


CLOCKS = ("wall", "cpu")
"""What an exploration's ``timeout`` counts (:class:`Options`)."""


def clock_of(name: str) -> Callable[[], float]:
    """The clock ``name`` of :data:`CLOCKS`: :func:`time.monotonic` or
    :func:`time.process_time`."""
    if name not in CLOCKS:
        raise ValueError(f"clock={name!r} is not one of {CLOCKS}")
    return time.monotonic if name == "wall" else time.process_time


class _Alarm:
    """A hard deadline: SIGALRM (wall clock) or SIGPROF (CPU time of the process) raises
    ``_Stop('timeout')`` even inside one long successor computation (exact arithmetic of high
    degree). Main thread on POSIX only; elsewhere the deadline is polled between states."""

    def __init__(self, timeout: float | None, clock: str = "wall") -> None:
        self.timeout = timeout
        self.clock = clock
        self.old: Any = None
        self.armed = False

    def __enter__(self) -> "_Alarm":
        import signal

        if (self.timeout is None or not hasattr(signal, "setitimer")
                or threading.current_thread() is not threading.main_thread()):
            return self
        self.sig, self.timer = ((signal.SIGALRM, signal.ITIMER_REAL) if self.clock == "wall"
                                else (signal.SIGPROF, signal.ITIMER_PROF))
        self.old = signal.signal(self.sig, _raise_timeout)
        # repeating: if exact arithmetic is inside a long C call, the next tick stops the run
        signal.setitimer(self.timer, max(self.timeout, 0.001) + 0.05, 0.25)
        self.armed = True
        return self

    def __exit__(self, *exc: Any) -> None:
        if self.armed:
            import signal

            signal.setitimer(self.timer, 0)
            signal.signal(self.sig, self.old)


def _raise_timeout(signum: int, frame: Any) -> None:
    # An exception raised inside a finalizer or a gc callback is printed and dropped by
    # Python ("Exception ignored in ..."); let the next tick of the repeating timer stop the
    # run instead.
    if frame is not None and (frame.f_code.co_name == "__del__" or any(
            getattr(cb, "__code__", None) is frame.f_code for cb in gc.callbacks)):
        return
    raise _Stop("timeout")


def _consistent(search: _Search) -> None:
    """After an asynchronous stop (SIGALRM) in the middle of storing a state: keep the
    states stored completely; unchecked states count as not satisfying ``eventually`` goals
    (they are unexpanded, so runs through them stay undecided)."""
    g = search.graph
    lists = [g.states, g.parent, g.via, g.depth, g.expanded, g.inside]
    if g.succ is not None:
        lists.append(g.succ)
    n = min(len(x) for x in lists)
    for x in lists:
        if isinstance(x, SuccRows):
            x.truncate(n)
        else:
            del x[n:]
    if len(g.index) > n:
        g.index = {k: v for k, v in g.index.items() if v < n}
    g.inits = [i for i in g.inits if i < n]
    if g.succ is not None and not isinstance(g.succ, SuccRows):
        for row in g.succ:
            for v in [v for v in row if v >= n]:
                del row[v]
    for sat in search.ev_sat:
        del sat[n:]
        sat.extend([False] * (n - len(sat)))


def _finish(search: _Search, stopped: str | None) -> CheckResult:
    if stopped is not None:
        _consistent(search)
    g = search.graph
    complete = stopped is None
    exhaustive = complete and search.frontier == 0 and all(g.inside)
    cycles = 0
    # The budget that stopped the exploration also bounds the analysis: none after a timeout,
    # an interruption or the memory limit (termination stays unknown, as for any incomplete run).
    if (search.eventually and stopped not in _HARD_STOPS
            and (stopped != "violation" or not search.opts.stop_on_first)):
        left = None if search.deadline is None else search.deadline - search.now()
        try:
            with _Alarm(left, search.opts.clock):
                if left is not None and left <= 0:
                    raise _Stop("timeout")
                cycles = _analyse_eventually_all(search, g)
        except _Stop as e:
            search.analysis_stopped = e.reason
        except KeyboardInterrupt:
            search.analysis_stopped = "interrupted"
        if search.analysis_stopped is not None:
            search.undecided.update(p.name for p in search.eventually
                                    if p.name not in search.failed)
    statuses = _statuses(search, complete, exhaustive)
    outcome = _outcome(search, stopped, exhaustive)
    return CheckResult(outcome, len(g), search.generated, max(g.depth, default=0),
                       search.frontier, time.monotonic() - search.start, statuses,
                       list(search.cex), dict(search.witness), search.opts.symmetry,
                       search.opts.strategy, cycles)


_HARD_STOPS = ("timeout", "interrupted", "max-memory")


def _analyse_eventually_all(search: _Search, g: Any) -> int:
    """The termination analysis (liveness) of every ``eventually`` property on the explored
    graph; records counterexamples and open states in ``search``; returns the largest number
    of cyclic components seen."""
    cycles = 0
    for j, p in enumerate(search.eventually):
        if search.opts.symmetry:
            cex, open_states, n_scc, undecided = analyse_eventually_quotient(
                search.ts, g, search.ev_sat[j], p, search.key)
            if undecided:
                search.undecided.add(p.name)
        else:
            cex, open_states, n_scc = analyse_eventually(search.ts, g, search.ev_sat[j],
                                                         p, True)
        cycles = max(cycles, n_scc)
        search.open_states[p.name] = open_states
        if cex is not None and p.name not in search.failed:
            search.failed.add(p.name)
            search.cex.append(cex)
    return cycles


def _statuses(search: _Search, complete: bool, exhaustive: bool) -> dict:
    out: dict = {}
    for p in search.always + search.transition:
        out[p.name] = (VIOLATED if p.name in search.failed else
                       NOT_APPLICABLE if p.applies is not None and not p.applies(search.model)
                       else HOLDS if exhaustive else HOLDS_WITHIN_BOUND if complete else UNKNOWN)
    for p in search.sometimes:
        out[p.name] = (WITNESSED if p.name in search.witness else
                       VIOLATED if p.name in search.failed else
                       NOT_WITNESSED)
    for p in search.unchecked:
        out[p.name] = UNCHECKED
    for p in search.eventually:
        open_states = search.open_states.get(p.name, 1)
        out[p.name] = (VIOLATED if p.name in search.failed else
                       UNKNOWN if not complete or p.name in search.undecided else
                       HOLDS if exhaustive or open_states == 0 else HOLDS_WITHIN_BOUND)
    return out


def _outcome(search: _Search, stopped: str | None, exhaustive: bool):
    if search.cex:
        return min(search.cex, key=lambda c: (c.kind in ("deadlock", "livelock"), c.length))
    if stopped is not None:
        return Incomplete(stopped, len(search.graph))
    if search.analysis_stopped is not None:
        return Incomplete(f"{search.analysis_stopped} in the termination analysis (every "
                          "other property was decided on the explored graph): "
                          + ", ".join(sorted(search.undecided)), len(search.graph))
    if search.undecided:
        return Incomplete("undecided under symmetry reduction (a quotient cycle that does not "
                          "lift to a fair concrete cycle): " + ", ".join(sorted(search.undecided)),
                          len(search.graph))
    o = search.opts
    return Verified({"depth": o.max_depth, "max_states": o.max_states, "timeout": o.timeout,
                     "exhaustive": exhaustive, "strategy": o.strategy,
                     "symmetry": o.symmetry,
                     "unchecked": [p.name for p in search.unchecked]})
