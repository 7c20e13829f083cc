"""Look: the snapshot a robot takes, in its local frame, within the model's visibility.

The visibility rules are :mod:`kverify.models.visibility` (shared with the goal test of opaque
models):

* unlimited visibility: every robot and fixed point;
* obstructed (Section 1.2.4, opaque robots): robot ``j`` is hidden from ``i`` when another robot
  lies on the open segment ``r_i r_j``; with zero knowledge (Section 5.2) fixed points are
  hidden the same way;
* fat robots (Section 6.2, unit disks) with obstructed visibility: ``j`` is hidden when the open
  segment between the centres meets the open unit disk of a third robot;
* lights (Chapter 5): the colours of the visible robots, the observer's own included.

The visible robots are listed in a canonical order (sorted by local ``(x, y)``), so the
algorithm learns nothing from identities.

Examples
--------
>>> from kverify.geometry import pt
>>> from kverify.models.spec import model_spec
>>> R = [pt(0, 0), pt(1, 0), pt(2, 0)]
>>> [j for j in range(3) if visible(R, 0, j, model_spec("opaque-complete"))]
[0, 1]
"""

from __future__ import annotations

from functools import cmp_to_key
from typing import Sequence

from ..algorithms.base import Snapshot
from ..geometry import Point
from ..models import visibility as _vis
from ..models.spec import ModelSpec
from ..models.visibility import segment_meets_open_disk
from ..numbers import sign
from .frames import Frame

__all__ = ["take_snapshot", "visible", "fixed_visible", "segment_meets_open_disk"]


def visible(robots: Sequence[Point], i: int, j: int, model: ModelSpec) -> bool:
    """Can robot ``i`` see robot ``j`` in ``model``? (:func:`kverify.models.visibility.visible`)"""
    return _vis.visible(robots, i, j, model.visibility, model.fat)


def fixed_visible(robots: Sequence[Point], i: int, f: Point, model: ModelSpec) -> bool:
    """Can robot ``i`` see fixed point ``f``? Hidden only with obstructed visibility and zero
    knowledge (Section 5.2; :func:`kverify.models.visibility.fixed_visible`)."""
    return _vis.fixed_visible(robots, i, f, model.visibility, model.knowledge, model.fat)


def _local_order(a: tuple[Point, object], b: tuple[Point, object]) -> int:
    s = sign(a[0].x - b[0].x)
    return s if s != 0 else sign(a[0].y - b[0].y)


def take_snapshot(robots: Sequence[Point], lights: Sequence[str | None] | None, i: int,
                  fixed: Sequence[Point], k: int, model: ModelSpec, frame: Frame) -> Snapshot:
    """The snapshot of robot ``i`` (global positions in, local coordinates out)."""
    me = robots[i]
    seen = [j for j in range(len(robots)) if visible(robots, i, j, model)]
    items = [(frame.to_local(me, robots[j]), j) for j in seen]
    items.sort(key=cmp_to_key(_local_order))
    local = tuple(p for p, _ in items)
    order = [j for _, j in items]
    cols = tuple(lights[j] for j in order) if (model.lights and lights is not None) else None
    fx = tuple(frame.to_local(me, f) for f in fixed if fixed_visible(robots, i, f, model))
    return Snapshot(robots=local, me=order.index(i), fixed=fx, k=k, agreement=model.agreement,
                    lights=cols, visibility=model.visibility, fat=model.fat)
