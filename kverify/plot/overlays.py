"""Overlays of ``kverify plot`` (and :func:`kverify.plot`): what other layers draw on a picture.

An overlay provider is ``provider(config, options, overlay) -> None``; it fills part of an
:class:`~kverify.plot.config.Overlay` and is applied when its option is set (``options`` is the
command line's namespace, or any object with the same attributes):

* ``symmetry`` -- :func:`symmetry_overlay`: lines of symmetry (``L1..Lk`` as in the thesis's
  figures), rotation centre, orbits;
* ``model`` -- :func:`model_overlay`: the classifier's witness for one model (the y-axis or the
  line L of Theorems 4.3.1 / 5.3.1, the adversary's axes, the obstruction's orbits, the pivot
  positions of Definition 6.2.1, the symmetric final configuration when one was built, and the
  verdict in the title).

:func:`radius_for` is the radius ``rho`` of the circles a picture draws: the model's own
(:meth:`kverify.models.spec.ModelSpec.rho`) unless a radius is named.

Layer 7 (plot): imports the symmetry and classify layers lazily (matplotlib is not needed here).
"""

from __future__ import annotations

from typing import Any, Callable

__all__ = ["PROVIDERS", "apply", "symmetry_overlay", "model_overlay", "radius_for", "RADII"]

RADII = ("auto", "one-axis", "no-axis", "fat", "none")
"""The radii a picture can draw: ``auto`` is the model's rho."""

# the name of each model's radius: Section 3.2 (one axis), Section 4.3 (no axis; the opaque
# models of Chapter 5 use it too), Section 6.2 (fat robots: rho_fat(k))
_MODEL_RADIUS = {"one-axis": "one-axis", "no-axis": "no-axis", "opaque-complete": "no-axis",
                 "opaque-zero": "no-axis", "opaque-zero-lights": "no-axis",
                 "fat-one-axis": "fat", "fat-no-axis": "fat", "fat-opaque": "fat"}


def radius_for(config: Any, which: str, model: str | None) -> tuple[str, Any]:
    """``(name, rho)`` for a radius choice: ``auto`` is the model's own rho
    (:meth:`kverify.models.spec.ModelSpec.rho`; one-axis without a model)."""
    from ..geometry.radii import constructible_k, rho_fat, rho_no_axis, rho_one_axis
    from ..models.spec import model_spec

    fixed = list(config.fixed)
    if which == "auto":
        key = model or "one-axis"
        return _MODEL_RADIUS.get(key, key), model_spec(key).rho(fixed, config.k)
    return which, {"one-axis": lambda: rho_one_axis(fixed),
                   "no-axis": lambda: rho_no_axis(fixed),
                   "fat": lambda: rho_fat(config.k) if constructible_k(config.k) else None,
                   "none": lambda: None}[which]()


def symmetry_overlay(config: Any, args: Any, overlay: Any) -> None:
    """Fill ``overlay`` with the axes (named ``L1..Lk`` as in the thesis's figures), the rotation
    centre and the orbits (one colour each)."""
    from ..symmetry import configuration_group, orbit_labels

    g = configuration_group(config)
    overlay.axes = list(overlay.axes) + [(a.point, a.direction, f"L{i + 1}")
                                         for i, a in enumerate(g.axes)]
    if g.rotation_order > 1 and g.centre is not None:
        overlay.centres = list(overlay.centres) + [g.centre]
    overlay.orbits = orbit_labels(config, g)
    overlay.notes.append(f"Aut: order {g.order}, rotation order {g.rotation_order} ({g.kind})")


def _pt(xy: list[str]) -> Any:
    from ..geometry import Point
    from ..numbers import parse_number

    return Point(parse_number(xy[0]), parse_number(xy[1]))


def _orbits(config: Any, ob: dict[str, Any]) -> list[list[str]]:
    return [orb["orbit"] for orb in ob["fixed_orbits"]]


def model_overlay(config: Any, args: Any, overlay: Any) -> None:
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


PROVIDERS: dict[str, Callable[[Any, Any, Any], None]] = {"symmetry": symmetry_overlay,
                                                          "model": model_overlay}
"""Option name -> overlay provider."""


def apply(config: Any, options: Any, overlay: Any) -> None:
    """Apply every provider whose option is set in ``options``."""
    for option, provider in PROVIDERS.items():
        if getattr(options, option, None):
            provider(config, options, overlay)
