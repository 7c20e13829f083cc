"""Draw a configuration: robots, fixed points, circles of radius rho, F_c, and overlays.

Overlays (lines of symmetry, rotation centres, orbits coloured one colour per orbit, paths of a
trace, labelled extra points) are passed as an :class:`Overlay`, so every command can add what
it knows without this module depending on higher layers.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from typing import Any, Sequence

from ..configuration import Configuration
from ..errors import InputError
from ..geometry import Point
from ..numbers import Real, to_float

__all__ = ["Overlay", "draw_configuration", "save_figure"]


@dataclass
class Overlay:
    """Extra things to draw on top of a configuration (all exact; converted only for drawing)."""

    axes: Sequence[tuple[Point, Point]] = ()          # (point, direction) lines
    centres: Sequence[Point] = ()                      # rotation centres
    orbits: Sequence[Sequence[str]] | None = None      # labels r<i>/f<j>, one colour per orbit
    paths: Sequence[tuple[Point, Point]] = ()          # segments (e.g. moves of a trace)
    points: Sequence[tuple[Point, str]] = ()           # labelled extra points (pivots, targets)
    radius: Real | None = None                         # circles C(f, rho) around every f
    title: str | None = None
    notes: list[str] = field(default_factory=list)


def _xy(p: Point) -> tuple[float, float]:
    return to_float(p.x), to_float(p.y)


def draw_configuration(config: Configuration, overlay: Overlay | None = None,
                       ax: Any = None) -> Any:
    """Draw on a matplotlib axes (a new figure if None); returns the axes."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ov = overlay or Overlay()
    if ax is None:
        _, ax = plt.subplots(figsize=(6, 6))
    colour_of: dict[str, Any] = {}
    if ov.orbits:
        cmap = plt.get_cmap("tab20")
        for i, orbit in enumerate(ov.orbits):
            for label in orbit:
                colour_of[label] = cmap(i % 20)
    xs = [_xy(p) for p in config.robots + config.fixed]
    span = max([abs(c) for xy in xs for c in xy] + [1.0])
    if ov.radius is not None:
        r = to_float(ov.radius)
        for f in config.fixed:
            ax.add_patch(plt.Circle(_xy(f), r, fill=False, lw=0.8, color="grey"))
    for j, f in enumerate(config.fixed):
        x, y = _xy(f)
        ax.plot([x], [y], marker="x", ms=9, mew=2, color=colour_of.get(f"f{j}", "red"))
        ax.annotate(f"f{j}", (x, y), textcoords="offset points", xytext=(4, -10), fontsize=7)
    for i, r_ in enumerate(config.robots):
        x, y = _xy(r_)
        ax.plot([x], [y], marker="o", ms=7, color=colour_of.get(f"r{i}", "tab:blue"))
        label = f"r{i}" + (f" ({config.lights[i]})" if config.lights else "")
        ax.annotate(label, (x, y), textcoords="offset points", xytext=(4, 4), fontsize=7)
    fc = _xy(config.centroid())
    ax.plot([fc[0]], [fc[1]], marker="s", ms=6, color="black")
    for p, d in ov.axes:
        (px, py), (dx, dy) = _xy(p), _xy(d)
        n = max((dx * dx + dy * dy) ** 0.5, 1e-300)
        t = 2.5 * span / n
        ax.plot([px - t * dx, px + t * dx], [py - t * dy, py + t * dy], ls="--", lw=1,
                color="purple")
    for c in ov.centres:
        ax.plot([to_float(c.x)], [to_float(c.y)], marker="*", ms=12, color="purple")
    for a, b in ov.paths:
        (ax_, ay), (bx, by) = _xy(a), _xy(b)
        ax.annotate("", (bx, by), (ax_, ay), arrowprops=dict(arrowstyle="->", lw=0.8,
                                                            color="tab:green"))
    for p, label in ov.points:
        x, y = _xy(p)
        ax.plot([x], [y], marker="D", ms=5, color="tab:orange")
        ax.annotate(label, (x, y), textcoords="offset points", xytext=(4, 4), fontsize=7)
    ax.set_aspect("equal")
    ax.set_xlim(-1.3 * span + fc[0], 1.3 * span + fc[0])
    ax.set_ylim(-1.3 * span + fc[1], 1.3 * span + fc[1])
    ax.grid(True, lw=0.3)
    title = ov.title or config.name or f"n={config.n}, m={config.m}, k={config.k}"
    ax.set_title(title, fontsize=9)
    if ov.notes:
        ax.text(0.01, 0.01, "\n".join(ov.notes), transform=ax.transAxes, fontsize=6, va="bottom")
    return ax


def save_figure(ax: Any, path: str) -> None:
    """Save the figure of ``ax`` to ``.png`` or ``.svg`` atomically."""
    ext = os.path.splitext(path)[1].lower()
    if ext not in (".png", ".svg"):
        raise InputError(path, None, "output must end in .png or .svg")
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    tmp = os.path.join(folder, f".tmp-{os.getpid()}{ext}")
    ax.figure.savefig(tmp, dpi=120, bbox_inches="tight")
    os.replace(tmp, path)
    import matplotlib.pyplot as plt

    plt.close(ax.figure)
