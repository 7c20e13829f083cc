"""The explored state graph of the model checker: concrete states, the BFS/DFS tree, the edges
with their fairness labels, and the tree path to a state.

Shared by the exploration (:mod:`kverify.check.explore`) and the termination analysis
(:mod:`kverify.check.liveness`, which unfolds quotient classes into a concrete graph).

Layer 6 (check).
"""

from __future__ import annotations

from typing import Any, Hashable

from .outcome import Step

__all__ = ["Graph", "path_to"]


class Graph:
    """The explored state graph: concrete states, BFS/DFS tree, edges with fairness labels."""

    def __init__(self, record_edges: bool) -> None:
        self.index: dict[Hashable, int] = {}
        self.states: list[Any] = []
        self.parent: list[int] = []
        self.via: list[Any] = []
        self.depth: list[int] = []
        self.expanded: list[bool] = []
        self.inside: list[bool] = []
        self.succ: list[dict[int, tuple[tuple[frozenset, Any], ...]]] | None = (
            [] if record_edges else None)
        self._labels: dict[frozenset, frozenset] = {}
        self.inits: list[int] = []

    def add(self, key: Hashable, state: Any, parent: int, action: Any, depth: int) -> int:
        """Store a new state; returns its id."""
        i = len(self.states)
        self.index[key] = i
        self.states.append(state)
        self.parent.append(parent)
        self.via.append(action)
        self.depth.append(depth)
        self.expanded.append(False)
        self.inside.append(True)
        if self.succ is not None:
            self.succ.append({})
        return i

    def edge(self, u: int, v: int, action: Any, labels: frozenset) -> None:
        """Record the edge u -> v: the first action with each distinct set of fairness labels
        (``succ[u][v]`` is a tuple of ``(labels, action)`` pairs; label sets are shared)."""
        if self.succ is not None:
            labels = self._labels.setdefault(labels, labels)
            row = self.succ[u]
            acts = row.get(v)
            if acts is None:
                row[v] = ((labels, action),)
            elif all(lab != labels for lab, _ in acts):
                row[v] = acts + ((labels, action),)

    def __len__(self) -> int:
        return len(self.states)


def path_to(graph: Graph, i: int) -> tuple:
    """The tree path (tuple of :class:`Step`) from an initial state to state ``i``."""
    steps = []
    while i >= 0:
        steps.append(Step(graph.via[i], graph.states[i]))
        i = graph.parent[i]
    return tuple(reversed(steps))
