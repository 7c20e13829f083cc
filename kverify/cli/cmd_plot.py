"""``kverify plot CONFIG -o FILE``: draw a configuration with its circles and overlays.

The format is chosen by the extension (``.png``, ``.svg``, ``.pdf``); ``--dpi`` sets the PNG
resolution. The picture keeps the thesis's conventions under every overlay (fixed points red
crosses, robots dots or unit disks for fat robots, lines of symmetry ``L1..Lk``), puts the
legend outside the axes and the notes in a caption below them (:mod:`kverify.plot.config`).

Other layers contribute overlays through :data:`kverify.plot.overlays.PROVIDERS`: functions
``(config, options, overlay)`` registered by option name (symmetry axes and orbits, a model's
witness).
"""

from __future__ import annotations

import argparse

from ..plot.overlays import RADII, radius_for
from ._common import add_config_arg, add_json_arg, emit, load_config

NAME = "plot"
HELP = ("draw a configuration (robots, fixed points, circles rho, F_c, axes, orbits) to "
        "PNG/SVG/PDF")

def add_arguments(p: argparse.ArgumentParser) -> None:
    add_config_arg(p)
    p.add_argument("-o", "--output", required=True, metavar="FILE",
                   help="output picture; the extension picks the format (.png, .svg, .pdf)")
    p.add_argument("--radius", choices=RADII, default="auto",
                   help="radius rho of the circles: 'auto' is the --model's rho (Section 3.2 "
                        "one-axis, 4.3 no-axis, 6.2 fat), one-axis without --model")
    p.add_argument("--symmetry", action="store_true",
                   help="draw the lines of symmetry (L1..Lk), rotation centre and orbits")
    p.add_argument("--model", metavar="KEY", default=None,
                   help="draw the classifier's witness for this model (e.g. one-axis)")
    p.add_argument("--labels", choices=("index", "thesis"), default="index",
                   help="robot/fixed-point labels: 0-based r0, f0 (as in JSON and traces) or "
                        "the thesis's 1-based r_1, f_1")
    p.add_argument("--dpi", type=int, default=150, help="resolution of a PNG")
    p.add_argument("--fat", action="store_true",
                   help="draw robots as unit disks (implied by a fat --model)")
    add_json_arg(p)


def run(args: argparse.Namespace) -> int:
    from ..errors import InputError
    from ..numbers import to_str
    from ..plot import Overlay, draw_configuration, save_figure
    from ..plot.config import FORMATS
    from ..plot import overlays

    import os

    from ._common import check_output_file

    check_output_file(args.output, "-o", tuple(FORMATS))  # before any drawing
    if not 10 <= args.dpi <= 2400:
        raise InputError(None, "--dpi", f"must be between 10 and 2400, got {args.dpi}")
    config = load_config(args.config)
    which, radius = radius_for(config, args.radius, args.model)
    fat = args.fat or (args.model or "").startswith("fat") or which == "fat"
    overlay = Overlay(radius=radius, labels=args.labels, fat=fat)
    if radius is not None:
        overlay.notes.append(f"circles: C(f, rho) with the {which} radius rho = "
                             f"{_float(radius):.6g}")
    overlays.apply(config, args, overlay)
    save_figure(draw_configuration(config, overlay), args.output, dpi=args.dpi)
    data = {"output": args.output, "format": os.path.splitext(args.output)[1][1:].lower(),
            "radius": which, "rho": None if radius is None else to_str(radius),
            "axes": len(overlay.axes), "labels": args.labels, "fat": fat,
            "title": overlay.title, "notes": list(overlay.notes)}
    emit(args, data, lambda d: d["output"])
    return 0


def _float(x) -> float:
    from ..numbers import to_float

    return to_float(x)
