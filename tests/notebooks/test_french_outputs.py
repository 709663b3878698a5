"""The French notebooks, run with wrong answers and wrong guesses, show no English sentence: not
in their printed outputs, their verdicts and hints, their HTML, nor in the titles, labels and
legends matplotlib draws into their figures, nor in their widgets' labels and options.

English is told by its function words (:data:`ENGLISH_WORDS`, words that are not French): a
line of text with two of them is English.  Code is not prose: a line of a GLSL listing (with
``;``, ``{``, ``}`` or ``//``) and an identifier (a word with ``_``) are left out, as are the
words the lab keeps in English on purpose (:data:`KEPT`).
"""
from __future__ import annotations

import html
import os
import re
from pathlib import Path

import nbformat
import pytest

pytestmark = pytest.mark.gl
nbclient = pytest.importorskip("nbclient")

ROOT = Path(__file__).resolve().parents[2]
FRENCH = ROOT / "notebooks" / "fr"

#: frequent English words that are not French words (nor the lab's identifiers)
ENGLISH_WORDS = frozenset("""
the and of to is are with from this that which your you not be it its into than there their
does has have was were will would can cannot must should each every only both what where when
how why who them they these those then here after before because while about above below
between through without within also again other another same any some such no yes one two
three first last right wrong answer guess picture cell cells run write shows show got
""".split()) - {"one", "two", "three"}

#: English the French edition keeps on purpose (none yet among the function words)
KEPT = frozenset()

#: wrong answers, by the exercise's question tag: (what the cell holds, what replaces it, then
#: more wrong answers, each run in a copy of the cell so that the check's other FAILs are read)
WRONG = {
    "exercise": ("my_angle = ...", ["my_angle = 0"]),                       # 00
    "q01": ("// votre code ici", [
        "colour = base;",
        "vec3 n = normalize(texture(normal_tex, uv).rgb);\n"
        "colour = phong(base, n, light_dir, view_dir, 32.0);",
        "vec3 n = normalize(texture(normal_tex, uv).rgb * 2.0 - 1.0);\n"
        "colour = 0.5 * phong(base, n, light_dir, view_dir, 32.0);"]),
    "q02": ('raise NotImplementedError("résolvez les deux équations en T et B")',
            ["return E1, E2", "return E2, E1"]),
    "q03": ('"vf_frag_pos":          ...,', ['"vf_frag_pos": (0.766, -0.766, -0.909),']),
    "q04": ("// votre code ici", [
        "text_coords = text_coords + viewDir.xy;",
        "text_coords = text_coords - viewDir.xy / viewDir.z * (height * 0.1);"]),
    "q09": ("// votre code ici", ["return vec3(0.0, 0.0, 1.0);"]),
    "q10": ("// votre code ici", ["t = 0.5;"]),
    "q05": ("// votre code ici", ["int cube_case = 0;"]),
    "q06": ("// votre code ici", ["v_slice = 0;"]),
    "q07": ("]\nlesson.check_texture_calls", ['    ("glActiveTexture", "GL_TEXTURE0"),\n'
                                               ']\nlesson.check_texture_calls']),
    # the function returns the table unfiltered; what followed becomes an unused function
    "q08": ("def filtered_read(table):", ["def filtered_read(table):\n    return table\n\n\n"
                                         "def _unused(table):"]),
    "q11": ("// votre code ici", ["return 1.0 - length(ws);"]),
    "q12": ("// votre code ici", ["return vec3(0.5);"]),
}

#: run in the default run; the rest of the path and the going-further notebooks in CI
NOTEBOOKS = ["00_start_here", "01_normal_mapping", "02_parallax_mapping",
             "04_normals_and_interpolation"] + [
    pytest.param(name, marks=pytest.mark.full) for name in
    ("03_marching_cubes_passes", "05_density_functions", "06_triplanar_texturing",
     "10_parallax_further", "11_marching_cubes_further", "12_density_further",
     "13_texturing_further", "07_under_the_hood")]

RECORDER = '''
import matplotlib.text as _mt
_drawn_texts = []
_draw = _mt.Text.draw
def _recording_draw(self, renderer):
    if self.get_visible() and self.get_text().strip():
        _drawn_texts.append(self.get_text())
    return _draw(self, renderer)
_mt.Text.draw = _recording_draw
'''

REPORT = '''
import ipywidgets.widgets.widget as _w
for _x in list(_w._instances.values()):
    for _name in ("description", "placeholder", "tooltip"):
        print("widget:", getattr(_x, _name, "") or "")
    _options = getattr(_x, "_options_labels", None) or ()
    print("widget:", " / ".join(str(o) for o in _options))
    if type(_x).__name__ in ("Label", "HTML", "HTMLMath"):
        print("widget:", _x.value)
for _t in _drawn_texts:
    print("figure:", _t)
'''


def with_wrong_answers(nb):
    """``nb`` with a wrong guess in every prediction and a wrong answer in every exercise."""
    cells = []
    for cell in nb.cells:
        cells.append(cell)
        tags = set(cell.metadata.get("tags", []))
        if "prediction" in tags:
            choice = re.search(r"choices=\((\"[^\"]*\")", cell.source)
            cell.source = cell.source.replace("..., ", (choice.group(1) if choice else "0")
                                              + ", ", 1)
        if "exercise" in tags:
            question = next((t for t in tags if re.fullmatch(r"q\d\d", t)), "exercise")
            old, answers = WRONG[question]
            assert old in cell.source, (question, cell.source)
            shipped = cell.source
            cell.source = shipped.replace(old, answers[0])
            cells += [nbformat.v4.new_code_cell(shipped.replace(old, more)) for more in answers[1:]]
    nb.cells = cells
    nb.cells.insert(0, nbformat.v4.new_code_cell(RECORDER))
    nb.cells.append(nbformat.v4.new_code_cell(REPORT))
    return nb


def output_text(nb) -> list[str]:
    """Every line of text the run notebook ``nb`` shows, its HTML without tags."""
    lines = []
    for cell in nb.cells:
        for out in cell.get("outputs", []):
            if out.output_type == "stream":
                lines += out.text.splitlines()
            elif out.output_type == "error":
                lines += [f"{out.ename}: {out.evalue}"]
            else:
                data = out.get("data", {})
                if "text/html" in data:
                    text = re.sub(r"<[^>]+>", " ", data["text/html"])
                    lines += html.unescape(text).splitlines()
                elif "text/plain" in data:
                    lines += data["text/plain"].splitlines()
    return lines


def english(line: str) -> set[str]:
    """The English function words of ``line`` when it reads as an English sentence (two or
    more of them), else nothing; code lines and identifiers are not sentences."""
    if re.search(r"[;{}]|//", line) or re.match(r"\s*(if|elif|else|for|while|def|return|"
                                                 r"import|from|with)\b.*[:\w)]$", line):
        return set()
    words = {w.lower() for w in re.findall(r"(?<![\w.'])[A-Za-z]+(?![\w(])", line)}
    found = (words & ENGLISH_WORDS) - KEPT
    return found if len(found) >= 2 else set()


def test_the_detector_tells_english_from_french():
    assert english("the highlight is at 45°, not at the bottom-left")
    assert english("write your guess in the cell above, then run it.")
    assert not english("le reflet est à 45°, pas en bas à gauche")
    assert not english("vec3 n = normalize(texture(normal_tex, uv).rgb * 2.0 - 1.0);")
    assert not english("steep parallax mapping, parallax occlusion mapping")
    assert not english("text_coords, viewDir, height_scale")
    assert not english("    if offset is not None:")


@pytest.mark.parametrize("name", NOTEBOOKS)
def test_a_french_notebook_run_with_wrong_answers_shows_no_english(name, tmp_path):
    nb = with_wrong_answers(nbformat.read(FRENCH / f"{name}.ipynb", as_version=4))
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(
        [str(ROOT)] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p])}
    client = nbclient.NotebookClient(nb, timeout=600, kernel_name="python3",
                                     resources={"metadata": {"path": str(FRENCH)}},
                                     allow_errors=True)
    os.environ.update({"PYTHONPATH": env["PYTHONPATH"]})
    client.execute()
    lines = output_text(nb)
    errors = [f"{o.ename}: {o.evalue}" for c in nb.cells for o in c.get("outputs", [])
              if o.output_type == "error"]
    assert not errors, errors
    shown = [(line, sorted(english(line))) for line in lines if english(line)]
    assert not shown, f"{name}: English in the French edition's outputs:\n" + "\n".join(
        f"  {line.strip()[:160]}   ({', '.join(words)})" for line, words in shown)
    if any("exercise" in c.metadata.get("tags", []) for c in nb.cells):
        assert any("ÉCHEC" in line for line in lines)  # the wrong answers were judged, in French
