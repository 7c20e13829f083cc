"""``kverify scan``: orbit-built symmetric instances where the thesis and the obstruction disagree.

The work is :mod:`kverify.classify.findings`: :func:`~kverify.classify.findings.symmetric_instances`
builds small configurations from orbits of point groups (symmetric cases random sampling never
hits), :func:`~kverify.classify.findings.scan` classifies each under every model, and
:func:`~kverify.classify.findings.write_findings` writes one representative per (model, theorem,
direction) to ``counterexamples/classifier/``.
"""

from __future__ import annotations

import argparse

from ._common import add_json_arg, emit, nonneg_int

NAME = "scan"
HELP = "scan symmetric small instances for disagreements between the thesis and the obstruction"


def add_arguments(p: argparse.ArgumentParser) -> None:
    from ..classify.findings import GROUPS

    p.add_argument("--radius", type=nonneg_int, default=2, help="seed grid [-r, r]^2 (default 2)")
    p.add_argument("--max-points", type=nonneg_int, default=8, help="n + m at most (default 8)")
    p.add_argument("--groups", nargs="+", default=None, choices=sorted(GROUPS),
                   help="point groups (default: all but C1)")
    p.add_argument("--models", nargs="+", default=None, help="model keys (default: all)")
    p.add_argument("--max-fixed-orbits", type=nonneg_int, default=2)
    p.add_argument("--max-robot-orbits", type=nonneg_int, default=2)
    p.add_argument("--ks", type=nonneg_int, nargs="+", default=[1, 2, 3, 4])
    p.add_argument("--root", default=".", help="repository root (default: .)")
    p.add_argument("--dry-run", action="store_true", help="report, write nothing")
    p.add_argument("--tally", action="store_true",
                   help="also count per (model, regime, verdict, found, agree)")
    add_json_arg(p)


def run(args: argparse.Namespace) -> int:
    from ..classify.findings import GROUPS, scan, scan_stats, symmetric_instances, write_findings
    from ..errors import InputError
    from ..models.keys import MODEL_KEYS

    for key in args.models or ():
        if key not in MODEL_KEYS:
            raise InputError(None, "--models",
                             f"unknown model {key!r} (known: {', '.join(MODEL_KEYS)})")
    groups = args.groups or [g for g in GROUPS if g != "C1"]
    tally: dict[str, int] = {}
    total, ds = scan(symmetric_instances(groups=groups, radius=args.radius,
                                         max_fixed_orbits=args.max_fixed_orbits,
                                         max_robot_orbits=args.max_robot_orbits, ks=args.ks,
                                         max_points=args.max_points), args.models,
                     tally=tally if args.tally else None)
    out = scan_stats(total, ds)
    if args.tally:
        out["tally"] = dict(sorted(tally.items()))
    if not args.dry_run:
        found_by = " ".join(["kverify", *args._argv])
        out["written"] = [f"counterexamples/classifier/{fid}.json"
                          for fid in write_findings(ds, args.root, found_by)]
    emit(args, out, _text)
    return 0


def _text(d: dict) -> str:
    lines = [f"{d['classified']} classified, {d['disagreements']} disagreements"]
    lines += [f"  {n}  {kind}" for kind, n in sorted(d["by_kind"].items())]
    lines += [f"  {k}: {v}" for k, v in d.get("tally", {}).items()]
    lines += [f"wrote {p}" for p in d.get("written", [])]
    return "\n".join(lines)
