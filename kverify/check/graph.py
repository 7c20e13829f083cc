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
        self.succ: list[dict[int, tuple[tuple[frozenset, Any], ...]]] | None = (
            [] if record_edges else None)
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
            row = self.succ[u]
            acts = row.get(v)
            new: tuple[tuple[frozenset[Any], Any], ...]
            if acts is None:
                new = ((labels, action),)
            elif all(lab != labels for lab, _ in acts):
                new = acts + ((labels, action),)
            else:
                return
            row[v] = self._acts.setdefault(new, new)

    def __len__(self) -> int:
        return len(self.states)


def path_to(graph: Graph, i: int) -> tuple:
    """The tree path (tuple of :class:`Step`) from an initial state to state ``i``."""
    steps = []
    while i >= 0:
        steps.append(Step(graph.via[i], graph.state(i)))
        i = graph.parent[i]
    return tuple(reversed(steps))
