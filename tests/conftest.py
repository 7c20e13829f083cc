"""Shared fixtures of the test suite (test modules never import each other).

``witness_check``
    Checks an automorphism group's witnesses by applying them: every element maps the
    coloured set onto itself, and the orbits are the unions of images.

``legacy_pair``
    ``legacy_pair(switch, *args, detail=..., run=..., **kw) -> (old, new)``: ``run(*args,
    **kw)`` (default :func:`check_instance`; also ``check_fat``, ``check_no_axis`` or the core's
    ``check``) on the old code path (``KVERIFY_LEGACY=switch``, :mod:`kverify.numbers.legacy`)
    and on the current one, each summarised (outcome name, state counts, statuses and the
    (first) counterexample: its length for ``detail="length"``, also its cycle start for
    ``"cycle"``, also its reason and steps for ``"path"``, the default). The comparison tests
    of the checker's passes use it.

``recorder``
    ``recorder(claim=None) -> (seen, rec)``: a recorder for a cross-check's ``rec(claim,
    reading, ok, what, positive=False)`` calls, collecting ``(ok, positive, what)`` per reading
    in ``seen`` (with ``claim``, every call must name it).

Shared configurations live in :data:`kverify.check.instances.REFERENCE`, not here.
"""

from __future__ import annotations

import pytest



def _coloured_set(points, colours):
    return {(p, c) for p, c in zip(points, colours)}


def check_witnesses(g, points, colours=None):
    """Every element maps the coloured set onto itself; orbits are unions of images."""
    cols = list(colours) if colours is not None else [None] * len(points)
    target = _coloured_set(points, cols)
    for e in g.elements():
        assert _coloured_set([e.apply(p) for p in points], cols) == target
    if g.is_infinite():
        assert len({p for p in points}) <= 1
        return
    assert g.order == len(g.elements())
    assert g.rotation_order == len(g.rotations)
    assert g.rotations[0].is_identity()
    for e in g.reflections:
        assert e.is_reflection()
    for e in g.rotations:
        assert not e.is_reflection()
    for i in range(len(points)):
        images = {g.permutation(e)[i] for e in g.elements()}
        assert tuple(sorted(images)) == g.orbit_of(i)


@pytest.fixture(scope="session")
def witness_check():
    """The witness checker (a session fixture, so hypothesis tests may use it)."""
    return check_witnesses



def _pass_summary(r, detail):
    # an InstanceResult (check_instance, check_fat) names its outcome and its counterexample;
    # a CheckResult (check, check_no_axis) holds an outcome object and every counterexample
    cex = (r.counterexample if hasattr(r, "counterexample") else
           r.counterexamples[0] if r.counterexamples else None)
    if cex is None:
        c = None
    else:
        c = (cex.property, cex.kind, cex.length)
        if detail in ("cycle", "path"):
            c += (cex.cycle_start,)
        if detail == "path":
            c += (cex.reason, tuple((getattr(s.action, "kind", None),
                                     getattr(s.action, "robot", None)) for s in cex.path))
    outcome = r.outcome if isinstance(r.outcome, str) else r.outcome.name
    return (outcome, r.states,
            getattr(r, "states_without_reduction", None), sorted(r.statuses.items()), c)


@pytest.fixture
def legacy_pair(monkeypatch):
    from kverify.check.decide import check_instance

    def pair(switch, *args, detail="path", run=check_instance, **kw):
        assert detail in ("length", "cycle", "path")
        monkeypatch.setenv("KVERIFY_LEGACY", switch)
        old = _pass_summary(run(*args, **kw), detail)
        monkeypatch.delenv("KVERIFY_LEGACY")
        new = _pass_summary(run(*args, **kw), detail)
        return old, new

    return pair


@pytest.fixture
def recorder():
    """``recorder(claim=None) -> (seen, rec)`` for the cross-checks' ``rec`` callbacks."""
    def make(claim=None):
        seen: dict = {}

        def rec(c, reading, ok, what, positive=False):
            assert claim is None or c == claim, c
            seen.setdefault(reading, []).append((ok, positive, what))
        return seen, rec
    return make

