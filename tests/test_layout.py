"""The package's shape, read from the source with ast (no import): no import cycle, counting
imports inside functions; at most six modules loose in tplib/, the others in packages named by
role; arrows run down (notebooks -> lessons -> display / student side -> engine -> gl); the
engines' faces small and engine only; the lab's four passes one file each; no public function
with more than eight parameters."""
import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent / "tplib"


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


@pytest.mark.parametrize("name", sorted(n for n in MODULES if n.startswith("tplib.gl")))
def test_the_gl_layer_imports_nothing_of_tplib_outside_gl(name):
    outside = {m for m in GRAPH[name] if not (m == "tplib.gl" or m.startswith("tplib.gl."))}
    assert not outside, f"{name} imports {sorted(outside)}"


def test_the_lab_passes_are_one_file_each():
    names = {p.name for p in (ROOT / "marching_cubes" / "passes").iterdir()}
    assert {"build_density.py", "list_triangles.py", "gen_vertices.py", "render.py"} <= names


TOP = {"__init__.py", "__main__.py", "camera.py", "validate.py", "i18n.py", "doctor.py"}
"""The modules loose in tplib/: the package, its command line, the doctor, and what every part
shares (the camera, the boundary checks, the message catalogue)."""
PARTS = {"gl", "parallax", "marching_cubes", "lessons", "display", "student", "course"}
SHARED = {"tplib.camera", "tplib.validate", "tplib.i18n"}
MAY_IMPORT = {
    # part: the parts it may import (itself, and the shared modules, always)
    "gl": set(),
    "parallax": {"gl"},
    "marching_cubes": {"gl"},
    "display": {"gl", "parallax", "marching_cubes"},
    "student": {"gl", "parallax", "marching_cubes"},
    "lessons": {"gl", "parallax", "marching_cubes", "display", "student"},
    "course": {"gl", "parallax", "marching_cubes", "display", "student", "lessons"},
}
"""Who may import whom: arrows run down, and the engine (parallax, marching_cubes) imports no
display, no student's side and no key."""


def _part(name: str) -> str | None:
    parts = name.split(".")
    return parts[1] if len(parts) > 1 and parts[1] in PARTS else None


def test_at_most_six_modules_are_loose_in_tplib():
    loose = {p.name for p in ROOT.iterdir() if p.is_file() and p.suffix == ".py"}
    assert loose <= TOP, f"modules loose in tplib/: {sorted(loose - TOP)} (put them in a part)"
    folders = {p.name for p in ROOT.iterdir() if p.is_dir() and (p / "__init__.py").exists()}
    assert folders == PARTS, sorted(folders ^ PARTS)


@pytest.mark.parametrize("name", sorted(n for n in MODULES if _part(n)))
def test_arrows_run_down(name):
    part = _part(name)
    allowed = MAY_IMPORT[part] | {part}
    wrong = {m for m in GRAPH[name] if m not in SHARED and m != "tplib"
             and _part(m) not in allowed}
    assert not wrong, f"{name} ({part}) imports {sorted(wrong)}"


def test_the_shared_modules_import_no_part():
    for name in SHARED:
        assert not {m for m in GRAPH[name] if _part(m)}, name


def _face(package: str) -> tuple[list[str], set[str]]:
    """A package's ``__all__`` and the modules its ``__init__`` imports names from."""
    tree = ast.parse((ROOT / package / "__init__.py").read_text(encoding="utf-8"))
    names, sources = [], set()
    for node in tree.body:
        if isinstance(node, ast.Assign) and any(getattr(t, "id", "") == "__all__"
                                                for t in node.targets):
            names = [e.value for e in node.value.elts]
        if isinstance(node, ast.ImportFrom) and node.module:
            sources.add(node.module)
    return names, sources


@pytest.mark.parametrize("package, most", [("marching_cubes", 30), ("parallax", 25)])
def test_an_engines_face_is_small_and_engine_only(package, most):
    names, sources = _face(package)
    assert 0 < len(names) <= most, f"tplib.{package}.__all__ has {len(names)} names (at most {most})"
    # the shared modules lie below the engine: Part 2's pictures take tplib.camera's OrbitCamera
    outside = {s for s in sources if not s.startswith(f"tplib.{package}") and s not in SHARED}
    assert not outside, f"tplib.{package} shows names of {sorted(outside)}"


MOST_PARAMETERS = 8
"""The most parameters a public function or method of tplib takes (scikit-image's
marching_cubes takes 8): more options become an object (``SurfaceOptions``, ``Style``,
``OrbitCamera``, ``QuadView``)."""


def _parameter_counts(tree, where: str = "") -> list[tuple[str, str, int]]:
    """``(where, name, parameter count)`` of the public functions and methods of a parsed
    module: functions and classes not named with a leading underscore (``__init__`` counts),
    ``self`` and ``cls`` left out, ``*args`` and ``**kwargs`` one each."""
    found = []

    def visit(node, prefix, in_class):
        for child in ast.iter_child_nodes(node):
            if isinstance(child, ast.ClassDef) and not child.name.startswith("_"):
                visit(child, f"{prefix}{child.name}.", True)
            elif isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef)):
                if child.name.startswith("_") and child.name != "__init__":
                    continue
                a = child.args
                names = [p.arg for p in a.posonlyargs + a.args + a.kwonlyargs]
                if in_class and names[:1] in (["self"], ["cls"]):
                    names = names[1:]
                count = len(names) + (a.vararg is not None) + (a.kwarg is not None)
                found.append((f"{where}:{child.lineno}", prefix + child.name, count))

    visit(tree, "", False)
    return found


def _public_functions():
    """:func:`_parameter_counts` of every public module of tplib."""
    return [found for name, path in MODULES.items()
            if not any(part.startswith("_") for part in name.split("."))
            for found in _parameter_counts(ast.parse(path.read_text(encoding="utf-8")),
                                           str(path.relative_to(ROOT.parent)))]


def test_the_counter_counts_stars_leaves_self_out_and_private_names_alone():
    source = ("def f(a, /, b, *c, d, **e): pass\n"
              "class K:\n    def __init__(self, x): pass\n    def _p(self, y): pass\n"
              "    @classmethod\n    def c(cls, z, w): pass\n"
              "def _g(a, b, c): pass\nclass _H:\n    def m(self, q): pass\n")
    counts = {name: n for _, name, n in _parameter_counts(ast.parse(source))}
    assert counts == {"f": 5, "K.__init__": 1, "K.c": 2}
    assert any(name == "OrbitView.__init__" for _, name, _n in _public_functions())


def test_no_public_function_takes_more_than_eight_parameters():
    many = [f"{where} {name}: {n}" for where, name, n in _public_functions()
            if n > MOST_PARAMETERS]
    assert not many, f"more than {MOST_PARAMETERS} parameters: {many}"


def test_no_issue_numbers_in_the_library_and_its_tests():
    import re
    files = [*ROOT.rglob("*.py"), *(ROOT.parent / "tests").rglob("*.py")]
    found = [f"{p.relative_to(ROOT.parent)}:{i + 1}" for p in files
             for i, line in enumerate(p.read_text(encoding="utf-8").splitlines())
             if re.search(r"\bissues? \d+", line)]
    assert not found, found
