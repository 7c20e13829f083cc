"""Notions of Sections 4.2.2-4.2.4, Definition 4.2.3 and Definition 5.3.2."""

from __future__ import annotations

import itertools

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from kverify.configuration import Configuration
from kverify.geometry import Point, cross, dot, norm2, pt, reflection, rotation
from kverify.numbers import Q, sign
from kverify.strategies import rational_isometries, symmetric_configurations
from kverify.symmetry.mec import circumcircle, minimum_enclosing_circle
from kverify.symmetry.notions import (d_radius, f_partition, global_y_axis, l_r_set,
                                      lines_of_symmetry_F, lines_with_fixed_points,
                                      master_rays, virtual_robot_positions, wedges_w1,
                                      wedges_w2, z_set)

SLOW_OK = [HealthCheck.too_slow, HealthCheck.filter_too_much]  # shared, loaded machine
FAST = settings(max_examples=40, deadline=None,
                     suppress_health_check=SLOW_OK)
SQUARE = (pt(1, 0), pt(0, 1), pt(-1, 0), pt(0, -1))
PINWHEEL = (pt(2, 0), pt(0, 2), pt(-2, 0), pt(0, -2), pt(2, 1), pt(-1, 2), pt(-2, -1), pt(1, -2))


def conf(fixed, robots=(), k=1):
    return Configuration(robots=tuple(robots), fixed=tuple(fixed), k=k)


@pytest.mark.parametrize("fixed,cls", [
    ([pt(0, 0), pt(3, 0), pt(1, 2)], "FASYM"),
    ([pt(0, 0), pt(2, 0), pt(1, 3)], "FREFL"),
    (PINWHEEL, "FCHIR"),
    (SQUARE, "FMULT"),
    ([pt(5, 5)], "FMULT"),
])
def test_partition(fixed, cls):
    assert f_partition(conf(fixed)) == cls


def test_l_and_l_prime_of_square():
    c = conf([p * 2 for p in SQUARE])
    assert len(lines_of_symmetry_F(c)) == 4
    lp = lines_with_fixed_points(c)
    assert [a.direction for a in lp] == [pt(1, 0), pt(0, 1)]
    with pytest.raises(ValueError):
        lines_of_symmetry_F(conf([pt(0, 0)]))


def test_z_l_r_and_d_like_figure_4_3():
    # F: square (4 lines, L' = the two axes); robots on the half-lines and off them
    robots = [pt(0, 5), pt(0, 3), pt(4, 0), pt(-3, -3), pt(-1, -1), pt(2, 1), pt(-2, 1)]
    c = conf([p * 2 for p in SQUARE], robots)
    z = z_set(c)
    assert set(z) == {pt(0, 5), pt(4, 0), pt(-3, -3)}
    assert l_r_set(c) == (pt(0, 5),)
    rest = [r for r in robots if r not in z]         # (0,3), (-1,-1), (2,1), (-2,1)
    centre, r2 = minimum_enclosing_circle(rest)
    assert d_radius(c) ** 2 == r2
    assert all(norm2(r - centre) <= r2 for r in rest)


def test_z_with_robot_at_centre_and_m_1():
    c = conf([pt(0, 0)], [pt(0, 0), pt(1, 0), pt(2, 0), pt(0, 1)])
    assert set(z_set(c)) == {pt(0, 0), pt(2, 0), pt(0, 1)}
    assert d_radius(c) == 0                                    # R \ Z = {(1, 0)}


def _brute_mec_r2(pts):
    best = None
    cands = [circumcircle(a, b, b) for a, b in itertools.combinations(pts, 2)]
    cands += [circumcircle(a, b, c) for a, b, c in itertools.combinations(pts, 3)]
    for centre, r2 in cands:
        if all(sign(norm2(p - centre) - r2) <= 0 for p in pts):
            best = r2 if best is None or r2 < best else best
    return best


@FAST
@given(st.lists(st.tuples(st.integers(-6, 6), st.integers(-6, 6)), min_size=2, max_size=7,
                unique=True))
def test_mec_matches_brute_force(xy):
    pts = [pt(x, y) for x, y in xy]
    centre, r2 = minimum_enclosing_circle(pts)
    assert all(norm2(p - centre) <= r2 for p in pts)
    assert r2 == _brute_mec_r2(pts)


def test_global_y_axis_fasym_and_frefl():
    a = global_y_axis(conf([pt(0, 0), pt(3, 0), pt(0, 6)]))      # F_c = (1, 2)
    assert a.origin == pt(1, 2) and a.direction == pt(-1, 4) and a.witnesses == (2,)
    # FREFL about x = 0, F_c = (0, 2/5): |(2,0) - F_c|^2 = 104/25 < |(1,3) - F_c|^2 = 194/25
    fixed = [pt(-2, 0), pt(2, 0), pt(-1, 3), pt(1, 3), pt(0, -4)]
    y = global_y_axis(conf(fixed))
    assert y.origin == pt(0, Q(2, 5)) and y.witnesses == (2, 3)
    assert sign(y.direction.x) == 0 and sign(y.direction.y) > 0
    # a tie in distance broken by the distance to the axis: (+-3, 0) against (+-1, y)
    tie = [pt(-3, 0), pt(3, 0), pt(-1, Q(2) * 2), pt(1, 4), pt(0, -4)]
    yt = global_y_axis(conf(tie))
    assert f_partition(conf(tie)) == "FREFL"
    assert yt is not None


def test_global_y_axis_extrapolated_when_f_lies_on_its_axis():
    """FREFL with every fixed point on L: item 2 of Section 4.2.4 names no pair; kverify points
    the axis at the farthest fixed point on L and flags it as extrapolated."""
    c = conf([pt(0, 0), pt(1, 0), pt(5, 0)])             # F_c = (2, 0)
    assert f_partition(c) == "FREFL"
    y = global_y_axis(c)
    assert y.extrapolated and y.witnesses == (2,) and sign(y.direction.x) > 0
    assert not global_y_axis(conf([pt(0, 0), pt(3, 0), pt(1, 2)])).extrapolated


def test_wedges_w1_pinwheel_and_chirality_flips_in_a_mirror():
    c = conf(PINWHEEL)
    wedges, cw = wedges_w1(c)
    assert len(wedges) == 4
    for w in wedges:
        assert sign(norm2(w.start) - norm2(w.end)) == 0
        # the bisector lies strictly inside the swept wedge
        s = -1 if w.clockwise else 1
        assert sign(cross(w.start, w.y_axis)) == s and sign(cross(w.y_axis, w.end)) == s
    m = reflection(pt(0, 0), pt(1, 0))
    mirrored = conf([m.apply(f) for f in PINWHEEL])
    wedges_m, cw_m = wedges_w1(mirrored)
    assert cw_m != cw
    assert {m.linear(w.y_axis) for w in wedges} == {w.y_axis for w in wedges_m}
    r = rotation(pt(0, 0), Q(3, 5), Q(4, 5))
    rotated = conf([r.apply(f) for f in PINWHEEL])
    assert wedges_w1(rotated)[1] == cw
    assert wedges_w1(conf(SQUARE)) is None


def test_wedges_w2_with_and_without_l_prime():
    ws = wedges_w2(conf(SQUARE))                     # L' = both axes: wedges centred on them
    assert len(ws) == 4
    assert {(sign(w.y_axis.x), sign(w.y_axis.y)) for w in ws} == {(1, 0), (0, 1), (-1, 0),
                                                                    (0, -1)}
    rect = [pt(2, 1), pt(-2, 1), pt(-2, -1), pt(2, -1)]   # L = axes, L' = {}
    ws = wedges_w2(conf(rect))
    assert len(lines_with_fixed_points(conf(rect))) == 0
    assert {(sign(w.y_axis.x), sign(w.y_axis.y)) for w in ws} == {(1, 1), (-1, 1), (-1, -1),
                                                                    (1, -1)}
    assert wedges_w2(conf([pt(0, 0)])) is None


def test_virtual_robot_positions_are_mirror_images():
    c = conf([p * 2 for p in SQUARE], [pt(1, 3), pt(0, 1)])
    vs = virtual_robot_positions(c)
    assert len(vs) == 2 * 2
    axes = lines_with_fixed_points(c)
    for v in vs:
        r, a = c.robots[v.robot], axes[v.axis]
        assert sign(cross(a.direction, (v.point + r) / 2)) == 0      # midpoint on the line
        assert sign(dot(a.direction, v.point - r)) == 0               # segment perpendicular
    assert [v.occupied for v in vs if v.robot == 1] == [False, True]  # (0,1) is on the y-axis


def test_master_rays():
    assert len(master_rays(conf(SQUARE))) == 4
    asym = conf([pt(0, 0), pt(3, 0), pt(1, 2), pt(4, 4)])
    hi, lo = master_rays(asym, highest=True), master_rays(asym)
    assert len(hi) == 1 and len(lo) == 1 and hi[0].chosen != lo[0].chosen
    on_ray = conf([pt(1, 0), pt(2, 0), pt(-3, 0), pt(0, 5)])
    for ray in master_rays(on_ray) + master_rays(on_ray, highest=True):
        assert ray.chosen in ray.fixed


def test_fchir_configuration_need_not_admit_a_rotation():
    """Section 4.2.4 item 3 says a configuration in FCHIR "admits a rotation phi in Aut(C(t))"
    and "satisfies Lemma 4.2.2". The class depends on F only (l.1148): one robot placed off the
    symmetry makes Aut(C(t)) trivial while F keeps its rotation of order 4. kverify builds W1 from
    Aut(F) (docs/interpretations.md, "4.2.4 Views and groups in the agreements are those of F")."""
    from kverify.symmetry import configuration_group, fixed_group, lemma_422_rotational

    c = conf(PINWHEEL, [pt(5, 1)])
    assert f_partition(c) == "FCHIR"
    assert configuration_group(c).order == 1 and not lemma_422_rotational(c)
    assert fixed_group(c).rotation_order == 4
    assert len(wedges_w1(c)[0]) == 4


def _moved(c, g):
    return Configuration(robots=tuple(map(g.apply, c.robots)),
                         fixed=tuple(map(g.apply, c.fixed)), k=c.k)


@settings(max_examples=30, deadline=None, suppress_health_check=SLOW_OK)
@given(st.sampled_from(["mirror", "dih2", "dih4", "rot4", "none"]).flatmap(
    lambda s: symmetric_configurations(symmetry=s, max_fixed_orbits=2)),
    rational_isometries())
def test_notions_are_isometry_invariant(c, g):
    """Z, L_R, D, the partition, virtual positions, master rays and y-axes move with the
    configuration under exact isometries (they depend on the geometry only)."""
    m = _moved(c, g)
    assert f_partition(m) == f_partition(c)
    if c.m == 1:
        return
    assert set(z_set(m)) == {g.apply(r) for r in z_set(c)}
    assert set(l_r_set(m)) == {g.apply(r) for r in l_r_set(c)}
    assert d_radius(m) == d_radius(c)
    assert {v.point for v in virtual_robot_positions(m)} == {
        g.apply(v.point) for v in virtual_robot_positions(c)}
    assert {r.chosen for r in master_rays(m)} == {r.chosen for r in master_rays(c)}
    y0, y1 = global_y_axis(c), global_y_axis(m)
    assert (y0 is None) == (y1 is None)
    if y0 is not None:
        assert y1.witnesses == y0.witnesses and y1.origin == g.apply(y0.origin)
        assert sign(cross(y1.direction, g.linear(y0.direction))) == 0
        assert sign(dot(y1.direction, g.linear(y0.direction))) > 0
