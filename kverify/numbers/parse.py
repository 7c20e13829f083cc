"""Safe parsing of exact number strings: no ``eval``, no ``sympify``, bounded work.

Grammar (whitespace ignored)::

    expr     := term (("+" | "-") term)*
    term     := unary (("*" | "/") unary)*
    unary    := ("+" | "-") unary | power
    power    := atom [("**" | "^") exponent]
    exponent := ["+" | "-"] INTEGER | "(" ["+" | "-"] INTEGER ")"
    atom     := NUMBER | "sqrt" "(" expr ")" | "(" expr ")"
    NUMBER   := digits ["." digits] | "." digits        (decimals are exact: 0.25 is 1/4)

Limits (each refused at once with a :class:`~kverify.errors.NumberError`; the values live in
:mod:`kverify.limits`): the text is at most :data:`MAX_LENGTH` characters, nests at most
:data:`MAX_DEPTH` levels, literals (and Python/JSON integers) have at most :data:`MAX_DIGITS`
digits, exponents are literal integers of absolute value at most :data:`MAX_EXPONENT`, powers
are not chained, no intermediate value exceeds :data:`MAX_BITS` bits (for an algebraic number
the proven bound :func:`kverify.numbers.bounds.height`), and a number involves at most
:data:`~kverify.limits.MAX_RADICALS` distinct square roots (so its degree is at most
:data:`~kverify.limits.MAX_DEGREE`). So ``9**9**9**9``, ``((1+sqrt(2))**64)**64**...`` and
``sqrt(2)+sqrt(3)+sqrt(5)+sqrt(7)`` are refused before any costly arithmetic is done.

Examples
--------
>>> parse_number("0.25")
mpq(1,4)
>>> parse_number("-3/6")
mpq(-1,2)
>>> from kverify.numbers.format import to_str
>>> to_str(parse_number("sqrt(3)/2"))
'sqrt(3)/2'
>>> parse_number("9**9**9**9")
Traceback (most recent call last):
...
kverify.errors.NumberError: chained powers are not allowed (write parentheses and a small integer exponent)
"""

from __future__ import annotations

from gmpy2 import mpq

from .. import limits
from ..errors import NumberError
from .algebraic import Real, div, power, sign, sqrt
from .bounds import RadicalMemo, count_radicals, height, radical_keys

__all__ = ["parse_number", "MAX_LENGTH", "MAX_DEPTH", "MAX_DIGITS", "MAX_EXPONENT", "MAX_BITS"]

MAX_LENGTH = limits.MAX_NUMBER_LENGTH
MAX_DEPTH = limits.MAX_DEPTH
MAX_DIGITS = limits.MAX_DIGITS
MAX_EXPONENT = limits.MAX_EXPONENT
MAX_BITS = limits.MAX_BITS
MAX_NODES = limits.MAX_NODES

_MPQ = type(mpq(0))
_PUNCT = set("+-*/^().")


def parse_number(text: object) -> Real:
    """Parse an exact real number from a string or an int (see the module grammar).

    Raises :class:`~kverify.errors.NumberError` with a one-line reason for anything else.
    """
    if isinstance(text, bool):
        raise NumberError(f"expected a number string or an integer, got {text!r}")
    if isinstance(text, int):
        if abs(text).bit_length() > 3.33 * MAX_DIGITS or len(str(abs(text))) > MAX_DIGITS:
            raise NumberError(f"integer with more than {MAX_DIGITS} digits")
        return mpq(text)
    if not isinstance(text, str):
        raise NumberError(f"expected a number string or an integer, got {type(text).__name__}")
    if len(text) > MAX_LENGTH:
        raise NumberError(f"number string longer than {MAX_LENGTH} characters")
    return _Parser(_tokenize(text)).parse()


def _tokenize(text: str) -> list[str]:
    tokens: list[str] = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if c in " \t":
            i += 1
        elif c.isascii() and (c.isdigit() or c == "."):
            j = i
            while j < n and text[j].isascii() and text[j].isdigit():
                j += 1
            if j < n and text[j] == ".":
                j += 1
                while j < n and text[j].isascii() and text[j].isdigit():
                    j += 1
            tok = text[i:j]
            if tok == "." or tok.count(".") > 1:
                raise NumberError(f"malformed number {tok!r}")
            if len(tok) - ("." in tok) > MAX_DIGITS:
                raise NumberError(f"number literal with more than {MAX_DIGITS} digits")
            tokens.append(tok)
            i = j
        elif text.startswith("sqrt", i):
            tokens.append("sqrt")
            i += 4
        elif text.startswith("**", i):
            tokens.append("**")
            i += 2
        elif c in _PUNCT:
            tokens.append("**" if c == "^" else c)
            i += 1
        else:
            raise NumberError(f"unexpected character {c!r} at position {i}")
    if not tokens:
        raise NumberError("empty number")
    return tokens


def _literal(tok: str) -> mpq:
    if "." in tok:
        whole, frac = tok.split(".")
        return mpq(int(whole or "0") * 10 ** len(frac) + int(frac or "0"), 10 ** len(frac))
    return mpq(int(tok))


def check_radicals(x: Real, memo: RadicalMemo | None = None) -> Real:
    """``x``, or a NumberError when it involves more than MAX_RADICALS square roots."""
    n = count_radicals(radical_keys(x, memo))
    if n > limits.MAX_RADICALS:
        raise NumberError(f"algebraic degree too high: {n} distinct square roots (at most "
                          f"{limits.MAX_RADICALS}, degree <= {limits.MAX_DEGREE})")
    return x


class _Parser:
    def __init__(self, tokens: list[str]) -> None:
        self.tokens = tokens
        self.pos = 0
        self.depth = 0
        self.nodes = 0
        self.heights: dict[int, int] = {}
        self.radicals: RadicalMemo = {}

    def _bits(self, x: Real) -> int:
        return height(x, self.heights)

    def peek(self) -> str | None:
        return self.tokens[self.pos] if self.pos < len(self.tokens) else None

    def take(self, expected: str | None = None) -> str:
        tok = self.peek()
        if tok is None:
            raise NumberError("unexpected end of number")
        if expected is not None and tok != expected:
            raise NumberError(f"expected {expected!r}, found {tok!r}")
        self.pos += 1
        return tok

    def parse(self) -> Real:
        value = self.expr()
        if self.peek() is not None:
            raise NumberError(f"unexpected {self.peek()!r} after the number")
        return check_radicals(value, self.radicals)

    def _enter(self) -> None:
        self.depth += 1
        if self.depth > MAX_DEPTH:
            raise NumberError(f"expression nested deeper than {MAX_DEPTH} levels")

    def _check(self, value: Real) -> Real:
        self.nodes += 1
        if self.nodes > MAX_NODES:
            raise NumberError(f"number with more than {MAX_NODES} operations")
        if self._bits(value) > MAX_BITS:
            raise NumberError(f"number too large (more than {MAX_BITS} bits)")
        return value

    def expr(self) -> Real:
        value = self.term()
        while self.peek() in ("+", "-"):
            op = self.take()
            rhs = self.term()
            value = self._check(value + rhs if op == "+" else value - rhs)
        return value

    def term(self) -> Real:
        value = self.unary()
        while self.peek() in ("*", "/"):
            op = self.take()
            rhs = self.unary()
            if op == "*":
                value = self._check(value * rhs)
            else:
                check_radicals(rhs, self.radicals)
                if sign(rhs) == 0:
                    raise NumberError("division by zero")
                value = self._check(div(value, rhs))
        return value

    def unary(self) -> Real:
        if self.peek() in ("+", "-"):
            op = self.take()
            self._enter()
            value = self.unary()
            self.depth -= 1
            return -value if op == "-" else value
        return self.power()

    def power(self) -> Real:
        base = self.atom()
        if self.peek() != "**":
            return base
        self.take("**")
        e = self.exponent()
        if self.peek() == "**":
            raise NumberError(
                "chained powers are not allowed (write parentheses and a small integer exponent)")
        if abs(e) > MAX_EXPONENT:
            raise NumberError(f"exponent {e} larger than {MAX_EXPONENT} in absolute value")
        if self._bits(base) * abs(e) > MAX_BITS:
            raise NumberError(f"number too large (more than {MAX_BITS} bits)")
        if e < 0 and sign(base) == 0:
            raise NumberError("division by zero")
        return self._check(power(base, e))

    def exponent(self) -> int:
        paren = self.peek() == "("
        if paren:
            self.take("(")
        neg = False
        if self.peek() in ("+", "-"):
            neg = self.take() == "-"
        tok = self.take()
        if not tok.isdigit():
            raise NumberError(f"exponent must be an integer literal, found {tok!r}")
        if len(tok) > 4:
            raise NumberError(f"exponent {tok} larger than {MAX_EXPONENT}")
        if paren:
            self.take(")")
        return -int(tok) if neg else int(tok)

    def atom(self) -> Real:
        tok = self.take()
        if tok == "(":
            self._enter()
            value = self.expr()
            self.take(")")
            self.depth -= 1
            return value
        if tok == "sqrt":
            self.take("(")
            self._enter()
            arg = self.expr()
            self.take(")")
            self.depth -= 1
            check_radicals(arg, self.radicals)
            if sign(arg) < 0:
                raise NumberError("square root of a negative number")
            return self._check(sqrt(arg))
        if tok[0].isdigit() or tok[0] == ".":
            return _literal(tok)
        raise NumberError(f"unexpected {tok!r}")

