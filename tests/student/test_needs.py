"""What needs an answer not passed yet (tplib.student.needs), on a student's install (no key
drawn: TPLIB_DRAW_WITH_KEY unset, nothing passed): a lesson function waits, naming the question
and its notebook; a prediction waits on it instead of judging; once the student's lines passed,
or with the key drawn, the function runs; the figure book names a waiting figure instead of
drawing it."""
import pytest

from tplib.lessons import figure_book
from tplib.student import blocks, needs, predictions


@pytest.fixture
def student(monkeypatch, tmp_path):
    monkeypatch.delenv("TPLIB_DRAW_WITH_KEY", raising=False)
    monkeypatch.setenv("TPLIB_PASSED_DIR", str(tmp_path / "passed"))
    blocks._passed.clear()
    blocks.shaders.block_source_changed()  # the caches know the blocks, not this setting
    yield
    monkeypatch.undo()
    blocks._passed.clear()
    blocks.shaders.block_source_changed()


@needs.needs("q05", "q06")
def measured():
    return "every slice"


def test_before_the_answers_the_function_waits_naming_each_question_and_notebook(student):
    waiting = measured()
    assert isinstance(waiting, needs.Needs) and waiting.questions == ("q05", "q06")
    assert str(waiting).startswith("WAITING for an earlier answer: ")
    assert "needs Q5's answer" in waiting and "needs Q6's answer" in waiting
    assert waiting.count("pass Q5's check in 03_marching_cubes_passes.ipynb") == 1
    assert "WAITING for an earlier answer" in waiting._repr_html_()
    assert waiting.where() == ("Q5 (03_marching_cubes_passes.ipynb), "
                               "Q6 (03_marching_cubes_passes.ipynb)")
    assert measured.needs == ("q05", "q06")


def test_what_is_taken_from_a_waiting_measurement_still_waits(student):
    waiting = measured()
    assert 100 * waiting is waiting and waiting * 2 is waiting
    assert waiting.shrink is waiting  # an attribute of a table not measured
    with pytest.raises(AttributeError):
        waiting._repr_png_  # IPython's probes still find nothing


def test_a_prediction_waits_on_it_instead_of_judging(student):
    predictions.predict("p03_test", "every slice", choices=("every slice", "no slice"))
    verdict = predictions.held("p03_test", measured(), look="look here")
    assert verdict.kind == "WAITING" and not verdict
    assert "needs Q5's answer" in verdict.message and "look here" not in verdict.message


def test_once_the_students_lines_passed_the_function_runs(student):
    blocks.use_passed("q05", "int cube_case = 0;", keep=False)
    assert needs.missing(("q05", "q06")) == ("q06",)
    assert measured().questions == ("q06",)
    blocks.use_passed("q06", "v_slice = 0;", keep=False)
    assert measured() == "every slice"


def test_with_the_key_drawn_nothing_waits(monkeypatch, student):
    monkeypatch.setenv("TPLIB_DRAW_WITH_KEY", "1")
    assert measured() == "every slice"


def test_a_question_without_a_block_is_refused():
    with pytest.raises(ValueError, match="no exercise block answers 'q07'"):
        needs.needs("q07")


def test_the_figure_book_names_a_waiting_figure_instead_of_drawing_it(student, tmp_path):
    lines = []
    out = tmp_path / "figures"
    written = figure_book.write_figures(out, only="q12_occlusion", log=lines.append)
    assert written == [] and not (out / "q12_occlusion.png").exists()
    assert lines == ["q12_occlusion not drawn: it needs the answers to "
                     "Q5 (03_marching_cubes_passes.ipynb), Q6 (03_marching_cubes_passes.ipynb); "
                     "pass their checks, then run the figures again."]
    assert "q12_occlusion" in (out / "index.html").read_text()


def test_every_figure_drawn_with_a_step_names_its_question():
    book = figure_book.registry()
    surfaces = [name for name in book if name[:3] in ("q09", "q10", "q11", "q12")]
    assert surfaces and all({"q05", "q06"} <= set(book[name].needs) for name in surfaces)
    assert set(book["q04_parallax_result"].needs) == {"q01", "q04"}


@needs.needs("q05", made_before=lambda records: len(records) == 0)
def records_shown(records):
    return f"{len(records)} records"


def test_an_input_made_before_the_answer_passed_says_to_run_its_cell_again(student):
    assert records_shown([]).questions == ("q05",)  # not passed: the usual wait
    blocks.use_passed("q05", "int cube_case = 0;", keep=False)
    stale = records_shown([])
    assert stale.questions == ("q05",)
    assert "made before Q5's answer passed: run again the cell above" in stale
    assert records_shown([1, 2]) == "2 records"

