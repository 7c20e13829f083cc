"""The enumerate API for the checker: every class of a small grid as named configurations.

``kverify check --enumerate`` (and ``benchmarks/fat_enumerate.py``) model-check each instance
this yields; the enumeration itself is :mod:`kverify.enumerate.work` (orderly generation, one
representative per congruence class) and :mod:`kverify.enumerate.orient` (y-axis placements).
"""

from __future__ import annotations

from typing import Any, Iterator

from ..configuration import Configuration
from .convert import placement_from_record, to_configuration
from .orient import lattice_axis_placements
from .work import make_spec, plan, run_chunk, spec_object

__all__ = ["enumerated_instances"]


def enumerated_instances(lattice: str, s: int, n: int, m: int, k: int,
                         symmetric_only: bool = False, orient: bool = True,
                         limit: int | None = None, spacing: int = 1,
                         similar: bool = False) -> Iterator[tuple[str, Any]]:
    """``(name, configuration)`` for every enumerated class of ``n`` robots and ``m`` fixed points
    on the ``s``-patch of ``lattice`` (and, with ``orient``, every placement of the agreed y-axis);
    the coordinates are multiplied by ``spacing`` (fat robots need room). At most ``limit``.
    ``similar``: an axis direction ``d`` is turned up by a similarity (the rotation times ``|d|``,
    :func:`kverify.enumerate.orient.lattice_axis_placements`), so square-grid coordinates stay
    rational.

    Examples
    --------
    >>> names = [name for name, _ in enumerated_instances("square", 2, 1, 1, 1, orient=False)]
    >>> len(names), names[0]
    (2, 'square2-n1m1k1-c0.0-as-placed')
    """
    spec = make_spec(lattice, s, n, m, k, symmetric_only=symmetric_only, classifier=None)
    sp = spec_object(spec)
    count = 0
    for i, chunk in enumerate(plan(spec, target_chunks=16)["chunks"]):
        for j, rec in enumerate(run_chunk(spec, i, chunk)["records"]):
            x = placement_from_record(rec, sp)
            places = lattice_axis_placements(x, sp, k, similar) if orient else [("as-placed", None)]
            for name, c in places:
                if c is None:
                    c = to_configuration(x, sp, k)
                label = f"{lattice}{s}-n{n}m{m}k{k}-c{i}.{j}-{name}"
                if spacing != 1:
                    c = Configuration(tuple(r * spacing for r in c.robots),
                                      tuple(f * spacing for f in c.fixed), c.k)
                    label += f"-x{spacing}"
                yield label, Configuration(c.robots, c.fixed, c.k, name=label)
                count += 1
                if limit is not None and count >= limit:
                    return
