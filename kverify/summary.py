"""The facts ``kverify show`` prints: sizes, ``F_c`` and the radii (layer 1, no SymPy)."""

from __future__ import annotations

from typing import Any

from .configuration import Configuration
from .geometry.radii import constructible_k, rho_1, rho_2, rho_fat, rho_no_axis, rho_one_axis
from .numbers import Real, to_float, to_str

__all__ = ["summarize"]


def _entry(value: Real | None, why: str) -> dict[str, Any]:
    if value is None:
        return {"exact": None, "approx": None, "why": why}
    return {"exact": to_str(value), "approx": round(to_float(value), 6), "why": None}


def summarize(c: Configuration) -> dict[str, Any]:
    """A JSON-ready summary: n, m, k, regime, centroid, rho_1, rho_2 and the three radii."""
    fixed = list(c.fixed)
    fat = (_entry(rho_fat(c.k), "") if constructible_k(c.k) else
           {"exact": None, "approx": None,
            "why": f"1/sin(pi/{c.k}) is not a square-root expression; kverify does not build it"})
    return {
        "name": c.name, "n": c.n, "m": c.m, "k": c.k, "regime": c.regime,
        "centroid": c.centroid().strs(),
        "rho_1": _entry(rho_1(fixed), "undefined for a single fixed point")["exact"],
        "rho_2": _entry(rho_2(fixed), "no fixed point off the y-axis")["exact"],
        "rho": {"one-axis": _entry(rho_one_axis(fixed), "undefined: one fixed point on the y-axis"),
                "no-axis": _entry(rho_no_axis(fixed), "undefined for a single fixed point"),
                "fat": fat},
        "lights": list(c.lights) if c.lights else None,
    }
