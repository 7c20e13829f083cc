"""Write the hostile corpus (``configs/``, ``traces/``, ``claims/``) and ``manifest.json``.

Run from the repository root: ``python tests/data/hostile/make_corpus.py``. Every entry of the
manifest names the command line (``argv``; ``{file}`` is the corpus file, ``{cfg}`` a valid
configuration, ``{trace}`` a valid trace, ``{tmp}`` a fresh folder, ``{afile}`` an existing
regular file in it), the expected exit status and a fragment of the one-line message on
stderr. ``kind = "claims"`` entries are read with :func:`kverify.proofs.claims.load_claims`
(expected: an InputError with the fragment). ``tests/test_hostile.py`` runs them all.
The ``expect`` values were checked by hand against what the code does and why.
"""

from __future__ import annotations

import json
import os
import shutil

HERE = os.path.dirname(os.path.abspath(__file__))
ENTRIES: list[dict] = []

VALID = {"k": 1, "fixed": [["-3", "0"], ["3", "0"]], "robots": [["-9", "0"], ["-8", "0"]]}
TRACE_SRC = "counterexamples/trace/one-axis-fsync-s0-6eb5a3571c.trace.json"


def _write(sub: str, name: str, data: bytes | str) -> str:
    path = os.path.join(HERE, sub, name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as fh:
        fh.write(data.encode("utf-8") if isinstance(data, str) else data)
    return f"{sub}/{name}"


def config(name: str, data, exit: int = 2, message: str = "", cmd: str = "show") -> None:
    text = data if isinstance(data, (str, bytes)) else json.dumps(data)
    rel = _write("configs", name, text)
    ENTRIES.append({"id": f"config/{name}", "file": rel, "argv": [cmd, "{file}"],
                    "exit": exit, "message": message})


def number(name: str, value, exit: int = 2, message: str = "", cmd: str = "show",
           where: str = "robots[0][0]") -> None:
    data = json.loads(json.dumps(VALID))
    data["robots"][0][0] = value
    config(f"num-{name}.json", data, exit, message, cmd)
    if exit == 2:
        ENTRIES[-1]["field"] = where


def trace(name: str, mutate, exit: int = 2, message: str = "", extra: list | None = None,
          raw: str | None = None) -> None:
    if raw is None:
        data = json.load(open(TRACE_SRC))
        mutate(data)
        raw = json.dumps(data)
    rel = _write("traces", name, raw)
    ENTRIES.append({"id": f"trace/{name}", "file": rel, "argv": ["replay", "{file}"]
                    + (extra or []), "exit": exit, "message": message})


def claims(name: str, text: str | bytes, message: str) -> None:
    rel = _write("claims", name, text)
    ENTRIES.append({"id": f"claims/{name}", "file": rel, "kind": "claims", "exit": 2,
                    "message": message})


def cli(name: str, argv: list[str], exit: int = 2, message: str = "") -> None:
    ENTRIES.append({"id": f"cli/{name}", "argv": argv, "exit": exit, "message": message})


def build() -> None:
    # -- configuration files: JSON -----------------------------------------------------------
    config("empty.json", "", 2, "malformed JSON")
    config("open-brace.json", "{", 2, "malformed JSON")
    config("array.json", "[]", 2, "expected a JSON object")
    config("null.json", "null", 2, "expected a JSON object")
    config("number.json", "1", 2, "expected a JSON object")
    config("string.json", '"k"', 2, "expected a JSON object")
    config("trailing-comma.json", '{"k": 1, "fixed": [[0, 0]], "robots": [[1, 1]],}', 2,
           "malformed JSON")
    config("nan.json", '{"k": 1, "fixed": [[0, 0]], "robots": [[NaN, 1]]}', 2, "NaN")
    config("infinity.json", '{"k": 1, "fixed": [[0, 0]], "robots": [[Infinity, 1]]}', 2,
           "Infinity")
    config("minus-infinity.json", '{"k": 1, "fixed": [[0, 0]], "robots": [[-Infinity, 1]]}',
           2, "Infinity")
    config("comment.json", '// c\n{"k": 1, "fixed": [[0, 0]], "robots": [[1, 1]]}', 2,
           "malformed JSON")
    config("single-quotes.json", "{'k': 1}", 2, "malformed JSON")
    config("unterminated.json", '{"k": 1, "fixed": [[0, 0]], "robots": [["1', 2,
           "malformed JSON")
    config("binary.bin", bytes(range(256)), 2, "not UTF-8")
    config("latin1.json", '{"name": "caf\xe9", "k": 1}'.encode("latin-1"), 2, "not UTF-8")
    config("bom.json", b"\xef\xbb\xbf" + json.dumps(VALID).encode(), 2, "malformed JSON")
    config("deep-arrays.json", "[" * 100_000 + "]" * 100_000, 2, "nested deeper")
    config("deep-objects.json", '{"a":' * 5000 + "1" + "}" * 5000, 2, "nested deeper")
    config("deep-65.json", json.dumps(dict(VALID, notes=None)).replace(
        '"notes": null', '"notes": ' + "[" * 70 + "]" * 70), 2, "nested deeper than 64")
    config("dup-k.json", '{"k": 1, "k": 2, "fixed": [[0, 0]], "robots": [[1, 1]]}', 2,
           "k: duplicate key")
    config("dup-robots.json", '{"k": 1, "fixed": [[0, 0]], "robots": [[1, 1]], '
                              '"robots": [[2, 2]]}', 2, "robots: duplicate key")
    config("dup-nested.json", '{"k": 1, "fixed": [[0, 0]], "robots": [[1, 1]], '
                              '"name": "a", "notes": "b", "notes": "c"}', 2, "duplicate key")
    # -- configuration files: schema -------------------------------------------------------
    for key in ("k", "fixed", "robots"):
        d = dict(VALID)
        del d[key]
        config(f"missing-{key}.json", d, 2, f"{key}: missing")
    config("unknown-key.json", dict(VALID, colour="red"), 2, "colour: unknown key")
    config("unknown-key-code.json", dict(VALID, algorithm="os:system"), 2,
           "algorithm: unknown key")
    for name, k, msg in [("string", "2", "must be an integer"), ("float", 1.5, "must be an integer"),
                         ("bool", True, "must be an integer"), ("null", None, "must be an integer"),
                         ("zero", 0, "must be at least 1"), ("negative", -3, "must be at least 1"),
                         ("list", [1], "must be an integer"), ("huge", 10 ** 4000, "larger than 10000"),
                         ("big", 10 ** 5, "larger than 10000"),
                         ("huge-negative", -10 ** 3000, "must be at least 1"),
                         ("float-exp", 1e300, "must be an integer")]:
        config(f"k-{name}.json", dict(VALID, k=k), 2, f"k: {msg}")
    config("k-digits-5000.json", '{"k": ' + "9" * 5000 + ', "fixed": [[0, 0]], "robots": '
                                 '[[1, 1]]}', 2, "malformed JSON")
    config("fixed-string.json", dict(VALID, fixed="abc"), 2, "fixed: must be a list")
    config("fixed-dict.json", dict(VALID, fixed={"x": 0}), 2, "fixed: must be a list")
    config("fixed-empty.json", dict(VALID, fixed=[]), 2, "at least one fixed point")
    config("robots-empty.json", dict(VALID, robots=[]), 2, "robots: at least one robot")
    config("robots-empty-simulate.json", dict(VALID, robots=[]), 2,
           "robots: at least one robot", cmd="simulate")
    config("robots-dict.json", dict(VALID, robots={"a": 1}), 2, "robots: must be a list")
    config("point-triple.json", dict(VALID, robots=[[1, 2, 3]]), 2, "robots[0]: must be a pair")
    config("point-single.json", dict(VALID, robots=[[1]]), 2, "robots[0]: must be a pair")
    config("point-string.json", dict(VALID, robots=["1,2"]), 2, "robots[0]: must be a pair")
    config("point-null.json", dict(VALID, robots=[None]), 2, "robots[0]: must be a pair")
    config("point-dict.json", dict(VALID, robots=[{"x": 1, "y": 2}]), 2,
           "robots[0]: must be a pair")
    config("duplicate-robots.json", dict(VALID, robots=[["1", "1"], ["2/2", "1.0"]]), 2,
           "robots[1]: duplicate position")
    config("duplicate-fixed.json", dict(VALID, fixed=[["0", "0"], ["0/5", "-0"]]), 2,
           "fixed[1]: duplicate position")
    config("lights-short.json", dict(VALID, lights=["a"]), 2, "lights: needs one colour")
    config("lights-string.json", dict(VALID, lights="red"), 2, "lights: must be a list")
    config("lights-int.json", dict(VALID, lights=[1, 2]), 2, "lights[0]: must be a nonempty")
    config("lights-empty-colour.json", dict(VALID, lights=["", "a"]), 2, "lights[0]")
    config("lights-huge.json", dict(VALID, lights=["x" * 100_001, "a"]), 2,
           "lights[0]: longer than 100000")
    config("name-int.json", dict(VALID, name=3), 2, "name: must be a string")
    config("notes-list.json", dict(VALID, notes=["a"]), 2, "notes: must be a string")
    config("name-huge.json", dict(VALID, name="n" * 100_001), 2, "name: longer than 100000")
    config("robots-41.json", dict(VALID, robots=[[str(i), "5"] for i in range(41)]), 2,
           "robots: more than 40 points")
    config("fixed-41.json", dict(VALID, fixed=[[str(i), "0"] for i in range(41)]), 2,
           "fixed: more than 40 points")
    config("robots-40.json", dict(VALID, robots=[[str(i), "5"] for i in range(40)]), 0, "")
    config("field-5-radicals.json", dict(VALID, robots=[["sqrt(2)", "sqrt(3)"],
                                                        ["sqrt(5)", "sqrt(7)"]],
                                         fixed=[["sqrt(11)", "0"], ["3", "0"]]), 2,
           "algebraic field too large")
    config("field-6-radicals-symmetry.json", dict(VALID, robots=[["sqrt(2)", "sqrt(3)"],
                                                                 ["sqrt(5)", "sqrt(7)"]],
                                                  fixed=[["sqrt(11)", "0"],
                                                         ["4", "sqrt(13)"]]), 2,
           "algebraic field too large", cmd="symmetry")
    config("field-4-radicals-symmetry.json", dict(VALID, robots=[["sqrt(2)", "sqrt(3)"],
                                                                 ["sqrt(5)", "sqrt(7)"]]), 2,
           "algebraic field too large", cmd="symmetry")
    config("field-3-radicals-symmetry.json", dict(VALID, robots=[["sqrt(2)", "sqrt(3)"],
                                                                 ["sqrt(5)", "sqrt(6)"]]), 0, "",
           cmd="symmetry")
    config("field-nested-twice.json", dict(VALID, robots=[["sqrt(1+sqrt(2))", "1"],
                                                          ["-sqrt(1+sqrt(2))", "1"]]), 0, "",
           cmd="symmetry")
    config("field-nested-4.json", dict(VALID, fixed=[["0", "0"], ["sqrt(1+sqrt(1+sqrt(2)))", "0"]],
                                       robots=[["sqrt(1+sqrt(1+sqrt(2)))/2", "1"],
                                               ["1", "sqrt(3)"]]), 2,
           "algebraic field too large", cmd="classify")
    # -- numbers -----------------------------------------------------------------------------
    for name, value, msg in [
            ("empty", "", "empty number"), ("space", "   ", "empty number"),
            ("word", "abc", "unexpected character"), ("exp", "1e5", "unexpected character"),
            ("hex", "0x10", "unexpected character"), ("underscore", "1_000", "unexpected character"),
            ("double-dot", "1..2", "unexpected '.2' after the number"), ("dot", ".", "malformed number"),
            ("two-dots", "1.2.3", "unexpected '.3' after the number"),
            ("chained-power", "9**9**9**9", "chained powers"),
            ("chained-caret", "2^3^4", "chained powers"),
            ("power-65", "2**65", "exponent 65 larger than 64"),
            ("power-neg-65", "2**-65", "larger than 64"),
            ("power-float", "2**0.5", "exponent must be an integer"),
            ("power-sqrt", "2**sqrt(4)", "exponent must be an integer"),
            ("power-long", "2**00000064", "larger than 64"),
            ("power-bits", "(1" + "0" * 300 + ")**64", "number too large"),
            ("power-bits-alg", "((1" + "0" * 300 + "+sqrt(2))**64)", "number too large"),
            ("self-squaring", "((((2**64)**64)**64)**64)", "number too large"),
            ("sqrt-negative", "sqrt(-1)", "square root of a negative number"),
            ("sqrt-negative-2", "sqrt(2-3)", "square root of a negative number"),
            ("sqrt-neg-alg", "sqrt(1-sqrt(2))", "square root of a negative number"),
            ("div-zero", "1/0", "division by zero"),
            ("div-zero-expr", "1/(1-1)", "division by zero"),
            ("div-zero-alg", "1/(sqrt(2)*sqrt(2)-2)", "division by zero"),
            ("div-zero-nested", "1/(sqrt(3+2*sqrt(2))-1-sqrt(2))", "division by zero"),
            ("zero-neg-power", "0**-1", "division by zero"),
            ("zero-neg-power-2", "(1-1)**-2", "division by zero"),
            ("digits-401", "1" * 401, "more than 400 digits"),
            ("digits-401-frac", "0." + "1" * 401, "more than 400 digits"),
            ("long-2001", "1+" * 1000 + "1", "longer than 2000"),
            ("parens-41", "(" * 41 + "1" + ")" * 41, "nested deeper than 40"),
            ("signs-41", "-" * 41 + "1", "nested deeper than 40"),
            ("sqrt-41", "sqrt(" * 41 + "2" + ")" * 41, "nested deeper than 40"),
            ("degree-16", "sqrt(2)+sqrt(3)+sqrt(5)+sqrt(7)", "algebraic degree too high"),
            ("degree-16-product", "(1+sqrt(2))*(1+sqrt(3))*(1+sqrt(5))*(1+sqrt(7))",
             "algebraic degree too high"),
            ("degree-nested", "sqrt(1+sqrt(1+sqrt(1+sqrt(2))))", "algebraic degree too high"),
            ("degree-4th-roots", "sqrt(sqrt(sqrt(sqrt(2))))", "algebraic degree too high"),
            ("degree-div", "1/(sqrt(2)+sqrt(3)+sqrt(5)+sqrt(7))", "algebraic degree too high"),
            ("unicode-digits", "\u0661\u0662", "unexpected character"),
            ("fullwidth", "\uff11", "unexpected character"),
            ("superscript", "2\u00b2", "unexpected character"),
            ("misspelt-sqrt", "sqr(2)", "unexpected character"),
            ("upper-sqrt", "SQRT(2)", "unexpected character"),
            ("sqrt-no-paren", "sqrt 2", "expected '('"),
            ("sqrt-empty", "sqrt()", "unexpected ')'"),
            ("pi", "pi", "unexpected character"), ("inf", "inf", "unexpected character"),
            ("nan-string", "nan", "unexpected character"),
            ("import", "__import__('os').system('id')", "unexpected character"),
            ("eval", "eval('1')", "unexpected character"),
            ("lambda", "lambda: 0", "unexpected character"),
            ("shell", "$(id)", "unexpected character"),
            ("semicolon", "1;2", "unexpected character"),
            ("comma", "1,2", "unexpected character"),
            ("unbalanced-open", "(1+2", "unexpected end"),
            ("unbalanced-close", "1+2)", "after the number"),
            ("dangling-op", "1+", "unexpected end"), ("only-op", "*", "unexpected '*'"),
            ("double-star-end", "2**", "unexpected end"),
            ("json-float", 0.5, "expected a number string or an integer, got float"),
            ("json-bool", True, "expected a number string or an integer"),
            ("json-null", None, "expected a number string or an integer"),
            ("json-list", [1], "expected a number string or an integer"),
            ("json-int-401", 10 ** 401, "more than 400 digits"),
            ("json-int-4000", 10 ** 4000, "more than 400 digits"),
            ("json-neg-int-500", -10 ** 500, "more than 400 digits")]:
        number(name, value, 2, msg)
    for name, value, msg, cmd in [
            ("degree-16-symmetry", "sqrt(2)+sqrt(3)+sqrt(5)+sqrt(7)", "algebraic degree too high",
             "symmetry"),
            ("degree-16-classify", "sqrt(2)+sqrt(3)+sqrt(5)+sqrt(7)", "algebraic degree too high",
             "classify"),
            ("quad-1.4e11-classify", "140000000000+sqrt(2)", "", "classify"),
            ("10-4000-simulate", 10 ** 4000, "more than 400 digits", "simulate"),
            ("degree-16-view", "sqrt(2)+sqrt(3)+sqrt(5)+sqrt(7)", "algebraic degree too high",
             "view"),
            ("degree-16-plot", "sqrt(2)+sqrt(3)+sqrt(5)+sqrt(7)", "algebraic degree too high",
             "plot")]:
        if cmd == "plot":
            number(name, value, 2, msg, "plot")
            ENTRIES[-1]["argv"] += ["-o", "{tmp}/p.png"]
            continue
        if not msg:
            number(name, value, 0, "", cmd)
            continue
        number(name, value, 2, msg, cmd)
    for name, value, msg in [("fixed-10-4000", 10 ** 4000, "more than 400 digits")]:
        data = json.loads(json.dumps(VALID))
        data["fixed"][1][0] = value
        config(f"num-{name}.json", data, 2, msg, cmd="classify")
        ENTRIES[-1]["field"] = "fixed[1][0]"
    # valid numbers that used to hang (issue 20): answered, exit 0
    for name, value, cmd in [("quad-1.4e11", "140000000000+sqrt(2)", "show"),
                             ("quad-1.4e11-symmetry", "140000000000+sqrt(2)", "symmetry"),
                             ("quad-1e12", "sqrt(2)*10**12", "show"),
                             ("quad-power", "((1+sqrt(2))**64)**64", "show"),
                             ("quad-400-digits", "1" * 400 + "+sqrt(2)/" + "3" * 300, "show"),
                             ("near-degenerate", "665857-470832*sqrt(2)", "show"),
                             ("degree-8", "sqrt(2)+sqrt(3)+sqrt(5)", "symmetry"),
                             ("nested-denestable", "sqrt(3+2*sqrt(2))", "show"),
                             ("sum-999-terms", "+".join(["1"] * 999), "show")]:
        number(name, value, 0, "", cmd)
    # -- traces ------------------------------------------------------------------------------
    for name, alg in [("evilmod", "evilmod:x"), ("this", "this:x"), ("os-system", "os:system"),
                      ("subprocess", "subprocess:run"), ("builtins-eval", "builtins:eval"),
                      ("kverify-main", "kverify.cli:main"), ("dotted", "a.b.c:d"),
                      ("antigravity", "antigravity:fly"), ("relative", "..evil:x"),
                      ("spaces", "evil mod:x"), ("double-colon", "a:b:c")]:
        trace(f"algorithm-{name}.json", lambda d, a=alg: d.update(algorithm=a), 2,
              "never imported" if name not in ("relative", "spaces", "double-colon") else
              "never imported")
    trace("algorithm-unknown.json", lambda d: d.update(algorithm="nope"), 2, "unknown algorithm")
    trace("algorithm-empty.json", lambda d: d.update(algorithm=""), 2, "unknown algorithm")
    trace("algorithm-int.json", lambda d: d.update(algorithm=123), 2, "must be an algorithm key")
    trace("algorithm-null.json", lambda d: d.update(algorithm=None), 2,
          "must be an algorithm key")
    trace("algorithm-list.json", lambda d: d.update(algorithm=["os", "system"]), 2,
          "must be an algorithm key")
    trace("algorithm-mismatch-cli.json", lambda d: d.update(algorithm="evilmod:x"), 2,
          "does not match", extra=["--algorithm", "other:y"])
    trace("format-missing.json", lambda d: d.pop("format"), 2, "not a kverify trace")
    trace("format-wrong.json", lambda d: d.update(format="x"), 2, "not a kverify trace")
    trace("not-object.json", None, 2, "not a kverify trace", raw="[1, 2]")
    trace("deep-nesting.json", None, 2, "nested deeper", raw="[" * 100_000 + "]" * 100_000)
    trace("duplicate-key.json", None, 2, "duplicate key",
          raw=open(TRACE_SRC).read().replace('"seed": 0,', '"seed": 0, "seed": 1,', 1))
    trace("nan.json", None, 2, "NaN",
          raw=open(TRACE_SRC).read().replace('"p_reach": 0.5', '"p_reach": NaN', 1))
    trace("events-dict.json", lambda d: d.update(events={}), 2, "events: must be a list")
    trace("event-string.json", lambda d: d["events"].insert(0, "look"), 2,
          "events[0]: kind must be")
    trace("event-kind.json", lambda d: d["events"][0].update(kind="teleport"), 2,
          "events[0]: kind must be")
    trace("event-robot-str.json", lambda d: d["events"][0].update(robot="0"), 2,
          "events[0].robot: must be an integer")
    trace("event-robot-bool.json", lambda d: d["events"][0].update(robot=True), 2,
          "events[0].robot: must be an integer")
    trace("event-choice-str.json", lambda d: d["events"][0].update(choice="0"), 2,
          "events[0].choice: must be an integer")
    trace("event-frame-null.json", lambda d: d["events"][0].update(frame=None), 2,
          "events[0].frame")
    trace("event-frame-scale-zero.json", lambda d: d["events"][0]["frame"].update(scale="0"),
          2, "events[0].frame")
    trace("event-frame-scale-huge.json",
          lambda d: d["events"][0]["frame"].update(scale="9" * 401), 2, "events[0].frame")

    def move(i: int):
        return lambda d, v=None: None

    def set_frac(value):
        def f(d):
            for ev in d["events"]:
                if ev["kind"] == "move":
                    ev["frac"] = value
                    return
        return f

    squarings = {"dag": [["sqrt", "2"], ["add", 0, "1"]] + [["mul", i, i] for i in range(1, 41)]}
    trace("frac-40-squarings.json", set_frac(squarings), 2, "dag number too large")
    trace("frac-rational-squarings.json",
          set_frac({"dag": [["add", "2", "0"]] + [["mul", i, i] for i in range(40)]}), 2,
          "dag number too large")
    trace("frac-div-zero.json", set_frac({"dag": [["div", "1", "0"]]}), 2, "division by zero")
    trace("frac-div-zero-alg.json", set_frac({"dag": [["sqrt", "3"], ["mul", 0, 0],
                                                      ["sub", 1, "3"], ["div", "1", 2]]}), 2,
          "division by zero")
    trace("frac-sqrt-neg.json", set_frac({"dag": [["sqrt", "-1"]]}), 2, "square root of a negative")
    trace("frac-dag-empty.json", set_frac({"dag": []}), 2, "bad number")
    trace("frac-dag-op.json", set_frac({"dag": [["pow", "2", "3"]]}), 2, "bad dag node")
    trace("frac-dag-forward.json", set_frac({"dag": [["add", 5, "1"]]}), 2, "not an earlier node")
    trace("frac-dag-self.json", set_frac({"dag": [["add", 0, "1"]]}), 2, "not an earlier node")
    trace("frac-dag-negative-index.json", set_frac({"dag": [["sqrt", "2"], ["add", -1, 0]]}), 2,
          "not an earlier node")
    trace("frac-dag-bool.json", set_frac({"dag": [["sqrt", "2"], ["add", True, 0]]}), 2,
          "earlier node's index")
    trace("frac-dag-arity.json", set_frac({"dag": [["add", "1"]]}), 2, "two operands")
    trace("frac-dag-neg-arity.json", set_frac({"dag": [["neg", "1", "2"]]}), 2, "one operand")
    trace("frac-dag-extra-key.json", set_frac({"dag": [["sqrt", "2"]], "eval": "x"}), 2,
          "bad number")
    trace("frac-dag-many-nodes.json",
          set_frac({"dag": [["sqrt", "2"]] + [["add", i, "1"] for i in range(20_001)]}), 2,
          "more than 20000 nodes")
    # MAX_TRACE_RADICALS + 1 = 7 independent square roots
    trace("frac-dag-degree.json", set_frac({"dag": [["sqrt", str(p)] for p in
                                                    (2, 3, 5, 7, 11, 13, 17)]
                                            + [["add", 0, 1]]
                                            + [["add", 6 + i, 1 + i] for i in range(1, 6)]}),
          2, "too high a degree")
    trace("frac-div-zero-string.json", set_frac("1/0"), 2, "division by zero")
    trace("frac-word.json", set_frac("abc"), 2, "unexpected character")
    trace("frac-int-401.json", set_frac(10 ** 401), 2, "bad number")
    trace("frac-list.json", set_frac([1, 2]), 2, "bad number")
    trace("delta-zero.json", lambda d: d.update(delta="0"), 2, "delta: must be a positive")
    trace("delta-negative.json", lambda d: d.update(delta="-1/10"), 2, "delta: must be a positive")
    trace("delta-irrational.json", lambda d: d.update(delta="sqrt(2)"), 2, "delta: must be")
    trace("delta-word.json", lambda d: d.update(delta="abc"), 2, "delta: unexpected character")
    trace("delta-null.json", lambda d: d.update(delta=None), 2, "delta: expected a number")
    trace("scheduler.json", lambda d: d.update(scheduler="warp"), 2, "scheduler: must be one of")
    trace("config-missing.json", lambda d: d.pop("config"), 2, "expected a JSON object")
    trace("config-empty-robots.json", lambda d: d["config"].update(robots=[]), 2,
          "robots: at least one robot")
    trace("config-bad-number.json", lambda d: d["config"]["robots"][0].__setitem__(0, "1/0"), 2,
          "division by zero")
    trace("config-degree.json", lambda d: d["config"]["robots"][0].__setitem__(
        0, "sqrt(2)+sqrt(3)+sqrt(5)+sqrt(7)"), 2, "algebraic degree too high")
    trace("config-k-huge.json", lambda d: d["config"].update(k=10 ** 4000), 2, "k: larger than")
    trace("model-string.json", lambda d: d.update(model="x"), 2, "model: unknown model 'x'")
    trace("model-agreement.json", lambda d: d["model"].update(agreement=5), 2,
          "model: no model of the thesis has")
    trace("model-fat.json", lambda d: d["model"].update(fat="yes"), 2,
          "model: no model of the thesis has")
    trace("model-extra.json", lambda d: d["model"].update(extra=1), 2, "model: unknown key")
    trace("config-field.json", lambda d: d["config"].update(
        robots=[["sqrt(2)", "sqrt(3)"], ["sqrt(5)", "sqrt(7)"]]), 2, "algebraic field too large")
    trace("config-41-robots.json", lambda d: d["config"].update(
        robots=[[str(i), "1"] for i in range(41)]), 2, "more than 40 points")
    trace("events-empty.json", lambda d: d.update(events=[]), 1, "")
    trace("dest-changed.json", lambda d: d["events"][1].update(dest=["-5", "0"]), 1, "")
    trace("start-bad-number.json", lambda d: d["events"][1].update(start=["1/0", "0"]), 2,
          "division by zero")
    trace("dest-not-pair.json", lambda d: d["events"][1].update(dest="x"), 2,
          "must be a pair of numbers")
    trace("valid.json", lambda d: None, 0, "")
    # -- claims files ------------------------------------------------------------------------
    claims("malformed.toml", "[[claim]\nid = ", "malformed TOML")
    claims("no-claims.toml", "title = 'x'\n", "expected [[claim]] tables")
    claims("claim-not-table.toml", "claim = 3\n", "expected [[claim]] tables")
    claims("missing-id.toml", "[[claim]]\ntitle = 't'\nstatement = 's'\n",
           "claim[0].id: missing")
    claims("empty-id.toml", "[[claim]]\nid = ''\ntitle = 't'\nstatement = 's'\n",
           "claim[0].id: missing")
    claims("duplicate-id.toml", "[[claim]]\nid = 'a'\ntitle = 't'\nstatement = 's'\n" * 2,
           "duplicate id")
    claims("chapter-string.toml", "[[claim]]\nid = 'a'\ntitle = 't'\nstatement = 's'\n"
                                  "chapter = 'three'\n", "claim[0].chapter: expected int")
    claims("chapter-bool.toml", "[[claim]]\nid = 'a'\ntitle = 't'\nstatement = 's'\n"
                                "chapter = true\n", "claim[0].chapter: expected int")
    claims("checks-string.toml", "[[claim]]\nid = 'a'\ntitle = 't'\nstatement = 's'\n"
                                 "checks = 'all'\n", "claim[0].checks: expected list")
    claims("binary.toml", bytes(range(256)), "not UTF-8")
    claims("duplicate-key.toml", "[[claim]]\nid = 'a'\nid = 'b'\ntitle = 't'\nstatement = 's'\n",
           "malformed TOML")
    claims("deep.toml", "x = " + "[" * 10_000 + "]" * 10_000 + "\n", "TOML")
    # -- command lines -----------------------------------------------------------------------
    cli("unknown-command", ["frobnicate"], 2, "invalid choice")
    cli("show-no-file", ["show"], 2, "required")
    cli("show-missing-file", ["show", "{tmp}/nope.json"], 2, "cannot read")
    cli("show-directory", ["show", "{tmp}"], 2, "is a directory")
    cli("show-dev-zero", ["show", "/dev/zero"], 2, "not a regular file")
    cli("show-dev-null", ["show", "/dev/null"], 2, "not a regular file")
    cli("show-fifo", ["show", "{fifo}"], 2, "not a regular file")
    cli("show-zero-link", ["show", "{zerolink}"], 2, "not a regular file")
    cli("show-sparse-21MB", ["show", "{bigfile}"], 2, "larger than 20000000 bytes")
    cli("show-points-1e5", ["show", "{points1e5}"], 2, "more than 40 points")
    cli("classify-robots-1e5", ["classify", "{robots1e5}"], 2, "more than 40 points")
    cli("classify-bad-model", ["classify", "{cfg}", "--model", "nope"], 2, "nope")
    cli("replay-dev-zero", ["replay", "/dev/zero"], 2, "not a regular file")
    cli("replay-fifo", ["replay", "{fifo}"], 2, "not a regular file")
    cli("replay-plugin-mismatch", ["replay", "{trace}", "--algorithm", "evilmod:x"], 2,
        "does not match")
    cli("replay-plot-ext", ["replay", "{trace}", "--plot", "{tmp}/x.xyz"], 2, "must end in")
    cli("replay-animate-dir", ["replay", "{trace}", "--animate", "{tmp}"], 2, "must end in")
    cli("check-no-algorithm", ["check", "{cfg}"], 2, "--algorithm")
    cli("check-bad-algorithm", ["check", "{cfg}", "--algorithm", "nope"], 2, "unknown algorithm")
    cli("check-no-config", ["check", "--algorithm", "one-axis"], 2, "CONFIG")
    cli("check-delta-zero", ["check", "{cfg}", "--algorithm", "one-axis", "--delta", "0",
                             "--no-write"], 2, "--delta: must be a positive")
    cli("check-delta-word", ["check", "{cfg}", "--algorithm", "one-axis", "--delta", "abc",
                             "--no-write"], 2, "--delta")
    cli("check-delta-sqrt", ["check", "{cfg}", "--algorithm", "one-axis", "--delta",
                             "sqrt(2)", "--no-write"], 2, "must be a positive rational")
    cli("check-delta-power", ["check", "{cfg}", "--algorithm", "one-axis", "--delta",
                              "9**9**9**9", "--no-write"], 2, "chained powers")
    cli("check-depth-negative", ["check", "{cfg}", "--algorithm", "one-axis", "--depth", "-1"],
        2, "must be >= 0")
    cli("check-depth-huge", ["check", "{cfg}", "--algorithm", "one-axis", "--depth", "9" * 5000],
        2, "not a small integer")
    cli("check-max-states-word", ["check", "{cfg}", "--algorithm", "one-axis", "--max-states",
                                  "many"], 2, "not an integer")
    cli("check-timeout-zero", ["check", "{cfg}", "--algorithm", "one-axis", "--timeout", "0"],
        2, "must be positive")
    cli("check-timeout-nan", ["check", "{cfg}", "--algorithm", "one-axis", "--timeout", "nan"],
        2, "must be positive")
    cli("check-jobs-1000", ["check", "--enumerate", "--grid", "2", "--robots", "1", "--fixed",
                            "1", "--k", "1", "--algorithm", "one-axis", "--jobs", "1000"], 2,
        "at most 64 worker processes")
    cli("check-jobs-negative", ["check", "{cfg}", "--algorithm", "one-axis", "--jobs", "-1"], 2,
        "must be >= 0")
    cli("check-enumerate-no-grid", ["check", "--enumerate", "--algorithm", "one-axis"], 2,
        "--grid: required")
    cli("check-out-is-file", ["check", "{cfg}", "--algorithm", "one-axis", "--out", "{afile}"],
        2, "is a file, not a folder")
    cli("check-out-read-only", ["check", "{cfg}", "--algorithm", "one-axis", "--out",
                                "/proc/kverify-hostile/out"], 2, "cannot write")
    cli("check-save-is-dir", ["check", "{cfg}", "--algorithm", "one-axis", "--no-write",
                              "--save", "{tmp}"], 2, "is a directory")
    cli("check-save-read-only", ["check", "{cfg}", "--algorithm", "one-axis", "--no-write",
                                 "--save", "/proc/kverify-hostile.json"], 2, "cannot write")
    cli("check-checkpoint-dir", ["check", "{cfg}", "--algorithm", "one-axis", "--no-write",
                                 "--checkpoint", "{tmp}"], 2, "is a directory")
    cli("check-resume-nothing", ["check", "{cfg}", "--algorithm", "one-axis", "--no-write",
                                 "--checkpoint", "{tmp}/none.ckpt", "--resume"], 2,
        "no checkpoint to resume from")
    cli("check-resume-no-checkpoint", ["check", "{cfg}", "--algorithm", "one-axis", "--no-write",
                                       "--no-checkpoint", "--resume"], 2, "needs a checkpoint")
    cli("check-resume-foreign", ["check", "{cfg}", "--algorithm", "one-axis", "--no-write",
                                 "--checkpoint", "{afile}", "--resume"], 2,
        "not a kverify check checkpoint")
    cli("check-resume-evil-pickle", ["check", "{cfg}", "--algorithm", "one-axis", "--no-write",
                                     "--checkpoint", "{evilckpt}", "--resume"], 2,
        "another instance")
    cli("simulate-trace-dir", ["simulate", "{cfg}", "--trace", "{tmp}"], 2, "is a directory")
    cli("simulate-trace-read-only", ["simulate", "{cfg}", "--trace", "/proc/x/t.json"], 2,
        "cannot write")
    cli("simulate-trace-parent-file", ["simulate", "{cfg}", "--trace", "{afile}/t.json"], 2,
        "is a file, not a folder")
    cli("simulate-plot-ext", ["simulate", "{cfg}", "--plot", "{tmp}/x.xyz"], 2, "must end in")
    cli("simulate-animate-ext", ["simulate", "{cfg}", "--animate", "{tmp}/x.png"], 2,
        "must end in .gif")
    cli("simulate-delta-zero-div", ["simulate", "{cfg}", "--delta", "1/0"], 2, "division by zero")
    cli("simulate-max-events", ["simulate", "{cfg}", "--max-events", "1000000000"], 2,
        "at most 1000000 events")
    cli("simulate-seed-word", ["simulate", "{cfg}", "--seed", "abc"], 2, "invalid int value")
    cli("simulate-scheduler", ["simulate", "{cfg}", "--scheduler", "warp"], 2, "invalid choice")
    cli("simulate-plugin-missing", ["simulate", "{cfg}", "--algorithm", "no_such_mod_xyz:f"], 2,
        "cannot import")
    cli("simulate-plugin-bad-name", ["simulate", "{cfg}", "--algorithm", "a b:c"], 2,
        "plug-in must be package.module:function")
    cli("plot-ext", ["plot", "{cfg}", "-o", "{tmp}/x.xyz"], 2, "must end in .png or .svg")
    cli("plot-dir", ["plot", "{cfg}", "-o", "{tmp}/d.png/"], 2, "")
    cli("plot-read-only", ["plot", "{cfg}", "-o", "/proc/kverify-x.png"], 2, "cannot write")
    cli("plot-no-output", ["plot", "{cfg}"], 2, "required")
    cli("enumerate-grid-huge", ["enumerate", "--grid", "1000", "--robots", "2", "--fixed", "1",
                                "--k", "1", "--out", "{tmp}/e"], 2, "grid: at most 64")
    cli("enumerate-jobs-1000", ["enumerate", "--grid", "2", "--robots", "1", "--fixed", "1",
                                "--k", "1", "--jobs", "1000"], 2, "at most 64 worker processes")
    cli("enumerate-out-file", ["enumerate", "--grid", "2", "--robots", "1", "--fixed", "1",
                               "--k", "1", "--out", "{afile}", "--no-classify"], 2,
        "is a file, not a folder")
    cli("enumerate-findings-file", ["enumerate", "--grid", "2", "--robots", "1", "--fixed", "1",
                                    "--k", "1", "--out", "{tmp}/e2", "--findings", "{afile}"], 2,
        "is a file, not a folder")
    cli("search-unknown-claim", ["search", "--claim", "thm-9.9.9", "--no-save"], 2, "thm-9.9.9")
    cli("view-missing", ["view", "{tmp}/none.json"], 2, "cannot read")
    cli("symmetry-dev-zero", ["symmetry", "/dev/zero"], 2, "not a regular file")


def main() -> None:
    for sub in ("configs", "traces", "claims"):
        shutil.rmtree(os.path.join(HERE, sub), ignore_errors=True)
    build()
    ids = [e["id"] for e in ENTRIES]
    assert len(ids) == len(set(ids)), "duplicate ids"
    with open(os.path.join(HERE, "manifest.json"), "w", encoding="utf-8") as fh:
        json.dump({"about": "hostile inputs and their expected outcome (tests/test_hostile.py)",
                   "entries": ENTRIES}, fh, indent=1)
        fh.write("\n")
    files = sum(1 for e in ENTRIES if "file" in e)
    print(f"{len(ENTRIES)} entries, {files} files")


if __name__ == "__main__":
    main()
