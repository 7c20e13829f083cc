"""Deciding ``eventually`` properties on an explored state graph: deadlocks and fair livelocks.

A run violates ``eventually p`` when it never meets a ``p``-state. In a finite explored graph
such a run either stops in a state without successors (a *deadlock*) or stays forever in a
strongly connected component of ``not p`` states (a *livelock*). Section 1.2.6 assumes a fair
scheduler ("each robot is activated infinitely often"), so a component counts only when the
model's ``fair(labels)`` hook accepts the union of the fairness labels of its internal steps; the
reported cycle is a closed walk through one step carrying each of those labels, hence itself fair.

Strongly connected components come from :func:`strongly_connected_components` (Tarjan's
algorithm on the exploration's own successor rows; it was networkx's, on a copy of the graph).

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

from .protocol import Property, is_fair
from .outcome import Counterexample, Step

__all__ = ["analyse_eventually", "analyse_eventually_quotient", "not_p_region",
           "strongly_connected_components"]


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
    """The strongly connected components of the region's subgraph that contain a cycle (more
    than one state, or a self-loop), read directly off the exploration's successor rows."""
    from ..numbers.legacy import legacy

    if legacy("check4"):
        return [c for c in strongly_connected_components(graph.succ, region)
                if len(c) > 1 or any(u in graph.succ[u] for u in c)]
    return strongly_connected_components(graph.succ, region, size=len(graph), cyclic_only=True)


def strongly_connected_components(succ: Any, nodes: Any, size: int | None = None,
                                  cyclic_only: bool = False) -> list[set[int]]:
    """Tarjan's algorithm, iterative, on the subgraph of ``succ`` (``succ[u]`` iterates over
    the successors of ``u``) induced by ``nodes``; components in reverse topological order.

    It replaces networkx here (issue 17): no copy of the graph is built, so the termination
    analysis needs no memory beyond its own index tables. With ``size`` (the nodes are
    integers below it) those tables are flat arrays (8 bytes per node instead of dictionary
    entries); ``cyclic_only`` keeps only the components that contain a cycle (more than one
    node, or a self-loop), so the trivial components of an acyclic region are not stored
    (issue 17, fourth pass: they were a set per state).

    Examples
    --------
    >>> succ = {0: [1], 1: [2], 2: [0, 3], 3: [3], 4: [0]}
    >>> sorted(sorted(c) for c in strongly_connected_components(succ, [0, 1, 2, 3]))
    [[0, 1, 2], [3]]
    >>> succ = {0: [1], 1: [2], 2: [0, 3], 3: [], 4: [0]}
    >>> strongly_connected_components(succ, [0, 1, 2, 3, 4], size=5, cyclic_only=True)
    [{0, 1, 2}]
    """
    inside = nodes if isinstance(nodes, (set, dict, frozenset)) else set(nodes)
    index: Any
    low: Any
    if size is not None:
        from array import array

        index = array("q", [-1]) * size
        low = array("q", [-1]) * size
        on_stack: Any = bytearray(size)

        def fresh(v: int) -> bool:
            return index[v] < 0
    else:
        index = {}
        low = {}
        on_stack = {}

        def fresh(v: int) -> bool:
            return v not in index
    stack: list[int] = []
    out: list[set[int]] = []
    counter = 0
    for root in nodes:
        if not fresh(root):
            continue
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on_stack[root] = 1
        work = [(root, iter(succ[root]))]
        while work:
            u, it = work[-1]
            pushed = False
            for v in it:
                if v not in inside:
                    continue
                if fresh(v):
                    index[v] = low[v] = counter
                    counter += 1
                    stack.append(v)
                    on_stack[v] = 1
                    work.append((v, iter(succ[v])))
                    pushed = True
                    break
                if on_stack[v] and index[v] < low[u]:
                    low[u] = index[v]
            if pushed:
                continue
            work.pop()
            if work:
                p = work[-1][0]
                if low[u] < low[p]:
                    low[p] = low[u]
            if low[u] == index[u]:
                comp = set()
                while True:
                    w = stack.pop()
                    on_stack[w] = 0
                    comp.add(w)
                    if w == u:
                        break
                if not cyclic_only or len(comp) > 1 or u in succ[u]:
                    out.append(comp)
    return out


def _labels(graph: Any, comp: set[int]) -> frozenset:
    out: set = set()
    for u in comp:
        for v, acts in graph.succ[u].items():
            if v in comp:
                for labels, _ in acts:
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
    out = [Step(None, graph.state(ids[0]))]
    for k in range(1, len(ids)):
        a = actions[k - 1] if actions is not None else _some_action(graph, ids[k - 1], ids[k])
        out.append(Step(a, graph.state(ids[k])))
    return tuple(out)


def _some_action(graph: Any, u: int, v: int) -> Any:
    return graph.succ[u][v][0][1]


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
              if v in comp for lab, act in acts]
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


# -- eventually properties on the symmetry-reduced graph ------------------------------------------
def analyse_eventually_quotient(model: Any, graph: Any, sat: list[bool], prop: Property,
                                key: Any, budget: int = 200_000
                                ) -> tuple[Counterexample | None, int, int, bool]:
    """Decide ``eventually prop`` on the quotient graph of a symmetry-reduced search.

    The reduced graph is the quotient of the state graph by a group ``G`` of automorphisms of
    the transition system (the same hypothesis that makes the reduction sound for safety): its
    states are classes, and every concrete step ``s -> t`` projects onto a quotient edge
    ``[s] -> [t]``. Hence

    * a class without successors is a concrete deadlock (its stored state is concrete);
    * a concrete cycle projects onto a closed walk, so a quotient region without cycles proves
      that no run avoids ``prop`` forever (no livelock, fair or not);
    * a cyclic quotient component is *unfolded*: the concrete states of its classes reachable
      from one concrete member are explored without reduction (at most ``budget`` of them), and
      their fair cycles found as in :func:`analyse_eventually`. By symmetry this decides the
      component (see :func:`_lifted_lasso`); over budget, it is left *undecided* (the unreduced
      run decides it). A component where no robot completes a cycle has no fair run.

    Counterexamples are concrete runs (exact replay): every path is lifted the same way.

    Returns
    -------
    (counterexample or None, open_states, nontrivial_sccs, undecided)
    """
    region = not_p_region(graph, sat)
    open_states = sum(1 for i in region if not graph.expanded[i])
    dead = [i for i in region if graph.expanded[i] and not graph.succ[i]]
    sccs = _cyclic_sccs(graph, region)
    cands = []
    if dead:
        d = min(dead, key=lambda i: (_depth(region, i), i))
        path = _lift(model, graph, key, _region_ids(region, d))
        if path is not None:
            cands.append(Counterexample(prop.name, "deadlock", path, None,
                                        "a maximal run ends without satisfying it", prop.claim,
                                        True))
    undecided = bool(dead) and not cands
    for comp in sorted(sccs, key=lambda c: min(_depth(region, i) for i in c)):
        if not any(lab for u in comp for v, acts in graph.succ[u].items() if v in comp
                   for lab, _ in acts):
            continue  # no robot completes a cycle inside: no fair run stays here
        found = _lifted_lasso(model, graph, key, region, comp, prop, budget)
        if isinstance(found, Counterexample):
            cands.append(found)
            break
        if found is None:
            undecided = True
    cex = min(cands, key=lambda c: c.length) if cands else None
    return cex, open_states, len(sccs), undecided and cex is None


def _region_ids(region: dict[int, int], i: int) -> list[int]:
    ids = []
    while i >= 0:
        ids.append(i)
        i = region[i]
    return ids[::-1]


def _lift_step(model: Any, key: Any, cur: Any, target: Any, want: frozenset | None
               ) -> tuple[Any, Any] | None:
    """An action from ``cur`` into the class ``target`` (key), preferring one whose fairness
    labels have the size of ``want``."""
    from .protocol import fairness_labels

    best = None
    for a in model.actions(cur):
        t = model.next_state(cur, a)
        if t is None or key(t) != target:
            continue
        if want is None or len(fairness_labels(model, cur, a)) == len(want):
            return a, t
        if best is None:
            best = (a, t)
    return best


def _lift(model: Any, graph: Any, key: Any, ids: list[int], start: Any = None
          ) -> tuple | None:
    """Concrete steps following the quotient walk ``ids`` (from ``start``, else the stored
    initial state ``ids[0]``), or None when some step has no concrete counterpart."""
    cur = graph.state(ids[0]) if start is None else start
    steps = [Step(None, cur)]
    for u, v in zip(ids, ids[1:]):
        want = graph.succ[u][v][0][0] if graph.succ[u].get(v) else None
        hit = _lift_step(model, key, cur, key(graph.state(v)), want)
        if hit is None:
            return None
        cur = hit[1]
        steps.append(Step(hit[0], cur))
    return tuple(steps)


def _lifted_lasso(model: Any, graph: Any, key: Any, region: dict[int, int], comp: set[int],
                  prop: Property, budget: int) -> Counterexample | None | bool:
    """A fair concrete cycle over the classes of the quotient component ``comp``.

    Explores the concrete states of those classes reachable from one concrete member ``c0``
    without leaving them (at most ``budget`` states). Every concrete cycle over ``comp`` is the
    image under a symmetry of one through this set, and a renaming keeps a cycle fair (fairness
    asks every robot to act), so the set has a fair cycle iff ``comp`` has one.

    Returns
    -------
    Counterexample (exact), False (no fair cycle over ``comp``), or None (budget exceeded, or
    a step did not lift).
    """
    entry = min(comp, key=lambda i: (_depth(region, i), i))
    classes = {key(graph.state(i)) for i in comp}
    found = _unfold(model, key, classes, graph.state(entry), budget)  # stored: concrete
    if found is None or found is False:
        return found
    prefix = _lift(model, graph, key, _region_ids(region, entry))
    if prefix is None:
        return None
    end = prefix[-1].state
    if model.key(end) != model.key(graph.state(entry)):  # the lifted run ends at another member of the class
        found = _unfold(model, key, classes, end, budget)
        if not found:
            return None
    cg, sub, comp2 = found
    inner = _lasso(cg, sub, comp2, prop, True)
    assert inner.cycle_start is not None
    return Counterexample(prop.name, "livelock", prefix + inner.path[1:],
                          inner.cycle_start + len(prefix) - 1,
                          "a fair cycle of states that never satisfy it", prop.claim, True)


def _unfold(model: Any, key: Any, classes: set, c0: Any, budget: int) -> Any:
    """The concrete graph over ``classes`` from ``c0``: (graph, region, fair component), or
    False (no fair cycle), or None (over budget)."""
    from .graph import Graph
    from .protocol import fairness_labels, key_of

    concrete = key_of(model)
    cg = Graph(record_edges=True)
    cg.inits.append(cg.add(concrete(c0), c0, -1, None, 0))
    queue = deque([0])
    while queue:
        u = queue.popleft()
        s = cg.states[u]
        for a in model.actions(s):
            t = model.next_state(s, a)
            if t is None or key(t) not in classes:
                continue
            ck = concrete(t)
            v = cg.index.get(ck)
            if v is None:
                if len(cg) >= budget:
                    return None
                v = cg.add(ck, t, u, a, cg.depth[u] + 1)
                queue.append(v)
            cg.edge(u, v, a, fairness_labels(model, s, a))
        cg.expanded[u] = True
    sub = not_p_region(cg, [False] * len(cg))
    fair = [c for c in _cyclic_sccs(cg, sub) if is_fair(model, _labels(cg, c))]
    if not fair:
        return False
    return cg, sub, min(fair, key=lambda c: min(_depth(sub, i) for i in c))
