"""Deciding ``eventually`` properties on an explored state graph: deadlocks and fair livelocks.

A run violates ``eventually p`` when it never meets a ``p``-state. In a finite explored graph
such a run either stops in a state without successors (a *deadlock*) or stays forever in a
strongly connected component of ``not p`` states (a *livelock*). Section 1.2.6 assumes a fair
scheduler ("each robot is activated infinitely often"), so a component counts only when the
model's ``fair(labels)`` hook accepts the union of the fairness labels of its internal steps; the
reported cycle is a closed walk through one step carrying each of those labels, hence itself fair.

Strongly connected components come from :func:`networkx.strongly_connected_components`.

Examples
--------
>>> from kverify.check.explore import check
>>> from kverify.check.toy import TinyRobots
>>> r = check(TinyRobots(4, 2, stuck=True))
>>> r.outcome.kind, r.outcome.cycle_start is not None
('livelock', True)
"""

from __future__ import annotations

from collections import deque
from typing import Any

import networkx as nx

from .model import Property, is_fair
from .outcome import Counterexample, Step

__all__ = ["analyse_eventually", "not_p_region"]


def not_p_region(graph: Any, sat: list[bool]) -> dict[int, int]:
    """States reachable from an initial state through ``not p`` states only.

    Returns
    -------
    dict
        state id -> parent id in a breadth-first tree of the region (-1 for initial states).
    """
    parent: dict[int, int] = {}
    queue: deque[int] = deque()
    for i in graph.inits:
        if not sat[i] and i not in parent:
            parent[i] = -1
            queue.append(i)
    while queue:
        u = queue.popleft()
        for v in graph.succ[u]:
            if not sat[v] and v not in parent:
                parent[v] = u
                queue.append(v)
    return parent


def analyse_eventually(model: Any, graph: Any, sat: list[bool], prop: Property,
                       exact: bool = True) -> tuple[Counterexample | None, int, int]:
    """Look for a deadlock or a fair livelock avoiding ``prop``.

    Returns
    -------
    (counterexample or None, open_states, nontrivial_sccs)
        ``open_states`` counts region states that were not expanded (depth bound, boundary,
        budget): runs through them are undecided.
    """
    region = not_p_region(graph, sat)
    open_states = sum(1 for i in region if not graph.expanded[i])
    dead = [i for i in region if graph.expanded[i] and not graph.succ[i]]
    sccs = _cyclic_sccs(graph, region)
    fair = [c for c in sccs if is_fair(model, _labels(graph, c))]
    cands = []
    if dead:
        d = min(dead, key=lambda i: (_depth(region, i), i))
        cands.append(Counterexample(prop.name, "deadlock", _region_path(graph, region, d),
                                    None, "a maximal run ends without satisfying it",
                                    prop.claim, exact))
    if fair:
        comp = min(fair, key=lambda c: min(_depth(region, i) for i in c))
        cands.append(_lasso(graph, region, comp, prop, exact))
    cex = min(cands, key=lambda c: c.length) if cands else None
    return cex, open_states, len(sccs)


def _depth(region: dict[int, int], i: int) -> int:
    d = 0
    while region[i] >= 0:
        i = region[i]
        d += 1
    return d


def _cyclic_sccs(graph: Any, region: dict[int, int]) -> list[set[int]]:
    g = nx.DiGraph()
    g.add_nodes_from(region)
    for u in region:
        for v in graph.succ[u]:
            if v in region:
                g.add_edge(u, v)
    return [c for c in nx.strongly_connected_components(g)
            if len(c) > 1 or any(u in graph.succ[u] for u in c)]


def _labels(graph: Any, comp: set[int]) -> frozenset:
    out: set = set()
    for u in comp:
        for v, acts in graph.succ[u].items():
            if v in comp:
                for labels in acts:
                    out |= labels
    return frozenset(out)


def _region_path(graph: Any, region: dict[int, int], i: int) -> tuple:
    ids = []
    while i >= 0:
        ids.append(i)
        i = region[i]
    ids.reverse()
    return _steps(graph, ids)


def _steps(graph: Any, ids: list[int], actions: list | None = None) -> tuple:
    """Steps along consecutive state ids (the first state has action ``None``)."""
    out = [Step(None, graph.states[ids[0]])]
    for k in range(1, len(ids)):
        a = actions[k - 1] if actions is not None else _some_action(graph, ids[k - 1], ids[k])
        out.append(Step(a, graph.states[ids[k]]))
    return tuple(out)


def _some_action(graph: Any, u: int, v: int) -> Any:
    return next(iter(graph.succ[u][v].values()))


def _inner_path(graph: Any, comp: set[int], a: int, b: int) -> list[int]:
    """Shortest path a -> b inside ``comp`` (ids, a first, b last; [a] when a == b)."""
    if a == b:
        return [a]
    parent = {a: -1}
    queue = deque([a])
    while queue:
        u = queue.popleft()
        for v in graph.succ[u]:
            if v in comp and v not in parent:
                parent[v] = u
                if v == b:
                    out = [b]
                    while parent[out[-1]] >= 0:
                        out.append(parent[out[-1]])
                    return out[::-1]
                queue.append(v)
    raise AssertionError("strongly connected component is not strongly connected")


def _fair_walk(graph: Any, comp: set[int], start: int) -> tuple[list[int], list]:
    """A closed walk from ``start`` through one internal step per fairness label."""
    needed = [(u, v, lab, act) for u in sorted(comp) for v, acts in graph.succ[u].items()
              if v in comp for lab, act in acts.items()]
    covered: set = set()
    ids: list[int] = [start]
    acts: list = []
    for u, v, lab, act in needed:
        if lab <= covered:
            continue
        _extend(graph, comp, ids, acts, u)
        ids.append(v)
        acts.append(act)
        covered |= lab
    if len(ids) == 1:  # no labelled step: any step out of start inside the component
        v = min(w for w in graph.succ[start] if w in comp)
        ids.append(v)
        acts.append(_some_action(graph, start, v))
    _extend(graph, comp, ids, acts, start)
    return ids, acts


def _extend(graph: Any, comp: set[int], ids: list[int], acts: list, target: int) -> None:
    seg = _inner_path(graph, comp, ids[-1], target)
    for k in range(1, len(seg)):
        acts.append(_some_action(graph, seg[k - 1], seg[k]))
    ids.extend(seg[1:])


def _lasso(graph: Any, region: dict[int, int], comp: set[int], prop: Property, exact: bool
           ) -> Counterexample:
    entry = min(comp, key=lambda i: (_depth(region, i), i))
    prefix = _region_path(graph, region, entry)
    ids, acts = _fair_walk(graph, comp, entry)
    cycle = _steps(graph, ids, acts)[1:]
    return Counterexample(prop.name, "livelock", prefix + cycle, len(prefix) - 1,
                          "a fair cycle of states that never satisfy it", prop.claim,
                          exact)
