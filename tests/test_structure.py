"""The package's structure: no import cycle between gidsym's modules, nothing outside the
repository named by the package.

Imports are read with ``ast`` from every ``gidsym/**/*.py``, at every level (inside functions
too); only those under ``if TYPE_CHECKING:`` are left out, as they never run. A cycle is reported
as the list of modules that form it.
"""

from __future__ import annotations

import ast
from pathlib import Path
from typing import Dict, List, Set

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "gidsym"


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _modules() -> Dict[str, Path]:
    return {_module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


def _type_checking_nodes(tree: ast.AST) -> Set[int]:
    skipped: Set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            for sub in node.body:
                skipped.update(id(n) for n in ast.walk(sub))
    return skipped


def _function_nodes(tree: ast.AST) -> Set[int]:
    inside: Set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            inside.update(id(n) for n in ast.walk(node))
    return inside


def imports_of(name: str, path: Path, modules: Dict[str, Path], in_functions_only: bool = False) -> Set[str]:
    """The gidsym modules that module ``name`` imports (a package import counts as its
    ``__init__``; ``from pkg import sub`` counts as ``pkg.sub`` when ``sub`` is a module)."""
    tree = ast.parse(path.read_text(), str(path))
    skipped = _type_checking_nodes(tree)
    in_functions = _function_nodes(tree) if in_functions_only else None
    is_pkg = path.name == "__init__.py"
    out: Set[str] = set()
    for node in ast.walk(tree):
        if id(node) in skipped or (in_functions is not None and id(node) not in in_functions):
            continue
        if isinstance(node, ast.Import):
            targets = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = name.split(".") if is_pkg else name.split(".")[:-1]
                base = base[: len(base) - (node.level - 1)]
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            subs = [f"{mod}.{a.name}" for a in node.names]
            # ``from pkg import sub`` depends on the submodule; any other name on ``pkg`` itself
            targets = subs + ([mod] if any(s not in modules for s in subs) else [])
        else:
            continue
        out.update(t for t in targets if t in modules and t != name)
    return out


def find_cycles(graph: Dict[str, Set[str]]) -> List[List[str]]:
    """Every cycle found by a depth-first search (each as the modules along it)."""
    cycles: List[List[str]] = []
    state: Dict[str, int] = {}
    stack: List[str] = []

    def visit(u: str) -> None:
        state[u] = 1
        stack.append(u)
        for v in sorted(graph[u]):
            if state.get(v) == 1:
                cycles.append(stack[stack.index(v):] + [v])
            elif v not in state:
                visit(v)
        stack.pop()
        state[u] = 2

    for u in sorted(graph):
        if u not in state:
            visit(u)
    return cycles


def test_no_import_cycle():
    modules = _modules()
    graph = {m: imports_of(m, p, modules) for m, p in modules.items()}
    # a package's __init__ re-exporting its submodules is not a cycle with them unless a
    # submodule imports the package itself, which the graph shows as an edge to the package
    cycles = find_cycles(graph)
    assert not cycles, "import cycles:\n" + "\n".join(" -> ".join(c) for c in cycles)


def test_no_gidsym_import_inside_a_lab_function():
    """The lab imports its gidsym dependencies at the top (only third-party libraries that are
    slow to import, scipy.signal and matplotlib, are imported inside functions)."""
    modules = _modules()
    lazy = {m: imports_of(m, p, modules, in_functions_only=True) for m, p in modules.items() if m.startswith("gidsym.lab")}
    assert not {m: t for m, t in lazy.items() if t}, lazy


def test_cycle_finder_finds_a_cycle():
    assert find_cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == [["a", "b", "c", "a"]]
    assert find_cycles({"a": {"b"}, "b": set()}) == []


def test_imports_inside_functions_count_and_type_checking_does_not(tmp_path):
    src = (
        "from typing import TYPE_CHECKING\n"
        "if TYPE_CHECKING:\n    from .b import B\n"
        "def f():\n    from . import c\n    return c\n"
    )
    p = tmp_path / "a.py"
    p.write_text(src)
    mods = {"pkg.a": p, "pkg.b": p, "pkg.c": p}
    assert imports_of("pkg.a", p, mods) == {"pkg.c"}
    assert imports_of("pkg.a", p, mods, in_functions_only=True) == {"pkg.c"}
    p.write_text("from . import b\n" + src)
    assert imports_of("pkg.a", p, mods) == {"pkg.b", "pkg.c"}
    assert imports_of("pkg.a", p, mods, in_functions_only=True) == {"pkg.c"}


@pytest.mark.parametrize("path", sorted(PACKAGE.rglob("*")), ids=lambda p: str(p.relative_to(PACKAGE)))
def test_package_names_no_file_outside_the_repository(path):
    if not path.is_file() or path.suffix in (".pyc",):
        return
    text = path.read_text(errors="replace")
    assert "../shared" not in text and "/work/" not in text, f"{path} names a file outside the repository"
