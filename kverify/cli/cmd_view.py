"""``kverify view CONFIG``: the views V+, V-, V of every point (Section 4.2.1) and Lemmas 4.2.1-2."""

from __future__ import annotations

import argparse

from ._common import add_config_arg, add_json_arg, emit, load_config

NAME = "view"
HELP = "configuration views V+(p), V-(p), V(p) (Section 4.2.1) and Lemmas 4.2.1 / 4.2.2"


def add_arguments(p: argparse.ArgumentParser) -> None:
    add_config_arg(p)
    add_json_arg(p)
    p.add_argument("--fixed-only", action="store_true",
                   help="views of F alone and the master rays (Definition 5.3.2)")


def run(args: argparse.Namespace) -> int:
    from ..symmetry.records import view_report

    emit(args, view_report(load_config(args.config), fixed_only=args.fixed_only), _text)
    return 0


def _entries(v: list) -> str:
    return " ".join(f"({q}:{t}, {d2}, {x})" for q, t, d2, x in v)


def _text(d: dict) -> str:
    lines = [f"F_c = ({', '.join(d['centre'])}); entries are (quadrant:angle key, d^2, r|f)"]
    for p in d["points"]:
        if p["at_centre"]:
            lines.append(f"{p['label']}: at F_c (no ray, no view)")
            continue
        lines.append(f"{p['label']}: V = V{'+' if p['view'] == 'plus' else '-'}")
        lines.append(f"  V+ = {_entries(p['plus'])}")
        lines.append(f"  V- = {_entries(p['minus'])}")
    lines.append(f"minimum view: {', '.join(d['min_view']) or '-'}")
    lines.append(f"Lemma 4.2.1 (line of symmetry): {d['lemma_4_2_1_line_of_symmetry']}")
    lines.append(f"Lemma 4.2.2 (rotational symmetry): {d['lemma_4_2_2_rotational']}")
    for which, rays in d.get("master_rays", {}).items():
        lines.append(f"master rays ({which} view): " + ", ".join(
            f"{r['chosen']} on ({', '.join(r['direction'])})" for r in rays))
    return "\n".join(lines)
