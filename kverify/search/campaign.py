"""Run a claim's property under hypothesis; shrink a failure and save it as a finding.

Found examples are retried first, in two ways. (1) Every finding already saved for the same
claim and property (``counterexamples/search/<claim>-<property>-*.config.json``) is checked
again before the search starts; if it still fails, the run fails with that finding, whatever the
seed. (2) Unseeded runs (``--no-seed``) also use hypothesis's own example database in
``.hypothesis-kverify/`` at the repository root (not committed); hypothesis ignores its database
when a seed is given, which is why seeded runs rely on (1). The durable record of a failure is
the finding written to
``counterexamples/search/``: ``<id>.json`` (metadata, the shared findings format),
``<id>.config.json`` (the shrunk configuration) and ``<id>.png`` (a plot).

Examples
--------
>>> r = run_search("def-4.2-radius", max_examples=5, seed_value=1, save=False)
>>> r["outcome"], r["results"][0]["examples"]
('pass', 5)
"""

from __future__ import annotations

import hashlib
import os
import re
import time
from typing import Any

from hypothesis import HealthCheck, Phase, given, seed, settings
from hypothesis.database import DirectoryBasedExampleDatabase

from ..configuration import Configuration
from ..errors import InputError
from ..fileformat import dumps, to_dict, write_json_atomic
from .properties import Property, Verdict, get_property

__all__ = ["repo_root", "run_search", "run_property", "replay_config", "save_finding",
           "DATABASE_DIR", "FINDINGS_DIR"]

DATABASE_DIR = ".hypothesis-kverify"
FINDINGS_DIR = os.path.join("counterexamples", "search")


def repo_root() -> str:
    """The repository root: ``$KVERIFY_ROOT``, else the nearest parent with ``proofs/``."""
    env = os.environ.get("KVERIFY_ROOT")
    if env:
        return env
    here = os.getcwd()
    d = here
    while True:
        if os.path.isfile(os.path.join(d, "proofs", "claims.toml")):
            return d
        parent = os.path.dirname(d)
        if parent == d:
            return here
        d = parent


def findings_dir(root: str) -> str:
    """Where findings go, relative to ``root``: ``counterexamples/search`` inside a kverify
    repository (the committed findings), ``kverify-out/search`` anywhere else."""
    if os.path.isfile(os.path.join(root, "proofs", "claims.toml")):
        return FINDINGS_DIR
    return os.path.join("kverify-out", "search")


def storage_dir(root: str) -> str:
    """Where hypothesis keeps its example database and caches.

    ``ROOT/.hypothesis-kverify`` inside a kverify repository; elsewhere the user's cache
    (``$XDG_CACHE_HOME/kverify/hypothesis``, default ``~/.cache/kverify/hypothesis``), so that a
    search run in an arbitrary folder writes nothing into it.
    """
    if os.path.isfile(os.path.join(root, "proofs", "claims.toml")):
        return os.path.join(root, DATABASE_DIR)
    cache = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return os.path.join(cache, "kverify", "hypothesis")


def _hypothesis_home(store: str) -> None:
    """Point hypothesis's own files (``.hypothesis/`` in the current folder by default) at
    ``store`` as well."""
    from hypothesis import configuration

    configuration.set_hypothesis_home_dir(os.path.join(store, "home"))


def run_search(claim: str, max_examples: int = 200, seed_value: int | None = 0,
               save: bool = True, use_database: bool = True, name: str | None = None,
               progress: Any = None, out: str | None = None, readings: Any = None) -> dict:
    """Run every property of ``claim`` (or the one called ``name``), under ``readings``
    (:class:`kverify.readings.Readings`; properties that depend on no reading ignore it).

    ``progress(property_name, examples_so_far)`` is called after every example (progress
    bars only). ``out`` is the findings folder (default :func:`findings_dir`). Returns
    ``{"claim", "outcome": "pass" | "fail", "results": [run_property(...), ...]}``.
    """
    results = [run_property(p.for_readings(readings) if readings is not None else p,
                            max_examples, seed_value, save, use_database,
                            None if progress is None else
                            (lambda n, name=p.name: progress(name, n)), out)
               for p in get_property(claim, name)]
    outcome = "fail" if any(r["outcome"] == "fail" for r in results) else "pass"
    report: dict[str, Any] = {"claim": claim, "outcome": outcome, "results": results}
    if readings is not None and readings.to_dict():
        report["readings"] = readings.to_dict()
    return report


def run_property(prop: Property, max_examples: int = 200, seed_value: int | None = 0,
                 save: bool = True, use_database: bool = True, progress: Any = None,
                 out: str | None = None) -> dict:
    """Run one property on ``max_examples`` examples (deterministic for a seed).

    Returns ``{"claim", "property", "outcome": "pass" | "fail", "examples", "calls",
    "applicable" (examples that exercised the claim), "seed", "seconds", "finding"?, "reason"?,
    "data"?, "config"?}``. On failure the shrunk
    configuration is saved as a finding (unless ``save`` is False).
    """
    claim = prop.claim
    root = repo_root()
    if prop.cap is not None:
        max_examples = min(max_examples, prop.cap)
    if out is not None:
        root, sub = os.path.abspath(os.path.dirname(out) or "."), os.path.basename(out)
        known = _retry_known(prop, root, sub)
    else:
        sub = findings_dir(root)
        known = _retry_known(prop, root, sub)
    failures: list[tuple[Configuration, Verdict]] = []
    calls = [0, 0]

    def body(c: Configuration) -> None:
        calls[0] += 1
        if progress is not None:
            progress(calls[0])
        try:
            v = prop.check(c)
        except Exception as e:  # noqa: BLE001 - a crash of the checked code is a finding too
            v = Verdict(False, f"the check raised {type(e).__name__}: {e}"[:300],
                        {"exception": type(e).__name__})
        calls[1] += int(v.applies)
        if not v.holds:
            failures.append((c, v))
            raise AssertionError(v.reason)

    body.__qualname__ = body.__name__ = re.sub(r"\W", "_", f"kverify_search_{claim}_{prop.name}")
    body.__module__ = "kverify.search.properties"
    store = storage_dir(root)
    _hypothesis_home(store)
    db = DirectoryBasedExampleDatabase(store) if use_database else None
    test = settings(max_examples=max_examples, deadline=None, database=db,
                    suppress_health_check=list(HealthCheck), print_blob=False,
                    report_multiple_bugs=False,
                    phases=tuple(Phase))(given(prop.strategy())(body))
    if seed_value is not None:
        test = seed(seed_value)(test)
    start = time.perf_counter()
    outcome = "pass"
    try:
        test()
    except AssertionError:
        outcome = "fail"
    result: dict[str, Any] = {"claim": claim, "property": prop.name,
                              "description": prop.description, "outcome": outcome,
                              "examples": max_examples, "calls": calls[0],
                              "applicable": calls[1], "seed": seed_value,
                              "seconds": round(time.perf_counter() - start, 3)}
    if prop.readings:
        result["readings"] = dict(prop.readings)
    if known:
        result["retried"] = known
        if any(not k["holds"] for k in known) and outcome == "pass":
            first = next(k for k in known if not k["holds"])
            result.update({"outcome": "fail", "reason": first["reason"], "data": first["data"],
                           "finding": first["finding"]})
    if failures:
        c, v = failures[-1]  # hypothesis replays the shrunk example last
        result.update({"reason": v.reason, "data": v.data, "config": to_dict(c)})
        if save:
            result["finding"] = save_finding(prop, c, v, max_examples, seed_value, root, sub)
    return result


def _retry_known(prop: Property, root: str, sub: str = FINDINGS_DIR) -> list[dict]:
    """Re-check every saved finding of this claim and property (retried first)."""
    import glob

    from ..fileformat import load

    out = []
    pattern = os.path.join(root, sub, f"{prop.claim}-{prop.name}-*.config.json")
    for path in sorted(glob.glob(pattern)):
        try:
            v = prop.check(load(path))
        except Exception as e:  # noqa: BLE001 - a crash is a failure of the property
            v = Verdict(False, f"the check raised {type(e).__name__}: {e}"[:300])
        meta = path[: -len(".config.json")] + ".json"
        out.append({"finding": os.path.relpath(meta, root), "holds": v.holds,
                    "reason": v.reason, "data": {k: x for k, x in v.data.items()
                                                 if k != "trace"}})
    return out


def _chosen(prop: Property) -> list[tuple[str, str]]:
    """The readings of ``prop`` that differ from their defaults (named in finding ids)."""
    from ..readings import get_reading

    return [(n, v) for n, v in prop.readings if v != get_reading(n).default]


def _finding_id(prop: Property, c: Configuration) -> str:
    chosen = _chosen(prop)
    tag = "".join(f"{n}={v};" for n, v in chosen)     # empty under the defaults: ids unchanged
    h = hashlib.sha1((prop.name + tag + dumps(c)).encode()).hexdigest()[:8]
    return f"{prop.claim}-{prop.name}-{h}"


def save_finding(prop: Property, c: Configuration, v: Verdict, max_examples: int,
                 seed_value: int | None, root: str, sub: str = FINDINGS_DIR) -> str:
    """Write ``<id>.json``, ``<id>.config.json`` and ``<id>.png`` into ``root/sub``; return the
    metadata path (relative to ``root``)."""
    claim = prop.claim
    fid = _finding_id(prop, c)
    folder = os.path.join(root, sub)
    rel_cfg = f"{sub}/{fid}.config.json"
    write_json_atomic(os.path.join(root, rel_cfg), to_dict(c))
    data = dict(v.data)
    trace = data.pop("trace", None)
    extra = {}
    if trace:
        extra["trace"] = f"{sub}/{fid}.trace.json"
        write_json_atomic(os.path.join(root, extra["trace"]), trace)
    _plot(c, os.path.join(folder, f"{fid}.png"), f"{claim}: {v.reason}"[:90])
    meta = {"id": fid, "claim": claim, "kind": "search",
            "found_by": f"kverify search --claim {claim} --property {prop.name} "
                        + "".join(f"--reading {n}={v} " for n, v in _chosen(prop))
                        + f"--max-examples {max_examples}"
                        + (f" --seed {seed_value}" if seed_value is not None else ""),
            "replay": ["search", "--claim", claim, "--property", prop.name, "--replay", rel_cfg,
                       *[a for n, v in _chosen(prop) for a in ("--reading", f"{n}={v}")],
                       "--json"],
            "expect": {"holds": False},
            "property": prop.name, "property_description": prop.description,
            "summary": v.reason, "data": data,
            "meaning": _meaning(claim, v), "plot": f"{sub}/{fid}.png", **extra}
    path = os.path.join(folder, f"{fid}.json")
    write_json_atomic(path, meta)
    return os.path.relpath(path, root)


def _meaning(claim: str, v: Verdict) -> str:
    d = v.data
    if "symmetric_final_exists" in d:
        if d["thesis_unsolvable"]:
            a, b = d.get("split") or (0, 0)
            return (f"{claim}'s criterion declares this configuration unsolvable, but the only "
                    "argument given (the mirror adversary of Theorem 3.3.1) needs every final "
                    "configuration to use a robot on the y-axis, and here a mirror-symmetric "
                    f"final-with-slack configuration exists ({a} mirror pair(s) of circles and "
                    f"{b} axis circle(s) saturated, no robot on the axis). The impossibility is "
                    "therefore not established by the thesis; this is not a proof that an "
                    "algorithm solves the instance.")
        return (f"No criterion of Theorems 3.7.1-3.7.4 fires, so Theorem 3.7.5 claims "
                "solvability, but no mirror-symmetric final configuration without robots on the "
                "y-axis exists, so the mirror adversary prevents every algorithm.")
    if "algorithm" in d:
        return (f"The algorithm {d['algorithm']} as implemented in kverify.algorithms does not "
                f"reach a stable final configuration (run stopped '{d.get('stopped')}') under "
                f"one fair ASYNC schedule (seed {d.get('seed')}, trace saved) from a "
                f"configuration the classifier calls solvable, so {claim}'s conclusion fails "
                "for kverify's reading of the algorithm. Replay the trace to see whether the "
                "thesis's algorithm or kverify's reading of it is at fault."
                + (" Here m = 1: rho_1 (the minimum distance between two fixed points, "
                   "Section 3.2) is undefined, the implemented algorithm stays put, and the "
                   "classifier still calls the configuration solvable -- the thesis gives no "
                   "radius for a single fixed point." if d.get("m") == 1 else ""))
    if "agree" in d:
        return (f"The thesis's verdict ({d.get('verdict')}, resting on {d.get('theorems')}) "
                "and the independent symmetric-adversary obstruction disagree on this "
                "configuration"
                + (": no obstruction exists, so the impossibility is not established by the "
                   "symmetry argument." if d.get("thesis_unsolvable") else
                   ": an obstruction exists, so no algorithm can solve it, contradicting the "
                   "thesis's solvability claim."))
    if "classifier_verdict" in d:
        return ("The classifier (kverify.classify) and kverify's independent literal reading "
                "of the criteria disagree: one of the two implementations misreads the thesis.")
    return f"The property '{v.reason}' fails: a counterexample to {claim} as kverify reads it."


def _plot(c: Configuration, path: str, title: str) -> None:
    try:
        from ..geometry.radii import rho_one_axis
        from ..plot import Overlay, draw_configuration, save_figure

        save_figure(draw_configuration(c, Overlay(radius=rho_one_axis(c.fixed), title=title)),
                    path)
    except ImportError:  # matplotlib missing: the finding is still complete without a picture
        pass


def replay_config(claim: str, path: str, name: str | None = None, readings: Any = None) -> dict:
    """Check the properties of ``claim`` (or the one called ``name``) on the file ``path``.

    ``holds`` is True when every checked property holds.
    """
    from ..fileformat import load

    c = load(path)
    rows: list[dict[str, Any]] = []
    for prop in get_property(claim, name):
        if readings is not None:
            prop = prop.for_readings(readings)
        v = prop.check(c)
        rows.append({"property": prop.name, "holds": v.holds, "reason": v.reason,
                     "data": v.data})
    return {"claim": claim, "config": path, "holds": all(r["holds"] for r in rows),
            "reason": "; ".join(str(r["reason"]) for r in rows), "properties": rows}
