"""``kverify plot CONFIG -o FILE.png|svg``: draw a configuration with its circles and overlays.

Other layers contribute overlays through :data:`OVERLAY_PROVIDERS`: functions
``(config, args) -> Overlay | None`` registered by name (symmetry axes and orbits, a model's
witness). Options added by providers appear below.
"""

from __future__ import annotations

import argparse

from ._common import add_config_arg, load_config

NAME = "plot"
HELP = "draw a configuration (robots, fixed points, circles rho, F_c, axes, orbits) to PNG/SVG"


def add_arguments(p: argparse.ArgumentParser) -> None:
    add_config_arg(p)
    p.add_argument("-o", "--output", required=True, metavar="FILE",
                   help="output picture (.png or .svg)")
    p.add_argument("--radius", choices=["one-axis", "no-axis", "fat", "none"], default="one-axis",
                   help="which radius rho to draw circles with (default: one-axis, Section 3.2)")
    p.add_argument("--symmetry", action="store_true",
                   help="draw the lines of symmetry, rotation centre and orbits")
    p.add_argument("--model", metavar="KEY", default=None,
                   help="draw the classifier's witness for this model (e.g. one-axis)")


def run(args: argparse.Namespace) -> int:
    from ..geometry.radii import constructible_k, rho_fat, rho_no_axis, rho_one_axis
    from ..plot import Overlay, draw_configuration, save_figure
    from . import _overlays

    config = load_config(args.config)
    fixed = list(config.fixed)
    radius = {"one-axis": lambda: rho_one_axis(fixed), "no-axis": lambda: rho_no_axis(fixed),
              "fat": lambda: rho_fat(config.k) if constructible_k(config.k) else None,
              "none": lambda: None}[args.radius]()
    overlay = Overlay(radius=radius)
    _overlays.apply(config, args, overlay)
    ax = draw_configuration(config, overlay)
    if args.radius == "fat" or (args.model or "").startswith("fat-"):
        from ..plot.trace import draw_disks

        draw_disks(ax, config.robots, "end")   # fat robots are unit disks (Section 6.2)
        ax.relim()
        ax.autoscale_view()
    save_figure(ax, args.output)
    print(args.output)
    return 0
