"""The package's modules form no import cycle: every module of finger_fmu imports, and the graph of the imports
between the package's own modules, read from the source (ast, so that an import inside a function, which hides
a cycle from a plain `import`, counts as well), has no cycle.

An edge a -> b: module a imports b, or a name from b, or a module below b (which initialises b first).  A
module's own parent packages are left out: they are initialised before it, so naming one never starts an
import (native/build.py's `from . import codegen` does not import native/__init__.py again).
"""

from __future__ import annotations

import ast
import importlib
from pathlib import Path

import pytest

import finger_fmu

PACKAGE = Path(finger_fmu.__file__).resolve().parent


def modules(package: Path = PACKAGE) -> dict:
    """{dotted name: path} of every Python module of the package folder (packages as their __init__.py)."""
    out = {}
    for path in sorted(package.rglob("*.py")):
        if "__pycache__" in path.parts:
            continue
        parts = path.relative_to(package.parent).with_suffix("").parts
        out[".".join(parts[:-1] if parts[-1] == "__init__" else parts)] = path
    return out


def _ancestors(name: str) -> set:
    parts = name.split(".")
    return {".".join(parts[:i]) for i in range(1, len(parts))}


def imports(name: str, path: Path, known: dict) -> set:
    """The modules of known that module name (at path) imports anywhere in its source."""
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    named = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), str(path))):
        if isinstance(node, ast.Import):
            named |= {alias.name for alias in node.names}
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join(anchor + ([node.module] if node.module else []))
            else:
                base = node.module or ""
            named.add(base)
            named |= {f"{base}.{alias.name}" for alias in node.names}  # kept where it is a module
    targets = {t for n in named for t in {n} | _ancestors(n)}
    return {t for t in targets if t in known} - _ancestors(name) - {name}


def graph(package: Path = PACKAGE) -> dict:
    """{module: the package's modules it imports} of every module of the package."""
    known = modules(package)
    return {name: imports(name, path, known) for name, path in known.items()}


def cycles(edges: dict) -> list:
    """One cycle (a -> ... -> a, as a list of names) through every strongly connected group of edges."""
    found, done, path, on_path = [], set(), [], {}

    def visit(v):
        on_path[v] = len(path)
        path.append(v)
        for w in sorted(edges.get(v, ())):
            if w in on_path:
                cycle = path[on_path[w] :] + [w]
                if not any(set(cycle) <= set(c) for c in found):
                    found.append(cycle)
            elif w not in done:
                visit(w)
        path.pop()
        del on_path[v]
        done.add(v)

    for v in sorted(edges):
        if v not in done:
            visit(v)
    return found


@pytest.mark.parametrize("name", sorted(modules()))
def test_every_module_of_the_package_imports(name):
    importlib.import_module(name)


def test_the_imports_between_the_package_modules_have_no_cycle():
    found = cycles(graph())
    assert found == [], "import cycles: " + "; ".join(" -> ".join(c) for c in found)


def test_a_cycle_behind_a_lazy_import_is_found(tmp_path):
    """The check sees what a plain import would not: build.py and native/build.py imported each other inside
    functions (fixed in this version); an import of a parent package from its child is no cycle."""
    root = tmp_path / "pkg"
    (root / "native").mkdir(parents=True)
    (root / "__init__.py").write_text("")
    (root / "build.py").write_text("def build_all():\n    from .native import build_native\n")
    (root / "native" / "__init__.py").write_text("from .build import build_native\n")
    (root / "native" / "codegen.py").write_text("")
    (root / "native" / "build.py").write_text(
        "from . import codegen\n\ndef build_native():\n    from ..build import build_all\n"
    )
    edges = graph(root)
    assert edges["pkg.native.build"] == {"pkg.native.codegen", "pkg.build"}
    assert cycles(edges) == [["pkg.build", "pkg.native", "pkg.native.build", "pkg.build"]]
    (root / "native" / "build.py").write_text("from . import codegen\n")
    assert cycles(graph(root)) == []
