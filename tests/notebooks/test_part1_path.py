"""Part 1's notebooks (00-02, and 10 going further) as the lab's path wants them, read from the
committed files (no kernel): within their word budget, every prediction a cell checked against
a measured value, Q2's formula and Q4's neighbours off the page before their exercises, the
content errors of Q1 and Q3 fixed, no code shown through ``inspect``.
"""
from __future__ import annotations

import ast
import re
from pathlib import Path

import nbformat
import pytest

from key_lines import code_lines
from notebook_words import markdown_words
from tplib.student import key as _key

NOTEBOOKS = Path(__file__).resolve().parents[2] / "notebooks"
PART1 = {"00": "00_start_here.ipynb", "01": "01_normal_mapping.ipynb",
         "02": "02_parallax_mapping.ipynb", "10": "10_parallax_further.ipynb"}
LESSONS = {"00": "start_here", "01": "normal_mapping", "02": "parallax_mapping",
           "10": "parallax_further"}
"""Each notebook's lesson module (tplib.lessons)."""
#: at most 7,500 words of markdown in 00-06, of which 00-02 take at most 3,000
WORD_BUDGET = 3000
#: the modules whose named functions measure what a prediction is compared with
MEASURING = {"lesson", "p1"}


def _cells(number):
    return nbformat.read(NOTEBOOKS / PART1[number], as_version=4).cells


def _tags(cell):
    return set(cell.metadata.get("tags", []))


def _exercise(cells, question):
    return next(i for i, c in enumerate(cells) if {"exercise", question} <= _tags(c))


def test_the_word_counter_counts_markdown_only():
    nb = nbformat.v4.new_notebook(cells=[
        nbformat.v4.new_markdown_cell("# A title\n\nfive words, one `code`"),
        nbformat.v4.new_code_cell("print('these words are code, not lesson text')")])
    assert markdown_words(nb) == 7


def test_00_to_02_stay_within_their_word_budget():
    words = {n: markdown_words(NOTEBOOKS / PART1[n]) for n in ("00", "01", "02")}
    assert sum(words.values()) <= WORD_BUDGET, words


# --- predictions -------------------------------------------------------------------------------

def _calls(source, name):
    for node in ast.walk(ast.parse(source)):
        if (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)
                and node.func.attr == name and getattr(node.func.value, "id", "") == "answers"):
            yield node


def _measured_by(cells, name):
    """The value last assigned to ``name`` in the notebook's code cells (None if never)."""
    value = None
    for cell in cells:
        if cell.cell_type == "code":
            for node in ast.walk(ast.parse(cell.source)):
                if isinstance(node, ast.Assign) and any(
                        getattr(t, "id", None) == name for t in node.targets):
                    value = node.value
    return value


@pytest.mark.parametrize("number", sorted(PART1))
def test_each_prediction_is_held_against_a_measured_value(number):
    cells = _cells(number)
    predictions = [(i, c) for i, c in enumerate(cells) if "prediction" in _tags(c)]
    assert len(predictions) >= (1 if number == "00" else 2), f"{number}: {len(predictions)}"
    for index, cell in predictions:
        (call,) = list(_calls(cell.source, "predict"))
        pid = call.args[0].value
        assert pid in _tags(cell) and pid.startswith(f"p{number}_"), (number, pid, _tags(cell))
        assert isinstance(call.args[1], ast.Constant) and call.args[1].value is Ellipsis, (
            f"{number} {pid}: as shipped the prediction waits (...)")
        held = [h for c in cells[index + 1:] if c.cell_type == "code"
                for h in _calls(c.source, "held") if h.args[0].value == pid]
        assert len(held) == 1, f"{number}: {pid} is held {len(held)} times after its cell"
        measured = held[0].args[1]
        while isinstance(measured, ast.Attribute) and isinstance(measured.value, ast.Name):
            measured = _measured_by(cells, measured.value.id)  # table.shrink: table = p1.f()
        assert isinstance(measured, ast.Call), f"{number} {pid}: a literal typed in the notebook"
        func = measured.func
        assert isinstance(func, ast.Attribute) and getattr(func.value, "id", "") in MEASURING, (
            f"{number} {pid}: measured by {ast.unparse(measured)}, not a function of the "
            f"notebook's lesson module or of tplib.parallax")
        assert any(k.arg == "look" for k in held[0].keywords)


def test_the_going_further_notebook_is_linked_where_it_branches_off():
    """From 02, after Q4's exercise (10 shows offset limiting, the answer but for one division),
    and from no cell before it."""
    cells = _cells("02")
    links = [i for i, c in enumerate(cells) if f"({PART1['10']})" in c.source]
    assert links and min(links) > _exercise(cells, "q04"), links
    for index, cell in enumerate(_cells("01")):
        assert PART1["10"] not in cell.source, f"01 cell {index} links to {PART1['10']}"


# --- Q1: the report's « ombre » is the ombre propre; no ombre portée can appear ---------------

def test_q1s_box_says_ombre_propre_not_ombre_portee_and_measures_both():
    cells = _cells("01")
    q2 = next(i for i, c in enumerate(cells) if c.source.startswith("## Q2"))
    boxes = [i for i, c in enumerate(cells[:q2]) if "Le rapport dit" in c.source]
    assert len(boxes) == 1
    box = cells[boxes[0]].source
    assert re.search(r"ombre propre\*?,\s+pas\s+(?:une\s+|d')\*?ombre portée", box), box
    assert "aucune ombre" not in box  # the report's « ombre » is not wrong: it is shading
    following = next(c for c in cells[boxes[0] + 1:] if c.cell_type == "code")
    assert "shading_report" in following.source


def test_the_shading_report_measures_ombre_propre_and_no_ombre_portee():
    pytest.importorskip("moderngl")
    from tplib.lessons.part1.measurements import shading_not_shadow
    from tplib.lessons.part1.tables import shading_report

    m = shading_not_shadow()
    assert m["away_darkening"] > 10 / 255 and m["flat_difference"] < 1.5 / 255
    text = shading_report()
    assert f"{m['away_darkening'] * 255:.0f}/255 darker" in text and "ombre portée" in text


# --- Q2: the formula is not on the page before the exercise ----------------------------------

FORMULA = [re.compile(p) for p in (
    r"\\Delta U_1\s*\\Delta V_2\s*-\s*\\Delta U_2\s*\\Delta V_1",   # the determinant, LaTeX
    r"ΔU1\s*·?\s*ΔV2\s*[−-]\s*ΔU2\s*·?\s*ΔV1",                     # ... and in plain text
    r"\\begin\{bmatrix\}\s*\\Delta V_2",                            # the inverse matrix
    r"(?<!check_)tangent_frame\(", r"triangle_uv_panel\(", r"\.tangent\b",  # tplib's twin
)]


def _squeezed(text):
    return re.sub(r"\s+", "", text)


def test_q2s_formula_is_not_on_the_page_before_its_exercise():
    cells = _cells("01")
    key_lines = code_lines(_key.answer("q02"), "#")  # the def line is the cell's own
    assert key_lines
    for index, cell in enumerate(cells[:_exercise(cells, "q02") + 1]):
        shown = [p.pattern for p in FORMULA if p.search(cell.source)]
        shown += [line for line in key_lines if line in _squeezed(cell.source)]
        assert not shown, f"01 cell {index} shows Q2's answer before its exercise: {shown}"


def test_the_formula_pattern_finds_the_old_page():
    """Control: the cell main had above Q2's exercise is caught."""
    old = (r"$$\begin{bmatrix} T \\ B \end{bmatrix} = \frac{1}{\Delta U_1 \Delta V_2 - "
           r"\Delta U_2 \Delta V_1}\begin{bmatrix} \Delta V_2 & -\Delta V_1 \\ \end{bmatrix}$$")
    assert any(p.search(old) for p in FORMULA)
    assert any(p.search("frame = px.tangent_frame(positions, uvs)") for p in FORMULA)


# --- Q3: texture coordinates are in texture (UV) space ---------------------------------------

def test_q3_offers_texture_space_and_01_calls_it_uv_space():
    cells = _cells("01")
    prose = cells[_exercise(cells, "q03") - 1].source
    assert '`"texture"` (UV space)' in prose, prose
    for index, cell in enumerate(cells):
        assert not re.search(r"(?i)\btexture[ -]space", cell.source), (
            f"01 cell {index} says 'texture space': 01 calls it UV space")


# --- Q4: the listing shows only what the exercise needs -------------------------------------

BEYOND_Q4 = ("offset_limited", "steep", "viewDir.xy * (height", "/ layers", "parallax_shadow")


def test_q4s_listing_is_the_function_only_and_nothing_beyond_the_lab_shows_before():
    from printed_text import printed_shader_text

    cells = _cells("02")
    before = cells[:_exercise(cells, "q04") + 1]
    printed = [printed_shader_text(c.source) for c in before if c.cell_type == "code"]
    listing = [p for p in printed if "parallax.glsl" in p]
    assert len(listing) == 1 and len(listing[0].splitlines()) <= 10, listing
    for index, cell in enumerate(before):
        text = cell.source + "\n" + (printed_shader_text(cell.source) if cell.cell_type == "code"
                                     else "")
        found = [term for term in BEYOND_Q4 if term in text]
        assert not found, f"02 cell {index} shows {found} before Q4's exercise"


# --- a small API: no code shown through inspect ----------------------------------------------

@pytest.mark.parametrize("number", ["00", "01", "02"])
def test_no_code_is_shown_through_inspect(number):
    for index, cell in enumerate(_cells(number)):
        if cell.cell_type == "code":
            assert "inspect" not in cell.source, f"{number} cell {index} uses inspect"


def _predictions_with_their_held(number):
    """(predict call, held call) source pairs of notebook ``number``."""
    cells = _cells(number)
    for index, cell in enumerate(cells):
        if "prediction" in _tags(cell):
            (call,) = list(_calls(cell.source, "predict"))
            pid = call.args[0].value
            held = next(h for c in cells[index + 1:] if c.cell_type == "code"
                        for h in _calls(c.source, "held") if h.args[0].value == pid)
            yield call, held


@pytest.mark.gl
@pytest.mark.parametrize("number", sorted(PART1))
def test_the_measured_value_is_one_a_student_can_guess(number):
    """Run each held cell's measurement (as the notebook does) after a guess: the verdict is
    HELD or MISSED, and for a choice the measured value is one of the choices offered."""
    import importlib

    import tplib.parallax as p1
    from tplib.student import answers

    lesson = importlib.import_module("tplib.lessons." + LESSONS[number])
    namespace = {"p1": p1, "lesson": lesson, "answers": answers}
    for predict, held in _predictions_with_their_held(number):
        pid = predict.args[0].value
        choices = next((ast.literal_eval(k.value) for k in predict.keywords if k.arg == "choices"),
                       None)
        measured = held.args[1]
        if not isinstance(measured, ast.Call):
            continue  # a value computed by an earlier cell (checked by the test above)
        value = eval(compile(ast.Expression(measured), pid, "eval"), namespace)
        if choices is not None:
            assert value in choices, f"{number} {pid}: measured {value!r}, choices {choices}"
            answers.predict(pid, choices[0], choices=choices)
        else:
            assert isinstance(value, (int, float)), (pid, value)
            answers.predict(pid, 0)
        assert answers.held(pid, value, look="").kind in ("HELD", "MISSED")


# --- Q3: the spaces are on no cell of 01, not even the box under the exercise ---------------

#: how 01's prose could state a varying's space (English and French)
SPACE_WORDS = {"world": ("world", "monde"), "tangent": ("tangent space", "repère tangent",
                                                         "repère **tangent**"),
               "texture": ("texture (uv)", "espace de texture", "uv space")}


def test_q3s_spaces_are_stated_in_no_cell_of_01():
    """The « En réalité » box once said each varying's space under the exercise: Q3's answer
    one scroll away. The correction is printed by p1.space_correction, after the PASS."""
    for index, cell in enumerate(_cells("01")):
        text = cell.source.lower()
        for varying, (space, _matrix) in _key.answer("q03").items():
            if varying.lower() in text or (varying.startswith("vf_tangent")
                                           and "vf_tangent_" in text):
                said = [w for w in SPACE_WORDS[space] if w in text]
                assert not said, f"01 cell {index} says {varying} is in {space} space: {said}"


def test_the_q3_correction_follows_the_box_and_waits_for_the_pass():
    cells = _cells("01")
    box = next(i for i, c in enumerate(cells) if "Le rapport dit" in c.source
               and "vf_frag_pos" in c.source)
    assert box > _exercise(cells, "q03")
    assert "lesson.space_correction(" in cells[box + 1].source


@pytest.mark.gl
def test_space_correction_is_q3s_answer_only_after_its_pass():
    from tplib.lessons import normal_mapping as lesson
    from tplib.student import answers

    answers._passed.pop("q03", None)
    assert answers.passed("q03", "by hand").passed  # a hand-made PASS unlocks nothing
    before = lesson.space_correction()
    assert "world" not in before and "first" in before, before
    spaces = {v: tuple(s) for v, s in _key.answer("q03").items()}
    assert lesson.check_varying_spaces(spaces).passed
    after = lesson.space_correction()
    assert "vf_frag_pos: world space" in after and "e-0" in after, after


# --- predictions come before what measures them -------------------------------------------------

def test_p02_grazing_is_asked_before_the_table_that_answers_it():
    cells = _cells("02")
    asked = next(i for i, c in enumerate(cells) if "p02_grazing" in _tags(c))
    table = next(i for i, c in enumerate(cells) if "offset_table()" in c.source)
    assert asked < table


def test_the_page_around_q4_does_not_spell_the_offset():
    """A student who scrolls past Q4's exercise (or runs its hints) reads no formula: the
    offset's length as tan θ · height · height_scale, or the division by viewDir.z."""
    from tplib.student import answers

    text = "\n".join(c.source for c in _cells("02")) + "\n".join(answers.HINTS["q04"])
    for term in ("tan θ · height", "divides by viewDir.z", "/ viewDir.z", "viewDir.z is small"):
        assert term not in text, term


# --- help() on tplib.parallax tells no answer ---------------------------------------------------

#: what a docstring of tplib.parallax once said of Q1's decode, Q3's spaces and Q4's offset
ANSWER_PHRASES = ("(rgb − 128) / 127", "· 2 − 1", "normalises after decoding", "world space: Q3",
                  "vf_frag_pos is in world space", "tangent space (T, B, N)", "tan θ · height",
                  "divides by viewDir.z", "frag_pos_vs_world")


def test_help_on_tplib_parallax_tells_no_answer():
    """The copying student runs help() on every function the page calls (and on the modules)."""
    import importlib
    import pydoc

    import tplib.parallax as p1

    for module in [p1, *(importlib.import_module("tplib.lessons." + m) for m in LESSONS.values())]:
        for name in [None, *module.__all__]:
            obj = module if name is None else getattr(module, name)
            if not callable(obj) and obj is not module:
                continue
            text = pydoc.render_doc(obj, renderer=pydoc.plaintext)
            found = [phrase for phrase in ANSWER_PHRASES if phrase in text]
            assert not found, f"help({module.__name__}.{name or ''}) says {found}"


# --- 10: its predictions are questions, not read off the page above them ------------------------

def test_10s_intro_does_not_answer_which_mode_holds_the_relief_best():
    cells = _cells("10")
    asked = next(i for i, c in enumerate(cells) if "p10_best" in _tags(c))
    above = "\n".join(c.source for c in cells[:asked] if c.cell_type == "markdown")
    for verdict in ("layers disappear", "relief flattens", "visible **layering**",
                    "cannot explode"):
        assert verdict not in above, verdict


@pytest.mark.gl
def test_p10_layers_does_not_hold_a_guess_of_no_shrink():
    """Its tolerance once held 1 ('it does not shrink') against a measured 1.8."""
    from tplib import parallax as p1
    from tplib.lessons import parallax_further as lesson
    from tplib.student import answers

    cells = _cells("10")
    (call,) = [c for cell in cells if "p10_layers" in _tags(cell)
               for c in _calls(cell.source, "predict")]
    tolerance = next(ast.literal_eval(k.value) for k in call.keywords if k.arg == "tolerance")
    close = dict(view=p1.QuadView(camera_pitch=70.0, camera_yaw=20.0, camera_distance=2.2),
                 height_scale=0.08, size=512)
    shrink = lesson.steep_against_pom(close, layers=(8, 16, 32, 64)).shrink
    for guess, kind in ((1, "MISSED"), (round(shrink), "HELD"), (8, "MISSED")):
        answers.predict("p10_layers", guess, tolerance=tolerance)
        assert answers.held("p10_layers", shrink, look="").kind == kind, (guess, shrink)


def test_10_does_not_relate_offset_limiting_to_q4s_division():
    """10 comes after Q4, but a student may open it first: it does not say that offset limiting
    is the lab's offset without the division by viewDir.z (one step from Q4's answer), nor
    print offset limiting's body."""
    text = "\n".join(c.source for c in _cells("10"))
    for term in ("division by `viewDir.z`", "without the division", "offset_limited_mapping"):
        assert term not in text, term
