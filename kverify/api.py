"""The public Python API: ``kverify.load / config / classify / symmetry / simulate / check / plot``.

These are the functions a notebook needs, one call each, with results that display themselves
(``_repr_html_`` tables, ``_repr_png_`` pictures drawn on an Agg canvas: no pyplot, the
notebook's backend is never changed). They forward to the layers below and add nothing to the
verdicts: :func:`classify` is :func:`kverify.classify.classify_all`, :func:`symmetry` is
:func:`kverify.symmetry.configuration_group`, :func:`simulate` is
:func:`kverify.engine.simulate`, :func:`check` is :func:`kverify.check.decide.check_instance`.

``import kverify`` stays cheap: ``kverify/__init__.py`` imports this module only when one of
these names is first used.

Layer 8 (the same as the command line: it may use every layer).

Examples
--------
>>> import kverify
>>> c = kverify.config(robots=[(0, 0), (9, 9)], fixed=[(3, 0), (-3, 0)], k=1)
>>> r = kverify.classify(c, "one-axis")
>>> r["models"]["one-axis"]["verdict"]
'solvable'
>>> kverify.symmetry(c).order
1
>>> run = kverify.simulate(c, "one-axis", scheduler="fsync", seed=1)
>>> run.final, run.stable
(True, True)
>>> "<table" in run._repr_html_()
True
"""

from __future__ import annotations

import html
import io
from typing import Any, Iterable, Sequence

from .configuration import Configuration

__all__ = ["load", "config", "classify", "symmetry", "simulate", "check", "plot",
           "Picture", "Classification", "Simulation", "Check"]


# -- small helpers --------------------------------------------------------------------------

def _table(rows: Sequence[Sequence[Any]], head: Sequence[str]) -> str:
    cells = "".join(f"<th>{html.escape(str(h))}</th>" for h in head)
    body = "".join("<tr>" + "".join(f"<td>{html.escape(str(c))}</td>" for c in r) + "</tr>"
                   for r in rows)
    return f"<table><thead><tr>{cells}</tr></thead><tbody>{body}</tbody></table>"


def _png(ax: Any, dpi: int = 100) -> bytes:
    buf = io.BytesIO()
    ax.figure.savefig(buf, format="png", dpi=dpi, bbox_inches="tight")
    return buf.getvalue()


class Picture:
    """A drawing (a :class:`matplotlib.figure.Figure` on an Agg canvas) a notebook displays.

    ``.figure`` and ``.ax`` are the matplotlib objects; :meth:`save` writes PNG/SVG/PDF.
    """

    def __init__(self, ax: Any) -> None:
        self.ax = ax
        self.figure = ax.figure

    def save(self, path: str, dpi: int = 150) -> str:
        """Write the picture (format by extension: .png, .svg, .pdf); returns ``path``."""
        from .plot import save_figure

        save_figure(self.ax, path, dpi=dpi)
        return path

    def _repr_png_(self) -> bytes:
        return _png(self.ax)


# -- configurations -------------------------------------------------------------------------

def load(path: str) -> Configuration:
    """Read and validate a configuration file (:func:`kverify.fileformat.load`), or a shipped
    example ``"example:NAME"`` (``"example:fig3.17A"``).

    Bad input raises :class:`kverify.errors.InputError` naming the file, field and problem.
    """
    from .cli._common import resolve_config
    from .fileformat import load as _load

    return _load(resolve_config(path))


def config(robots: Iterable[Sequence[Any]], fixed: Iterable[Sequence[Any]], k: int,
                  name: str | None = None) -> Configuration:
    """A configuration from coordinates: integers, ``mpq``, or exact number strings.

    Strings are parsed by the safe parser (:func:`kverify.numbers.parse_number`: ``"1/3"``,
    ``"sqrt(2)"``); nothing is evaluated.

    >>> config([(0, 0), ("1/2", "sqrt(3)/2")], [(1, 0)], k=1).n
    2
    """
    from .geometry import Point
    from .numbers import Q, parse_number

    def num(v: Any) -> Any:
        if isinstance(v, str):
            return parse_number(v)
        if isinstance(v, bool):
            raise TypeError("a coordinate cannot be a bool")
        return Q(v) if isinstance(v, int) else v

    def pts(xs: Iterable[Sequence[Any]]) -> tuple:
        return tuple(Point(num(x), num(y)) for x, y in xs)

    return Configuration(robots=pts(robots), fixed=pts(fixed), k=k, name=name)


def plot(config: Configuration, *, symmetry: bool = False, model: str | None = None,
         radius: str = "auto", labels: str = "index", fat: bool = False) -> Picture:
    """Draw ``config`` as ``kverify plot`` does (same options); returns a :class:`Picture`."""
    from types import SimpleNamespace

    from .plot import Overlay, draw_configuration, overlays

    which, rho = overlays.radius_for(config, radius, model)
    ov = Overlay(radius=rho, labels=labels,
                 fat=fat or (model or "").startswith("fat") or which == "fat")
    overlays.apply(config, SimpleNamespace(symmetry=symmetry, model=model, labels=labels), ov)
    return Picture(draw_configuration(config, ov))


# -- classification -------------------------------------------------------------------------

class Classification(dict):
    """The classifier's JSON result (a ``dict``), displayed as a table of the models."""

    config: Configuration | None = None

    def _repr_html_(self) -> str:
        rows = []
        for key, m in self.get("models", {}).items():
            agree = {None: "not compared", True: "agree", False: "DISAGREE"}[m.get("agree")]
            rows.append((key, m.get("class"), m.get("verdict"),
                         ", ".join(m.get("theorems") or []), agree))
        head = (f"<p>n = {self.get('n')}, m = {self.get('m')}, k = {self.get('k')} "
                f"({html.escape(str(self.get('regime')))})</p>")
        return head + _table(rows, ("model", "class", "verdict (thesis)", "theorems",
                                    "obstruction check"))

    def _repr_png_(self) -> bytes | None:
        if self.config is None:
            return None
        first = next(iter(self.get("models", {})), None)
        return plot(self.config, model=first)._repr_png_()


def classify(config: Configuration, models: str | Iterable[str] | None = None,
             construct: bool = False) -> Classification:
    """Classify ``config`` under the thesis's models (all eight by default).

    Returns the JSON contract of :func:`kverify.classify.classify_all` (``n, m, k, regime,
    sets, models``; each model with ``class``, ``verdict``, ``theorems``, ``reason``, witness
    and the independent obstruction check) as a displayable :class:`Classification`.
    """
    from .classify import classify_all

    keys = [models] if isinstance(models, str) else models
    out = Classification(classify_all(config, keys, construct=construct))
    out.config = config
    return out


# -- symmetry -------------------------------------------------------------------------------

def symmetry(config: Configuration, lights: bool = True) -> Any:
    """``Aut(R u F)``, exactly (Section 4.2): :func:`kverify.symmetry.configuration_group`.

    The :class:`~kverify.symmetry.group.SymmetryGroup` has ``order``, ``rotation_order``,
    ``kind``, ``centre``, ``axes`` (lines of symmetry, exact) and the elements as witnesses.
    """
    from .symmetry import configuration_group

    return configuration_group(config, lights=lights)


# -- simulation -----------------------------------------------------------------------------

class Simulation:
    """A run (:class:`kverify.engine.simulation.RunResult`; every attribute is forwarded) that a
    notebook shows as a summary table and a picture of its paths."""

    def __init__(self, result: Any) -> None:
        self.result = result

    def __getattr__(self, name: str) -> Any:
        return getattr(self.__dict__["result"], name)

    def steps(self) -> list[dict[str, Any]]:
        """Every event with snapshot summary, plan, positions and markers
        (:func:`kverify.engine.steps.trace_steps`)."""
        from .engine.steps import trace_steps

        return trace_steps(self.result.trace, plugin=self._plugin())

    def _plugin(self) -> str | None:
        """The plug-in this run was started with by the caller (named in this process, never
        read from a file), needed to replay its steps."""
        alg = str(self.result.trace.get("algorithm", ""))
        return alg if ":" in alg else None

    def picture(self) -> Picture:
        """The paths, violations and cycle of the run (:func:`kverify.plot.trace_plot.plot_trace`)."""
        from .plot import draw_configuration
        from .plot.trace_plot import trace_overlay

        config, ov = trace_overlay(self.result.trace, plugin=self._plugin())
        return Picture(draw_configuration(config, ov))

    def _repr_html_(self) -> str:
        s = self.result.summary()
        rows = [(k, s[k]) for k in ("final", "stable", "stopped", "events", "rounds", "epochs",
                                    "final_at")]
        rows.append(("collisions", len(s["collisions"])))
        return _table(rows, ("", "value"))

    def _repr_png_(self) -> bytes:
        return self.picture()._repr_png_()


def simulate(config: Configuration, algorithm: str = "one-axis", **options: Any) -> Simulation:
    """Run ``algorithm`` on ``config`` (:func:`kverify.engine.simulate`, same keyword options:
    ``scheduler``, ``seed``, ``delta``, ``max_events``, ``model``, ``random_frames``)."""
    from .engine import simulate as _simulate

    return Simulation(_simulate(config, algorithm, **options))


# -- model checking -------------------------------------------------------------------------

class Check:
    """A model-checking result (:class:`kverify.check.decide.InstanceResult`, attributes
    forwarded): verified within the stated bound, counterexample (with trace), or
    incomplete."""

    def __init__(self, result: Any) -> None:
        self.result = result

    def __getattr__(self, name: str) -> Any:
        return getattr(self.__dict__["result"], name)

    def to_json(self) -> dict[str, Any]:
        """The ``kverify check --json`` record."""
        return self.result.to_json()

    def trace(self) -> dict[str, Any] | None:
        """The counterexample as a replayable engine trace (None without one)."""
        if self.result.counterexample is None:
            return None
        from .check.counterexample import counterexample_trace

        return counterexample_trace(self.result)

    def _repr_html_(self) -> str:
        d = self.result.to_json()
        rows = [("outcome", d["outcome"]), ("states", d["states"]),
                ("bound", ", ".join(f"{k}={v}" for k, v in d["bound"].items()
                                    if v is not None))]
        rows += [(f"property: {k}", v) for k, v in d["properties"].items()]
        if d.get("violation"):
            v = d["violation"]
            rows.append(("counterexample", f"{v['kind']} of '{v['property']}' in "
                                           f"{v['length']} steps"))
        if d.get("reason"):
            rows.append(("reason", d["reason"]))
        return _table(rows, ("", "value"))

    def _repr_png_(self) -> bytes | None:
        t = self.trace()
        if t is None:
            return None
        from .plot import draw_configuration
        from .plot.trace_plot import trace_overlay

        config, ov = trace_overlay(t)
        return _png(draw_configuration(config, ov))


def check(config: Configuration, algorithm: str = "one-axis", scheduler: str = "async",
          **options: Any) -> Check:
    """Bounded model checking (:func:`kverify.check.decide.check_instance`, same options:
    ``depth``, ``max_states``, ``timeout``, ``symmetry``, ``liveness``, ...)."""
    from .check.decide import check_instance

    return Check(check_instance(config, algorithm, scheduler, **options))
