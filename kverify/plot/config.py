"""Draw a configuration: robots, fixed points, circles of radius rho, F_c, and overlays.

Overlays (lines of symmetry, rotation centres, orbits, paths of a trace, labelled extra points,
violation markers) are passed as an :class:`Overlay`, so every command can add what it knows
without this module depending on higher layers.

Conventions (kept under every overlay, after the thesis's figures): fixed points are **red
crosses**, robots are dots (unit **disks** for fat robots, Section 6.2), ``F_c`` (the centroid
of the fixed points) a black square, the circles ``C(f, rho)`` grey. Orbits never recolour a
fixed point's cross: an orbit is shown by a coloured ring around its members. Lines of symmetry
are labelled ``L1 .. Lk``. Labels are ``r0, f0`` (0-based, as in traces and JSON) or, with
``labels="thesis"``, the thesis's ``r_1, f_1`` (1-based). The legend sits outside the axes, the
notes in a caption area below them, and labels are placed so that they do not overlap each
other or the markers.

The figure is a :class:`matplotlib.figure.Figure` drawn by the Agg canvas: no pyplot, so no
global backend is ever chosen for the caller (a notebook keeps its own).

Examples
--------
>>> from kverify.configuration import Configuration
>>> from kverify.geometry import pt
>>> c = Configuration(robots=(pt(0, 0), pt(9, 9)), fixed=(pt(3, 0), pt(-3, 0)), k=1)
>>> ax = draw_configuration(c, Overlay(labels="thesis"))
>>> sorted(t.get_text() for t in ax.texts)
['f_1', 'f_2', 'r_1', 'r_2']
"""

from __future__ import annotations

import os
import textwrap
from dataclasses import dataclass, field
from typing import Any, Sequence

from ..configuration import Configuration
from ..errors import InputError
from ..geometry import Point
from ..numbers import Real, to_float

__all__ = ["Overlay", "draw_configuration", "save_figure", "new_figure", "label",
           "FORMATS"]

FORMATS = (".png", ".svg", ".pdf")
"""Output formats, chosen by the file's extension."""

ROBOT = "#1f4e9c"
FIXED = "red"
AXIS = "purple"
PATH = "tab:green"
VIOLATION = "crimson"
CYCLE = "darkorange"


@dataclass
class Overlay:
    """Extra things to draw on top of a configuration (all exact; converted only for drawing).

    ``axes`` are ``(point, direction)`` or ``(point, direction, name)`` lines (unnamed ones are
    labelled ``L1..Lk``, or by ``axis_names``; lines that coincide are drawn once, their names
    joined by ``=``); ``orbits`` lists label groups (``r<i>``/``f<j>``, 0-based); ``paths`` are
    segments travelled (optionally one colour per robot through ``path_robots``); ``planned``
    are dashed segments not travelled (a violating plan); ``cycle`` segments and ``cycle_points``
    belong to a livelock's repeating part; ``violations`` are ``(point, text)`` markers;
    ``fat`` draws robots as disks of radius ``disk_radius`` (Section 6.2: unit disks).
    """

    axes: Sequence[tuple] = ()            # (point, direction) or (point, direction, name)
    axis_names: Sequence[str] | None = None
    centres: Sequence[Point] = ()
    orbits: Sequence[Sequence[str]] | None = None
    paths: Sequence[tuple[Point, Point]] = ()
    path_robots: Sequence[int] | None = None
    planned: Sequence[tuple[Point, Point]] = ()
    cycle: Sequence[tuple[Point, Point]] = ()
    cycle_points: Sequence = ()        # Point or (Point, label)
    points: Sequence[tuple[Point, str]] = ()
    points_label: str = "constructed point"
    violations: Sequence[tuple[Point, str]] = ()
    radius: Real | None = None
    title: str | None = None
    notes: list[str] = field(default_factory=list)
    labels: str = "index"
    fat: bool = False
    disk_radius: float = 1.0
    legend: bool = True


def label(kind: str, i: int, style: str = "index") -> str:
    """``r0`` / ``f0`` (``index``) or the thesis's 1-based ``r_1`` / ``f_1`` (``thesis``).

    >>> label("r", 0), label("f", 2, "thesis")
    ('r0', 'f_3')
    """
    if style == "thesis":
        return f"{kind}_{i + 1}"
    if style != "index":
        raise InputError(None, "--labels", f"must be index or thesis, got {style!r}")
    return f"{kind}{i}"


def _xy(p: Point) -> tuple[float, float]:
    return to_float(p.x), to_float(p.y)


def new_figure(width: float = 7.5, height: float = 6.0) -> Any:
    """A :class:`matplotlib.figure.Figure` on an Agg canvas (no pyplot, no backend switch)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width, height))
    FigureCanvasAgg(fig)
    return fig


_OFFSETS = [(5, 5), (5, -12), (-16, 5), (-16, -12), (9, -3), (-22, -3), (-4, 9), (-4, -16),
            (12, 10), (12, -18), (-26, 10), (-26, -18), (0, 16), (0, -22), (18, 0), (-30, 0)]


class _Labeller:
    """Greedy label placement: the first offset whose box meets no placed box or marker."""

    def __init__(self, ax: Any) -> None:
        self.ax = ax
        self.renderer = ax.figure.canvas.get_renderer()
        self.boxes: list[Any] = []
        self.frame = ax.get_window_extent(self.renderer)

    def block(self, x: float, y: float, r: float = 5.0) -> None:
        from matplotlib.transforms import Bbox

        px, py = self.ax.transData.transform((x, y))
        self.boxes.append(Bbox([[px - r, py - r], [px + r, py + r]]))

    def put(self, x: float, y: float, text: str, **kw: Any) -> Any:
        best = None
        for dx, dy in _OFFSETS:
            t = self.ax.annotate(text, (x, y), textcoords="offset points", xytext=(dx, dy),
                                 fontsize=8, **kw)
            bb = t.get_window_extent(self.renderer).expanded(1.05, 1.1)
            inside = (bb.x0 >= self.frame.x0 and bb.x1 <= self.frame.x1
                      and bb.y0 >= self.frame.y0 and bb.y1 <= self.frame.y1)
            hits = sum(bb.overlaps(b) for b in self.boxes)
            score = 10 * hits + (0 if inside else 5)
            if score == 0:
                if best is not None:
                    best[0].remove()
                self.boxes.append(bb)
                return t
            if best is None or score < best[2]:
                if best is not None:
                    best[0].remove()
                best = (t, bb, score)
            else:
                t.remove()
        assert best is not None
        self.boxes.append(best[1])
        return best[0]


def draw_configuration(config: Configuration, overlay: Overlay | None = None,
                       ax: Any = None) -> Any:
    """Draw on a matplotlib axes (a new figure if None); returns the axes.

    Parameters
    ----------
    config : Configuration
        Robots, fixed points, k.
    overlay : Overlay, optional
        What to add (see :class:`Overlay`).
    ax : matplotlib Axes, optional
        Draw into this axes (e.g. a notebook's); default: a new Agg figure with room for the
        legend on the right and the caption below.
    """
    from matplotlib.lines import Line2D
    from matplotlib.patches import Circle

    ov = overlay or Overlay()
    style = ov.labels
    label("r", 0, style)  # validate the style early
    own = ax is None
    if own:
        fig = new_figure()
        ax = fig.add_axes((0.07, 0.26 if ov.notes else 0.08, 0.6, 0.66 if ov.notes else 0.84))
    cmap_colours = _tab20()
    ring: dict[str, Any] = {}
    for i, orbit in enumerate(ov.orbits or ()):
        for name in orbit:
            ring[name] = cmap_colours[i % len(cmap_colours)]
    pts = [_xy(p) for p in config.robots + config.fixed]
    fc = _xy(config.centroid()) if config.fixed else (0.0, 0.0)
    span = max([abs(c - o) for xy in pts for c, o in zip(xy, fc)] + [1.0])
    if ov.radius is not None:
        span = max(span, max(abs(c - o) for xy in map(_xy, config.fixed) for c, o in zip(xy, fc))
                   + to_float(ov.radius)) if config.fixed else span
    if ov.fat:
        span += ov.disk_radius
    lim = 1.15 * span
    ax.set_xlim(fc[0] - lim, fc[0] + lim)
    ax.set_ylim(fc[1] - lim, fc[1] + lim)
    ax.set_aspect("equal")
    ax.grid(True, lw=0.3, color="0.85")
    ax.set_axisbelow(True)
    handles: list[Any] = []

    if ov.radius is not None:
        r = to_float(ov.radius)
        for f in config.fixed:
            ax.add_patch(Circle(_xy(f), r, fill=False, lw=0.8, color="0.55"))
        handles.append(Line2D([], [], color="0.55", lw=0.8,
                              label=f"C(f, rho), rho = {r:.4g}"))
    axis_label_pos = []
    lines = _merge_lines(ov, lim)
    for (px, py, dx, dy), name in lines:
        t = 3 * lim
        ax.plot([px - t * dx, px + t * dx], [py - t * dy, py + t * dy], ls="--", lw=1,
                color=AXIS, zorder=1)
        axis_label_pos.append((name, _edge_point(px, py, dx, dy, fc, lim)))
    if lines:
        handles.append(Line2D([], [], ls="--", color=AXIS, lw=1,
                              label="lines: " + ", ".join(n for _, n in lines)))
    for c in ov.centres:
        ax.plot([to_float(c.x)], [to_float(c.y)], marker="*", ms=13, color=AXIS, ls="none",
                zorder=4)
    if ov.centres:
        handles.append(Line2D([], [], marker="*", ms=10, color=AXIS, ls="none",
                              label="rotation centre"))

    per_robot = _robot_colours(config.n)
    for idx, (a, b) in enumerate(ov.paths):
        colour = PATH
        if ov.path_robots is not None:
            colour = per_robot[ov.path_robots[idx] % len(per_robot)]
        (ax_, ay), (bx, by) = _xy(a), _xy(b)
        ax.annotate("", (bx, by), (ax_, ay), arrowprops=dict(arrowstyle="->", lw=1.0,
                                                            color=colour), zorder=2)
    if ov.paths:
        handles.append(Line2D([], [], color=PATH if ov.path_robots is None else "0.3", lw=1,
                              marker=">", ms=4, label="move travelled"))
    for a, b in ov.planned:
        (ax_, ay), (bx, by) = _xy(a), _xy(b)
        ax.annotate("", (bx, by), (ax_, ay), arrowprops=dict(arrowstyle="->", lw=1.4, ls="--",
                                                            color=VIOLATION), zorder=3)
    if ov.planned:
        handles.append(Line2D([], [], color=VIOLATION, lw=1.4, ls="--",
                              label="planned path (violating)"))
    for a, b in ov.cycle:
        (ax_, ay), (bx, by) = _xy(a), _xy(b)
        ax.annotate("", (bx, by), (ax_, ay), arrowprops=dict(arrowstyle="->", lw=2.0,
                                                            color=CYCLE,
                                                            connectionstyle="arc3,rad=0.25"),
                    zorder=3)
    for p in ov.cycle_points:
        p = p[0] if isinstance(p, tuple) else p
        ax.plot(*map(lambda v: [v], _xy(p)), marker="o", ms=17, mfc="none", mec=CYCLE, mew=2,
                ls="none", zorder=3)
    if ov.cycle or ov.cycle_points:
        handles.append(Line2D([], [], color=CYCLE, lw=2, marker="o", mfc="none", ms=9,
                              label="livelock cycle (repeats forever)"))

    # fixed points: always red crosses; an orbit adds a coloured ring
    for j, f in enumerate(config.fixed):
        x, y = _xy(f)
        col = ring.get(f"f{j}")
        if col is not None:
            ax.plot([x], [y], marker="o", ms=13, mfc="none", mec=col, mew=1.8, ls="none",
                    zorder=4)
        ax.plot([x], [y], marker="x", ms=9, mew=2, color=FIXED, ls="none", zorder=5)
    handles.append(Line2D([], [], marker="x", ms=8, mew=2, color=FIXED, ls="none",
                          label="fixed point f"))
    for i, r_ in enumerate(config.robots):
        x, y = _xy(r_)
        col = ring.get(f"r{i}", ROBOT)
        if ov.fat:
            ax.add_patch(Circle((x, y), ov.disk_radius, color=col, alpha=0.35, zorder=4))
            ax.add_patch(Circle((x, y), ov.disk_radius, fill=False, color=col, lw=1, zorder=4))
        ax.plot([x], [y], marker="o", ms=7 if not ov.fat else 3, color=col, ls="none", zorder=6)
    handles.append(Line2D([], [], marker="o", ms=7, color=ROBOT, ls="none",
                          label="robot r" + (" (unit disk)" if ov.fat else "")))
    if ov.orbits:
        handles.append(Line2D([], [], marker="o", ms=9, mfc="none", mec=cmap_colours[0],
                              mew=1.8, ls="none", label="orbit (one colour each)"))
    if config.fixed:
        ax.plot([fc[0]], [fc[1]], marker="s", ms=6, color="black", ls="none", zorder=5)
        handles.append(Line2D([], [], marker="s", ms=6, color="black", ls="none",
                              label="F_c (centroid of F)"))
    for p, _ in ov.points:
        x, y = _xy(p)
        ax.plot([x], [y], marker="D", ms=5, mfc="white", mec="black", mew=1.2, ls="none",
                zorder=5)
    if ov.points:
        handles.append(Line2D([], [], marker="D", ms=5, mfc="white", mec="black", mew=1.2,
                              ls="none",
                              label=ov.points_label))
    for p, _ in ov.violations:
        x, y = _xy(p)
        ax.plot([x], [y], marker="X", ms=14, color=VIOLATION, mec="white", mew=1, ls="none",
                zorder=7)
    if ov.violations:
        handles.append(Line2D([], [], marker="X", ms=11, color=VIOLATION, ls="none",
                              label="violation"))

    # labels last, placed around the markers without collisions
    lab = _Labeller(ax)
    for xy in pts:
        lab.block(*xy)
    for p, _ in ov.points:
        lab.block(*_xy(p))
    for p, _ in ov.violations:
        lab.block(*_xy(p), r=9.0)
    for j, f in enumerate(config.fixed):
        lab.put(*_xy(f), label("f", j, style), color="darkred")
    for i, r_ in enumerate(config.robots):
        text = label("r", i, style) + (f" ({config.lights[i]})" if config.lights else "")
        lab.put(*_xy(r_), text, color=ROBOT)
    for p, text in ov.points:
        lab.put(*_xy(p), text, color="0.2")
    for p, text in ov.violations:
        lab.put(*_xy(p), text, color=VIOLATION, fontweight="bold")
    for item in ov.cycle_points:
        if isinstance(item, tuple):
            lab.put(*_xy(item[0]), item[1], color=CYCLE)
    for name, (x, y) in axis_label_pos:
        lab.put(x, y, name, color=AXIS, fontstyle="italic")

    title = ov.title or config.name or f"n={config.n}, m={config.m}, k={config.k}"
    ax.set_title("\n".join(textwrap.wrap(title, 70)), fontsize=9)
    if ov.legend:
        ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=8,
                  frameon=False, borderaxespad=0.0)
    if ov.notes and own:
        body = "\n".join(textwrap.fill(n, 110) for n in ov.notes)
        ax.figure.text(0.07, 0.2, body, fontsize=7.5, va="top", ha="left", wrap=True)
    elif ov.notes:
        ax.set_xlabel("\n".join(textwrap.fill(n, 80) for n in ov.notes), fontsize=7)
    return ax


def _merge_lines(ov: Overlay, lim: float) -> list[tuple[tuple[float, float, float, float], str]]:
    """The overlay's lines as float (point, unit direction) with their names; lines that
    coincide in the drawing are drawn once with their names joined by ``=`` (drawing only)."""
    out: list[tuple[tuple[float, float, float, float], str]] = []
    given = list(ov.axis_names or ())
    count = 0
    for idx, item in enumerate(ov.axes):
        p, d = item[0], item[1]
        if len(item) > 2:
            name = str(item[2])  # type: ignore[misc]
        elif idx < len(given):
            name = given[idx]
        else:
            count += 1
            name = f"L{count}"
        (px, py), (dx, dy) = _xy(p), _xy(d)
        n = max((dx * dx + dy * dy) ** 0.5, 1e-300)
        dx, dy = dx / n, dy / n
        for k, ((qx, qy, ex, ey), other) in enumerate(out):
            if abs(dx * ey - dy * ex) < 1e-9 and abs((px - qx) * ey - (py - qy) * ex) < 1e-9 * lim:
                if name not in other.split(" = "):
                    out[k] = ((qx, qy, ex, ey), f"{other} = {name}")
                break
        else:
            out.append(((px, py, dx, dy), name))
    return out


def _edge_point(px: float, py: float, dx: float, dy: float, fc: tuple[float, float],
                lim: float) -> tuple[float, float]:
    """Where the line leaves the visible square (upper/right end), pulled in a little."""
    best = None
    for t in (s * lim * k / 20 for s in (1, -1) for k in range(0, 80)):
        x, y = px + t * dx, py + t * dy
        if abs(x - fc[0]) <= 0.9 * lim and abs(y - fc[1]) <= 0.9 * lim:
            key = (y - fc[1]) + 0.5 * (x - fc[0])
            if best is None or key > best[0]:
                best = (key, x, y)
    return (best[1], best[2]) if best else (px, py)


def _tab20() -> list[Any]:
    from matplotlib import colormaps

    cmap = colormaps["tab10"]
    return [cmap(i) for i in range(10) if i != 3]   # no red: red means fixed points


def _robot_colours(n: int) -> list[Any]:
    from matplotlib import colormaps

    cmap = colormaps["viridis"]
    return [cmap(0.1 + 0.8 * i / max(n - 1, 1)) for i in range(max(n, 1))]


def save_figure(ax: Any, path: str, dpi: int = 150) -> None:
    """Save the figure of ``ax`` to ``.png``, ``.svg`` or ``.pdf`` (by extension), atomically.

    ``dpi`` applies to PNG (vector formats ignore it).
    """
    ext = os.path.splitext(path)[1].lower()
    if ext not in FORMATS:
        raise InputError(path, None, "output must end in " + ", ".join(FORMATS))
    if dpi < 10 or dpi > 2400:
        raise InputError(None, "--dpi", f"must be between 10 and 2400, got {dpi}")
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    tmp = os.path.join(folder, f".tmp-{os.getpid()}{ext}")
    try:
        meta = {".png": {"Software": None}, ".svg": {"Date": None},
                ".pdf": {"CreationDate": None}}[ext]
        ax.figure.savefig(tmp, dpi=dpi, bbox_inches="tight", format=ext[1:], metadata=meta)
        os.chmod(tmp, 0o644 & ~_umask())
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def _umask() -> int:
    m = os.umask(0)
    os.umask(m)
    return m
