"""JSON-ready reports of symmetry groups and views (the ``kverify symmetry`` / ``view`` contract).

Numbers are exact strings (:func:`kverify.numbers.to_str`); points are ``[x, y]``; labels
``r<i>`` / ``f<j>`` index the input lists.

Examples
--------
>>> from kverify.configuration import Configuration
>>> from kverify.geometry import pt
>>> c = Configuration(robots=(pt(1, 1), pt(-1, 1)), fixed=(pt(2, 0), pt(-2, 0)), k=1)
>>> d = symmetry_report(c)
>>> d["order"], d["axes"], d["orbits"], d["fixed"]["order"]
(2, [{'point': ['0', '1/2'], 'direction': ['0', '1']}], [['r0', 'r1'], ['f0', 'f1']], 4)
"""

from __future__ import annotations

from typing import Any

from ..configuration import Configuration
from ..geometry import Isometry, Point
from ..numbers import to_str
from .config_groups import configuration_group, fixed_group, orbit_labels
from .group import SymmetryGroup
from .views import (View, ViewEntry, at_centre, lemma_421_line_of_symmetry, lemma_422_rotational,
                    view_minus, view_plus)

__all__ = ["group_report", "symmetry_report", "view_report", "entry_json"]


def _rotation_json(g: Isometry, centre: Point | None) -> dict[str, Any]:
    return {"centre": centre.strs() if centre is not None else None,
            "angle": {"cos": to_str(g.a), "sin": to_str(g.c)}}


def group_report(g: SymmetryGroup) -> dict[str, Any]:
    """``order``, ``rotation_order``, ``kind``, ``centre``, ``axes``, ``rotations`` of a group.

    ``rotations`` lists every rotation, the identity first, by increasing angle. For the
    infinite group of a single position ``order`` and ``rotation_order`` are 0 and
    ``infinite`` is true.
    """
    return {"order": g.order, "rotation_order": g.rotation_order, "kind": g.kind,
            "infinite": g.is_infinite(),
            "centre": g.centre.strs() if g.centre is not None else None,
            "axes": [{"point": a.point.strs(), "direction": a.direction.strs()} for a in g.axes],
            "rotations": [_rotation_json(r, g.centre) for r in g.rotations]}


def symmetry_report(c: Configuration, lights: bool = True) -> dict[str, Any]:
    """The ``kverify symmetry --json`` object: ``Aut(R u F)``, its orbits, and ``Aut(F)``."""
    g = configuration_group(c, lights)
    out = group_report(g)
    out["orbits"] = orbit_labels(c, g)
    out["stabilizer_orders"] = _stabilizer_orders(c, g)
    out["fixed"] = group_report(fixed_group(c))
    return out


def _stabilizer_orders(c: Configuration, g: SymmetryGroup) -> dict[str, int | None]:
    """``|Stab(p)|`` per label, from the elements fixing ``p`` (None for the infinite group).

    The orbit-stabilizer theorem ``|orbit| * |Stab| = |G|`` is checked by the tests.
    """
    labels = [f"r{i}" if i < c.n else f"f{i - c.n}" for i in range(c.n + c.m)]
    if g.is_infinite():
        return {lab: None for lab in labels}
    return {lab: len(g.stabilizer(i)) for i, lab in enumerate(labels)}


def entry_json(e: ViewEntry) -> list[Any]:
    """One view entry ``(q, t, d2, x)`` as ``[q, "t", "d2", "r"|"f"]``."""
    q, t, d2, x = e
    return [q, to_str(t), to_str(d2), "r" if x == 0 else "f"]


def _view_json(v: View) -> list[list[Any]]:
    return [entry_json(e) for e in v]


def view_report(c: Configuration, fixed_only: bool = False) -> dict[str, Any]:
    """The ``kverify view --json`` object: ``V+``, ``V-`` and ``V`` of every point, the lemmas.

    With ``fixed_only`` the views are those of ``F`` alone (Definition 5.3.2), labels ``f<j>``,
    and the master rays (minimum view, and the literal highest view) are added.
    """
    if fixed_only:
        out = view_report(Configuration(robots=(), fixed=c.fixed, k=c.k))
        out["master_rays"] = {"minimum": _rays_json(c, False), "highest": _rays_json(c, True)}
        return out
    points = []
    for i in range(c.n + c.m):
        label = f"r{i}" if i < c.n else f"f{i - c.n}"
        if at_centre(c, i):
            points.append({"label": label, "at_centre": True})
            continue
        vp, vm = view_plus(c, i), view_minus(c, i)
        points.append({"label": label, "at_centre": False, "plus": _view_json(vp),
                       "minus": _view_json(vm), "view": "plus" if vp <= vm else "minus"})
    return {"centre": c.centroid().strs(), "points": points,
            "min_view": _min_labels(c, points),
            "lemma_4_2_1_line_of_symmetry": lemma_421_line_of_symmetry(c),
            "lemma_4_2_2_rotational": lemma_422_rotational(c)}


def _rays_json(c: Configuration, highest: bool) -> list[dict[str, Any]]:
    from .notions import master_rays

    return [{"direction": r.direction.strs(), "fixed": [f"f{j}" for j in r.fixed],
             "chosen": f"f{r.chosen}"} for r in master_rays(c, highest=highest)]


def _min_labels(c: Configuration, points: list[dict[str, Any]]) -> list[str]:
    views = {}
    for i, p in enumerate(points):
        if not p["at_centre"]:
            views[p["label"]] = min(view_plus(c, i), view_minus(c, i))
    if not views:
        return []
    best = min(views.values())
    return [lab for lab, v in views.items() if v == best]
