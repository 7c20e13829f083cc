"""The classifier's argument in words a referee can follow (``kverify classify --explain``).

Layer 3 (classify).

Examples
--------
>>> from kverify.configuration import Configuration
>>> from kverify.geometry import pt
>>> from kverify.classify import classify_all
>>> c = Configuration(robots=(pt(-1, 1), pt(1, 1)), fixed=(pt(0, 2), pt(0, -2)), k=1)
>>> text = explain_all(classify_all(c, ["one-axis"]))
>>> "Theorem 3.3.1" in text and "agree" in text
True
"""

from __future__ import annotations

from typing import Any

from ..models import MODELS

__all__ = ["explain_model", "explain_all", "summary_table"]


def _labels(xs: list[str]) -> str:
    return ", ".join(xs) if xs else "none"


def _witness_lines(w: dict[str, Any]) -> list[str]:
    out = []
    if "axis" in w:
        a = w["axis"]
        out.append(f"the y-axis is the vertical line x = {a['point'][0]} through F_c; fixed "
                   f"points on it: {_labels(w.get('F_y', []))}; robots on it: "
                   f"{_labels(w.get('R_y', []))}")
    if "L" in w:
        L = w["L"]
        out.append(f"line of symmetry L through ({', '.join(L['point'])}) with direction "
                   f"({', '.join(L['direction'])}): fixed points on L: "
                   f"{_labels(L['fixed_on_L'])}; robots on L: {_labels(L['robots_on_L'])}")
    for num, crit in sorted(w.get("criteria", {}).items()):
        vals = ", ".join(f"{k} = {v}" for k, v in crit.items()
                         if k in ("p", "m1", "n/2", "(n-k|F_y|)/2", "2km1", "2m1", "condition"))
        out.append(f"criterion of Theorem {num} holds with {vals}")
    if w.get("observations"):
        out.append("the thesis's " + "; ".join(w["observations"]) + " also claims solvable")
    if w.get("failed_preconditions"):
        out.append("failed model assumption(s): " + "; ".join(w["failed_preconditions"]))
    if "unsafe" in w:
        u = w["unsafe"]
        out.append(f"unsafe (Definition 6.2.1): literal reading (k odd and I3) = "
                   f"{u['literal_I3']}, J3 reading = {u['J3_reading']}")
    if w.get("pivot_positions"):
        pts = "; ".join(f"{p['name']} = ({', '.join(p['point'])})" for p in w["pivot_positions"])
        out.append(f"pivot positions (eta = rho, upper intersection): {pts}")
    return out


def _obstruction_lines(ob: dict[str, Any]) -> list[str]:
    g = ob["group"]
    what = ("the reflection in the agreed y-axis" if g["source"] == "y-reflection"
            else "Aut(C), the automorphisms of R u F")
    if g["order"] == 1:
        out = [f"symmetries the adversary may keep: none ({what} is trivial here)"]
    else:
        out = [f"symmetries the adversary may keep: {what}, a group of order {g['order']}"]
    if ob["robots_with_nontrivial_stabilizer"]:
        out.append("robots with a nontrivial stabilizer (they can break those symmetries): "
                   + _labels(ob["robots_with_nontrivial_stabilizer"]))
    out.append(("OBSTRUCTION: " if ob["found"] else "no obstruction: ") + ob["argument"])
    axes = ob["adversary"].get("axes", [])
    if axes:
        out.append("the adversary's mirror line(s): " + "; ".join(
            f"through ({', '.join(a['point'])}) with direction ({', '.join(a['direction'])})"
            for a in axes))
    if ob["found"] and ob["fixed_orbits"]:
        out.append("orbits of fixed points under the adversary (|H_f|): " + "; ".join(
            f"{{{', '.join(o['orbit'])}}} ({o['stabilizer']})" for o in ob["fixed_orbits"]))
    fin = ob.get("final")
    if fin is not None:
        if fin.get("built"):
            robots = "; ".join("(" + ", ".join(p) + ")" for p in fin["configuration"]["robots"])
            out.append(f"a final configuration invariant under that group (rho = {fin['rho']}), "
                       f"checked directly ({fin['check']}): robots at {robots}")
        else:
            out.append(f"symmetric final configuration not built: {fin['reason']}")
    return out


def _agree_line(rep: dict[str, Any]) -> str:
    a = rep["agree"]
    if a is None:
        return ("agree: not compared (the verdict is open or does not rest on a symmetry "
                "argument)")
    return "agree: yes" if a else ("agree: NO -- the thesis's verdict and the obstruction check "
                                  "disagree (a finding)")


def explain_model(key: str, rep: dict[str, Any]) -> str:
    """One paragraph per model: class, verdict with reason and witness, obstruction, agreement."""
    info = MODELS[key]
    thm = ", ".join(rep["theorems"]) or "none"
    lines = [f"[{key}] {info.title} ({info.chapter})",
             f"  class {rep['class']}; thesis verdict: {rep['verdict']} (theorems: {thm})",
             f"  because: {rep['reason']}"]
    lines += [f"  - {s}" for s in _witness_lines(rep["witness"])]
    lines += [f"  - {s}" for s in _obstruction_lines(rep["obstruction"])]
    lines.append(f"  {_agree_line(rep)}")
    return "\n".join(lines)


def summary_table(result: dict[str, Any]) -> str:
    """A compact table: one line per model."""
    head = (f"n = {result['n']}, m = {result['m']}, k = {result['k']} ({result['regime']}); "
            + ", ".join(f"{s} = {v}" for s, v in result["sets"].items()))
    rows = [head, f"{'model':20s} {'class':6s} {'verdict':11s} {'theorems':12s} "
                  f"{'obstruction':12s} agree"]
    for key, rep in result["models"].items():
        rows.append(f"{key:20s} {str(rep['class']):6s} {rep['verdict']:11s} "
                    f"{','.join(rep['theorems']) or '-':12s} "
                    f"{'found' if rep['obstruction']['found'] else 'not found':12s} "
                    f"{'-' if rep['agree'] is None else ('yes' if rep['agree'] else 'NO')}")
    return "\n".join(rows)


def explain_all(result: dict[str, Any]) -> str:
    """The table followed by one explained paragraph per model."""
    return summary_table(result) + "\n\n" + "\n\n".join(
        explain_model(key, rep) for key, rep in result["models"].items())
