"""``kverify symmetry CONFIG``: the exact automorphism group of ``R u F`` and of ``F`` alone."""

from __future__ import annotations

import argparse

from ._common import add_config_arg, add_json_arg, emit, load_config

NAME = "symmetry"
HELP = "exact automorphism group (Section 4.2): order, rotations, lines of symmetry, orbits"


def add_arguments(p: argparse.ArgumentParser) -> None:
    add_config_arg(p)
    add_json_arg(p)
    p.add_argument("--no-lights", action="store_true",
                   help="ignore light colours (Chapter 4 robots have none)")


def run(args: argparse.Namespace) -> int:
    from ..symmetry.records import symmetry_report

    emit(args, symmetry_report(load_config(args.config), lights=not args.no_lights), _text)
    return 0


def _group_lines(d: dict, title: str) -> list[str]:
    if d["infinite"]:
        return [f"{title}: infinite (a single position: every rotation about it, every line "
                f"through it)"]
    lines = [f"{title}: order {d['order']}, rotation order {d['rotation_order']} ({d['kind']}),"
             f" centre ({', '.join(d['centre'])})"]
    for r in d["rotations"][1:]:
        lines.append(f"  rotation cos = {r['angle']['cos']}, sin = {r['angle']['sin']}")
    for a in d["axes"]:
        lines.append(f"  line of symmetry through ({', '.join(a['point'])}) "
                     f"direction ({', '.join(a['direction'])})")
    return lines


def _text(d: dict) -> str:
    lines = _group_lines(d, "Aut(R u F)")
    lines.append("orbits: " + "  ".join("{" + ", ".join(o) + "}" for o in d["orbits"]))
    lines += _group_lines(d["fixed"], "Aut(F)")
    return "\n".join(lines)
