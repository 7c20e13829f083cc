"""Run the commands of ``docs/tutorial.md`` and write (or check) their real output.

The tutorial is ordinary Markdown with two kinds of executable blocks:

* a fenced block right after a line ``<!-- file: NAME -->`` is written to ``NAME`` in the
  working folder (the configurations the reader transcribes by hand, a Python script);
* a ``console`` block holds commands (lines starting with ``$ ``) each followed by its output.
  ``kverify ARGS`` runs ``python -m kverify ARGS``; other commands (``ls``) run as they are.

Every command runs in one fresh temporary folder, outside the repository, in order, as a
reader would. ``python docs/build_tutorial.py`` rewrites the outputs in place;
``tests/test_tutorial.py`` runs :func:`check` and fails when an output differs. Run times and
rates are the only thing normalised (``0.066 s`` -> ``<T> s``).
"""

from __future__ import annotations

import os
import re
import shlex
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
TUTORIAL = os.path.join(HERE, "tutorial.md")

_TIME = re.compile(r"\b\d+(?:\.\d+)?(?: ?s\b| states/s| classes/s)")


def normalise(text: str) -> str:
    """Mask wall-clock times (the only part of an output that varies between runs)."""
    return _TIME.sub("<T>", text.rstrip())


def _run(cmd: str, cwd: str) -> str:
    argv = shlex.split(cmd)
    if argv and argv[0] == "kverify":
        argv = [sys.executable, "-m", "kverify"] + argv[1:]
    elif argv and argv[0] == "python":
        argv = [sys.executable] + argv[1:]
    env = dict(os.environ, PYTHONPATH=ROOT, COLUMNS="100", MPLBACKEND="agg")
    env.pop("KVERIFY_ROOT", None)
    r = subprocess.run(argv, cwd=cwd, env=env, capture_output=True, text=True, timeout=600)
    out = r.stdout + r.stderr
    if r.returncode != 0:
        out += f"[exit {r.returncode}]\n"
    return out.rstrip("\n")


def process(text: str, cwd: str) -> tuple[str, list[tuple[str, str, str]]]:
    """Run every block; returns the tutorial with fresh outputs and the
    ``(command, recorded, actual)`` triples."""
    lines = text.split("\n")
    out: list[str] = []
    results: list[tuple[str, str, str]] = []
    i = 0
    pending_file: str | None = None
    while i < len(lines):
        line = lines[i]
        m = re.match(r"<!-- file: (\S+) -->", line)
        if m:
            pending_file = m.group(1)
        if line.startswith("```") and pending_file:
            j = i + 1
            while not lines[j].startswith("```"):
                j += 1
            with open(os.path.join(cwd, pending_file), "w", encoding="utf-8") as fh:
                fh.write("\n".join(lines[i + 1:j]) + "\n")
            out.extend(lines[i:j + 1])
            pending_file, i = None, j + 1
            continue
        if line.startswith("```console"):
            out.append(line)
            j = i + 1
            while not lines[j].startswith("```"):
                if lines[j].startswith("$ "):
                    cmd = lines[j][2:]
                    k = j + 1
                    while not lines[k].startswith("```") and not lines[k].startswith("$ "):
                        k += 1
                    recorded = "\n".join(lines[j + 1:k])
                    actual = _run(cmd, cwd)
                    results.append((cmd, recorded, actual))
                    out.append(lines[j])
                    if actual:
                        out.extend(actual.split("\n"))
                    j = k
                else:
                    j += 1
            out.append(lines[j])
            i = j + 1
            continue
        out.append(line)
        i += 1
    return "\n".join(out), results


def check(path: str = TUTORIAL) -> list[tuple[str, str, str]]:
    """The commands whose output differs from the tutorial (empty when it is current)."""
    with open(path, encoding="utf-8") as fh:
        text = fh.read()
    with tempfile.TemporaryDirectory(prefix="kverify-tutorial-") as d:
        _, results = process(text, d)
    return [(c, r, a) for c, r, a in results if normalise(r) != normalise(a)]


def build(path: str = TUTORIAL) -> int:
    """Rewrite the outputs of ``path``; returns the number of commands run."""
    with open(path, encoding="utf-8") as fh:
        text = fh.read()
    with tempfile.TemporaryDirectory(prefix="kverify-tutorial-") as d:
        new, results = process(text, d)
    with open(path, "w", encoding="utf-8") as fh:
        fh.write(new)
    return len(results)


if __name__ == "__main__":
    print(f"{build()} commands run; outputs written to {TUTORIAL}")
