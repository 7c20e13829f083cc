"""Run the registered checks of the claims and store the results in ``proofs/results.json``.

Status of a claim (the rule is applied mechanically, in this order; :func:`status_of`):

* ``not-checkable`` -- ``checkable = false`` in ``proofs/claims.toml`` (the reason is its
  ``why_not``);
* ``refuted`` -- a check failed independently of every reading (a counterexample to the
  statement or to its argument, e.g. a criterion against the orbit count), or failing evidence
  exists under *every* combination of the claim's readings (:mod:`kverify.readings`);
* ``reading-dependent`` -- some check failed under some readings only: the entry lists the
  readings that fail and those under which the checks pass or did not decide;
* ``gap`` -- nothing failed, but the text leaves a step undefined (``gap`` in
  ``proofs/claims.toml``, the passage quoted, or a check whose outcome is ``gap``: its run ends
  in a step the text leaves undefined, its ``gap`` quotes the passage), or a finding names the
  definition (a finding on
  a definition shows that it does not define what the text uses);
* ``verified`` -- at least one check ran, every check passed, and at least one of them carries
  *weight*: it covers the claim itself (not *partial*), a planted violation of it is registered
  and caught by the tests (:mod:`kverify.proofs.vacuity`), and it is either exhaustive over a
  named family (a symbolic proof, every tuple or grid class of a bound) or exercised the claim
  on at least :data:`MIN_EXERCISED` instances;
* ``unchecked`` -- otherwise (the reason says which condition is missing).

Every entry carries ``readings`` (the readings the claim depends on and those its evidence ran
under), ``instances``, ``exercised`` (summed over its evidence) and ``bound``.

Examples
--------
>>> from kverify.proofs.claims import Claim
>>> status_of(Claim("x", "t", "s"), [{"outcome": "pass"}, {"outcome": "incomplete"}])
'unchecked'
>>> status_of(Claim("x", "t", "s"), [{"outcome": "pass"}, {"outcome": "gap"}])
'gap'
>>> status_of(Claim("x", "t", "s"),
...           [{"outcome": "fail", "readings": {"subproc-3.1.line46": "stay"}},
...            {"outcome": "pass", "readings": {"subproc-3.1.line46": "drop-rk-term"}}])
'reading-dependent'
"""

from __future__ import annotations

import os
import time
import traceback
from datetime import datetime, timezone
from itertools import product
from typing import Any, Iterable

from ..errors import InputError
from ..fileformat import write_json_atomic
from .claims import (Claim, claims_path, is_checkout, load_claims, packaged, registry_file,
                     results_path)
from .checks import Budget, check_matches, checks_for
from .outcomes import CLAIM_STATUSES, Evidence

__all__ = ["status_of", "run_claims", "finding_evidence", "claims_path", "results_path", "load_results",
           "save_results", "STATUSES", "MIN_EXERCISED", "weight", "instances_of", "bound_of", "claim_readings",
           "reading_split"]

STATUSES = CLAIM_STATUSES
"""``('verified', 'refuted', 'reading-dependent', 'gap', 'unchecked', 'not-checkable')``
(:class:`kverify.proofs.outcomes.ClaimStatus`)."""

MIN_EXERCISED = 50
"""Instances that must exercise a claim before a non-exhaustive check can verify it."""


def claim_readings(claim_id: str) -> list[str]:
    """The registered readings whose scope names ``claim_id``."""
    import kverify.algorithms  # noqa: F401  (registers the Chapter 3 readings)
    from ..readings import READINGS

    return sorted(n for n, r in READINGS.items() if claim_id in r.scope)


def weight(e: dict, claim: str | None = None) -> tuple[bool, str]:
    """Whether passing evidence ``e`` can verify a claim, and why not.

    With ``claim``, the plants must also hit what this claim's check reads
    (:func:`kverify.proofs.vacuity.uncovered`): its own implementation for a cross-check, each
    property of a Chapter 3, 4 or 6 model check."""
    from .vacuity import planted_for, uncovered

    if e.get("outcome") != "pass":
        return False, f"{e.get('check')}: {e.get('outcome')}"
    if e.get("partial"):
        return False, f"{e.get('check')}: partial (a necessary condition only)"
    props = e.get("properties")
    if e.get("method") == "finding" or not planted_for(str(e.get("check", "")),
                                                       props if isinstance(props, list) else None):
        return False, (f"{e.get('check')}: no planted violation registered for this check"
                       + (f" and each property it reads ({'; '.join(props)})"
                          if isinstance(props, list) else ""))
    lacking = uncovered(claim, str(e.get("check", ""))) if claim else []
    if lacking:
        return False, (f"{e.get('check')}: no planted violation of what it reads for {claim} "
                       f"({'; '.join(lacking)})")
    if e.get("exhaustive"):
        return True, ""
    ex = e.get("exercised")
    if isinstance(ex, int) and ex >= MIN_EXERCISED:
        return True, ""
    return False, (f"{e.get('check')}: {ex if ex is not None else 'no'} exercising instance(s), "
                   f"fewer than {MIN_EXERCISED}, and not exhaustive over a named family")


def _consistent(e_readings: dict, combo: dict) -> bool:
    return all(combo.get(n, v) == v for n, v in e_readings.items())


def reading_split(claim_id: str, evidence: list[dict]) -> dict:
    """Which readings fail, and which pass or stay undecided (over the failing dimensions).

    A combination of readings *fails* when some evidence under it fails, *passes* when its
    evidence all passes and at least one piece of it is not partial, and is *undecided*
    otherwise (no evidence, an incomplete check, or only partial checks passing).

    >>> split = reading_split("x", [
    ...     {"outcome": "fail", "readings": {"frames.scale": "fixed"}},
    ...     {"outcome": "pass", "partial": True, "readings": {"frames.scale": "random"}}])
    >>> split["fail"], split["pass"], split["undecided"]
    ([{'frames.scale': 'fixed'}], [], [{'frames.scale': 'random'}])
    """
    from ..readings import get_reading

    fails = [e for e in evidence if e.get("outcome") == "fail"]
    names = sorted(set(claim_readings(claim_id)) | {n for e in evidence
                                                    for n in (e.get("readings") or {})})
    varied = sorted({n for e in evidence for n in (e.get("readings") or {})
                     if len({(x.get("readings") or {}).get(n) for x in evidence
                             if (x.get("readings") or {}).get(n)}) > 1}
                    | {n for e in fails for n in (e.get("readings") or {})
                       if e["readings"][n] != get_reading(n).default})
    combos = [dict(zip(varied, vs)) for vs in product(*(get_reading(n).values for n in varied))]
    out: dict[str, Any] = {"names": names, "varied": varied, "fail": [], "pass": [],
                           "undecided": []}
    for combo in combos:
        here = [e for e in evidence if e.get("readings") and _consistent(e["readings"], combo)]
        if any(e.get("outcome") == "fail" for e in here):
            out["fail"].append(combo)
        elif here and all(e.get("outcome") == "pass" for e in here) and \
                any(not e.get("partial") for e in here):
            # a combination passes only on evidence of the claim itself: a partial check (a
            # necessary condition, e.g. a simulation's final check) passing alone decides nothing
            out["pass"].append(combo)
        else:
            out["undecided"].append(combo)
    out["every_combination_fails"] = bool(combos) and not out["pass"] and not out["undecided"]
    return out


def status_of(claim: Claim, evidence: list[dict], gap: bool = False) -> str:
    """The status of ``claim`` from its evidence (see the module docstring)."""
    if not claim.checkable:
        return "not-checkable"
    fails = [e for e in evidence if e.get("outcome") == "fail"]
    if fails:
        if any(not e.get("readings") for e in fails):
            return "refuted"
        if reading_split(claim.id, evidence)["every_combination_fails"]:
            return "refuted"
        return "reading-dependent"
    if gap or claim.extra.get("gap") or any(e.get("outcome") == "gap" for e in evidence):
        return "gap"
    outcomes = [e.get("outcome") for e in evidence]
    if outcomes and all(o == "pass" for o in outcomes) and any(weight(e, claim.id)[0]
                                                               for e in evidence):
        return "verified"
    return "unchecked"


def _run_check(check, budget: Budget) -> dict:
    start = time.perf_counter()
    try:
        ev = check.run(budget)
        if isinstance(ev, Evidence):
            ev = ev.to_json()
    except Exception as e:  # noqa: BLE001 - a crashing check is evidence of nothing
        ev = {"outcome": "error", "detail": f"{type(e).__name__}: {e}",
              "trace": traceback.format_exc(limit=3)}
    ev = {"check": check.name, "method": check.method, **ev,
          "seconds": round(time.perf_counter() - start, 3)}
    if "exercised" not in ev and isinstance(ev.get("applicable"), int):
        ev["exercised"] = ev["applicable"]
    return {k: v for k, v in ev.items() if v is not None}


_ALGORITHM_THEOREMS = frozenset({"thm-3.5.10", "thm-3.6.2", "thm-3.7.5", "thm-3.8.3", "thm-4.5.4",
                                 "thm-5.3.14", "thm-5.4.16", "thm-6.5.7"})


def finding_evidence(root: str) -> dict[str, list[dict]]:
    """Findings of other kinds (classifier, enumerate, trace) as evidence, by claim id.

    Findings of kind ``search`` are this runner's own and already appear as check evidence.
    A finding on a theorem, lemma or observation is failing evidence; it refutes the statement
    when it is an engine/model-checking trace against an algorithm theorem (the algorithm, as
    kverify reads it, fails), and otherwise the thesis's argument; a trace carries the readings it
    ran under. A trace finding whose metadata names an ``undefined_step`` (the run ends where
    the text gives the robot no rule; the passage quoted) is ``gap`` evidence, not a
    counterexample. Findings on definitions are notes that make the definition a ``gap``; findings
    about deliberately broken test variants change nothing (evidence that kverify's checkers
    work, not about the thesis).
    """
    from .render import findings

    out: dict[str, list[dict]] = {}
    for m in findings(root):
        if m.get("kind") == "search" or not m.get("claim"):
            continue
        claim = m["claim"]
        trace = _trace_of(root, m) if m.get("kind") == "trace" else None
        if trace is not None:
            if not isinstance(m.get("readings"), dict) and isinstance(trace.get("readings"),
                                                                      dict):
                m = {**m, "readings": trace["readings"]}    # the readings the run was under
            if not isinstance(m.get("undefined_step"), dict):
                und = _undefined_plans(trace)
                if und is not None:
                    m = {**m, "undefined_step": und}
        theorem_like = claim.startswith(("thm-", "lem-", "obs-", "prop-")) and \
            not _about_test_variant(m)
        ev = {"check": m.get("id"), "method": "finding", "outcome": "fail" if theorem_like
              else "note", "counterexample": m["_path"], "detail": m.get("summary", ""),
              "found_by": m.get("found_by"), "kind": m.get("kind")}
        if _about_test_variant(m):
            ev["test_variant"] = True
        if theorem_like and claim in _ALGORITHM_THEOREMS and trace is not None:
            why = _outside_hypothesis(trace)
            if why:
                # a run from a configuration the thesis declares unsolvable does not exercise
                # an algorithm theorem (its hypothesis fails): a negative control, not evidence
                out.setdefault(claim, []).append({**ev, "outcome": "note",
                                                  "negative_control": why})
                continue
        if m.get("kind") == "trace" and theorem_like and (claim in _ALGORITHM_THEOREMS
                                                         or _reading_names(claim, m)):
            # a trace ran under readings: a lemma's counterexample under the default readings
            # is not one under a reading that was checked and holds (lem-6.5.6 was 'refuted'
            # by a collision that fat.free-path-guard=always avoids)
            ev["readings"] = _trace_readings(claim, m)
        if theorem_like and isinstance(m.get("undefined_step"), dict):
            # the run ends in a step the text leaves undefined: a gap, not a counterexample
            ev["outcome"] = "gap"
            ev["gap"] = m["undefined_step"]
        elif theorem_like:
            ev["refutes"] = ("statement" if m.get("kind") == "trace"
                             and claim in _ALGORITHM_THEOREMS else "argument")
        out.setdefault(claim, []).append(ev)
    return out


def _trace_of(root: str, meta: dict) -> dict | None:
    """The trace file a trace finding replays (the ``*.trace.json`` of its ``replay`` argv, else the one next to its metadata),
    read as data; None when it names none, lies outside ``counterexamples/`` or is unreadable."""
    from ..errors import InputError
    from ..fileformat import load_json

    base = os.path.realpath(os.path.join(root, "counterexamples"))
    rel = next((a for a in meta.get("replay") or [] if isinstance(a, str)
                and a.endswith(".trace.json")), None)
    cands = [os.path.realpath(os.path.join(root, rel))] if rel else []
    if isinstance(meta.get("_abs"), str) and isinstance(meta.get("id"), str):
        # the trace next to its metadata (a replay path written outside the checkout)
        cands.append(os.path.realpath(os.path.join(os.path.dirname(meta["_abs"]),
                                                   os.path.basename(meta["id"])
                                                   + ".trace.json")))
    path = next((c for c in cands if c.startswith(base + os.sep) and os.path.isfile(c)), None)
    if path is None:
        return None
    try:
        data = load_json(path)
    except InputError:
        return None
    return data if isinstance(data, dict) else None


def _undefined_plans(trace: dict) -> dict | None:
    """The undefined step a trace ends in: the robots' last plans (their last Look) of a run
    that stops or cycles, when one of them is ``undefined: ...`` (kverify's algorithms say so
    where the text gives the robot no rule). None otherwise.

    >>> _undefined_plans({"check": {"kind": "livelock"}, "events": [
    ...     {"kind": "look", "robot": 0, "reason": "undefined: M21: neither case holds"},
    ...     {"kind": "look", "robot": 1, "reason": "Phase2: not the robot that moves"}]})["robot"]
    0
    >>> _undefined_plans({"check": {"kind": "transition"}, "events": []}) is None
    True
    """
    got = trace.get("check")
    chk: dict = got if isinstance(got, dict) else {}
    res = trace.get("result")
    stopped = res.get("stopped") if isinstance(res, dict) else None
    if chk.get("kind") != "livelock" and stopped != "stuck":
        return None
    last: dict = {}
    for e in trace.get("events") or []:
        if isinstance(e, dict) and e.get("kind") == "look" and isinstance(e.get("reason"), str):
            last[e.get("robot")] = e["reason"]
    def undefined(why: str) -> bool:
        return any(p == "undefined" or p.startswith("undefined (")
                   for p in (x.strip() for x in why.split(":")[:2]))

    hit = next(((r, why) for r, why in sorted(last.items(), key=lambda x: str(x[0]))
                if undefined(why)), None)
    if hit is None:
        return None
    return {"robot": hit[0], "plan": hit[1],
            "what": "the run ends where the robot's plan is an undefined step of the text "
                    "(no rule applies): " + hit[1],
            "checked_by": "the plan reasons recorded in the trace (its last Look per robot)"}


def _outside_hypothesis(trace: dict) -> str | None:
    """Why a trace's configuration is outside every algorithm theorem's hypothesis: the thesis
    declares it unsolvable in the trace's model (the negative controls, e.g. o1-u1-k1 in U1).
    None when it is declared solvable or the verdict cannot be told."""
    from ..fileformat import from_dict
    from ..models.spec import MODEL_SPECS

    key, cfg = trace.get("model"), trace.get("config")
    if not isinstance(key, str) or key not in MODEL_SPECS or not isinstance(cfg, dict):
        return None
    try:
        v = MODEL_SPECS[key].thesis_verdict(from_dict(cfg), witness=False)
    except Exception:  # noqa: BLE001 - unknown: keep the finding as evidence
        return None
    if getattr(v, "verdict", None) != "unsolvable":
        return None
    thms = ", ".join(f"Theorem {t}" for t in getattr(v, "theorems", ()) or ())
    return (f"C(0) is declared unsolvable in model {key}"
            + (f" ({thms})" if thms else "") + f": {getattr(v, 'reason', '')}; outside the "
            "theorem's hypothesis (a negative control)")


def _reading_names(claim: str, meta: dict) -> list[str]:
    """The readings a trace finding on ``claim`` is judged under: those scoped to the claim,
    else those of the algorithm its ``found_by`` names (``--algorithm KEY``).

    >>> _reading_names("lem-6.5.6", {"found_by": "kverify check x --algorithm fat-robot"})[:2]
    ['fat.unsafe', 'fat.pivot-intersection']
    """
    import re

    names = claim_readings(claim)
    if names:
        return names
    hit = re.search(r"--algorithm (\S+)", str(meta.get("found_by", "")))
    if not hit:
        return []
    from ..algorithms.registry import ALGORITHM_SPECS

    spec = ALGORITHM_SPECS.get(hit.group(1))
    return list(spec.readings) if spec is not None else []


def _trace_readings(claim: str, meta: dict) -> dict[str, str]:
    """The readings an engine or checker trace ran under: the defaults of the claim's algorithm
    readings (traces before readings existed), its own ``readings`` if recorded, and the frame
    family (``kverify check`` and ``--fixed-frames`` runs use the global unit)."""
    from ..readings import Readings

    raw = meta.get("readings")
    rec: dict = raw if isinstance(raw, dict) else {}
    names = [n for n in _reading_names(claim, meta) if n != "frames.scale"]
    if _finding_m(meta) not in (None, 1):
        names = [n for n in names if n != "rho.m1"]     # rho is defined: the reading is moot
    out = Readings(tuple(rec.items())).resolved(names)
    if _shared_unit(meta):
        return out          # the robots share the unit: every frame has scale 1, the reading is moot
    fb = str(meta.get("found_by", ""))
    out["frames.scale"] = rec.get("frames.scale") or (
        "fixed" if fb.startswith("kverify check") or "--fixed-frames" in fb else "random")
    return out


def _shared_unit(meta: dict) -> bool:
    """Does the algorithm a finding's ``found_by`` names (``--algorithm KEY``) run only in
    models whose robots share the unit of length (fat robots, Chapter 6)? Then
    ``frames.scale`` is moot: :meth:`kverify.models.spec.ModelSpec.random_frame` and the
    checker's frames both have scale 1.

    >>> _shared_unit({"found_by": "kverify check x --algorithm fat-robot"})
    True
    >>> _shared_unit({"found_by": "kverify simulate x --algorithm one-axis"})
    False
    """
    import re

    from ..algorithms.registry import ALGORITHM_SPECS
    from ..models.spec import model_spec

    hit = re.search(r"--algorithm (\S+)", str(meta.get("found_by", "")))
    spec = ALGORITHM_SPECS.get(hit.group(1)) if hit else None
    return spec is not None and bool(spec.models) and \
        all(model_spec(m).shared_unit for m in spec.models)


def _finding_m(meta: dict) -> int | None:
    """The number of fixed points of a trace finding's configuration, when it can be told."""
    import re

    hit = re.search(r"\bm=(\d+)", str(meta.get("summary", "")))
    if hit:
        return int(hit.group(1))
    hit = re.match(r"kverify check (\S+)", str(meta.get("found_by", "")))
    if hit:
        try:
            from ..fileformat import load

            root = os.path.dirname(os.path.dirname(os.path.dirname(meta.get("_abs", ""))))
            return load(os.path.join(root, hit.group(1))).m
        except Exception:  # noqa: BLE001 - unknown: keep every reading
            return None
    return None


def _about_test_variant(meta: dict) -> bool:
    """A finding on a deliberately broken test variant is evidence about kverify's checkers."""
    from ..algorithms.registry import TEST_VARIANTS

    text = f"{meta.get('found_by', '')} {meta.get('summary', '')}"
    return any(f"--algorithm {v}" in text or text.split("/")[0].strip() == v
               or f" {v} " in f" {meta.get('summary', '')} " for v in TEST_VARIANTS)


def cut_texts(ev: dict) -> dict:
    """``ev`` with every text field longer than :data:`kverify.limits.MAX_EVIDENCE_TEXT` cut
    (saying how many characters were cut).

    >>> cut_texts({"detail": "x" * 30_000, "outcome": "fail"})["detail"][-44:]
    '... (10000 more characters cut; see the trace)'
    """
    from ..limits import MAX_EVIDENCE_TEXT as cap

    return {k: (v[:cap] + f" ... ({len(v) - cap} more characters cut; see the trace)"
                if isinstance(v, str) and len(v) > cap else v) for k, v in ev.items()}


def _entry(claim: Claim, evidence: list[dict]) -> dict:
    evidence = [cut_texts(e) for e in evidence]
    notes = [e for e in evidence if e.get("outcome") == "note"]
    evidence = [e for e in evidence if e.get("outcome") != "note"]
    ran = {e["method"] for e in evidence}
    definition_notes = [e for e in notes if claim.id.startswith("def-")
                        and not e.get("test_variant")]
    gap = _gap(claim, definition_notes, [e for e in evidence if e.get("outcome") == "gap"])
    status = status_of(claim, evidence, gap=gap is not None)
    entry: dict[str, Any] = {"id": claim.id, "title": claim.title, "kind": claim.kind,
                             "section": claim.section, "chapter": claim.chapter,
                             "status": status, "evidence": evidence,
                             "not_run": [c for c in claim.checks if c not in ran]}
    entry.update(_weights(evidence, claim.id))
    split = reading_split(claim.id, evidence)
    entry["readings"] = {"depends_on": split["names"],
                         "run": _unique([e["readings"] for e in evidence if e.get("readings")])}
    if status in ("reading-dependent", "refuted") and split["varied"]:
        entry["readings"].update({"fail": split["fail"], "pass": split["pass"],
                                  "undecided": split["undecided"]})
    if gap is not None:
        entry["gap"] = gap
    if notes:
        entry["findings"] = notes
    if status == "not-checkable":
        entry["why"] = claim.why_not or "marked not checkable in proofs/claims.toml"
    elif not evidence:
        entry["why"] = ("no check is bound to this claim in kverify yet (planned: "
                        f"{', '.join(claim.checks) or 'none'})")
    elif status == "unchecked":
        bad = [f"{e['check']} ({e['outcome']})" for e in evidence if e.get("outcome") != "pass"]
        if bad:
            entry["why"] = "a check did not complete: " + ", ".join(bad)
        else:
            entry["why"] = "no check carries the weight verified needs: " + "; ".join(
                weight(e, claim.id)[1] for e in evidence)
    elif status == "gap":
        entry["why"] = "the text leaves a step undefined (see gap)"
    return entry


def _gap(claim: Claim, definition_notes: list[dict],
         gap_evidence: list[dict] | None = None) -> dict | None:
    """The claim's gap: ``gap`` of ``proofs/claims.toml``, findings on a definition, and checks
    whose outcome is ``gap`` (a run that ends in a step the text leaves undefined; the check
    quotes the passage in its own ``gap``)."""
    g = claim.extra.get("gap")
    if isinstance(g, dict) or definition_notes or gap_evidence:
        out = dict(g) if isinstance(g, dict) else {}
        if definition_notes:
            out["findings"] = [e.get("check") for e in definition_notes]
        if gap_evidence:
            out["checks"] = [{"check": e.get("check"), **(e.get("gap") or {})}
                             for e in gap_evidence]
        return out
    return None


def instances_of(e: dict) -> int | None:
    """The instances one piece of evidence ran: its ``instances``, else its ``applicable`` (the
    cross-checks and model checks count comparisons or explored instances there), else its
    ``examples`` (worked examples, seeded searches), else 1 for a symbolic proof (one proof for
    every value; its ``exhaustive`` says so), else None.

    Examples
    --------
    >>> instances_of({"applicable": 4, "exercised": 4}), instances_of({"examples": 7})
    (4, 7)
    >>> instances_of({"instances": 3, "applicable": 2}), instances_of({"outcome": "pass"})
    (3, None)
    >>> instances_of({"method": "symbolic", "exhaustive": "symbolic proof (all real values)"})
    1
    """
    for key in ("instances", "applicable", "examples"):
        v = e.get(key)
        if isinstance(v, int) and not isinstance(v, bool):
            return v
    return 1 if e.get("method") == "symbolic" else None


def bound_of(e: dict) -> str | None:
    """The bound one piece of evidence ran within: its ``bound``, else its examples and seed
    (the seeded searches; as :func:`kverify.proofs.render.evidence_line` prints them).

    >>> bound_of({"examples": 100, "seed": 0}), bound_of({"bound": "3 instances"})
    ('100 examples, seed 0', '3 instances')
    """
    if e.get("bound"):
        return str(e["bound"])
    if isinstance(e.get("examples"), int) and e.get("method") != "finding":
        return f"{e['examples']} examples, seed {e.get('seed')}"
    return None


def _weights(evidence: list[dict], claim: str | None = None) -> dict:
    inst = [n for n in (instances_of(e) for e in evidence) if n is not None]
    exer = [e["exercised"] if isinstance(e.get("exercised"), int) else 1 for e in evidence
            if isinstance(e.get("exercised"), int) or e.get("method") == "symbolic"]
    bounds = [b for b in (bound_of(e) for e in evidence) if b]
    return {"instances": sum(inst) if inst else None, "exercised": sum(exer) if exer else None,
            "bound": "; ".join(dict.fromkeys(bounds)) or None,
            "weighty": [e["check"] for e in evidence if weight(e, claim)[0]]}


def _unique(ds: list[dict]) -> list[dict]:
    out: list[dict] = []
    for d in ds:
        if d not in out:
            out.append(d)
    return out


def run_claims(root: str, ids: Iterable[str] | None = None, budget: Budget | None = None,
               run: bool = True, previous: dict | None = None, progress: Any = None,
               on_claim: Any = None, corrections_only: bool = False,
               only_checks: Iterable[str] | None = None) -> dict:
    """Results for the claims ``ids`` (all when None): re-run the checks or reuse ``previous``.

    ``progress(claim_id, checks_done)`` is called before every check that is run (progress
    bars only). ``on_claim(entry)`` is called with each claim's entry as soon as it is known
    (``kverify proofs --run`` saves it then, so an interrupted run keeps every claim it
    finished).

    The result has ``claims`` (one entry per claim), ``corrections`` (the proposals of
    ``proofs/corrections.toml`` with their evidence, :mod:`kverify.proofs.corrections`),
    ``budget``, ``min_exercised`` and ``generated``.

    ``corrections_only``: the claims' entries come from ``previous`` (as with ``run=False``) and
    only the checks of their corrections are run (a correction's evidence without re-running
    a claim's expensive model checks).

    ``only_checks`` (with ``run``): only the checks so named are run (a name matches itself and
    its reading variants, ``simulate-kepf`` matching ``simulate-kepf[rho.m1=unit]``); every
    other check of the claim keeps its stored evidence from ``previous`` (none stored: it is
    reported not run). The claims' corrections are not re-run.
    """
    if corrections_only:
        stored = run_claims(root, ids, budget, run=False, previous=previous)
        from .corrections import evaluate_corrections, load_corrections

        only = set(ids or ())
        picked = [r for r in load_corrections(registry_file(root, "corrections.toml"))
                  if not only or r["claim"] in only]
        stored["corrections"] = evaluate_corrections(picked, stored["claims"],
                                                     budget or Budget(), run=True)
        return stored
    claims = load_claims(claims_path(root))
    wanted = list(ids) if ids else None
    known = {c.id for c in claims}
    for cid in wanted or []:
        if cid not in known:
            raise InputError(claims_path(root), "--claim", f"unknown claim id {cid!r}")
    old = {e["id"]: e for e in (previous or {}).get("claims", [])}
    b = budget or Budget()
    names = set(only_checks or ())

    def named(ch: Any) -> bool:
        return not names or ch.name in names or ch.name.split("[", 1)[0] in names
    checkout = is_checkout(root)
    external = finding_evidence(root) if checkout else {}
    out = []
    for claim in claims:
        if wanted and claim.id not in wanted:
            continue
        if run:
            evidence: list[dict] = []
            kept = {e.get("check"): e for e in old.get(claim.id, {}).get("evidence", [])
                    if e.get("method") != "finding"}
            for ch in checks_for(claim.id):
                if not named(ch):
                    if ch.name in kept:
                        evidence.append(kept[ch.name])
                    continue
                if check_matches(ch, b):
                    if progress is not None:
                        progress(claim.id, len(evidence))
                    evidence.append(_run_check(ch, b))
            evidence += external.get(claim.id, [])
        elif checkout:
            evidence = [e for e in old.get(claim.id, {}).get("evidence", [])
                        if e.get("method") != "finding"] + external.get(claim.id, [])
        else:   # the installed registry: its stored evidence, findings included
            prev = old.get(claim.id, {})
            evidence = list(prev.get("evidence", [])) + list(prev.get("findings", []))
        out.append(_entry(claim, evidence))
        if on_claim is not None and run:
            on_claim(out[-1])
    from .corrections import evaluate_corrections, load_corrections

    rows = [r for r in load_corrections(registry_file(root, "corrections.toml"))
            if not wanted or r["claim"] in wanted]
    corrections = evaluate_corrections(rows, out, b, run=run and not names,
                                       previous=(previous or {}).get("corrections"))
    return {"claims": out, "corrections": corrections, "budget": b.stored(),
            "min_exercised": MIN_EXERCISED,
            "generated": datetime.now(timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")}


def load_results(root: str) -> dict:
    """The stored results (empty when none were saved yet)."""
    import json

    path = results_path(root)
    if not os.path.exists(path):
        return {"claims": []}
    try:
        with open(path, encoding="utf-8") as fh:
            return json.load(fh)
    except ValueError as e:
        raise InputError(path, None, f"malformed JSON: {e}") from None


def save_results(root: str, results: dict) -> None:
    """Merge ``results`` into ``proofs/results.json`` (atomic), keeping other claims' entries."""
    stored = load_results(root)
    by_id = {e["id"]: e for e in stored.get("claims", [])}
    for e in results["claims"]:
        by_id[e["id"]] = e
    order = [c.id for c in load_claims(claims_path(root))]
    merged = [by_id[i] for i in order if i in by_id]
    done = {e["claim"] for e in results.get("corrections", [])}
    corr = [c for c in stored.get("corrections", []) if c["claim"] not in done] + \
        results.get("corrections", [])
    write_json_atomic(results_path(root), {**stored, **results, "claims": merged,
                                           "corrections": corr})
