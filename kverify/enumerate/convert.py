"""Placements (cell codes) to exact configurations and to JSON records, and back.

Examples
--------
>>> from kverify.enumerate.lattice import TRIANGULAR
>>> from kverify.enumerate.orderly import Spec
>>> sp = Spec(TRIANGULAR, 3, 1, 1)
>>> c = to_configuration(((1,), (3,)), sp, k=1)
>>> c.robots[0], c.fixed[0]
(Point(1/2, sqrt(3)/2), Point(1, 0))
>>> placement_record(((1,), (3,)), sp)
{'robots': [[0, 1]], 'fixed': [[1, 0]]}
"""

from __future__ import annotations

from typing import Any

from ..configuration import Configuration
from ..errors import InputError
from .orderly import Placement, Spec

__all__ = ["to_configuration", "placement_record", "placement_from_record",
           "summarize_model_result"]


def to_configuration(x: Placement, sp: Spec, k: int, name: str | None = None) -> Configuration:
    """The exact configuration of a placement (square: rational; triangular: Q(sqrt 3))."""
    lat, s = sp.lattice, sp.s
    return Configuration(robots=tuple(lat.to_point(divmod(i, s)) for i in x[0]),
                         fixed=tuple(lat.to_point(divmod(i, s)) for i in x[1]), k=k, name=name)


def placement_record(x: Placement, sp: Spec) -> dict[str, Any]:
    """Lattice coordinates ``[a, b]`` of the robots and fixed points (JSON-ready)."""
    s = sp.s
    return {"robots": [list(divmod(i, s)) for i in x[0]],
            "fixed": [list(divmod(i, s)) for i in x[1]]}


def placement_from_record(rec: dict[str, Any], sp: Spec, file: str | None = None) -> Placement:
    """Inverse of :func:`placement_record`; InputError naming the field on bad data."""
    out = []
    for key in ("robots", "fixed"):
        cells = rec.get(key)
        if not isinstance(cells, list):
            raise InputError(file, key, "must be a list of [a, b] lattice cells")
        codes = []
        for j, c in enumerate(cells):
            if (not isinstance(c, list) or len(c) != 2
                    or not all(isinstance(v, int) and 0 <= v < sp.s for v in c)):
                raise InputError(file, f"{key}[{j}]", f"not a cell of the {sp.s}x{sp.s} patch")
            codes.append(c[0] * sp.s + c[1])
        out.append(tuple(sorted(codes)))
    return out[0], out[1]


def summarize_model_result(res: dict[str, Any], orientation: str = "any") -> dict[str, Any]:
    """The part of one model's classification kept for every class (and axis placement).

    Examples
    --------
    >>> r = summarize_model_result({"class": "I5", "verdict": "unsolvable", "agree": True,
    ...                             "theorems": ("3.3.1",), "witness": {}}, "axis(0,1)")
    >>> r["orientation"], r["verdict"], r["theorems"], "witness" in r
    ('axis(0,1)', 'unsolvable', ['3.3.1'], False)
    """
    out = {"orientation": orientation, "class": res.get("class"),
           "verdict": res.get("verdict"), "agree": res.get("agree")}
    if res.get("theorems"):
        out["theorems"] = list(res["theorems"])
    return out
