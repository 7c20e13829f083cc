"""The module graph of kverify: no circle between modules or between the packages of a layer,
and no private name imported across modules (docs/architecture.md)."""

from __future__ import annotations

import ast
import os

ROOT = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "kverify")


def _module_name(path: str, root: str = ROOT) -> str:
    rel = os.path.relpath(path, os.path.dirname(root))[:-3].replace(os.sep, ".")
    return rel[: -len(".__init__")] if rel.endswith(".__init__") else rel


def _modules(root: str = ROOT) -> dict[str, str]:
    out = {}
    for dirpath, _, files in os.walk(root):
        for f in files:
            if f.endswith(".py"):
                path = os.path.join(dirpath, f)
                out[_module_name(path, root)] = path
    return out


def _edges(mods: dict[str, str]):
    """(importer, imported module, names, line) for every ``kverify`` import, wherever it stands
    (top level or inside a function: an import inside a function is still an arrow)."""
    for mod, path in mods.items():
        tree = ast.parse(open(path, encoding="utf-8").read(), path)
        is_pkg = path.endswith("__init__.py")
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom):
                if node.level:
                    base = mod.split(".") if is_pkg else mod.split(".")[:-1]
                    base = base[: len(base) - node.level + 1]
                    target = ".".join(base + ([node.module] if node.module else []))
                else:
                    target = node.module or ""
                if target.split(".")[0] != "kverify":
                    continue
                for a in node.names:
                    sub = f"{target}.{a.name}"
                    if sub in mods:      # "from . import x": the module x
                        yield mod, sub, (), node.lineno
                    else:
                        yield mod, target, (a.name,), node.lineno
            elif isinstance(node, ast.Import):
                for a in node.names:
                    if a.name.split(".")[0] == "kverify":
                        yield mod, a.name, (), node.lineno


def _circles(mods: dict[str, str]) -> list[list[str]]:
    """Strongly connected sets of modules (Tarjan), a package's ``__init__`` re-exports excluded
    (a package importing its own submodules to re-export them is its face, not a circle)."""
    graph: dict[str, set[str]] = {m: set() for m in mods}
    for a, b, _, _ in _edges(mods):
        if b in mods and b != a and not b.startswith(a + "."):
            graph[a].add(b)
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    out: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def _is_package(mod: str, mods: dict[str, str]) -> bool:
    return mods.get(mod, "").endswith("__init__.py")


def test_no_circle_between_modules():
    mods = _modules()
    circles = _circles(mods)
    assert not circles, "import circles: " + "; ".join(" <-> ".join(c) for c in circles)
    # and none between the packages of one layer (search <-> proofs was one)
    pkg_graph: dict[str, set[str]] = {}
    for a, b, _, _ in _edges(mods):
        pa, pb = ".".join(a.split(".")[:2]), ".".join(b.split(".")[:2])
        if pa != pb and pb in mods:
            pkg_graph.setdefault(pa, set()).add(pb)
    both = sorted((p, q) for p, qs in pkg_graph.items() for q in qs
                  if p in pkg_graph.get(q, set()) and p < q)
    assert not both, f"packages importing each other: {both}"


def test_no_private_name_across_modules():
    mods = _modules()
    bad = [f"{a}:{line} imports {name} from {b}" for a, b, names, line in _edges(mods)
           for name in names if name.startswith("_") and not name.startswith("__") and b != a]
    bad += [f"{a}:{line} imports the private module {b}" for a, b, names, line in _edges(mods)
            if not names and b.rsplit(".", 1)[-1].startswith("_")
            and not b.rsplit(".", 1)[-1].startswith("__")]
    assert not bad, "\n".join(bad)


def test_the_graph_checks_catch_a_circle_and_a_private_import(tmp_path):
    pkg = tmp_path / "kverify"
    (pkg / "p").mkdir(parents=True)
    (pkg / "__init__.py").write_text("")
    (pkg / "p" / "__init__.py").write_text("")
    (pkg / "p" / "a.py").write_text("from .b import g\n")
    (pkg / "p" / "b.py").write_text("def g():\n    from .a import _f\n")
    mods = _modules(str(pkg))
    assert _circles(mods) == [["kverify.p.a", "kverify.p.b"]]
    assert any(names == ("_f",) for _, _, names, _ in _edges(mods))
