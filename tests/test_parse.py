"""The safe number parser: exact values, limits, round trips, and only its own error."""

from __future__ import annotations


import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from kverify.errors import NumberError
from kverify.numbers import Q, parse_number, sign, sqrt, to_str


@pytest.mark.parametrize("text,value", [
    ("0.25", Q(1, 4)), ("-3/6", Q(-1, 2)), ("1.5e0".replace("e0", ""), Q(3, 2)),
    ("2**10", Q(1024)), ("(1/2)**-2", Q(4)), ("2^3", Q(8)), (" 7 ", Q(7)), (".5", Q(1, 2)),
    ("-(-(3))", Q(3)), ("1 - 2 - 3", Q(-4)), ("12/3/2", Q(2)), ("2*3+4", Q(10)),
    (5, Q(5)), ("sqrt(16)", Q(4)), ("sqrt(9/4)", Q(3, 2)),
])
def test_exact_values(text, value):
    assert parse_number(text) == value


def test_algebraic_values():
    assert sign(parse_number("sqrt(3)/2") - sqrt(Q(3)) / 2) == 0
    assert sign(parse_number("sqrt(3+2*sqrt(2))") - 1 - sqrt(Q(2))) == 0


@pytest.mark.parametrize("text", [
    "9**9**9**9", "2**100000", "10**65", "1/0", "sqrt(-1)", "sqrt(1-sqrt(5))", "", "   ",
    "1e5", "abc", "eval('1')", "__import__('os')", "1..2", "(1", "1)", "2**x", "2**1.5",
    "((" * 30 + "1" + "))" * 30, "9" * 401, "1" + "+1" * 1000, "\u0661", "1/(sqrt(2)*sqrt(2)-2)",
    True, None, 1.5, [1], "0**-1",
])
def test_refused(text):
    with pytest.raises(NumberError):
        parse_number(text)


def test_hostile_strings_fail_fast():
    for text in ["9**9**9**9", "(" * 1500 + "1" + ")" * 1500, "9" * 100000,
                 "*".join(["99999999999999999999"] * 99)]:
        with pytest.raises(NumberError):
            parse_number(text)
    # refused by the parser's limits before any arithmetic (the hostile corpus,
    # tests/test_hostile.py, bounds the work of every refusal by counts)


@settings(max_examples=400, deadline=None)
@given(st.text(alphabet=st.sampled_from(list("0123456789.+-*/^() sqrt")), max_size=40))
def test_random_text_raises_only_number_error(text):
    try:
        parse_number(text)
    except NumberError:
        pass


@settings(max_examples=200, deadline=None)
@given(st.text(max_size=30))
def test_random_unicode_raises_only_number_error(text):
    try:
        parse_number(text)
    except NumberError:
        pass


@settings(max_examples=150, deadline=None)
@given(st.fractions(max_denominator=10**6))
def test_rational_round_trip(f):
    q = Q(f)
    assert parse_number(to_str(q)) == q


@pytest.mark.parametrize("text", ["sqrt(2) + sqrt(3)", "sqrt(1 + sqrt(2))/3 - 1/7",
                                  "-sqrt(5)", "2 - 3*sqrt(7)/5"])
def test_algebraic_round_trip(text):
    x = parse_number(text)
    assert sign(parse_number(to_str(x)) - x) == 0
