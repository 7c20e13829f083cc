"""The checker's state keys never ask a coordinate for its minimal polynomial.

A delta = 1 mirror run of AlgorithmNoAxis (Theorem 4.3.1's negative control) once stalled for more
than 10 minutes inside one FLINT resultant: ``RobotSystem.representative`` hashed the bare
coordinates of a robot record, and ``Alg.__hash__`` of a number beyond the tower of square roots
is the hash of its minimal polynomial. Records now hold the positions as :class:`Point` objects,
which hash by ``floor(2**16 x), floor(2**16 y)`` (``coarse_key``) and compare exactly.
"""

from __future__ import annotations

import pytest

import kverify.numbers.algebraic as algebraic
from kverify.check.decide import build_system
from kverify.check.instances import REFERENCE
from kverify.check.robots import RobotSystem
from kverify.engine.state import RobotState
from kverify.geometry import Point
from kverify.numbers import Q, sqrt


def _no_minimal_polynomial(*_a, **_k):
    raise AssertionError("a state key asked for a minimal polynomial")


@pytest.fixture
def model():
    config = REFERENCE["i4-k1"]
    return RobotSystem(build_system(config, "one-axis", "async"), config, "one-axis")


def _state(model, x):
    s = model.init_states()[0]
    r0 = s.robots[0]
    moved = RobotState(pos=Point(x, r0.pos.y), phase="planned", start=r0.pos,
                       dest=Point(x, r0.pos.y + 1), frac=Q(1, 2))
    return s.__class__(robots=(moved,) + s.robots[1:], stage=s.stage, looked=s.looked)


def test_keys_of_a_state_with_a_general_algebraic_coordinate(monkeypatch, model):
    x = sqrt(Q(2)) + sqrt(Q(3))          # degree 4: an "add" node, not a quadratic q2 node
    assert isinstance(x, algebraic.Alg) and x.op != "q2"
    monkeypatch.setattr(algebraic, "_minimal_polynomial", _no_minimal_polynomial)
    monkeypatch.setattr(algebraic, "minimal_polynomial", _no_minimal_polynomial)
    s = _state(model, x)
    k1, r1 = model.key(s), model.representative(s)
    # an equal coordinate built another way gets the same keys (exact equality, value hash)
    s2 = _state(model, sqrt(Q(3)) + sqrt(Q(2)))
    assert model.key(s2) == k1 and model.representative(s2) == r1
    # a different coordinate gets a different key
    s3 = _state(model, sqrt(Q(2)) + sqrt(Q(5)))
    assert model.key(s3) != k1


def test_a_coordinate_equal_to_a_rational_keys_as_the_rational(model):
    x = (sqrt(Q(2)) + sqrt(Q(3))) * (sqrt(Q(3)) - sqrt(Q(2)))      # = 1, a "mul" node
    assert isinstance(x, algebraic.Alg)
    s_alg, s_q = _state(model, x), _state(model, Q(1))
    assert model.key(s_alg) == model.key(s_q)
    assert model.representative(s_alg) == model.representative(s_q)
