"""The lab's imports: no cycle through a gidsym.lab module (imports inside functions counted,
those under ``if TYPE_CHECKING:`` aside), and no gidsym module imported inside a lab function."""

from __future__ import annotations

import ast
from pathlib import Path

import gidsym

ROOT = Path(gidsym.__file__).resolve().parent


def _modules():
    out = {}
    for f in ROOT.rglob("*.py"):
        parts = ("gidsym",) + f.relative_to(ROOT).with_suffix("").parts
        is_pkg = parts[-1] == "__init__"
        out[".".join(parts[:-1] if is_pkg else parts)] = (f, is_pkg)
    return out


def _imports(name, f, is_pkg, modules):
    """(target, inside a function) of every import of a gidsym module in ``f``."""
    tree = ast.parse(f.read_text())
    typing_only, in_function = set(), set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            typing_only |= {id(k) for m in node.body for k in ast.walk(m)}
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            in_function |= {id(k) for k in ast.walk(node)}
    base = name.split(".") if is_pkg else name.split(".")[:-1]
    for node in ast.walk(tree):
        if id(node) in typing_only:
            continue
        if isinstance(node, ast.Import):
            targets = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            stem = ".".join(base[: len(base) - node.level + 1] + ([node.module] if node.module else [])) \
                if node.level else (node.module or "")
            targets = [stem] + [f"{stem}.{a.name}" for a in node.names if f"{stem}.{a.name}" in modules]
        else:
            continue
        for t in targets:
            if t in modules and t != name:
                yield t, id(node) in in_function


def test_no_import_cycle_through_the_lab_and_no_lazy_gidsym_import_in_it():
    modules = _modules()
    graph = {m: set() for m in modules}
    lazy = []
    for m, (f, is_pkg) in modules.items():
        for t, inside in _imports(m, f, is_pkg, modules):
            graph[m].add(t)
            if inside and m.startswith("gidsym.lab."):
                lazy.append(f"{m} -> {t}")
    assert not lazy, lazy
    cycles = []

    def visit(m, path, on_path, done):
        on_path.add(m)
        path.append(m)
        for t in graph[m]:
            if t in on_path:
                cycle = path[path.index(t):] + [t]
                if any(c.startswith("gidsym.lab") for c in cycle):
                    cycles.append(" -> ".join(cycle))
            elif t not in done:
                visit(t, path, on_path, done)
        path.pop()
        on_path.discard(m)
        done.add(m)

    done: set = set()
    for m in sorted(graph):
        if m not in done:
            visit(m, [], set(), done)
    assert not cycles, cycles
