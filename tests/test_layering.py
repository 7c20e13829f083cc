"""Layers import downward only: numbers -> geometry -> symmetry -> models/classify -> algorithms
-> engine -> check -> enumerate/search -> cli (docs/architecture.md)."""

from __future__ import annotations

import ast
import os

ROOT = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "kverify")

LAYERS = {
    "errors": 0, "readings": 0, "numbers": 0, "util": 0, "_version": 0, "limits": 0,
    "vocabulary": 0,
    "geometry": 1, "configuration": 1, "fileformat": 1, "summary": 1,
    "symmetry": 2,
    "models": 3, "classify": 3,
    "algorithms": 4,
    "engine": 5,
    "check": 6,
    "enumerate": 7, "search": 7, "strategies": 7, "proofs": 7, "plot": 7,
    "cli": 8, "api": 8,
    "__init__": 0, "__main__": 8,
}


def _imports(path: str, package: list[str]):
    tree = ast.parse(open(path, encoding="utf-8").read(), path)
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                parts = a.name.split(".")
                if parts[0] == "kverify" and len(parts) > 1:
                    yield parts[1], node.lineno
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[: len(package) - node.level + 1]
                mod = (node.module or "").split(".") if node.module else []
                full = base + mod
                if full:
                    yield full[0], node.lineno
                else:  # "from . import x" at the top package
                    for a in node.names:
                        yield a.name, node.lineno
            elif node.module and node.module.split(".")[0] == "kverify":
                parts = node.module.split(".")
                if len(parts) > 1:
                    yield parts[1], node.lineno
                else:
                    for a in node.names:
                        yield a.name, node.lineno


def test_layers_import_downward_only():
    problems = []
    for dirpath, _, files in os.walk(ROOT):
        for f in files:
            if not f.endswith(".py"):
                continue
            path = os.path.join(dirpath, f)
            rel = os.path.relpath(path, ROOT).replace(os.sep, "/")
            parts = rel[:-3].split("/")
            top = parts[0]
            assert top in LAYERS, f"module {rel} has no layer: add it to LAYERS and the docs"
            own = LAYERS[top]
            package = parts[:-1]  # the package the module lives in, relative to kverify
            for target, line in _imports(path, package):
                if target == "__version__":
                    continue
                level = LAYERS.get(target)
                if level is None:
                    continue
                if level > own:
                    problems.append(f"{rel}:{line} imports kverify.{target} "
                                    f"(layer {level}) from layer {own}")
    assert not problems, "\n".join(problems)


def test_the_layering_test_catches_violations(tmp_path):
    bad = tmp_path / "x.py"
    bad.write_text("from ..engine import run\nfrom kverify.cli import main\nfrom .check import x\n")
    found = list(_imports(str(bad), ["numbers"]))
    assert ("engine", 1) in found and ("cli", 2) in found
    assert list(_imports(str(bad), []))[2] == ("check", 3)  # a top-level module's sibling
