"""The package's import graph: every module imports, no module imports the command line
(ffcore.cli, the entry point: only ``python -m ffcore``'s __main__ may), and no two package
modules import each other, directly or through others.

The graph is read from the source (every ``import``/``from`` statement of python/ffcore/*.py,
also those inside functions, which run later but still tie the modules together), so a lazy
``from .cli import ...`` in campaign.py counts as much as a top-level one.

The independent reference (ffcore.reference and its parts, python/ffcore/_reference/*.py) may
import only a few standard modules, numpy, scipy and osqp, and otherwise only its own parts,
relatively (tests/python/test_reference.py also loads it by path and checks what came with it).
"""
import ast
import importlib
from pathlib import Path
from typing import Dict, List, Set

import pytest

PKG_DIR = Path(__file__).resolve().parents[2] / "python" / "ffcore"
MODULES = sorted(p.stem for p in PKG_DIR.glob("*.py"))
#: Entry points that may import the command line: the ``python -m ffcore`` shim.
ENTRY_POINTS = {"__main__"}
#: The reference's parts and what they may import besides each other.
REFERENCE_DIR = PKG_DIR / "_reference"
REFERENCE_PARTS = sorted(p.stem for p in REFERENCE_DIR.glob("*.py") if p.stem != "__init__")
REFERENCE_MAY_IMPORT = {"__future__", "dataclasses", "functools", "time", "typing", "numpy", "scipy", "osqp"}


def _targets(node: ast.AST, module: str) -> List[str]:
    """Package modules named by one import statement of ``module`` ("__init__" for the package)."""
    if isinstance(node, ast.Import):
        names = [a.name for a in node.names if a.name == "ffcore" or a.name.startswith("ffcore.")]
        return [n.split(".")[1] if "." in n else "__init__" for n in names]
    if not isinstance(node, ast.ImportFrom):
        return []
    if node.level == 0 and node.module is not None and node.module.split(".")[0] == "ffcore":
        parts = node.module.split(".")[1:]
    elif node.level == 1:
        parts = node.module.split(".") if node.module else []
    else:
        return []
    if parts:
        return [parts[0]]
    return [a.name if a.name in MODULES else "__init__" for a in node.names]  # from . import x


def import_graph() -> Dict[str, Set[str]]:
    """module -> the package modules it imports (self-imports and the extension left out)."""
    graph = {}
    for name in MODULES:
        tree = ast.parse((PKG_DIR / (name + ".py")).read_text(encoding="utf-8"))
        edges = {t for node in ast.walk(tree) for t in _targets(node, name)}
        graph[name] = {t for t in edges if t in MODULES and t != name}
    return graph


def find_cycle(graph: Dict[str, Set[str]]):
    """One cycle [a, b, ..., a] of ``graph``, or None (depth-first search, no recursion)."""
    state: Dict[str, int] = {}  # 1 on the current path, 2 done
    for root in sorted(graph):
        if state.get(root):
            continue
        path, stack = [root], [iter(sorted(graph[root]))]
        state[root] = 1
        while stack:
            nxt = next(stack[-1], None)
            if nxt is None:
                state[path.pop()] = 2
                stack.pop()
            elif state.get(nxt) == 1:
                return path[path.index(nxt):] + [nxt]
            elif not state.get(nxt):
                state[nxt] = 1
                path.append(nxt)
                stack.append(iter(sorted(graph.get(nxt, ()))))
    return None


@pytest.mark.parametrize("name", [m for m in MODULES if m not in ("__main__", "_build_ffi")]
                         + ["_reference." + p for p in REFERENCE_PARTS])
def test_every_module_imports(name):
    importlib.import_module("ffcore" if name == "__init__" else "ffcore." + name)


def test_nothing_imports_the_command_line():
    graph = import_graph()
    importers = sorted(m for m, deps in graph.items() if "cli" in deps and m not in ENTRY_POINTS)
    assert importers == [], "ffcore.cli is imported by %s" % importers


def test_no_import_cycle():
    cycle = find_cycle(import_graph())
    assert cycle is None, "import cycle: %s" % " -> ".join(cycle)


def test_the_checks_see_what_they_must_refuse():
    """The scan finds a lazy import inside a function, and the cycle search finds the
    campaign <-> cli cycle this package had."""
    tree = ast.parse("def f():\n    from .cli import write_gc_plots\n")
    assert [t for n in ast.walk(tree) for t in _targets(n, "campaign")] == ["cli"]
    assert find_cycle({"campaign": {"cli"}, "cli": {"campaign"}}) == ["campaign", "cli", "campaign"]
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": set()}) == ["a", "b", "c", "a"]
    assert find_cycle({"a": {"b"}, "b": set()}) is None
    graph = import_graph()
    assert "core" in graph["closedloop"] and "_cmdline" in graph["campaign"] and "campaign" in graph["cli"]


def reference_imports(path: Path):
    """(absolute top-level modules, relative imports as (level, module)) of one source file."""
    absolute, relative = set(), set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            absolute |= {a.name.split(".")[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.level == 0:
            absolute.add(node.module.split(".")[0])
        elif isinstance(node, ast.ImportFrom):
            relative.add((node.level, node.module or ""))
    return absolute, relative


def reference_graph() -> Dict[str, Set[str]]:
    """part -> the parts it imports (``from .part import ...``) inside python/ffcore/_reference."""
    return {name: {m.split(".")[0] for _, m in reference_imports(REFERENCE_DIR / (name + ".py"))[1]}
            for name in REFERENCE_PARTS}


def test_the_reference_imports_nothing_else_of_the_package():
    absolute, relative = reference_imports(PKG_DIR / "reference.py")
    assert absolute - REFERENCE_MAY_IMPORT == set()
    assert {m.split(".")[0] for _, m in relative} == {"_reference"} and {lv for lv, _ in relative} == {1}
    for name in REFERENCE_PARTS + ["__init__"]:
        absolute, relative = reference_imports(REFERENCE_DIR / (name + ".py"))
        assert absolute - REFERENCE_MAY_IMPORT == set(), "%s imports %s" % (name, absolute - REFERENCE_MAY_IMPORT)
        outside = {(lv, m) for lv, m in relative if lv != 1 or m.split(".")[0] not in REFERENCE_PARTS}
        assert outside == set(), "_reference.%s imports %s" % (name, outside)
    assert find_cycle(reference_graph()) is None
