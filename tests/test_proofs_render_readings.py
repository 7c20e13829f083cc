"""docs/claims.md says, for every claim whose status depends on the readings, which readings hold
and which fail, with counts (kverify.proofs.render.reading_summary; issue 16)."""

from __future__ import annotations

import json
import os

from kverify.proofs.render import claims_markdown, reading_summary, text_table

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def _results() -> dict:
    with open(os.path.join(ROOT, "proofs", "results.json"), encoding="utf-8") as fh:
        return json.load(fh)


def test_every_reading_dependent_claim_states_which_readings_hold_and_fail():
    res = _results()
    md = claims_markdown(res)
    dependent = [c for c in res["claims"] if c["status"] == "reading-dependent"]
    assert dependent
    for c in dependent:
        s = reading_summary(c)
        assert s is not None and s["counts"]["fail"] >= 1, c["id"]
        r = c["readings"]
        assert s["counts"] == {"fail": len(r["fail"]), "hold": len(r["pass"]),
                               "undecided": len(r["undecided"])}, c["id"]
        section = md[md.index(f"### {c['id']} "):]
        section = section[:section.index("\n### ", 4)] if "\n### " in section[4:] else section
        n = s["counts"]
        assert f"**{n['fail']} fail**, **{n['hold']} hold**" in section, c["id"]
        assert f"* Fail ({n['fail']}):" in section and f"* Hold ({n['hold']}):" in section
        for value, d in s["by_value"].items():       # each value with its counts
            assert f"{value}: {d['fail']} / {d['hold']} / {d['undecided']}" in section
        # a value counted once per combination it appears in
        total = sum(n.values())
        for name in s["names"]:
            assert sum(sum(d.values()) for v, d in s["by_value"].items()
                       if v.split("=", 1)[0] == name) == total, (c["id"], name)


def test_reading_summary_of_a_split_and_the_text_table():
    c = {"id": "lem-x", "title": "t", "status": "reading-dependent",
         "readings": {"depends_on": ["a", "b"], "run": [],
                      "fail": [{"a": "1", "b": "x"}, {"a": "1", "b": "y"}],
                      "pass": [{"a": "2", "b": "x"}], "undecided": [{"a": "2", "b": "y"}]},
         "evidence": [{"check": "c1", "method": "modelcheck", "outcome": "fail",
                       "readings": {"a": "1"}},
                      {"check": "c2", "method": "modelcheck", "outcome": "pass",
                       "readings": {"a": "2"}}]}
    s = reading_summary(c)
    assert s["counts"] == {"fail": 2, "hold": 1, "undecided": 1}
    assert s["by_value"]["a=1"] == {"fail": 2, "hold": 0, "undecided": 0}
    assert s["by_value"]["b=x"] == {"fail": 1, "hold": 1, "undecided": 0}
    assert s["failing"] == [("c1", {"a": "1"})]
    md = claims_markdown({"claims": [c]})
    assert "**2 fail**, **1 hold**" in md and "* Hold (1): a=2, b=x" in md
    assert "Failing evidence (1): c1 (a=1)" in md
    assert "readings (2 fail, 1 hold, 1 undecided)" in text_table({"claims": [c]})
    assert reading_summary({"readings": {"depends_on": []}, "evidence": []}) is None
