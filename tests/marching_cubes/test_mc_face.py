"""``import tplib.marching_cubes as mc`` on a small API: the names notebooks call are
``mc.__all__``, none of them a module, no function named like a module of the package, and
notebook 03 reaches nothing else through ``mc``."""
import ast
import importlib
import pkgutil
import types
from pathlib import Path

import nbformat

import tplib.marching_cubes as mc

NOTEBOOKS = Path(__file__).resolve().parents[2] / "notebooks"


def test_every_public_name_exists_and_none_is_a_module():
    assert len(set(mc.__all__)) == len(mc.__all__)
    modules = [n for n in mc.__all__ if isinstance(getattr(mc, n), types.ModuleType)]
    assert not modules, f"modules in mc.__all__: {modules}"


def shadows(package) -> list[str]:
    """``pkg.name is <function ...>`` for every module ``pkg.name`` of ``package`` (all
    depths) that its parent's attribute of the same name does not give."""
    found = []
    for info in pkgutil.walk_packages(package.__path__, package.__name__ + "."):
        module = importlib.import_module(info.name)
        parent_name, _, name = info.name.rpartition(".")
        attribute = getattr(importlib.import_module(parent_name), name)
        if attribute is not module:
            found.append(f"{info.name} is {attribute!r}")
    return found


def test_no_function_shadows_a_module_of_its_package():
    assert not shadows(mc)


def test_the_shadow_search_finds_a_shadow(tmp_path, monkeypatch):
    """Control: a package that imports a function over its own module (as mc.render did
    before the passes moved to mc.passes) is caught."""
    package = tmp_path / "shadowpkg"
    package.mkdir()
    (package / "__init__.py").write_text("from .render import render\n")
    (package / "render.py").write_text("def render():\n    return 1\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    found = shadows(importlib.import_module("shadowpkg"))
    assert len(found) == 1 and found[0].startswith("shadowpkg.render is <function render")


def test_a_pass_module_imported_by_its_path_is_the_module():
    import tplib.marching_cubes.passes.render as module

    assert isinstance(module, types.ModuleType) and module.render is mc.render


def _mc_attributes(notebook):
    found = []
    for cell in nbformat.read(NOTEBOOKS / notebook, as_version=4).cells:
        if cell.cell_type != "code":
            continue
        for node in ast.walk(ast.parse(cell.source)):
            if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) \
                    and node.value.id == "mc":
                found.append(node.attr)
            if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Attribute) \
                    and isinstance(node.value.value, ast.Name) and node.value.value.id == "mc":
                found.append(f"{node.value.attr}.{node.attr}")
    return found


def test_notebook_03_calls_only_mc_public_names():
    used = _mc_attributes("03_marching_cubes_passes.ipynb")
    assert used, "03 calls nothing through mc"
    outside = sorted({n for n in used if n not in mc.__all__})
    assert not outside, f"03 reaches mc.{outside}, not in mc.__all__"


def _markdown(notebook):
    return "\n".join(c.source for c in nbformat.read(NOTEBOOKS / notebook, as_version=4).cells
                     if c.cell_type == "markdown")


def test_what_03_cut_is_linked_from_where_it_branches_off():
    """03's beyond-the-lab material lives in 11 (linked from 03's top, linking back), and Q6's
    timing in 07 under the heading 03's Q6 links to."""
    text03 = _markdown("03_marching_cubes_passes.ipynb")
    assert "(11_marching_cubes_further.ipynb)" in text03
    assert "(03_marching_cubes_passes.ipynb)" in _markdown("11_marching_cubes_further.ipynb")
    assert "07_under_the_hood.ipynb#Q6-on-this-GL" in text03
    assert "\n### Q6 on this GL\n" in _markdown("07_under_the_hood.ipynb")


def test_pass_2s_host_code_binds_its_textures_on_its_one_table_of_units():
    """list_triangles.py binds each sampler's texture on the unit of TEXTURE_UNITS (the
    engine's own choice, as the lab's C++ makes it), with no unit number written elsewhere."""
    import re

    source = (Path(mc.__file__).parent / "passes" / "list_triangles.py").read_text()
    body = source[source.index("def triangle_records_gl"):source.index("def _active_groups_gl")]
    assert "units = TEXTURE_UNITS" in body
    unit_number = re.compile(r"\.use\(\s*\d\s*\)|\]\.value\s*=\s*\d\b")
    assert unit_number.search('counts.use(0)') and unit_number.search('program["density"].value = 2')
    assert not unit_number.search(body), "a unit number in pass 2"
