"""How much could a partial-order reduction of ASYNC remove? (issue 17, eleventh pass)

Measurement before building anything. ``python benchmarks/bench_check_por_potential.py
--instance i4-k1 [--symmetry] [--dfs] [--c1 local|frozen] [--proviso visited|depth|none]
[--max-depth D] [--strict-progress] [--no-progress-measure] [--only-full]`` explores the
instance's ASYNC graph (AlgorithmOneAxis, delta = 1/10, the progress-measure ghost on, as
``kverify check`` does) twice:

* **full**: every enabled event of every state: the checker's own graph (``--symmetry``: keyed
  by the symmetry class, as the checker's reduced run, which decides every property; otherwise
  as its unreduced run); the counts equal the checker's (tests/test_check_por_potential.py);
* **ample**: at each state the enabled events of one robot ``i`` only, when they pass

  - C1: ``--c1 frozen`` (the sound form): on *every* state ``s'`` reachable from ``s`` by the
    other robots' events alone (every path on which no ample event occurs first), robot
    ``i`` has the same events, and each of them commutes with every enabled event ``b`` of
    another robot at ``s'``: ``b`` enabled after it and it after ``b``, both orders give the
    same state (the visited-set key: records and the ghost), each event's engine findings (the
    "no possible collision" property) the same in both orders; ``--c1 local``: the same test
    at ``s`` only (one step ahead: weaker than C1, so optimistic, a ceiling);
  - C2: ``a`` invisible, by value: the state properties (no multiplicity, solvability
    preserved, final) have the same truth value before and after ``a`` (at every ``s'`` with
    ``--c1 frozen``, at ``s`` only with ``--c1 local``); ``--strict-progress``: the end of a
    candidate's cycle (the progress measure reads every position there) is visible too;
  - C3: ``--dfs``: depth first, fully expanded when an ample successor is on the stack (Peled's
    proviso: every cycle of the reduced graph has a fully expanded state); breadth first:
    fully expanded when an ample successor is stored (``visited``) or stored at a depth <= the
    state's (``depth``; a cycle has an edge that does not go deeper, so it is still sound);
    ``none``: no proviso (unsound: a ceiling only);
  - among the robots that pass, the one with the fewest events that meets C3.

  Weak fairness of every robot (the termination property's fair cycles) is *not* protected by
  these rules, which can only make the ample count smaller than a reduction sound for
  termination would store: the ample figures are upper bounds on a gain.

It prints the states and transitions of both explorations (per depth when breadth first), the
states with a robot whose events pass C1 and C2 (``with_candidate``), the transitions such
states could leave out (``prunable``), and the first failed test per rejected robot. Nothing
here decides a verdict; it is a count. Floats are for reporting only.
"""

from __future__ import annotations

import argparse
import sys
import time
from collections import Counter, deque

from kverify.check.decide import build_system
from kverify.check.instances import REFERENCE, SCALE
from kverify.check.robots import RobotSystem


def _make(key: str, progress_measure: bool = True) -> RobotSystem:
    cfg = {**REFERENCE, **SCALE}[key]
    system = build_system(cfg, "one-axis", "async")
    return RobotSystem(system, cfg, "one-axis", liveness=False, goal=system.resolved.goal,
                       progress_measure=progress_measure)


def _truth(r) -> bool:
    return r is True or (bool(r) and not isinstance(r, str))


class Probe:
    def __init__(self, m: RobotSystem, symmetry: bool, strict_progress: bool) -> None:
        self.m = m
        self.keyf = m.representative if symmetry else m.key
        self.always = [p for p in m.properties() if p.kind == "always"]
        self.strict = strict_progress
        self.pairs = 0
        self.proviso = "visited"
        self.ids: dict = {}
        self.c1 = "local"
        self.prunable = 0
        self.why: Counter = Counter()
        self.memo: dict = {}
        self.frozen_cap = 5_000
        self.capped = 0
        self.frozen_sizes: list = []

    def label(self, s) -> tuple:
        return tuple(_truth(p.test(self.m, s)) for p in self.always) + (self.m.is_final(s),)

    def expand(self, s) -> list:
        """[(event, successor, findings)] of ``s`` (through the system's step cache)."""
        m = self.m
        acts = m.actions(s)
        out = []
        for a in acts:
            t = m.next_state(s, a)
            out.append((a, t, _issues(m.step_issues(s, a))))
        return out

    def exp(self, s) -> list:
        """:meth:`expand`, memoized on the state's key (bounded)."""
        k = self.m.key(s)
        hit = self.memo.get(k)
        if hit is None:
            if len(self.memo) > 50_000:
                self.memo.clear()
            hit = self.memo[k] = self.expand(s)
        return hit

    def frozen_ok(self, s, i: int, mine: list) -> bool:
        """The sound form of C1 (and C2) for ``ample(s) = `` robot ``i``'s events ``mine``:
        on every state ``s'`` reachable from ``s`` by the other robots' events alone (every
        path on which no ample event occurs), robot ``i`` has the same events, each of them is
        invisible at ``s'`` and commutes with every enabled event of another robot there (same
        state both ways, same engine findings both ways). At most ``self.frozen_cap`` states
        are looked at; beyond that the robot fails (conservative)."""
        m = self.m
        evs = {a for a, _, _ in mine}
        start = m.key(s)
        seen = {start}
        todo = [s]
        while todo:
            u = todo.pop()
            succ = self.exp(u)
            lab = self.label(u)
            by_i = {a: (t, iss) for a, t, iss in succ if a.robot == i}
            if set(by_i) != evs:
                self.why["robot i's events change"] += 1
                return False
            for a, (ta, issa) in by_i.items():
                if self.label(ta) != lab:
                    self.why["visible (a state property changes)"] += 1
                    return False
                if self.strict and a.kind == "move" and a.end and \
                        getattr(u, "ghost", None) and u.ghost[i] is not None:
                    self.why["visible (a candidate's cycle end)"] += 1
                    return False
            after_a = {a: {b: (t2, i2) for b, t2, i2 in self.exp(ta)}
                       for a, (ta, _) in by_i.items()}
            for b, tb, issb in succ:
                if b.robot == i:
                    continue
                after_b = {x: (t2, i2) for x, t2, i2 in self.exp(tb)}
                for a, (ta, issa) in by_i.items():
                    self.pairs += 1
                    ab = after_a[a].get(b)
                    ba = after_b.get(a)
                    if ab is None or ba is None:
                        self.why["disables"] += 1
                        return False
                    if m.key(ab[0]) != m.key(ba[0]):
                        parts = []
                        for f in ("pos", "phase", "start", "dest", "frac", "light", "reason"):
                            if any(getattr(r1, f) != getattr(r2, f)
                                   for r1, r2 in zip(ab[0].robots, ba[0].robots)):
                                parts.append(f)
                        if getattr(ab[0], "ghost", ()) != getattr(ba[0], "ghost", ()):
                            parts.append("ghost V_j")
                        what = ", ".join(parts)
                        self.why[f"{a.kind}/{b.kind}: different state ({what})"] += 1
                        return False
                    if ab[1] != issb or ba[1] != issa:
                        self.why[f"{a.kind}/{b.kind}: different findings"] += 1
                        return False
                kb = m.key(tb)
                if kb not in seen:
                    if len(seen) >= self.frozen_cap:
                        self.capped += 1
                        return False
                    seen.add(kb)
                    todo.append(tb)
        self.frozen_sizes.append(len(seen))
        return True

    def candidates(self, s, succ: list) -> list[int]:
        """Robots whose events pass the local C1/C2 tests at ``s``."""
        m = self.m
        if self.c1 == "frozen":
            by0: dict[int, list] = {}
            for x in succ:
                by0.setdefault(x[0].robot, []).append(x)
            if len(by0) < 2:
                return []
            return [i for i, mine in by0.items() if self.frozen_ok(s, i, mine)]
        by: dict[int, list] = {}
        for a, t, iss in succ:
            by.setdefault(a.robot, []).append((a, t, iss))
        if len(by) < 2:
            return []
        lab = self.label(s)
        out = []
        # one expansion of each successor t_a (the step cache holds one state at a time, so
        # the successors after t_a are collected first)
        after: dict[int, dict] = {}
        for a, t, iss in succ:
            after[a] = {b: (b, u, i2) for b, u, i2 in self.expand(t)}
        for i, mine in by.items():
            ok = True
            for a, t, iss in mine:
                if self.label(t) != lab:
                    ok = False
                    break
                if self.strict and a.kind == "move" and a.end and \
                        getattr(s, "ghost", None) and s.ghost[i] is not None:
                    ok = False
                    break
                for j, theirs in by.items():
                    if j == i or not ok:
                        continue
                    for b, tb, issb in theirs:
                        self.pairs += 1
                        ab = after[a].get(b)
                        ba = after[b].get(a)
                        if ab is None or ba is None:
                            ok = False
                            break
                        if self.m.key(ab[1]) != self.m.key(ba[1]):
                            ok = False
                            break
                        if ab[2] != issb or ba[2] != iss:
                            ok = False
                            break
                    # b's events of j at t_a must be the same set (a neither enables nor
                    # disables any of them)
                    if ok:
                        mine_after = {b for b in after[a] if b.robot == j}
                        if mine_after != {b for b, _, _ in theirs}:
                            ok = False
                if not ok:
                    break
            if ok:
                out.append(i)
        return out

    def dfs(self, max_depth: int, reduce: bool) -> dict:
        """Depth first with the stack proviso (C3 of Peled's DFS: a state is fully expanded
        when an ample successor is on the stack), the proviso that fires only on cycles."""
        m = self.m
        s0 = m.init_states()[0]
        k0 = self.keyf(s0)
        seen = {k0}
        on_stack = {k0}
        trans = expanded = with_candidate = reduced_states = blocked = 0

        def push(s, k, d):
            nonlocal expanded, with_candidate, reduced_states, blocked
            if d >= max_depth:
                return (k, iter(()))
            expanded += 1
            succ = self.expand(s)
            cands = self.candidates(s, succ)
            chosen = succ
            if cands:
                with_candidate += 1
                self.prunable += len(succ) - min(sum(1 for a, _, _ in succ if a.robot == i)
                                                 for i in cands)
            if reduce and cands:
                for best in sorted(cands, key=lambda i: sum(1 for a, _, _ in succ
                                                            if a.robot == i)):
                    amp = [x for x in succ if x[0].robot == best]
                    if self.proviso == "none" or all(self.keyf(t) not in on_stack
                                                     for _, t, _ in amp):
                        chosen = amp
                        reduced_states += 1
                        break
                else:
                    blocked += 1
            return (k, iter([(t, d + 1) for _, t, _ in chosen]))

        stack = [push(s0, k0, 0)]
        while stack:
            k, it = stack[-1]
            nxt = next(it, None)
            if nxt is None:
                stack.pop()
                on_stack.discard(k)
                continue
            t, d = nxt
            trans += 1
            kt = self.keyf(t)
            if kt in seen:
                continue
            seen.add(kt)
            on_stack.add(kt)
            stack.append(push(t, kt, d))
        return {"on_cycles": -1, "blocked_by_C3": blocked, "states": len(seen),
                "transitions": trans, "expanded": expanded, "with_candidate": with_candidate,
                "reduced_expansions": reduced_states, "per_depth": {}, "pairs": self.pairs}

    def bfs(self, max_depth: int, reduce: bool) -> dict:
        m = self.m
        s0 = m.init_states()[0]
        seen = {self.keyf(s0): 0}
        queue = deque([(s0, 0)])
        per_depth: Counter = Counter({0: 1})
        trans = 0
        reduced_states = 0
        with_candidate = 0
        expanded = 0
        edges: dict[int, set] = {}
        blocked: Counter = Counter()
        while queue:
            s, d = queue.popleft()
            if d >= max_depth:
                continue
            expanded += 1
            succ = self.expand(s)
            cands = self.candidates(s, succ)
            if cands:
                with_candidate += 1
                self.prunable += len(succ) - min(sum(1 for a, _, _ in succ if a.robot == i)
                                                 for i in cands)
            chosen = succ
            if reduce and cands:
                # the robots that pass, fewest events first; the first that also meets C3
                for best in sorted(cands, key=lambda i: sum(1 for a, _, _ in succ
                                                            if a.robot == i)):
                    amp = [x for x in succ if x[0].robot == best]
                    # C3, BFS form: every cycle has an edge u -> v with depth(v) <= depth(u);
                    # the source of such an edge is fully expanded ('depth'), or of any edge to
                    # a stored state ('visited'); 'none' is no proviso (unsound: a ceiling)
                    if self.proviso == "none" or all(
                            seen.get(self.keyf(t), d + 1) > d if self.proviso == "depth"
                            else self.keyf(t) not in seen for _, t, _ in amp):
                        chosen = amp
                        reduced_states += 1
                        break
            if reduce and cands and chosen is succ:
                blocked["C3"] += 1
            u = self.ids.setdefault(self.keyf(s), len(self.ids))
            row = edges.setdefault(u, set())
            for a, t, _ in chosen:
                trans += 1
                k = self.keyf(t)
                if k not in seen:
                    seen[k] = d + 1
                    per_depth[d + 1] += 1
                    queue.append((t, d + 1))
                row.add(self.ids.setdefault(k, len(self.ids)))
        from kverify.check.liveness import strongly_connected_components

        comps = strongly_connected_components(edges, set(edges), cyclic_only=True)
        on_cycles = sum(len(c) for c in comps)
        return {"on_cycles": on_cycles, "blocked_by_C3": blocked["C3"],
                "states": len(seen), "transitions": trans, "expanded": expanded,
                "with_candidate": with_candidate, "reduced_expansions": reduced_states,
                "per_depth": dict(sorted(per_depth.items())), "pairs": self.pairs}


def _issues(issues) -> tuple:
    return tuple(sorted((i["kind"], tuple(i["robots"])) for i in issues))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--instance", default="i4-k1")
    ap.add_argument("--max-depth", type=int, default=1000)
    ap.add_argument("--symmetry", action="store_true")
    ap.add_argument("--c1", choices=("local", "frozen"), default="local",
                    help="C1 one step ahead ('local', optimistic) or on every path of the "
                         "other robots ('frozen', the sound form)")
    ap.add_argument("--dfs", action="store_true",
                    help="depth first, C3 = no ample successor on the stack (with --proviso "
                         "none: no proviso)")
    ap.add_argument("--strict-progress", action="store_true")
    ap.add_argument("--only-full", action="store_true",
                    help="only the full exploration (the share of states with an ample "
                         "candidate and the prunable transitions)")
    ap.add_argument("--no-progress-measure", action="store_true",
                    help="without the progress-measure ghost (plain engine states)")
    ap.add_argument("--proviso", choices=("visited", "depth", "none"), default="visited",
                    help="C3: fully expand when an ample successor is stored at all "
                         "('visited') or at a depth <= the state's ('depth': still every "
                         "cycle of the reduced graph has a fully expanded state)")
    a = ap.parse_args(argv)
    for reduce in (False,) if a.only_full else (False, True):
        m = _make(a.instance, not a.no_progress_measure)
        p = Probe(m, a.symmetry, a.strict_progress)
        p.proviso = a.proviso
        p.c1 = a.c1
        c = time.process_time()
        r = (p.dfs if a.dfs else p.bfs)(a.max_depth, reduce)
        r["cpu_s"] = round(time.process_time() - c, 2)
        print(f"{a.instance} progress_measure={not a.no_progress_measure} "
              f"symmetry={a.symmetry} strict_progress={a.strict_progress} "
              f"max_depth={a.max_depth} proviso={a.proviso} dfs={a.dfs} c1={a.c1} "
              f"{'ample' if reduce else 'full'}: "
              f"states={r['states']} transitions={r['transitions']} expanded={r['expanded']} "
              f"with_candidate={r['with_candidate']} ample_expansions="
              f"{r['reduced_expansions']} blocked_by_C3={r['blocked_by_C3']} "
              f"expanded_on_cycles={r['on_cycles']} prunable={p.prunable} pairs={r['pairs']} "
              f"cpu={r['cpu_s']}s",
              flush=True)
        print("  per depth:", r["per_depth"], flush=True)
        if p.frozen_sizes or p.capped:
            fs = sorted(p.frozen_sizes)
            print(f"  frozen subgraphs passed: {len(fs)}, sizes median "
                  f"{fs[len(fs) // 2] if fs else '-'} max {fs[-1] if fs else '-'}; "
                  f"capped at {p.frozen_cap}: {p.capped}", flush=True)
        if p.why:
            print("  why a robot's events are not ample (first failed test):",
                  dict(p.why.most_common()), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
