"""Pictures of a run: the paths of a trace over the configuration drawing, and an animation.

:func:`plot_trace` draws the initial configuration (:func:`kverify.plot.config.draw_configuration`)
with every completed move of the trace as an arrow and the final positions as hollow circles;
:func:`animate_trace` writes a GIF (matplotlib's ``PillowWriter``), one frame per move. Floats
are used for drawing only.
"""

from __future__ import annotations

import os
from typing import Any

from ..fileformat import from_dict
from ..geometry import Point
from ..numbers import to_float
from .config import Overlay, draw_configuration, save_figure

__all__ = ["trace_paths", "plot_trace", "animate_trace"]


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


def _radius(config):
    from ..geometry.radii import rho_one_axis

    return rho_one_axis(list(config.fixed))


def plot_trace(trace: dict[str, Any], path: str) -> None:
    """Draw the run of ``trace`` to ``path`` (.png or .svg)."""
    config = from_dict(trace["config"], "trace")
    paths, final = trace_paths(trace)
    res = trace.get("result", {})
    title = (f"{trace.get('algorithm')} / {trace.get('scheduler')} seed {trace.get('seed')}: "
             f"final={res.get('final')} events={res.get('events')}")
    ov = Overlay(paths=paths, radius=_radius(config), title=title,
                 points=[(p, f"r{i}'") for i, p in enumerate(final)])
    save_figure(draw_configuration(config, ov), path)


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
    ax = draw_configuration(config.with_robots(config.robots), Overlay(radius=_radius(config)))
    dots, = ax.plot([], [], "o", color="tab:green", ms=6)

    def update(k: int):
        xs, ys = zip(*frames[k])
        dots.set_data(xs, ys)
        return (dots,)

    anim = FuncAnimation(ax.figure, update, frames=len(frames), blit=True)
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    tmp = os.path.join(folder, f".tmp-{os.getpid()}.gif")
    anim.save(tmp, writer=PillowWriter(fps=8))
    os.replace(tmp, path)
    plt.close(ax.figure)
