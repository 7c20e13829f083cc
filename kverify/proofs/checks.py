"""The registry: which checks kverify runs for which claim, and what each check returns.

A :class:`Check` is a function ``(budget) -> evidence`` where evidence is a dict with at least
``outcome`` (``pass`` / ``fail`` / ``incomplete`` / ``unavailable`` / ``error``) and
``detail``, plus the bound (``bound``), number of examples (``examples``) and seed (``seed``)
that make it reproducible, and on failure a ``counterexample`` file. ``refutes`` says what a
failure refutes: ``"statement"`` (a counterexample to the claim) or ``"argument"`` (the
configuration escapes the thesis's proof argument; not a proof that the claim is false).

Checks bound here:

* ``symbolic`` -- :mod:`kverify.proofs.symbolic` (SymPy) for Sections 3.2, 4.2 and 6.2.2.
* ``exhaustive`` -- :mod:`kverify.models.orbitcount`: the criteria of Theorems 3.3.1, 3.6.1,
  3.7.1-3.7.4 against the mirror orbit count on every parameter tuple within a bound; and
  :mod:`kverify.proofs.exhaustive`: every small grid configuration (classifier against the
  literal reading and against the obstruction).
* ``hypothesis`` -- the properties of :mod:`kverify.search` (a failure becomes a finding).
* ``example`` -- the thesis's worked examples of Chapter 3 (``proofs/examples.toml``) against
  the literal criteria and the orbit count, and against the classifier when it is installed.
* ``exhaustive`` (implementation cross-check) -- :mod:`kverify.proofs.crosscheck`: kverify's
  implementation of a definition against an independent reading of it, on small grids.
* ``modelcheck`` -- :mod:`kverify.proofs.modelcheck`: the bounded model checker
  (:mod:`kverify.check`) on small exhaustively explored instances, per claim the property that
  states it (Lemmas 3.5.2-3.5.9, Theorems 3.5.10, 3.6.2, 3.7.5, 3.8.3).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable

__all__ = ["Budget", "Check", "registry", "checks_for", "check_tag", "check_matches",
           "EXTRA_CHECKS"]


@dataclass(frozen=True)
class Budget:
    """Limits for one run: hypothesis examples, seed, and the exhaustive bound."""

    examples: int = 300
    seed: int = 0
    max_k: int = 7
    max_m1: int = 5
    max_fy: int = 4
    max_n: int = 60
    save_findings: bool = True
    grid_seconds: float = 240.0
    crosscheck_seconds: float = 600.0
    model_timeout: float = 60.0
    readings: tuple[tuple[str, str], ...] = ()
    """Readings fixed with ``kverify proofs --reading``: checks run under other values of them
    are skipped (:func:`check_matches`), the others are built for them."""
    jobs: int = 1
    """Local worker processes for the grid families' explorations (``kverify proofs --jobs``):
    how the work runs, never what it finds (results come back in the families' order)."""
    dask: str | None = None
    """A Dask scheduler address for the same explorations (``kverify proofs --dask``)."""

    log_dir: str | None = None
    """Where the grid families keep their per-class result logs (:mod:`kverify.proofs.runlog`;
    ``kverify proofs --run`` in a checkout: ``kverify-out/proofs-log``); None: no log."""

    def stored(self) -> dict:
        """The budget as ``proofs/results.json`` records it (without where the work ran)."""
        return {k: v for k, v in self.__dict__.items() if k not in ("jobs", "dask", "log_dir")}


@dataclass(frozen=True)
class Check:
    """One check of one claim."""

    claim: str
    name: str
    method: str
    run: Callable[[Budget], dict]


def _symbolic(fn_name: str) -> Callable[[Budget], dict]:
    def run(_: Budget) -> dict:
        from . import symbolic

        proof = getattr(symbolic, fn_name)()
        bad = [t for t, ok in proof.steps if not ok]
        return {"outcome": "pass" if proof.holds else "incomplete",
                "bound": "symbolic (all values)", "statement": proof.statement,
                "instances": 1, "exercised": 1,     # one proof for every value
                "exhaustive": "symbolic proof (all real values)",
                "detail": (f"{len(proof.steps)} steps proved by SymPy" if proof.holds else
                           f"SymPy did not prove: {'; '.join(bad)}"),
                "steps": proof.to_dict()["steps"]}

    return run


_ORBIT_SCOPE = {"thm-3.3.1": "n = km", "thm-3.6.1": "n > km", "thm-3.7.1": "n < km, I4",
                "thm-3.7.2": "n < km, I5, k even", "thm-3.7.3": "n < km, I5, k = 1",
                "thm-3.7.4": "n < km, I5, k odd > 1",
                "thm-3.5.10": "n = km, I4/I5 declared solvable",
                "thm-3.6.2": "n > km, I4/I5 declared solvable",
                "thm-3.7.5": "n < km, I4/I5 declared solvable"}
_ALGORITHM = ("thm-3.5.10", "thm-3.6.2", "thm-3.7.5")
_ORBIT_DECIDERS = {"thm-3.3.1": ("thm-3.3.1", "thm-3.5.10"),
                   "thm-3.6.1": ("thm-3.6.1", "thm-3.6.2")}


def _orbit(claim: str) -> Callable[[Budget], dict]:
    def run(b: Budget) -> dict:
        from ..models.orbitcount import compare_all

        from ..models.orbitcount import decided_by

        total, bad = compare_all(b.max_k, b.max_m1, b.max_fy, b.max_n)
        mine = [d for d in bad if d.claim in _ORBIT_DECIDERS.get(claim, (claim,))]
        inscope = decided_by(_ORBIT_DECIDERS.get(claim, (claim,)), b.max_k, b.max_m1, b.max_fy,
                             b.max_n)
        bound = (f"all (n even, k, m_1, |F_y|) with n <= {b.max_n}, k <= {b.max_k}, "
                 f"m_1 <= {b.max_m1}, |F_y| <= {b.max_fy}: {total} tuples")
        ev: dict[str, Any] = {"outcome": "fail" if mine else "pass", "bound": bound,
              "partial": True if claim in _ALGORITHM else None,
              "scope": _ORBIT_SCOPE[claim], "disagreements": len(mine),
              "instances": total, "exercised": inscope,
              "exhaustive": f"every parameter tuple of the bound ({total})",
              "detail": (f"criterion agrees with the mirror orbit count on every tuple it "
                         f"decides ({_ORBIT_SCOPE[claim]}); the mirror argument is exact here"
                         if not mine else
                         f"{len(mine)} tuples disagree; smallest: {mine[0].explain()}")}
        if mine:
            ev["refutes"] = "argument" if mine[0].thesis_unsolvable else "statement"
            ev["examples_of_disagreement"] = [d.explain() for d in _spread(mine)]
        return ev

    return run


def _spread(ds: list) -> list:
    """The smallest disagreement, and the smallest one with m_1 >= 1 and with |F_y| >= 1."""
    out = ds[:1]
    for pred in (lambda d: d.params.m1 >= 1, lambda d: d.params.m1 >= 2):
        more = [d for d in ds if pred(d)]
        if more and more[0] not in out:
            out.append(more[0])
    return out


def _hypothesis(prop) -> Callable[[Budget], dict]:
    def run(b: Budget) -> dict:
        from ..search import run_property

        r = run_property(prop, max_examples=b.examples, seed_value=b.seed,
                         save=b.save_findings)
        outcome = r["outcome"]
        if outcome == "pass" and r["applicable"] == 0:
            outcome = "incomplete"   # every example was vacuous: nothing was checked
        ev = {"outcome": outcome, "examples": r["calls"], "budget": r["examples"],
              "seed": b.seed, "applicable": r["applicable"], "instances": r["calls"],
              "exercised": r["applicable"], "property": r["description"],
              "partial": prop.partial or None,
              "readings": dict(prop.readings) or None,
              "detail": (f"{r['calls']} examples ran, {r['applicable']} exercised the claim, "
                         "property held" if r["outcome"] == "pass"
                         else f"shrunk counterexample: {r['reason']}")}
        if r["outcome"] == "fail":
            ev["counterexample"] = r.get("finding")
            ev["config"] = r.get("config")
            ev["refutes"] = ("argument" if r.get("data", {}).get("thesis_unsolvable")
                             else "statement")
        return ev

    return run


_GRID_PARTIAL = frozenset({"thm-3.5.10", "thm-3.6.2", "thm-3.7.5", "thm-4.5.4", "thm-5.3.14"})
_GRID_CLAIMS = ("thm-3.3.1", "thm-3.5.10", "thm-3.6.1", "thm-3.6.2", "thm-3.7.1", "thm-3.7.2",
                "thm-3.7.3", "thm-3.7.4", "thm-3.7.5", "thm-4.3.1", "thm-4.5.4", "thm-5.3.1",
                "thm-5.3.14")


def _grid(claim: str) -> Callable[[Budget], dict]:
    def run(b: Budget) -> dict:
        from .exhaustive import grid_scan, scan_evidence

        return scan_evidence(claim, grid_scan(time_limit=b.grid_seconds),
                             partial=claim in _GRID_PARTIAL)

    return run


def _modelcheck_reading(claim: str, family: str, readings: dict[str, str],
                        cap: float | None) -> Callable[[Budget], dict]:
    def run(b: Budget) -> dict:
        from .modelcheck import modelcheck_evidence

        t = b.model_timeout if cap is None else min(cap, b.model_timeout)
        return modelcheck_evidence(claim, t, family=family, readings=readings)

    return run


def _examples(claim: str) -> Callable[[Budget], dict]:
    def run(_: Budget) -> dict:
        from .examples import replay_examples

        return replay_examples(claim)

    return run


def _crosscheck(claim: str) -> Callable[[Budget], dict]:
    def run(b: Budget) -> dict:
        from .crosscheck import crosscheck_evidence

        return crosscheck_evidence(claim, b.seed, b.crosscheck_seconds)

    return run


def _modelcheck(claim: str) -> Callable[[Budget], dict]:
    def run(b: Budget) -> dict:
        from .modelcheck import modelcheck_evidence

        return modelcheck_evidence(claim, b.model_timeout, readings=dict(b.readings) or None)

    return run


EVIDENCE_MODULES = ("chapter4", "chapter5", "chapter6")
"""Modules of :mod:`kverify.proofs` that add claims to ``modelcheck.CLAIM_PROPERTIES`` /
``modelcheck.INSTANCES`` or to :data:`EXTRA_CHECKS` when imported (missing ones are skipped)."""


def _load_evidence_modules() -> None:
    import importlib

    for name in EVIDENCE_MODULES:
        try:
            importlib.import_module(f"{__package__}.{name}")
        except ModuleNotFoundError as e:
            if e.name != f"{__package__}.{name}":
                raise


def _build() -> dict[str, list[Check]]:
    reg: dict[str, list[Check]] = {}
    _load_evidence_modules()

    def add(claim: str, name: str, method: str, fn: Callable[[Budget], dict]) -> None:
        reg.setdefault(claim, []).append(Check(claim, name, method, fn))

    from ..search.properties import PROPERTIES

    add("def-3.2-radius", "sympy-radius-gaps", "symbolic", _symbolic("radius_one_axis"))
    add("def-4.2-radius", "sympy-radius-gaps", "symbolic", _symbolic("radius_no_axis"))
    add("def-6.2.2-radius", "sympy-chord-2", "symbolic", _symbolic("fat_chord"))
    add("def-6.2.2-radius", "sympy-separation", "symbolic", _symbolic("fat_separation"))
    for claim in _ORBIT_SCOPE:
        add(claim, "mirror-orbit-count", "exhaustive", _orbit(claim))
    for claim in _GRID_CLAIMS:
        add(claim, "grid-scan", "exhaustive", _grid(claim))
    from ..readings import Readings, combinations

    for claim, props in PROPERTIES.items():
        for prop in props:
            if prop.variant is None:
                add(claim, prop.name, "hypothesis", _hypothesis(prop))
                continue
            for combo in combinations(_VARIED):          # every combination that matters
                v = prop.for_readings(combo)
                tag = ",".join(f"{n}={x}" for n, x in combo.chosen)
                add(claim, f"{prop.name}[{tag}]", "hypothesis", _hypothesis(v))
    for claim in ("thm-3.6.1", "thm-3.7.1", "thm-3.7.2", "thm-3.7.3", "thm-3.7.4"):
        add(claim, "worked-examples", "example", _examples(claim))
    from .crosscheck import CROSSCHECKS
    from .modelcheck import CLAIM_PROPERTIES

    for claim in CROSSCHECKS:
        add(claim, "implementation-cross-check", "exhaustive", _crosscheck(claim))
    from .modelcheck import READING_RUNS

    for claim in CLAIM_PROPERTIES:
        add(claim, "bounded-model-check", "modelcheck", _modelcheck(claim))
    from .chapter6 import register as register_chapter6   # Chapter 6 (AlgorithmFatRobot)
    register_chapter6(add)
    from .chapter5 import register_chapter5                # Chapter 5 (OpaqueAlgorithm1/2)
    register_chapter5(add, lambda b: b.model_timeout)
    from .chapter4 import register_checks as _chapter4  # Chapter 4 (AlgorithmNoAxis)
    _chapter4(add)
    from .chapter3 import register as register_chapter3   # Chapter 3 grid families
    register_chapter3(add)
    from .crosscheck_defs import register as register_defs  # Definitions 4.2-6.4 (views...)
    register_defs(add)
    for claim, runs in READING_RUNS.items():
        for family, rd, cap in runs:
            tag = ",".join(f"{n}={x}" for n, x in rd.items())
            add(claim, f"bounded-model-check[{family}: {tag}]", "modelcheck",
                _modelcheck_reading(claim, family, rd, cap))
    for claim, fns in EXTRA_CHECKS.items():
        for name, method, fn in fns:
            add(claim, name, method, fn)
    return reg


_VARIED = ("rho.m1", "frames.scale")
"""The readings the simulation properties are run under in every combination (line 46 is
varied by the model checker, on the instance where it matters)."""

EXTRA_CHECKS: dict[str, list[tuple[str, str, Callable[[Budget], dict]]]] = {}
"""claim -> ``[(check name, method, fn(budget) -> evidence)]``: checks added by other modules
(the Chapter 4-6 evidence modules extend this dict, or ``modelcheck.CLAIM_PROPERTIES``)."""


_REGISTRY: dict[str, list[Check]] = {}


def registry() -> dict[str, list[Check]]:
    """claim id -> the checks kverify runs for it (built on first use)."""
    if not _REGISTRY:
        _REGISTRY.update(_build())
    return _REGISTRY


def checks_for(claim: str) -> list[Check]:
    """The registered checks of ``claim`` (empty when kverify has none)."""
    return registry().get(claim, [])


def check_tag(name: str) -> dict[str, str]:
    """The readings in a check name's ``[...]`` tag (``simulate-x[a=1,b=2]``,
    ``bounded-model-check[family: a=1]``)."""
    if "[" not in name:
        return {}
    tag = name.split("[", 1)[1].rstrip("]").split(": ")[-1]
    return dict(p.split("=", 1) for p in tag.split(",") if "=" in p)


def check_matches(check: Check, budget: Budget) -> bool:
    """False when ``check`` runs under a value of a reading that ``budget.readings`` fixes
    otherwise."""
    tag = check_tag(check.name)
    return all(tag.get(n, v) == v for n, v in budget.readings)
