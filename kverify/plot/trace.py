"""Pictures of a run: the paths of a trace over the configuration drawing, and an animation.

:func:`plot_trace` draws the initial configuration (:func:`kverify.plot.config.draw_configuration`)
with every completed move of the trace as an arrow and the final positions as hollow circles;
:func:`animate_trace` writes a GIF (matplotlib's ``PillowWriter``), one frame per move. The
circles ``C(f, rho)`` use the trace's model radius (:meth:`kverify.models.spec.ModelSpec.rho`);
fat robots (Section 6.2) are drawn as unit disks, at the start (dashed) and at the end (filled).
Floats are used for drawing only.
"""

from __future__ import annotations

import os
from typing import Any

from ..fileformat import from_dict
from ..geometry import Point
from ..numbers import to_float
from .config import Overlay, draw_configuration, save_figure

__all__ = ["trace_paths", "plot_trace", "animate_trace", "draw_disks"]


def _p(xy: list) -> Point:
    from ..engine.exact import decode

    return Point(decode(xy[0]), decode(xy[1]))


def trace_paths(trace: dict[str, Any]) -> tuple[list[tuple[Point, Point]], list[Point]]:
    """The segments travelled (one per move event) and the last position of every robot."""
    config = from_dict(trace["config"], "trace")
    pos = list(config.robots)
    paths = []
    for ev in trace["events"]:
        if ev.get("kind") == "move":
            new = _p(ev["pos"])
            if not (new == pos[ev["robot"]]):
                paths.append((pos[ev["robot"]], new))
            pos[ev["robot"]] = new
    return paths, pos


def _spec(trace: dict[str, Any]):
    from ..models.spec import legacy_model

    return legacy_model(trace.get("model"))


def _radius(config, spec=None):
    from ..models.spec import MODEL_SPECS

    return (spec or MODEL_SPECS["one-axis"]).rho(list(config.fixed), config.k)


def draw_disks(ax: Any, points, style: str = "end") -> None:
    """Unit disks (fat robots) around ``points``: dashed outlines (``start``) or filled
    (``end``)."""
    from matplotlib.patches import Circle

    for p in points:
        x, y = to_float(p.x), to_float(p.y)
        if style == "start":
            ax.add_patch(Circle((x, y), 1.0, fill=False, ls="--", lw=0.8, color="tab:gray"))
        else:
            ax.add_patch(Circle((x, y), 1.0, alpha=0.25, color="tab:green", lw=0.8))


def plot_trace(trace: dict[str, Any], path: str) -> None:
    """Draw the run of ``trace`` to ``path`` (.png or .svg)."""
    config = from_dict(trace["config"], "trace")
    paths, final = trace_paths(trace)
    res = trace.get("result", {})
    title = (f"{trace.get('algorithm')} / {trace.get('scheduler')} seed {trace.get('seed')}: "
             f"final={res.get('final')} events={res.get('events')}")
    spec = _spec(trace)
    title += f" [{spec.key}]"
    ov = Overlay(paths=paths, radius=_radius(config, spec), title=title,
                 points=[(p, f"r{i}'") for i, p in enumerate(final)])
    ax = draw_configuration(config, ov)
    if spec.fat:
        draw_disks(ax, config.robots, "start")
        draw_disks(ax, final, "end")
        ax.relim()
        ax.autoscale_view()
    save_figure(ax, path)


def animate_trace(trace: dict[str, Any], path: str, max_frames: int = 100) -> None:
    """Write an animated GIF of the run (robots' positions after each move)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.animation import FuncAnimation, PillowWriter

    if not path.lower().endswith(".gif"):
        from ..errors import InputError

        raise InputError(path, None, "animation output must end in .gif")
    config = from_dict(trace["config"], "trace")
    pos = [(to_float(p.x), to_float(p.y)) for p in config.robots]
    frames = [list(pos)]
    for ev in trace["events"]:
        if ev.get("kind") == "move":
            q = _p(ev["pos"])
            pos[ev["robot"]] = (to_float(q.x), to_float(q.y))
            frames.append(list(pos))
    step = max(1, len(frames) // max_frames)
    frames = frames[::step] + ([frames[-1]] if (len(frames) - 1) % step else [])
    spec = _spec(trace)
    ax = draw_configuration(config.with_robots(config.robots),
                            Overlay(radius=_radius(config, spec)))
    dots, = ax.plot([], [], "o", color="tab:green", ms=6)
    if spec.fat:
        from matplotlib.patches import Circle

        disks = [ax.add_patch(Circle(xy, 1.0, alpha=0.25, color="tab:green")) for xy in pos]
    else:
        disks = []

    def update(k: int):
        xs, ys = zip(*frames[k])
        dots.set_data(xs, ys)
        for d, xy in zip(disks, frames[k]):
            d.set_center(xy)
        return (dots, *disks)

    anim = FuncAnimation(ax.figure, update, frames=len(frames), blit=True)
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    tmp = os.path.join(folder, f".tmp-{os.getpid()}.gif")
    anim.save(tmp, writer=PillowWriter(fps=8))
    os.replace(tmp, path)
    plt.close(ax.figure)
