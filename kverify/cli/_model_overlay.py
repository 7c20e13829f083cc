"""``kverify plot --model KEY``: draw the classifier's witness for one model.

Draws the thesis's witness line (the y-axis for the one-axis models, the line L of Theorems
4.3.1 / 5.3.1), the axes of the adversary's group, the orbits of the obstruction's group
(one colour each), the pivot positions of Definition 6.2.1, the symmetric final configuration
(labelled points) when one was built, and the verdict in the title.
"""

from __future__ import annotations

import argparse
from typing import Any

__all__ = ["model_overlay"]


def _pt(xy: list[str]) -> Any:
    from ..geometry import Point
    from ..numbers import parse_number

    return Point(parse_number(xy[0]), parse_number(xy[1]))


def _orbits(config: Any, ob: dict[str, Any]) -> list[list[str]]:
    return [orb["orbit"] for orb in ob["fixed_orbits"]]


def model_overlay(config: Any, args: argparse.Namespace, overlay: Any) -> None:
    """Fill ``overlay`` with the witness of ``classify(config, args.model)``."""
    from ..classify import classify
    from ..models import check_model_key

    key = check_model_key(args.model)
    rep = classify(config, key, construct=True)
    w, ob = rep["witness"], rep["obstruction"]
    axes = list(overlay.axes)
    if "axis" in w:
        axes.append((_pt(w["axis"]["point"]), _pt(w["axis"]["direction"]), "y (agreed axis)"))
    if "L" in w:
        axes.append((_pt(w["L"]["point"]), _pt(w["L"]["direction"]), "L (witness)"))
    for i, ax in enumerate(ob["adversary"].get("axes", [])):
        axes.append((_pt(ax["point"]), _pt(ax["direction"]), f"A{i + 1} (adversary)"))
    overlay.axes = axes
    if not overlay.orbits:
        overlay.orbits = _orbits(config, ob)
    points = list(overlay.points)
    thesis = getattr(args, "labels", "index") == "thesis"
    for p in w.get("pivot_positions") or []:
        points.append((_pt(p["point"]), p["name"]))
    fin = ob.get("final") or {}
    if fin.get("built"):
        for i, xy in enumerate(fin["configuration"]["robots"]):
            points.append((_pt(xy), f"s_{i + 1}" if thesis else f"s{i}"))
    overlay.points = points
    thm = ",".join(rep["theorems"]) or "-"
    agree = {None: "not compared", True: "agree", False: "DISAGREE"}[rep["agree"]]
    overlay.title = (f"{key}: class {rep['class']}, {rep['verdict']} (Thm {thm}); obstruction "
                     f"{'found' if ob['found'] else 'not found'}; {agree}")
    overlay.notes = list(overlay.notes) + [ob["argument"]] + (
        ["s: the symmetric final configuration built by the obstruction check"] if fin.get("built") else [])
