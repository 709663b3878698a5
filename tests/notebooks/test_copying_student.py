"""Notebooks 04-06 tried by a student who copies what the page shows (student2's read-through):

* the « En réalité » corrections of Q9, Q10 and Q12 are on the page, for every student (a
  correction a failing student never sees is withheld), but without the answer's formula or
  code: Q9's says the report's normal points inward, not what to write; Q10's that l_0, l_1
  are densities, not the formula (the report's, read with densities, is the answer: the
  PASS prints it); Q12's that the report's code takes abs, not the weights' formula;
* Q10's « Le rapport dit » keeps the report's words, not its formula (t = l_0 / (l_0 − l_1)
  with l read as the densities is the answer);
* help() on every function 04-06 call gives no answer: Q9's ellipsoid axes (an analytic
  normal passed Q9 without any gradient), "one-sided", the triplanar weights' formula;
* Q9's check runs the code on a second surface too, so normals written for the ellipsoid fail.
"""
from __future__ import annotations

import pydoc
from dataclasses import replace
import re
from pathlib import Path

import nbformat
import pytest

import tplib.marching_cubes as mc
from tplib.student import answers
from tplib.student.checks.shading import check_edge_interpolation, check_gradient_glsl, check_triplanar_blend
from tplib.lessons.part2.shape_figures import composite_body
from tplib.lessons.part2.accuracy import brightness_ratio, naive_stretch_share

NOTEBOOKS = Path(__file__).resolve().parents[2] / "notebooks"
PATH = ("04_normals_and_interpolation", "05_density_functions", "06_triplanar_texturing")

#: words of each correction's answer, as the PASS gives them
CORRECTIONS = {
    "q09": ("−normalize(grad)", "rentrante"),
    "q10": ("l_0 / (l_0 − l_1)", "sont les densités"),
    "q12": ("valeurs absolues", "|n.x| / (|n.x| + |n.y| + |n.z|)"),
}
#: the answer's formula or code in each correction: never on the page (the box on the page
#: names the mistake; the PASS adds the formula)
FORMULAS = {
    "q09": ("−normalize(grad)", "-normalize(grad)", "normale rentrante", "−∇d"),
    "q10": ("l_0 / (l_0 − l_1)", "da / (da − db)", "da / (da - db)"),
    "q12": ("|n.x| / (|n.x| + |n.y| + |n.z|)", "abs(n) /", "abs(n.x) / sum"),
}

#: the words of each correction that are the answer: on no page, and in no PASS either (the
#: PASS texts ship in the wheel); and the words the PASS keeps (the report's mistake)
ANSWER_WORDS = {"q09": ("−normalize(grad)",), "q10": ("sont les densités",),
                "q12": ("valeurs absolues", "|n.x| / (|n.x| + |n.y| + |n.z|)")}
PASS_WORDS = {"q09": ("rentrante",), "q10": ("l_0 / (l_0 − l_1)",),
              "q12": ("rejette les poids signés",)}

CENTRAL = """vec3 g;
for (int i = 0; i < 3; ++i) {
    vec3 e = vec3(0.0);
    e[i] = h[i];
    g[i] = sample_density(ws + e) - sample_density(ws - e);
}
return -normalize(g);"""
BLEND = """vec3 a = abs(n);
vec3 w = a / (a.x + a.y + a.z);
return w.x * texture(surface_texture, p.yz).rgb + w.y * texture(surface_texture, p.xz).rgb
     + w.z * texture(surface_texture, p.xy).rgb;"""


def _text(name):
    return "\n".join(c.source for c in nbformat.read(NOTEBOOKS / f"{name}.ipynb", 4).cells)


def _called(name):
    cells = nbformat.read(NOTEBOOKS / f"{name}.ipynb", 4).cells
    return sorted({m for c in cells if c.cell_type == "code"
                   for m in re.findall(r"\bmc\.(\w+)", c.source)})


@pytest.mark.parametrize("question", sorted(FORMULAS))
def test_no_correction_that_is_the_answer_is_on_the_page(question):
    text = "\n".join(_text(n) for n in PATH)
    assert "<details" not in text  # a folded cell is still on the page
    for words in FORMULAS[question]:
        assert words not in text, (question, words)


def test_q10s_box_quotes_the_reports_words_not_its_formula():
    text = _text("04_normals_and_interpolation")
    assert "la distance respective entre notre point et les angles v_0 et v_1" in text
    assert "l_0 / (l_0" not in text and "l0 / (l0" not in text and "l0/(l0" not in text
    box = text.split("Exercise Q10")[1].split("**Le rapport dit**")[1].split("Going further")[0]
    assert "**En réalité**" in box and "t =" not in box


@pytest.mark.parametrize("name", PATH)
def test_help_on_what_the_page_calls_gives_no_answer(name):
    leaks = ("1.3, 1, 0.7", "1.3, 1.0, 0.7", "one-sided", "one side", "Σ|n|", "|n| /",
             "|n.x|", "``abs``", "minus the gradient", "−normalize", "l0 / (l0", "(1, 0, 0)")
    for function in _called(name):
        doc = pydoc.render_doc(getattr(mc, function), renderer=pydoc.plaintext)
        for leak in leaks:
            assert leak not in doc, (function, leak)


@pytest.mark.parametrize("question", sorted(CORRECTIONS))
def test_a_hand_made_pass_reveals_nothing(question, monkeypatch):
    monkeypatch.setattr(answers, "_passed", {})  # no real pass earlier in this session
    answers.passed(question, "")
    assert "first" in answers.reveal(question)


@pytest.mark.gl
def test_q09_normals_written_for_the_ellipsoid_fail_the_gradient_passes_without_the_answer():
    # the ellipsoid's exact outward normal, as help() once gave its axes: no gradient at all
    analytic = check_gradient_glsl("return normalize(ws / vec3(1.69, 1.0, 0.49));")
    assert not analytic.passed and "do not follow the density" in analytic.message
    result = check_gradient_glsl(CENTRAL)
    assert result.passed, result.message
    for words in PASS_WORDS["q09"]:
        assert words in result.message and words in answers.reveal("q09")
    for words in ANSWER_WORDS["q09"]:
        assert words not in result.message


@pytest.mark.gl
def test_q10_pass_carries_the_reports_formula_and_not_the_answer():
    wrong = check_edge_interpolation("t = 1.0 - da / (da - db);")
    assert not wrong.passed and "l_0" not in wrong.message
    result = check_edge_interpolation("t = da / (da - db);")
    assert result.passed
    for words in PASS_WORDS["q10"]:
        assert words in result.message and words in answers.reveal("q10")
    for words in ANSWER_WORDS["q10"]:
        assert words not in result.message


@pytest.mark.gl
def test_q12_pass_holds_no_answer_and_signed_weights_fail():
    signed = BLEND.replace("abs(n)", "n")
    wrong = check_triplanar_blend(signed)
    assert not wrong.passed and "valeurs absolues" not in wrong.message
    result = check_triplanar_blend(BLEND)
    assert result.passed, result.message
    for words in PASS_WORDS["q12"]:
        assert words in result.message and words in answers.reveal("q12")
    for words in ANSWER_WORDS["q12"]:
        assert words not in result.message


def _cell(name, tag):
    cells = nbformat.read(NOTEBOOKS / f"{name}.ipynb", 4).cells
    return next(c.source for c in cells if tag in c.metadata.get("tags", []))


@pytest.mark.gl
def test_06s_number_predictions_hold_near_the_measure_only():
    """p06_occlusion's comment (now p13_occlusion, in 13) once suggested 0.9, which held (the
    measure is 0.73, the default tolerance 25 %): a student copying the example got YOUR GUESS
    HELD.  Each numeric prediction of 06 (and the occlusion one, moved to 13) holds for its
    measured value, misses 20 % away, and no number in its comment holds."""
    texture = mc.rock_texture(64)
    rock = mc.shading_surface(composite_body("noise"), bounds=mc.SHAPE_BOUNDS, cells=64,
                              options=mc.SurfaceOptions(occlusion_rays=16))
    view = dict(camera=mc.OrbitCamera(yaw=35, pitch=20, up="z"), size=(320, 320))
    style = mc.Style(texturing="triplanar", texture=texture, texture_scale=1.5)
    off = mc.render(rock, style=replace(style, occlusion=False), **view)
    on = mc.render(rock, style=replace(style, occlusion=True), **view)
    measures = {"p13_occlusion": brightness_ratio(off, on),  # moved to 13
                "p06_stretched": 100 * naive_stretch_share(rock, 2.0)}
    notebooks = {"p13_occlusion": "13_texturing_further", "p06_stretched": "06_triplanar_texturing"}
    for pid, measured in measures.items():
        source = _cell(notebooks[pid], pid)
        examples = [float(x) for x in re.findall(r"#.*?(\d+\.\d+|\d+)", source)]
        for guess, kind in [(measured, "HELD"), (1.2 * measured, "MISSED"),
                            (0.8 * measured, "MISSED"), *((x, "MISSED") for x in examples)]:
            exec(source.replace("...", repr(guess)), {"answers": answers})
            assert answers.held(pid, measured, look="").kind == kind, (pid, guess, measured)
