"""Issue 16: readings as variants of the Chapter 3 algorithms, the registry outside a checkout,
the corrected statements."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

import kverify.algorithms  # noqa: F401  (registers the readings)
from kverify.algorithms.base import Snapshot
from kverify.algorithms.movetodest import Target, move_to_destination
from kverify.algorithms.algorithm_one_axis import algorithm_one_axis
from kverify.algorithms.registry import ALGORITHMS, build_algorithm
from kverify.errors import InputError
from kverify.geometry import ORIGIN, pt
from kverify.numbers import Q
from kverify.readings import READINGS, Readings

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def test_chapter_3_readings_are_registered_with_todays_defaults():
    want = {"subproc-3.1.line46": "stay", "rho.m1": "unit", "halfplane.h1h2": "open",
            "subproc-3.1.halfplane": "closed", "frames.scale": "random"}
    for name, default in want.items():
        assert READINGS[name].default == default
    # the default build is the very function used before readings existed
    assert build_algorithm("one-axis", Readings()) is ALGORITHMS["one-axis"]
    with pytest.raises(InputError):
        Readings.parse(["subproc-3.1.line46=jump"])


def test_line_46_reading_changes_the_step():
    t = dict(f=pt(-13, 0), rho=Q(1), others=(pt(-6, 0),), saturated=(pt(-7, 0),))
    (q,), why = move_to_destination(Target(**t))
    assert q == ORIGIN and "line 46" in why
    dests, why = move_to_destination(Target(**t, line46="drop-rk-term"))
    assert len(dests) == 2 and "without r_k" in why       # either tangent: the adversary picks
    assert all(d != ORIGIN for d in dests)


def test_rho_m1_reading():
    snap = Snapshot((ORIGIN,), 0, (pt(5, 0),), 1)
    assert algorithm_one_axis(snap).choices[0].dest == pt(4, 0)            # rho = 1 (default)
    undefined = Readings.parse(["rho.m1=undefined"])
    assert algorithm_one_axis(snap, undefined).is_stay()
    assert build_algorithm("one-axis", undefined)(snap).is_stay()


def test_closed_half_planes_put_axis_fixed_points_in_both():
    from kverify.algorithms.algorithm_one_axis import make_view

    s = Snapshot((pt(-2, 5), pt(2, 5)), 0, (pt(-3, 0), pt(3, 0), pt(0, 3)), 1)
    f_axis = pt(0, 3)                      # on the y-axis x = 0 of this view
    assert not make_view(s).f_in_half(f_axis, 1)
    closed = make_view(s, Readings.parse(["halfplane.h1h2=closed"]))
    assert closed.f_in_half(f_axis, 1) and closed.f_in_half(f_axis, -1)


def test_model_checking_under_each_line_46_reading():
    from kverify.proofs.modelcheck import modelcheck_evidence

    stay = modelcheck_evidence("thm-3.5.10", 30, family="line46",
                               readings={"subproc-3.1.line46": "stay"})
    assert stay["outcome"] == "fail" and stay["readings"]["subproc-3.1.line46"] == "stay"
    assert stay["readings"]["frames.scale"] == "fixed"
    assert "--reading subproc-3.1.line46=stay" in stay["reproduce"]


def test_thm_3_5_10_is_not_refuted_when_a_reading_is_undecided():
    from kverify.proofs.claims import Claim
    from kverify.proofs.run_claims import reading_split, status_of

    ev = [{"check": "a", "outcome": "fail", "readings": {"subproc-3.1.line46": "stay"}},
          {"check": "b", "outcome": "incomplete",
           "readings": {"subproc-3.1.line46": "drop-rk-term"}}]
    assert status_of(Claim("thm-3.5.10", "t", "s"), ev) == "reading-dependent"
    split = reading_split("thm-3.5.10", ev)
    assert split["fail"] == [{"subproc-3.1.line46": "stay"}]
    assert split["undecided"] == [{"subproc-3.1.line46": "drop-rk-term"}]


@pytest.mark.slow   # 15-90 s: keeps .ci/run under 15 minutes; run with -m slow
def test_corrected_statements_are_checked_exhaustively():
    from kverify.proofs.corrections import CORRECTION_CHECKS, FINDING_CHECKS, corrected_374
    from kverify.models.orbitcount import thesis_unsolvable
    from kverify.proofs.checks import Budget

    assert thesis_unsolvable(8, 3, 1, 1) == ("thm-3.7.4", True)     # the printed criterion
    assert not corrected_374(8, 3, 1, 1)                            # floor(8/3) = 2 = 2 m_1
    for name, fn in CORRECTION_CHECKS.items():
        if name == "no-axis-table-4.3-a2-row":
            continue    # undecided within any test budget (graphs > 500 states); bounded test:
            #             tests/test_proofs_corrections.py::test_corrected_a2_row_admits_...
        if name == "slack-2dii-family":
            continue    # the whole AlgoSlack grid family (772 explorations); bounded test:
            #             tests/test_proofs_corrections.py::test_the_slack_exception_on_a_...
        if name.startswith("mtl-g-corrected["):
            continue    # lem-4.4.11's grid families (hundreds of explorations); bounded test:
            #             tests/test_proofs_chapter4.py::test_lemma_4_4_11_corrected_...
        if name.startswith("def-"):
            continue    # the definitions' proposals (a whole 4x4 family each, minutes); bounded
            #             test: tests/test_crosscheck_regions.py::test_a_proposal_check_cut_...
        if name == "mtl-destination-reached":
            continue    # fails under no-axis.g-miss=distance-to-x (the c1.5 finding): tests/
            #             test_proofs_corrections.py::test_lemma_4_4_11_findings_end_at_the_...
        ev = fn(Budget(max_n=30, max_k=5, max_m1=3, max_fy=3))
        assert ev["outcome"] == "pass", name
        if name.startswith("orbit-count"):      # exhaustive over the parameter range
            assert ev["exercised"] > 50, name
        elif name in FINDING_CHECKS:            # every committed finding inside the exception
            assert ev["exercised"] >= 2 and "necessary test" in ev["detail"], name
        else:                                   # a missing rule: model-checked, each scheduler
            assert ev["exercised"] >= 3, name


def test_corrected_374_check_fails_on_the_printed_criterion():
    """Vacuity of the correction check: the printed Theorem 3.7.4 must not pass it."""
    from kverify.proofs import corrections as cr
    from kverify.models.orbitcount import Params, criterion_374
    from kverify.proofs.checks import Budget

    printed = cr._against_orbit(cr._i5_odd, lambda q: criterion_374(Params(q.n, q.k, q.m1,
                                                                             q.fy)), "printed")
    assert printed(Budget(max_n=20, max_k=5, max_m1=3, max_fy=2))["outcome"] == "fail"


def _kverify(args, cwd):
    env = dict(os.environ, PYTHONPATH=ROOT)
    env.pop("KVERIFY_ROOT", None)
    return subprocess.run([sys.executable, "-m", "kverify", *args], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=300)


def test_proofs_works_from_another_folder(tmp_path):
    r = _kverify(["proofs", "--claim", "thm-3.7.4", "--json"], tmp_path)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["registry"].startswith("installed package")
    assert out["claims"][0]["id"] == "thm-3.7.4"
    assert not any(tmp_path.iterdir())                       # nothing written there
    r = _kverify(["proofs", "--registry", ROOT, "--claim", "thm-3.7.4", "--json"], tmp_path)
    assert r.returncode == 0 and json.loads(r.stdout)["registry"] == os.path.join(ROOT, "proofs")
    r = _kverify(["proofs", "--registry", str(tmp_path)], tmp_path)
    assert r.returncode == 2 and "--registry" in r.stderr and "Traceback" not in r.stderr


def test_registry_files_are_one_source_of_truth():
    from kverify.proofs.run_claims import packaged

    for name in ("claims.toml", "examples.toml", "corrections.toml", "results.json"):
        assert os.path.samefile(packaged(name), os.path.join(ROOT, "proofs", name))


def test_search_takes_readings(capsys):
    from kverify.cli import main

    assert main(["search", "--claim", "thm-3.5.10", "--property", "simulate-one-axis",
                 "--replay", "counterexamples/search/thm-3.5.10-simulate-one-axis-9f42c8ab"
                 ".config.json", "--reading", "frames.scale=fixed", "--json"]) == 0
    fixed = json.loads(capsys.readouterr().out)
    assert main(["search", "--claim", "thm-3.5.10", "--property", "simulate-one-axis",
                 "--replay", "counterexamples/search/thm-3.5.10-simulate-one-axis-9f42c8ab"
                 ".config.json", "--json"]) == 0
    default = json.loads(capsys.readouterr().out)
    # m = 1, robot on the fixed point: stuck only with a random scale per Look
    assert fixed["holds"] and not default["holds"]


# --- Chapter 5: one evidence per reading set (a failure under the defaults only is not a
# refutation of the thesis) ---------------------------------------------------------------

def _ch5_entry(claim: str, per_set: dict[str, str]) -> dict:
    from kverify.proofs.chapter5 import CHAPTER5_CLAIMS, check_name, set_readings
    from kverify.proofs.claims import claims_path, load_claims
    from kverify.proofs.run_claims import _entry

    claims = {c.id: c for c in load_claims(claims_path(None))}
    family = CHAPTER5_CLAIMS[claim][0]
    ev = [{"check": check_name(family, rs), "method": "modelcheck", "outcome": o,
           "readings": set_readings(family, rs), "applicable": 1} for rs, o in per_set.items()]
    return _entry(claims[claim], ev)


def test_chapter5_failure_under_the_defaults_only_is_reading_dependent():
    e = _ch5_entry("lem-5.3.5", {"default": "fail", "repair": "pass"})
    assert e["status"] == "reading-dependent"
    assert e["readings"]["fail"] and e["readings"]["pass"]
    assert all(c["opaque.m21-mover"] != "unplaced" for c in e["readings"]["fail"])
    assert all(c["opaque.m21-mover"] == "unplaced" for c in e["readings"]["pass"])


def test_chapter5_failure_under_every_set_run_leaves_unrun_combinations_undecided():
    # every set that ran fails, but other combinations of the same readings were never run
    e = _ch5_entry("lem-5.3.5", {"default": "fail", "repair": "fail"})
    assert e["status"] == "reading-dependent"
    assert e["readings"]["undecided"]


def test_frames_scale_is_moot_for_fat_robot_findings():
    # fat robots share the unit (Chapter 6): every frame has scale 1, so a fat finding is not
    # split by frames.scale (lem-6.5.6 had 'holds under frames.scale=random' from runs that
    # never used a random scale); a one-axis finding still records it
    from kverify.proofs.run_claims import _trace_readings

    fat = _trace_readings("lem-6.5.6", {"found_by": "kverify check x --algorithm fat-robot"})
    assert "frames.scale" not in fat and fat["fat.free-path-guard"] == "as-stated"
    one = _trace_readings("thm-3.5.10", {"found_by": "kverify simulate x --algorithm one-axis"})
    assert one["frames.scale"] == "random"
