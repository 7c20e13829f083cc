"""``kverify show CONFIG``: n, m, k, F_c and the radii rho of Chapters 3, 4 and 6."""

from __future__ import annotations

import argparse

from ._common import add_config_arg, add_json_arg, emit, load_config

NAME = "show"
HELP = "print n, m, k, the centroid F_c of the fixed points and the radii rho"


def add_arguments(p: argparse.ArgumentParser) -> None:
    add_config_arg(p)
    add_json_arg(p)


def run(args: argparse.Namespace) -> int:
    from ..summary import summarize

    emit(args, summarize(load_config(args.config)), _text)
    return 0


def _text(d: dict) -> str:
    lines = [f"name: {d['name']}" if d.get("name") else None,
             f"n = {d['n']}, m = {d['m']}, k = {d['k']}  ({d['regime']})",
             f"F_c = ({d['centroid'][0]}, {d['centroid'][1]})"]
    for key, label in (("one-axis", "Chapter 3, rho = min(rho_1, rho_2)/3"),
                       ("no-axis", "Chapter 4, rho = rho_1/3"),
                       ("fat", "Chapter 6, rho = 1/sin(pi/k)")):
        r = d["rho"][key]
        lines.append(f"rho [{label}] = {r['exact']}" + (f"  (~{r['approx']})" if r["exact"] else
                                                        f"  ({r['why']})"))
    if d.get("lights"):
        lines.append(f"lights: {', '.join(d['lights'])}")
    return "\n".join(x for x in lines if x)
