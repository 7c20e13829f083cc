"""The explored state graph of the model checker: concrete states, the BFS/DFS tree, the edges
with their fairness labels, and the tree path to a state.

Shared by the exploration (:mod:`kverify.check.explore`) and the termination analysis
(:mod:`kverify.check.liveness`, which unfolds quotient classes into a concrete graph).

Layer 6 (check).
"""

from __future__ import annotations

from array import array
from typing import Any, Hashable

from .outcome import Step

__all__ = ["Graph", "path_to"]


class Graph:
    """The explored state graph: concrete states (stored in the model's compact form, read back
with :meth:`Graph.state`), BFS/DFS tree, edges with fairness labels."""

    def __init__(self, record_edges: bool, decode: Any = None) -> None:
        self.decode = decode  # stored codes -> states (None: states are stored as they are)
        self.index: dict[Hashable, int] = {}
        self.states: list[Any] = []
        # compact columns: 4 bytes per parent and depth, 1 per flag (memory, issue 17)
        self.parent: Any = array("l")
        self.via: list[Any] = []
        self.depth: Any = array("l")
        self.expanded: Any = bytearray()
        self.inside: Any = bytearray()
        self.succ: Any = (
            (SuccRows() if _compact_rows() else []) if record_edges else None)
        self._labels: dict[frozenset, frozenset] = {}
        self._acts: dict[tuple, tuple] = {}  # equal edge payloads are one object
        self.inits: list[int] = []

    def add(self, key: Hashable, state: Any, parent: int, action: Any, depth: int) -> int:
        """Store a new state; returns its id."""
        i = len(self.states)
        self.index[key] = i
        self.states.append(state)
        self.parent.append(parent)
        self.via.append(action)
        self.depth.append(depth)
        self.expanded.append(0)
        self.inside.append(1)
        if self.succ is not None:
            self.succ.append({})
        return i

    def state(self, i: int) -> Any:
        """The stored state ``i`` (decoded)."""
        s = self.states[i]
        return s if self.decode is None else self.decode(s)

    def edge(self, u: int, v: int, action: Any, labels: frozenset) -> None:
        """Record the edge u -> v: the first action with each distinct set of fairness labels
        (``succ[u][v]`` is a tuple of ``(labels, action)`` pairs; label sets are shared)."""
        if self.succ is not None:
            labels = self._labels.setdefault(labels, labels)
            succ = self.succ
            row = succ.open_row(u) if type(succ) is SuccRows else succ[u]
            acts = row.get(v)
            new: tuple[tuple[frozenset[Any], Any], ...]
            if acts is None:
                new = ((labels, action),)
            elif all(lab != labels for lab, _ in acts):
                new = acts + ((labels, action),)
            else:
                return
            row[v] = self._acts.setdefault(new, new)

    def done(self, u: int) -> None:
        """State ``u`` is expanded: its successor row is complete (kept compactly from now on)."""
        succ = self.succ
        if type(succ) is SuccRows:
            succ.freeze(u)

    def __len__(self) -> int:
        return len(self.states)


def _compact_rows() -> bool:
    from ..numbers.legacy import legacy

    return not legacy("check4")


class SuccRows:
    """The successor rows of a :class:`Graph` (issue 17, fourth pass; ``KVERIFY_LEGACY=check4``
    keeps a list of dicts): ``rows[u]`` is the dict ``{v: ((labels, action), ...)}`` of state
    ``u``. A row is a dict while its state is being expanded; once complete
    (:meth:`freeze`) it is moved into two flat integer arrays (successor and payload number, 8 bytes
    each; equal payloads are one object already, numbered in a table), so a stored state costs
    16 bytes plus 16 per successor instead of a dict (about 230 bytes).
    Reading a frozen row builds a fresh dict (the termination analysis reads rows; the
    exploration writes only open rows).

    Examples
    --------
    >>> rows = SuccRows()
    >>> rows.append({})
    >>> rows.open_row(0)[3] = ("a",)
    >>> rows.freeze(0)
    >>> rows[0], len(rows), 3 in rows[0]
    ({3: ('a',)}, 1, True)
    >>> rows.open_row(0)[4] = ("b",)   # a frozen row opened again (a re-expanded state)
    >>> sorted(rows[0])
    [3, 4]
    """

    __slots__ = ("_open", "_start", "_count", "_data", "_payloads", "_pid")

    def __init__(self, rows: Any = ()) -> None:
        self._open: dict[int, dict] = {}
        self._start = array("q")
        self._count = array("l")   # -1: the row is open (in ``_open``)
        self._data = array("q")    # (v, payload id) pairs
        self._payloads: list = []
        self._pid: dict = {}
        for row in rows:
            self.append(dict(row))

    def append(self, row: dict) -> None:
        u = len(self._count)
        self._start.append(0)
        self._count.append(-1)
        self._open[u] = row

    def __len__(self) -> int:
        return len(self._count)

    def __getitem__(self, u: int) -> dict:
        c = self._count[u]
        if c < 0:
            return self._open[u]
        data, pay = self._data, self._payloads
        s = self._start[u]
        return {data[j]: pay[data[j + 1]] for j in range(s, s + 2 * c, 2)}

    def __iter__(self) -> Any:
        for u in range(len(self._count)):
            yield self[u]

    def open_row(self, u: int) -> dict:
        """The mutable row of ``u`` (a frozen row becomes open again)."""
        if self._count[u] >= 0:
            self._open[u] = self[u]
            self._count[u] = -1
        return self._open[u]

    def freeze(self, u: int) -> None:
        """Move the complete row of ``u`` into the flat arrays."""
        if self._count[u] >= 0:
            return
        row = self._open.pop(u)
        data, pid, pay = self._data, self._pid, self._payloads
        self._start[u] = len(data)
        self._count[u] = len(row)
        for v, acts in row.items():
            i = pid.get(acts)
            if i is None:
                i = pid[acts] = len(pay)
                pay.append(acts)
            data.append(v)
            data.append(i)

    def truncate(self, n: int) -> None:
        """Keep the rows of states ``< n`` and only their edges to states ``< n`` (after an
        asynchronous stop, :func:`kverify.check.explore._consistent`)."""
        for u in [u for u in self._open if u >= n]:
            del self._open[u]
        del self._start[n:]
        del self._count[n:]
        for u in range(len(self._count)):
            row = self[u]
            if any(v >= n for v in row):
                row = self.open_row(u)
                for v in [v for v in row if v >= n]:
                    del row[v]


def path_to(graph: Graph, i: int) -> tuple:
    """The tree path (tuple of :class:`Step`) from an initial state to state ``i``."""
    steps = []
    while i >= 0:
        steps.append(Step(graph.via[i], graph.state(i)))
        i = graph.parent[i]
    return tuple(reversed(steps))
