"""Pictures of a run: the paths of a trace, its violation and its cycle, and an animation.

:func:`plot_trace` draws the initial configuration (:func:`kverify.plot.config.draw_configuration`)
with every move of the trace as an arrow (one colour per robot), the final positions as labelled
diamonds, the **violation point** (a crossed robot, a multiplicity point) with the violating
planned path dashed, and for a livelock the **cycle**: the moves of its repeating part in
orange, and an orange ring around every robot that acts in it (a robot that plans to stay on
the cycle). The events listed under the picture are the markers of
:func:`kverify.engine.steps.trace_steps`. The circles ``C(f, rho)`` use the trace's model radius
(:meth:`kverify.models.spec.ModelSpec.rho`); fat robots (Section 6.2) are unit disks.

:func:`animate_trace` writes a GIF with **one frame per event** (positions after the event, the
acting robot highlighted, a step counter ``event i / N`` and the marker text); a trace longer
than ``max_frames`` events is sampled evenly and the sampling is written on every frame. Frames
are rendered on an Agg canvas (no pyplot) and assembled with Pillow. Floats are used for
drawing only.
"""

from __future__ import annotations

import os
from typing import Any

from ..fileformat import from_dict
from ..geometry import Point
from ..numbers import to_float
from .config import Overlay, draw_configuration, label, new_figure, save_figure

__all__ = ["trace_paths", "plot_trace", "animate_trace", "trace_overlay"]


def _p(xy: list) -> Point:
    from ..engine.exact import decode

    return Point(decode(xy[0]), decode(xy[1]))


def trace_paths(trace: dict[str, Any]) -> tuple[list[tuple[Point, Point]], list[Point]]:
    """The segments travelled (one per move event) and the last position of every robot."""
    segs, _, final = _moves(trace)
    return segs, final


def _moves(trace: dict[str, Any]) -> tuple[list[tuple[Point, Point]], list[tuple[int, int]],
                                           list[Point]]:
    config = from_dict(trace["config"], "trace")
    pos = list(config.robots)
    paths, who = [], []
    for i, ev in enumerate(trace["events"]):
        if ev.get("kind") == "move":
            new = _p(ev["pos"])
            if not (new == pos[ev["robot"]]):
                paths.append((pos[ev["robot"]], new))
                who.append((ev["robot"], i))
            pos[ev["robot"]] = new
    return paths, who, pos


def _spec(trace: dict[str, Any]) -> Any:
    """The model spec a trace was recorded under (a key; older traces: attributes or none)."""
    from ..models.spec import legacy_model

    return legacy_model(trace.get("model"))


def _radius(config: Any, trace: dict[str, Any]):
    """The radius of the model the trace was recorded under (the one ``ModelSpec.rho``)."""
    return _spec(trace).rho(list(config.fixed), config.k)


def _cycle_start(trace: dict[str, Any], steps: list[dict[str, Any]]) -> int | None:
    chk = trace.get("check") or {}
    if chk.get("kind") == "livelock" and chk.get("cycle_start_event") is not None:
        return min(int(chk["cycle_start_event"]), max(len(steps) - 1, 0))
    if (trace.get("result") or {}).get("stopped") == "stuck":
        # the repeating part of a fixpoint: every event after the last change of position
        last = -1
        prev = None
        for s in steps:
            pos = s.get("positions")
            if prev is not None and pos != prev:
                last = s["event"]
            prev = pos
        return last + 1 if last + 1 < len(steps) else None
    return None


def trace_overlay(trace: dict[str, Any], steps: list[dict[str, Any]] | None = None,
                  labels: str = "index", plugin: str | None = None) -> tuple[Any, Overlay]:
    """The configuration and :class:`Overlay` of :func:`plot_trace` (for notebooks).

    ``plugin``: the ``module:function`` the user named, for a trace recorded with a plug-in (its
    steps are replayed to draw the violation and the cycle)."""
    from ..engine.steps import trace_steps

    config = from_dict(trace["config"], "trace")
    steps = trace_steps(trace, plugin=plugin) if steps is None else steps
    paths, who, final = _moves(trace)
    cstart = _cycle_start(trace, steps)
    normal = [(seg, r) for seg, (r, i) in zip(paths, who) if cstart is None or i < cstart]
    cyc = [seg for seg, (r, i) in zip(paths, who) if cstart is not None and i >= cstart]
    cycle_pts: list = []
    if cstart is not None:
        acting = sorted({s["robot"] for s in steps[cstart:] if "robot" in s})
        movers = {s["robot"] for s in steps[cstart:] if s["kind"] == "move"
                  and s["positions"][s["robot"]] != (steps[s["event"] - 1]["positions"]
                                                     if s["event"] > 0 else
                                                     trace["config"]["robots"])[s["robot"]]}
        pos_at = steps[cstart - 1]["positions"] if cstart > 0 else None
        for r in acting:
            p = _p(pos_at[r]) if pos_at else config.robots[r]
            cycle_pts.append((p, "moves on the cycle" if r in movers else "stays (cycle)"))
    violations: list[tuple[Point, str]] = []
    planned: list[tuple[Point, Point]] = []
    notes: list[str] = []
    for s in steps:
        for mk in s.get("marks", []):
            notes.append(f"event {s['event']}: {mk['text']}")
            if mk["kind"] != "violation":
                continue
            before = (steps[s["event"] - 1]["positions"] if s["event"] > 0
                      else trace["config"]["robots"])
            for issue in s.get("issues") or [{}]:
                others = [j for j in issue.get("robots", []) if j != s.get("robot")]
                tag = f"{issue.get('kind', 'violation')} (event {s['event']})"
                if s["kind"] == "look" and "plan" in s:
                    planned.append((_p(before[s["robot"]]), _p(s["plan"]["dest"])))
                for j in others or [s.get("robot", 0)]:
                    violations.append((_p(s["positions"][j]), tag))
    moved = {r for r, _ in who}
    points = [(p, label("r", i, labels) + "'") for i, p in enumerate(final) if i in moved]
    res = trace.get("result", {})
    chk = trace.get("check") or {}
    spec = _spec(trace)
    title = (f"{trace.get('algorithm')} / {trace.get('scheduler')} [{spec.key}]"
             + (f" seed {trace['seed']}" if trace.get("seed") is not None else "")
             + f": {len(trace['events'])} events, final={res.get('final')}, "
               f"stopped={res.get('stopped')}"
             + (f"; {chk.get('kind')} of '{chk.get('property')}'" if chk else ""))
    if normal:
        notes.append("arrows: moves, one colour per robot; r' : last position")
    ov = Overlay(paths=[s for s, _ in normal], path_robots=[r for _, r in normal],
                 cycle=cyc, cycle_points=cycle_pts, planned=planned, violations=violations,
                 radius=_radius(config, trace), title=title, points=points, notes=notes[:8],
                 points_label="last position r'",
                 labels=labels, fat=spec.fat)
    return config, ov


def plot_trace(trace: dict[str, Any], path: str, steps: list[dict[str, Any]] | None = None,
               dpi: int = 150, labels: str = "index", plugin: str | None = None) -> None:
    """Draw the run of ``trace`` to ``path`` (.png, .svg or .pdf); ``plugin`` as for
    :func:`trace_overlay`."""
    config, ov = trace_overlay(trace, steps, labels, plugin)
    save_figure(draw_configuration(config, ov), path, dpi=dpi)


def animate_trace(trace: dict[str, Any], path: str, max_frames: int = 400,
                  steps: list[dict[str, Any]] | None = None, fps: int = 4,
                  labels: str = "index", on_frame: Any = None, plugin: str | None = None
                  ) -> dict[str, int]:
    """Write an animated GIF of the run: one frame per event (or an even, stated sampling).

    ``on_frame(frames_so_far)`` is called after each rendered frame (progress bars). Returns ``{"frames": ..., "events": ..., "every": ...}`` (``every`` events per frame).
    """
    from PIL import Image

    from ..engine.steps import trace_steps
    from ..errors import InputError

    if not path.lower().endswith(".gif"):
        raise InputError(path, None, "animation output must end in .gif")
    if max_frames < 2:
        raise InputError(None, "--max-frames", "must be at least 2")
    config = from_dict(trace["config"], "trace")
    steps = trace_steps(trace, plugin=plugin) if steps is None else steps
    n_ev = len(steps)
    every = max(1, -(-n_ev // (max_frames - 1)))
    chosen = list(range(0, n_ev, every))
    if n_ev and chosen[-1] != n_ev - 1:
        chosen.append(n_ev - 1)
    marked = [s["event"] for s in steps if s.get("marks")]
    chosen = sorted(set(chosen) | set(marked[: max_frames // 4]))
    start = [(to_float(p.x), to_float(p.y)) for p in config.robots]
    fig = new_figure(6.4, 6.0)
    ax = fig.add_axes((0.08, 0.14, 0.84, 0.76))
    spec = _spec(trace)
    draw_configuration(config, Overlay(radius=_radius(config, trace), legend=False,
                                       labels=labels, fat=spec.fat), ax=ax)
    ghost, = ax.plot(*zip(*start), "o", mfc="none", mec="0.6", ms=7, ls="none", zorder=5)
    dots, = ax.plot([], [], "o", color="tab:green", ms=8, ls="none", zorder=8)
    actor, = ax.plot([], [], "o", mfc="none", mec="black", mew=2, ms=14, ls="none", zorder=9)
    disks: list = []
    if spec.fat:                       # fat robots move as unit disks (Section 6.2)
        from matplotlib.patches import Circle

        disks = [ax.add_patch(Circle(xy, 1.0, alpha=0.3, color="tab:green", zorder=7))
                 for xy in start]
    counter = fig.text(0.08, 0.06, "", fontsize=9, family="monospace")
    mark = fig.text(0.08, 0.02, "", fontsize=8, color="crimson")
    sampling = ("one frame per event" if every == 1 else
                f"sampled: every {every}th event (+ marked events)")
    images = []

    fig.set_dpi(80)
    for a in (dots, actor, counter, mark, *disks):
        a.set_animated(True)
    fig.canvas.draw()                                   # the static picture, drawn once
    background = fig.canvas.copy_from_bbox(fig.bbox)

    def render(pos: list[tuple[float, float]], head: str, sub: str, who: int | None) -> None:
        xs, ys = zip(*pos)
        dots.set_data(xs, ys)
        actor.set_data(([pos[who][0]], [pos[who][1]]) if who is not None else ([], []))
        counter.set_text(head)
        mark.set_text(sub)
        fig.canvas.restore_region(background)
        for d, xy in zip(disks, pos):
            d.set_center(xy)
        for a in (*disks, dots, actor):
            ax.draw_artist(a)
        for a in (counter, mark):
            fig.draw_artist(a)
        buf = fig.canvas.buffer_rgba()
        w, h = fig.canvas.get_width_height()
        images.append(Image.frombuffer("RGBA", (w, h), bytes(buf), "raw", "RGBA", 0, 1)
                      .convert("P", palette=Image.Palette.ADAPTIVE, colors=64))
        if on_frame is not None:
            on_frame(len(images))

    render(start, f"event    - / {n_ev}: initial configuration  [{sampling}]", "", None)
    for i in chosen:
        s = steps[i]
        if "positions" not in s:
            break
        pos = [(to_float(_p(xy).x), to_float(_p(xy).y)) for xy in s["positions"]]
        who = s.get("robot")
        what = s["kind"] + (f" {label('r', who, labels)}" if who is not None else "")
        sub = "; ".join(mk["text"] for mk in s.get("marks", []))[:110]
        render(pos, f"event {i + 1:>4} / {n_ev}: {what}  [{sampling}]", sub, who)
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    tmp = os.path.join(folder, f".tmp-{os.getpid()}.gif")
    durations = [int(1000 / fps)] * len(images)
    durations[-1] = 2000
    try:
        images[0].save(tmp, save_all=True, append_images=images[1:], duration=durations,
                       loop=0)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return {"frames": len(images), "events": n_ev, "every": every}
