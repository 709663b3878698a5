"""Notebooks 04-06 hold what the lab asks: at most 2,800 words of lesson text
together, what goes beyond the lab in the going-further notebooks 12 and 13, each linked from
where it branches off, and linked only after the exercise it would give away."""
import re
from pathlib import Path

import nbformat

NOTEBOOKS = Path(__file__).resolve().parents[2] / "notebooks"
PATH = ("04_normals_and_interpolation", "05_density_functions", "06_triplanar_texturing")
BUDGET = 2800
FURTHER = {"12_density_further": ("04_normals_and_interpolation", "05_density_functions"),
           "13_texturing_further": ("06_triplanar_texturing",)}


def _cells(name):
    return nbformat.read(NOTEBOOKS / f"{name}.ipynb", as_version=4).cells


def words(name) -> int:
    """The words of a notebook's markdown cells."""
    return sum(len(c.source.split()) for c in _cells(name) if c.cell_type == "markdown")


def test_04_to_06_fit_the_word_budget():
    counts = {name: words(name) for name in PATH}
    assert sum(counts.values()) <= BUDGET, counts


def test_each_going_further_notebook_is_linked_after_the_exercises_it_follows():
    for further, sources in FURTHER.items():
        assert (NOTEBOOKS / f"{further}.ipynb").is_file()
        for source in sources:
            cells = _cells(source)
            links = [i for i, c in enumerate(cells) if f"({further}.ipynb)" in c.source]
            assert links, f"{source} does not link {further}"
            if further == "13_texturing_further":  # it shows the blend's weights
                exercise = next(i for i, c in enumerate(cells)
                                if "exercise" in c.metadata.get("tags", []))
                assert min(links) > exercise, f"{source} links {further} before its exercise"


def test_the_moved_studies_are_gone_from_the_path():
    text = "\n".join(c.source for name in PATH for c in _cells(name))
    for moved in (r"stretching_panel", r"occlusion_panel", r"rays_view", r"\.save\(",
                  r"noise_volumes", r"sharpness=k", r"gradient step \(cells\)\", ylabel"):
        assert not re.search(moved, text), moved
