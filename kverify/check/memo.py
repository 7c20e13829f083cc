"""A :class:`~kverify.engine.semantics.System` whose plans are memoized by what the robot sees.

The engine caches a plan per state *object*; the checker meets the same snapshot in many states
(every state that differs only in other robots' phases, and every look of a synchronous round).
A robot's snapshot depends only on the positions, the lights, the robot and the frame
(:func:`kverify.engine.snapshot.take_snapshot`), so :class:`MemoSystem` memoizes
``System.plan`` on exactly that key. It changes no result, only the number of algorithm calls.
It also memoizes the Look's segment tests on the identity of the checker's hash-consed points
(:meth:`MemoSystem.segments_meet`, issue 17, fifth pass).

Layer 6 (check).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from ..engine.semantics import System
from ..engine.state import State, fast_replace
from ..numbers import Q

__all__ = ["MemoSystem", "cheap_hash"]


def cheap_hash(c: Any) -> bool:
    """A number whose hash needs no minimal polynomial (rational, or a quadratic field's normal
    form), the guard of the per-configuration memo of AgreementOneAxis too."""
    return type(c) is _MPQ or getattr(c, "op", None) == "q2"


_MPQ = type(Q(0))


def _slim_plan(plan: Any, frame: Any, me: Any, dests: tuple) -> Any:
    """``plan`` with each local destination that is not a cheap number replaced by the equal
    point ``frame.to_local(me, d)`` of its global destination ``d`` (issue 17, eighth pass;
    ``KVERIFY_LEGACY=check8`` keeps the algorithm's own points).

    The memo keeps its plans for the whole run, and the algorithm's local destinations are the
    expression DAGs of its constructions (circle intersections, tangents): on the class c2.1
    of the 3x3 grid family under SSYNC they were 13.4 of the memo's 14.6 MB after 1,000 states
    (about 6 KB a plan). ``d`` is the compacted, hash-consed global point
    (:meth:`System.global_point` of ``frame.to_global(me, c.dest)``), and ``to_local`` inverts
    ``to_global`` exactly (an orthogonal rational matrix and a positive rational scale), so the
    new point is the same value, built from the shared coordinates by a few exact operations;
    every choice keeps its reason and light. A cheap destination (rational or a quadratic
    field's normal form, :func:`cheap_hash`) is kept as it is.
    """
    choices = plan.choices
    new = []
    changed = False
    for c, d in zip(choices, dests):
        p = c.dest
        if cheap_hash(p.x) and cheap_hash(p.y):
            new.append(c)
            continue
        q = frame.to_local(me, d)
        new.append(fast_replace(c, dest=q))
        changed = True
    if not changed:
        return plan
    return fast_replace(plan, choices=tuple(new))


@dataclass
class MemoSystem(System):
    """``System`` with ``plan`` memoized on (positions, lights, robot, frame)."""

    memo_size: int = 200_000
    _memo: dict = field(default_factory=dict, repr=False)
    calls: int = 0

    def plan(self, state: Any, i: int, frame: Any) -> Any:
        if self.legacy6():
            return self._plan(state, i, frame)
        # sixth pass (issue 17): the plans of the last two state objects asked about, by robot
        # and frame object (listing a state's Looks and applying each asks twice per Look; the
        # progress measure asks about the successor in between)
        recent = self.__dict__.get("_recent")
        if recent is None:
            recent = self.__dict__["_recent"] = [None, None, None, None]
        if recent[0] is state:
            table = recent[1]
        elif recent[2] is state:
            table = recent[3]
            recent[0], recent[1], recent[2], recent[3] = state, table, recent[0], recent[1]
        else:
            table = {}
            recent[0], recent[1], recent[2], recent[3] = state, table, recent[0], recent[1]
        hit = table.get((i, id(frame)))
        if hit is not None and hit[0] is frame:
            return hit[1]
        out = self._plan(state, i, frame)
        table[(i, id(frame))] = (frame, out)  # keeps the frame alive: its id is not reused
        return out

    def _plan(self, state: Any, i: int, frame: Any) -> Any:
        # points hash once (cached on the point) and compare on identity first: the checker
        # hash-conses the points of its states (RobotSystem._share_points)
        robots = state.robots
        pos = state.positions() if isinstance(state, State) else tuple(r.pos for r in robots)
        key = (pos, tuple([r.light for r in robots]), i, frame)
        hit = self._memo.get(key)
        if hit is None:
            self.calls += 1
            hit = System.plan(self, state, i, frame)
            if not self.legacy8():
                hit = (_slim_plan(hit[0], frame, robots[i].pos, hit[1]), hit[1])
            if not self.legacy3():
                # hash-cons the destinations (System.shared_point), so a Look's record
                # needs no second copy in RobotSystem._share_points
                dests = tuple(self.shared_point(d) for d in hit[1])
                if any(a is not b for a, b in zip(dests, hit[1])):
                    hit = (hit[0], dests)
                if not self.legacy4() and all(cheap_hash(c.dest.x) and cheap_hash(c.dest.y)
                                              for c in hit[0].choices):
                    # fourth pass: equal plans (and equal entries) are one object; the memo
                    # keeps a pointer per configuration, not a Plan with its strings and
                    # local points (i2-k1: 306 distinct plans among 8,595 entries)
                    key = (key[0], self._shared(key[1]), i, frame)
                    hit = self._shared(hit)
            if len(self._memo) >= self.memo_size:
                self._memo.clear()
            self._memo[key] = hit
        return hit

    def legacy8(self) -> bool:
        """``KVERIFY_LEGACY=check8`` (read once per system): the path before the eighth pass."""
        v = self.__dict__.get("_legacy8")
        if v is None:
            from ..numbers.legacy import legacy

            v = self.__dict__["_legacy8"] = legacy("check8")
        return v

    def legacy4(self) -> bool:
        """``KVERIFY_LEGACY=check4`` (read once per system): the path before the fourth pass."""
        v = self.__dict__.get("_legacy4")
        if v is None:
            from ..numbers.legacy import legacy

            v = self.__dict__["_legacy4"] = legacy("check4")
        return v

    def _shared(self, value: Any) -> Any:
        """The first value met equal to ``value`` (exact equality; a table of plans, memo
        entries and light tuples, bounded like the memo)."""
        table = self.__dict__.get("_values_table")
        if table is None or len(table) >= self.memo_size:
            table = self.__dict__["_values_table"] = {}
        return table.setdefault(value, value)

    def segments_meet(self) -> Any:
        """:func:`kverify.geometry.segments_intersect` memoized on the identity of its four
        points (issue 17, fifth pass; ``KVERIFY_LEGACY=check5`` turns it off): the checker's
        points are hash-consed (:meth:`System.shared_point`), so the same pair of paths recurs
        in many states, and the Look's path checks were 16 % of an n = 4 ASYNC run (exact
        orientation tests on algebraic points). The entry keeps its points alive, so an id
        is not reused while it lives; a miss computes the exact test."""
        fn = self.__dict__.get("_meet")
        if fn is None:
            from ..geometry import segments_intersect
            from ..numbers.legacy import legacy

            if legacy("check5"):
                fn = segments_intersect
            else:
                memo: dict = {}

                def fn(a: Any, b: Any, c: Any, d: Any) -> bool:
                    if (type(a.x) is _MPQ and type(a.y) is _MPQ and type(b.x) is _MPQ
                            and type(b.y) is _MPQ and type(c.x) is _MPQ and type(c.y) is _MPQ
                            and type(d.x) is _MPQ and type(d.y) is _MPQ):
                        return segments_intersect(a, b, c, d)  # cheap: no memory spent
                    key = (id(a), id(b), id(c), id(d))
                    hit = memo.get(key)
                    if hit is not None and hit[0] is a and hit[1] is b and hit[2] is c \
                            and hit[3] is d:
                        return hit[4]
                    v = segments_intersect(a, b, c, d)
                    if len(memo) >= 200_000:
                        memo.clear()
                    memo[key] = (a, b, c, d, v)
                    return v
            self.__dict__["_meet"] = fn
        return fn

    def shares_points(self) -> bool:
        """True (outside ``KVERIFY_LEGACY=check3``/``check6``): the positions a move reaches and
        a plan's destinations are hash-consed here (:meth:`_moved_uncached`, :meth:`plan`), a
        Look's start is the robot's position, so every point of a record this system makes is
        the shared one and ``RobotSystem._share_points`` has nothing to replace (issue 17,
        sixth pass)."""
        return not self.legacy3() and not self.legacy6()

    def _looked(self, r: Any, dest: Any, light: Any, reason: str) -> Any:
        """The record after a Look, memoized on the identity of the record and the (shared)
        destination, and on the light and the reason (issue 17, sixth pass;
        ``KVERIFY_LEGACY=check6`` turns it off): equal Looks then give one record object, so
        the checker's identity caches (keys, codes, symmetry images) hit on it instead of
        starting a new entry per successor. The entry keeps both objects alive (an id is not
        reused while it lives)."""
        if self.legacy6():
            return r.look(dest, light, reason)
        memo = self.__dict__.get("_look_memo")
        if memo is None or len(memo) >= 50_000:
            memo = self.__dict__["_look_memo"] = {}
        key = (id(r), id(dest), light, reason)
        hit = memo.get(key)
        if hit is not None and hit[0] is r and hit[1] is dest:
            return hit[2]
        nr = r.look(dest, light, reason)
        memo[key] = (r, dest, nr)
        return nr

    def global_point(self, p: Any) -> Any:
        """A plan's global destination or the position a move reaches: the equal point this
        system hash-consed before, if any, else the compacted point (issue 17, seventh pass;
        ``KVERIFY_LEGACY=check7``: always compacted first, then hash-consed by the callers).

        Compacting (:func:`kverify.engine.exact.compact_point`: the rational, quadratic or
        canonical value of each coordinate) was about 9 % of an n = 4 ASYNC run, and 96 % of
        the destinations of n4-m2-k2's plans equal a point met before (2,381 of 2,480 at 8,000
        states). The lookup hashes the raw point (``floor(2^16 x)``, no minimal polynomial) and
        compares exactly, so the result is the very object the old path returned: the first
        compacted point met equal to it (:meth:`shared_point` keeps the first)."""
        if not self.legacy7():
            table = self.__dict__.get("_points_table")
            if table is not None:
                hit = table.get(p)
                if hit is not None:
                    return hit
        return System.global_point(self, p)

    def _moved_uncached(self, r: Any, ev: Any) -> Any:
        # hash-cons the position a move reaches (System.shared_point), so the checker's
        # RobotSystem._share_points finds it shared already (issue 17, third pass)
        nr = System._moved_uncached(self, r, ev)
        if not self.legacy3():
            pos = self.shared_point(nr.pos)
            if pos is not nr.pos:
                nr = fast_replace(nr, pos=pos)
        return nr
