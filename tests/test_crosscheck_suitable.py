"""Section 5.3.2 (z_ij, omega_ij) and Definition 5.3.3 (suitable configurations) against
recounts from the text (kverify.proofs.crosscheck_suitable); bounded by counts."""

from __future__ import annotations

from kverify.geometry import pt
from kverify.numbers import Q, sign
from kverify.proofs import crosscheck_defs as cd
from kverify.proofs import crosscheck_suitable as cs


def test_chord_point_is_on_the_circle_at_the_chord_and_side() -> None:
    c, start = pt(0, 0), pt(5, 0)
    p = cs.chord_point(c, start, Q(10), 1)            # chord^2 = 10 on the circle of radius 5
    from kverify.geometry import norm2, cross
    assert sign(norm2(p) - 25) == 0 and sign(norm2(p - start) - 10) == 0
    assert sign(cross(start, p)) > 0                 # counter-clockwise of the start
    q = cs.chord_point(c, start, Q(10), -1)
    assert sign(cross(start, q)) < 0


def test_recount_of_a_triangle_agrees_with_the_construction_under_every_reading(recorder) -> None:
    F = (pt(-1, -4) * Q(1, 3), pt(-1, -1) * Q(1, 3), pt(2, 5) * Q(1, 3))
    seen, rec = recorder()
    cs.chain_checks((F, 1), rec)
    chains = [r for r in seen if r.startswith("chain (omega")]
    assert len(chains) == 4                           # 2 readings of omega-p x 2 of omega-end
    assert all(ok for r in seen for ok, _, _ in seen[r])
    assert any(pos for r in chains for _, pos, _ in seen[r])      # some chain is defined
    assert all(ok for ok, _, _ in seen["chain (angle-fraction=exact)"])
    assert len(seen["frames"]) == 2 * len(cs.SIMILARITIES)


def test_a_wrong_omega_end_is_a_disagreement() -> None:
    F = (pt(-1, -4) * Q(1, 3), pt(-1, -1) * Q(1, 3), pt(2, 5) * Q(1, 3))
    from kverify.algorithms.opaque_notions import (alpha_m_cos, big_circle, fixed_rays,
                                                   position_chain)
    from kverify.geometry import centroid
    from kverify.geometry.radii import rho_no_axis
    rays = fixed_rays(F)
    r2, rho = big_circle(F, ())[1], rho_no_axis(F)
    far, _ = cs.recount_chain(centroid(F), rays[0].direction, rays[0].fixed, alpha_m_cos(rays),
                              1, 1, r2, rho, F, ())
    impl = position_chain(rays, 0, 1, 1, r2, rho, F, (), omega_end="near")
    assert not all(a[2] == s.omega for a, s in zip(far, impl))


def test_suitable_positions_decide_p6_and_p7_as_the_text(recorder) -> None:
    F = (pt(-1, -4) * Q(1, 3), pt(-1, -1) * Q(1, 3), pt(2, 5) * Q(1, 3))
    seen, rec = recorder()
    cs.suitable_checks((F, 1), rec)
    assert [ok for ok, _, _ in seen["positions"]] == [True]
    assert [(ok, pos) for ok, pos, _ in seen["P6/P7 (every robot on its position)"]] == [(True, True)]
    assert [(ok, pos) for ok, pos, _ in seen["P6/P7 (one robot at its omega)"]] == [(True, True)]
    assert [(ok, pos) for ok, pos, _ in seen["P6/P7 (one robot at z_i0)"]] == [(True, False)]


def test_a_prefix_of_the_scans_agrees_and_is_never_exhaustive() -> None:
    for claim in ("def-5.3.2-suitable-notation", "def-5.3.3"):
        ev = cd.evidence_defs(claim, time_limit=1e9, max_items=8)
        assert ev["outcome"] == "incomplete" and "exhaustive" not in ev, claim
        assert all(s["bad"] == 0 for s in ev["readings_checked"].values())


def test_the_planted_broken_constructions_are_caught() -> None:
    from kverify.proofs.vacuity import PLANTED

    plants = [p for p in PLANTED["implementation-cross-check"]
              if p.target in ("def-5.3.2-suitable-notation", "def-5.3.3")]
    assert len(plants) == 2
    for p in plants:
        caught, why = p.run()
        assert caught, why


def test_the_proposal_for_the_readings_is_a_registered_correction() -> None:
    from kverify.proofs.corrections import CORRECTION_CHECKS, load_corrections
    from kverify.proofs.crosscheck_regions import proposal_evidence

    rows = {r["claim"]: r for r in load_corrections("proofs/corrections.toml")}
    assert rows["def-5.3.2-suitable-notation"]["check"] == "def-5.3.2-suitable-readings"
    assert "def-5.3.2-suitable-readings" in CORRECTION_CHECKS
    ev = proposal_evidence("def-5.3.2-suitable-notation", time_limit=1e9, max_items=3)
    assert ev["outcome"] == "incomplete" and ev["disagreements"] == 0 and ev["exercised"] > 0


def test_the_grid_gap_is_the_double_intersection(recorder) -> None:
    # F = (0, 0), (0, 1), k = 1: F_c z_i(beta k) crosses C(f, rho) twice on both rays
    seen, rec = recorder()
    cs.chain_checks(((pt(0, 0), pt(0, 1)), 1), rec)
    assert seen["gap"] and all(pos for _, pos, _ in seen["gap"])
    assert all(ok for r in seen if r != "gap" for ok, _, _ in seen[r])
