"""The package's shape, read from the source with ast (no import): no import cycle, counting
imports inside functions; no module over 500 lines; the GL layer imports nothing of tplib
outside tplib/gl/; the lab's four passes one file each."""
import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent / "tplib"
MAX_LINES = 500


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


MODULES = {_module_name(p): p for p in sorted(ROOT.rglob("*.py"))}


def _package(name: str) -> str:
    """The package a module's relative imports start from."""
    return name if MODULES[name].name == "__init__.py" else name.rpartition(".")[0]


def imports(name: str) -> set[str]:
    """The tplib modules ``name`` imports anywhere in its body (a ``from pkg import x`` counts
    as importing ``pkg.x`` when that is a module, else ``pkg``)."""
    found = set()
    for node in ast.walk(ast.parse(MODULES[name].read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            targets = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = _package(name).split(".")
                base = base[:len(base) - node.level + 1]
                base = ".".join(base + ([node.module] if node.module else []))
            else:
                base = node.module
            targets = [f"{base}.{a.name}" if f"{base}.{a.name}" in MODULES else base
                       for a in node.names]
        else:
            continue
        found.update(t for t in targets if t in MODULES and t != name)
    return found


GRAPH = {name: imports(name) for name in MODULES}


def test_the_resolver_sees_relative_and_function_level_imports():
    assert "tplib.gl" in GRAPH["tplib.marching_cubes.passes.build_density"]   # from ... import gl
    assert "tplib.marching_cubes.mesh" in GRAPH["tplib.marching_cubes.world"]  # inside a method
    assert "tplib.marching_cubes.densities.terms" in GRAPH["tplib.marching_cubes.densities.shapes"]


def _cycle():
    """One import cycle as a list of modules, or None (depth-first search, three colours)."""
    state, stack = {}, []

    def visit(node):
        state[node] = "open"
        stack.append(node)
        for nxt in sorted(GRAPH[node]):
            if state.get(nxt) == "open":
                return stack[stack.index(nxt):] + [nxt]
            if nxt not in state:
                found = visit(nxt)
                if found:
                    return found
        state[node] = "done"
        stack.pop()
        return None

    for node in sorted(GRAPH):
        if node not in state:
            found = visit(node)
            if found:
                return found
    return None


def test_no_import_cycle():
    cycle = _cycle()
    assert cycle is None, "import cycle: " + " -> ".join(cycle)


@pytest.mark.parametrize("name", sorted(MODULES))
def test_module_is_at_most_500_lines(name):
    lines = MODULES[name].read_text(encoding="utf-8").count("\n")
    assert lines <= MAX_LINES, f"{MODULES[name]} has {lines} lines (at most {MAX_LINES})"


@pytest.mark.parametrize("name", sorted(n for n in MODULES if n.startswith("tplib.gl")))
def test_the_gl_layer_imports_nothing_of_tplib_outside_gl(name):
    outside = {m for m in GRAPH[name] if not (m == "tplib.gl" or m.startswith("tplib.gl."))}
    assert not outside, f"{name} imports {sorted(outside)}"


def test_the_lab_passes_are_one_file_each():
    names = {p.name for p in (ROOT / "marching_cubes" / "passes").iterdir()}
    assert {"build_density.py", "list_triangles.py", "gen_vertices.py", "render.py"} <= names
