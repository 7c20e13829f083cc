"""Hostile inputs (issue 20): every one gets an answer or a one-line exit 2, never a traceback,
never a hang, and nothing named inside a file is imported.

The corpus ``tests/data/hostile/`` (written by its ``make_corpus.py``) lists each hostile file
or command line with its expected exit status and a fragment of the one-line message. Entries
run in-process through :func:`kverify.cli.main`. The work is bounded by counts: the number of
exact sign decisions (``kverify.numbers.STATS``) of every refused input is asserted small. An
alarm is armed only as a hang guard (a guard, not an assertion on speed).
"""

from __future__ import annotations

import io
import json
import os
import pickle
import signal
import sys
from contextlib import redirect_stderr, redirect_stdout

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from kverify import limits
from kverify.cli import main
from kverify.errors import InputError, NumberError
from kverify.numbers import STATS, parse_number

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CORPUS = os.path.join(ROOT, "tests", "data", "hostile")
MANIFEST = json.load(open(os.path.join(CORPUS, "manifest.json"), encoding="utf-8"))["entries"]
CFG = os.path.join(ROOT, "examples", "two-fixed-points.json")
TRACE = os.path.join(ROOT, "counterexamples", "trace", "one-axis-fsync-s0-6eb5a3571c.trace.json")
HANG_GUARD_SECONDS = 300  # only a guard against a hang; never an assertion on speed
MAX_EXACT_SIGNS_REFUSED = 20  # exact (qqbar) sign decisions allowed before a refusal


class _Hang(BaseException):
    pass


def _alarm(signum, frame):  # noqa: ANN001
    raise _Hang()


def run_cli(argv: list[str]) -> tuple[int, str, str, dict]:
    """Run the CLI in-process: (exit status, stdout, stderr, sign-decision counters used)."""
    out, err = io.StringIO(), io.StringIO()
    before = dict(STATS)
    old = signal.signal(signal.SIGALRM, _alarm)
    signal.alarm(HANG_GUARD_SECONDS)
    try:
        with redirect_stdout(out), redirect_stderr(err):
            try:
                code = main(argv)
            except SystemExit as e:  # argparse --help
                code = int(e.code or 0)
    except _Hang:
        pytest.fail(f"hang guard fired: {argv}")
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)
    used = {k: STATS[k] - before.get(k, 0) for k in STATS}
    return code, out.getvalue(), err.getvalue(), used


@pytest.fixture(scope="module")
def places(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("hostile")
    afile = tmp / "afile.txt"
    afile.write_text("not a folder\n")
    fifo = tmp / "fifo.json"
    os.mkfifo(fifo)
    zerolink = tmp / "zero.json"
    os.symlink("/dev/zero", zerolink)
    big = tmp / "big.json"
    with open(big, "wb") as fh:
        fh.truncate(limits.MAX_FILE_BYTES + 1_000_000)  # sparse: no disk used
    pts = [[str(i), "0"] for i in range(100_000)]
    p1 = tmp / "points1e5.json"
    p1.write_text(json.dumps({"k": 1, "fixed": pts, "robots": [["0", "1"]]}))
    r1 = tmp / "robots1e5.json"
    r1.write_text(json.dumps({"k": 1, "fixed": [["0", "-1"]], "robots": pts}))
    evil = tmp / "evil.ckpt"
    evil.write_bytes(b'{"format": "kverify-check-checkpoint/1", "fingerprint": "x"}\n'
                     + pickle.dumps(_Evil()))
    return {"tmp": str(tmp), "afile": str(afile), "fifo": str(fifo), "zerolink": str(zerolink),
            "bigfile": str(big), "points1e5": str(p1), "robots1e5": str(r1),
            "evilckpt": str(evil), "cfg": CFG, "trace": TRACE}


class _Evil:
    def __reduce__(self):
        return (os.system, ("touch /tmp/kverify-hostile-pwned",))


def _argv(entry: dict, places: dict) -> list[str]:
    subst = dict(places, file=os.path.join(CORPUS, entry["file"]) if "file" in entry else "")
    return [a.format(**subst) for a in entry["argv"]]


def test_corpus_is_large_enough():
    files = [e for e in MANIFEST if "file" in e]
    assert len(files) >= 150 and len([e for e in MANIFEST if "file" not in e]) >= 50
    for e in files:
        assert os.path.exists(os.path.join(CORPUS, e["file"])), e["id"]


@pytest.mark.parametrize("entry", [e for e in MANIFEST if e.get("kind") != "claims"],
                         ids=lambda e: e["id"])
def test_corpus_entry(entry, places, monkeypatch, tmp_path):
    monkeypatch.chdir(tmp_path)  # nothing a run might write lands in the repository
    argv = _argv(entry, places)
    code, out, err, used = run_cli(argv)
    assert "Traceback" not in err and "Traceback" not in out, err
    assert code == entry["exit"], (argv, code, err[-500:])
    if code == 2:
        lines = err.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("error: "), err
        assert entry["message"] in lines[0], (entry["message"], lines[0])
        if "field" in entry:
            assert f": {entry['field']}: " in lines[0], (entry["field"], lines[0])
        assert len(lines[0]) <= 600
        assert used["exact"] <= MAX_EXACT_SIGNS_REFUSED, used
    assert "internal error" not in err
    assert not os.path.exists("/tmp/kverify-hostile-pwned")


@pytest.mark.parametrize("entry", [e for e in MANIFEST if e.get("kind") == "claims"],
                         ids=lambda e: e["id"])
def test_corpus_claims_file(entry):
    from kverify.proofs.claims import load_claims

    with pytest.raises(InputError) as info:
        load_claims(os.path.join(CORPUS, entry["file"]))
    text = str(info.value)
    assert entry["message"] in text and "\n" not in text


@pytest.mark.parametrize("path", ["/dev/zero", "fifo", "zerolink", "tmp"])
def test_claims_file_bounded_read(path, places):
    from kverify.proofs.claims import load_claims

    with pytest.raises(InputError):
        load_claims(places.get(path, path))


# -- security: a trace naming a module imports nothing ----------------------------------------
@pytest.mark.parametrize("algorithm", ["evilmod:x", "this:x", "os:system", "antigravity:fly",
                                       "evilpkg.sub:run"])
def test_trace_naming_a_module_imports_nothing(algorithm, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    marker = tmp_path / "imported"
    (tmp_path / "evilmod.py").write_text(f"open({str(marker)!r}, 'w').write('x')\n"
                                         f"def x(s):\n    return None\n")
    (tmp_path / "evilpkg").mkdir()
    (tmp_path / "evilpkg" / "__init__.py").write_text(f"open({str(marker)!r}, 'w').write('x')\n")
    trace = json.load(open(TRACE))
    trace["algorithm"] = algorithm
    path = tmp_path / "t.json"
    path.write_text(json.dumps(trace))
    mod = algorithm.split(":")[0].split(".")[0]
    was_loaded = mod in sys.modules
    path_before = list(sys.path)
    code, _, err, _ = run_cli(["replay", str(path)])
    assert code == 2 and "never imported" in err and len(err.strip().splitlines()) == 1
    assert not marker.exists()
    assert was_loaded or mod not in sys.modules
    assert sys.path == path_before  # the working folder was not put on sys.path


def test_trace_plugin_runs_only_when_named_on_the_command_line(tmp_path, monkeypatch):
    monkeypatch.chdir(ROOT)
    from kverify.engine.simulation import simulate
    from kverify.fileformat import load

    plugin = "examples.plugins.nearest_circle:go_to_nearest_circle"
    t = simulate(load(CFG), plugin, seed=1, max_events=30).trace
    path = tmp_path / "p.json"
    path.write_text(json.dumps(t))
    code, _, err, _ = run_cli(["replay", str(path)])
    assert code == 2 and "never imported" in err
    code, out, err, _ = run_cli(["replay", str(path), "--algorithm", plugin])
    assert code in (0, 1) and "error" not in err, err


def test_safe_unpickler_refuses_code(tmp_path):
    from kverify.check.checkpoint import load_checkpoint

    path = tmp_path / "c.ckpt"
    header = b'{"format": "kverify-check-checkpoint/1", "fingerprint": "fp"}\n'
    for evil in (_Evil(), {"run": "reduced", "x": _Evil()}):
        path.write_bytes(header + pickle.dumps(evil))
        with pytest.raises(InputError, match="refused to load posix.system|refused to load os"):
            load_checkpoint(str(path), "fp")
    assert not os.path.exists("/tmp/kverify-hostile-pwned")
    path.write_bytes(header + b"garbage")
    with pytest.raises(InputError, match="corrupted checkpoint"):
        load_checkpoint(str(path), "fp")


# -- the limits admit every legitimate instance ------------------------------------------------
def _legit_configs():
    import glob

    for f in sorted(glob.glob(os.path.join(ROOT, "examples", "**", "*.json"), recursive=True)
                    + glob.glob(os.path.join(ROOT, "counterexamples", "**", "*.json"),
                                recursive=True)):
        d = json.load(open(f))
        if isinstance(d, dict) and "robots" in d and "fixed" in d:
            yield f, d
        elif isinstance(d, dict) and isinstance(d.get("config"), dict):
            yield f, d["config"]


def test_every_shipped_instance_is_within_the_limits():
    from kverify.engine import load_trace
    from kverify.fileformat import from_dict

    n = 0
    for f, d in _legit_configs():
        from_dict(d, f)
        n += 1
    assert n >= 30
    import glob

    for f in glob.glob(os.path.join(ROOT, "counterexamples", "**", "*.trace.json"),
                       recursive=True):
        load_trace(f)


def test_worked_examples_are_within_the_limits():
    from kverify.proofs.examples import _config, load_examples

    limit_words = ("more than", "larger than", "degree", "digits", "field too large", "nested",
                   "longer than")
    n = 0
    for ex in load_examples():
        try:
            n += _config(ex) is not None
        except InputError as e:  # a malformed worked example is not a limit refusing it
            assert not any(w in e.problem for w in limit_words), e
    assert n >= 10


# -- hypothesis: random hostile configurations and number strings ----------------------------
_TOKENS = ["1", "2", "0", "9" * 30, "3/7", ".5", "+", "-", "*", "/", "**", "^", "(", ")",
           "sqrt(", "sqrt", " ", "64", "65", "-1", "1/0", "x", "e", ",", "2**64", "((", "))"]


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.sampled_from(_TOKENS), min_size=1, max_size=40))
def test_number_strings_parse_or_refuse(tokens):
    from kverify.numbers.bounds import height, radicals

    text = "".join(tokens)
    before = STATS["exact"]
    try:
        x = parse_number(text)
    except NumberError as e:
        assert "\n" not in str(e)
    else:
        assert height(x) <= limits.MAX_BITS * 2 and radicals(x) <= limits.MAX_RADICALS
    assert STATS["exact"] - before <= 10


_JSON = st.recursive(st.none() | st.booleans() | st.integers() | st.floats(allow_nan=False)
                     | st.text(max_size=20) | st.sampled_from(["sqrt(2)", "1/0", "9**9**9",
                                                               "sqrt(-1)", "1e9"]),
                     lambda inner: st.lists(inner, max_size=4)
                     | st.dictionaries(st.text(max_size=6), inner, max_size=4), max_leaves=12)


@settings(max_examples=60, deadline=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(st.sampled_from(["k", "fixed", "robots", "lights", "name", "extra", "fixed0",
                        "robots0"]), _JSON)
def test_mutated_configurations_answer_or_refuse(tmp_path, field, value):
    d = json.load(open(CFG))
    if field in ("fixed0", "robots0"):
        d[field[:-1]][0] = value
    else:
        d[field] = value
    path = tmp_path / "m.json"
    path.write_text(json.dumps(d))
    code, out, err, used = run_cli(["show", str(path)])
    assert "Traceback" not in err and "internal error" not in err, err
    assert code in (0, 2), err
    if code == 2:
        assert len(err.strip().splitlines()) == 1 and err.startswith("error: ")
        assert used["exact"] <= MAX_EXACT_SIGNS_REFUSED


def test_plot_refuses_a_bad_output_before_matplotlib_loads(tmp_path):
    import subprocess

    code = ("import sys; from kverify.cli import main; "
            f"r = main(['plot', {CFG!r}, '-o', {str(tmp_path / 'x.xyz')!r}]); "
            "print(r, 'matplotlib' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         env=dict(os.environ, PYTHONPATH=ROOT), timeout=HANG_GUARD_SECONDS)
    assert out.stdout.split() == ["2", "False"], out.stderr
    assert "must end in .png or .svg" in out.stderr and len(out.stderr.splitlines()) == 1
