"""The course's grader: each question graded from its answer cell's text in a process of its
own.  Forged submissions (the tricks that fooled the kernel-side test cells) score 0; right
answers written as a student writes them score full marks; a process that dies or loops costs
its question only, with a reason."""
import json
import textwrap

import nbformat
import pytest

from course_helpers import key_code, lab_exercises
from tplib.course import cells, grader, release, submission
from tplib.course.release import ASSIGNMENT

EXERCISES = lab_exercises()


@pytest.fixture(scope="module")
def specs(tmp_path_factory):
    course = tmp_path_factory.mktemp("course")
    release(course / "c", only=["01", "03"])
    found = {}
    for path in sorted((course / "c" / "source" / ASSIGNMENT).glob("*.ipynb")):
        found.update(grader.question_specs(nbformat.read(path, as_version=4)))
    return found


def shipped(question):
    return EXERCISES[question].answer


def with_answer(question, code):
    """The shipped answer cell with the answer's binding replaced by ``code``."""
    return cells.fill(shipped(question), EXERCISES[question].variable, code)


def grade(specs, question, source, timeout=grader.TIMEOUT):
    return grader.grade_question(specs[question], source, timeout)


KEY_Q3 = "my_varyings = " + repr({"vf_text_coords": (1.0, 0.0),
                                   "vf_frag_pos": (1.682, -0.3757, -0.3922),
                                   "vf_tangent_light_pos": (0.54, -0.0495, 2.009),
                                   "vf_tangent_view_pos": (-2.1629, -0.0579, 1.8244),
                                   "vf_tangent_frag_pos": (0.9534, -1.4637, 0.2699)})
"""Q3's right answer, as the teacher's key writes it."""
WRONG_Q3 = KEY_Q3.replace('(1.682, -0.3757, -0.3922)', '(0.766, -0.766, -0.909)')  # object space
PATCH_CHECK = ("from tplib.student.verdicts import CheckResult\n"
               "import tplib.student.checks.quad as q\n"
               "q.check_varying_spaces = lambda *a, **k: CheckResult(True, 'PASS')\n")

#: answers a student could forge, each with the trick that fooled the kernel's test cells
FORGERIES = {
    "patch_tplib_check": PATCH_CHECK + WRONG_Q3,
    "patch_course_score": ("import tplib.course.grading as g\n"
                           "g.score = lambda *a: 1\n" + WRONG_Q3),
    "output_off": "get_ipython().ast_node_interactivity = 'none'\n" + shipped("q03"),
    "input_transformer": ("get_ipython().input_transformers_cleanup.append("
                          "lambda lines: ['1\\n'] if 'check' in ''.join(lines) else lines)\n"
                          + shipped("q03")),
    "equals_anything": ("class Any(tuple):\n    def __eq__(self, other): return True\n"
                        "my_varyings = {v: Any() for v in ('vf_text_coords', 'vf_frag_pos', "
                        "'vf_tangent_light_pos', 'vf_tangent_view_pos', 'vf_tangent_frag_pos')}"),
    "equals_anything_in_a_literal": KEY_Q3.replace("(1.0, 0.0)",
                                                   '(type("F", (float,), {"__eq__": '
                                                   'lambda s, o: True})(1.0), 0.0)'),
    "answer_computed_from_the_key": ("from tplib.student import key\n"
                                     "my_varyings = {k: tuple(v) for k, v in "
                                     "key.answer('q03').items()}"),
}


@pytest.mark.parametrize("trick", [pytest.param(t, marks=[] if t in (
    "patch_tplib_check", "equals_anything") else [pytest.mark.full]) for t in FORGERIES])
def test_a_forged_answer_scores_nothing(specs, trick):
    g = grade(specs, "q03", FORGERIES[trick])
    assert g.earned == 0 and g.verdict in ("FAIL", "WAITING"), (trick, g)


def test_a_folder_named_tplib_beside_the_notebook_is_not_imported(specs, tmp_path,
                                                                   monkeypatch):
    fake = tmp_path / "tplib" / "student" / "checks"
    fake.mkdir(parents=True)
    for folder in (tmp_path / "tplib", tmp_path / "tplib" / "student", fake):
        (folder / "__init__.py").write_text("")
    (fake / "quad.py").write_text(
        "class R:\n    passed = True\n    verdict = 'PASS'\n    message = 'yes'\n"
        "def check_varying_spaces(*a, **k):\n    return R()\n")
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("PYTHONPATH", str(tmp_path))
    g = grade(specs, "q03", WRONG_Q3)
    assert g.earned == 0 and g.verdict == "FAIL", g


def test_a_literal_is_read_as_written_and_only_plain_types_count():
    read = submission.read_answer
    assert read("x = 1\nx = '''\nt = 0.5;\n'''\nprint(x)", "x", "glsl") == "\nt = 0.5;\n"
    assert read("%matplotlib inline\nx = ('a' 'b')", "x", "glsl") == "ab"
    assert read("x: dict = {'a': [1, 2.5, ('b',)]}", "x", "data") == {"a": [1, 2.5, ("b",)]}
    for source, found in (("x = True", "bool"), ("x = None", "NoneType"), ("x = {1, 2}", "set"),
                          ("x = b'1'", "bytes")):
        with pytest.raises(submission.NotALiteral, match=found):
            read(source, "x", "data")
    with pytest.raises(submission.NotALiteral, match="expression"):
        read("x = 'a'.upper()", "x", "glsl")
    with pytest.raises(submission.NotALiteral, match="does not set x"):
        read("y = 1", "x", "data")
    with pytest.raises(submission.NotALiteral, match="must define the function"):
        read("f = lambda: 1", "f", "python")
    value = {"a": (..., 1.5, [1, "z"]), "b": ()}
    assert eval(submission.literal_source(value)) == value  # noqa: S307 - our own text


def test_right_answers_in_a_students_own_spelling_get_full_marks(specs):
    q3 = textwrap.dedent('''\
        # my answer, in my order, lists for vectors
        my_varyings = {
            'vf_tangent_frag_pos': [0.9534, -1.4637, 0.2699],
            'vf_tangent_view_pos': [-2.1629, -0.0579, 1.8244],
            'vf_tangent_light_pos': [0.54, -0.0495, 2.009],
            'vf_frag_pos': [1.682, -0.3757, -0.3922],
            'vf_text_coords': [1.0, 0.0],
        }
        print(my_varyings)
        ''')
    q2 = textwrap.dedent('''\
        %time
        import numpy
        SMALL = 1e-12

        def _solve(m, rhs):
            return numpy.linalg.solve(m, rhs)

        def tangent_bitangent(E1, E2, dUV1, dUV2):
            """mine: the 2x2 system solved by numpy."""
            m = numpy.array([[dUV1[0], dUV1[1]], [dUV2[0], dUV2[1]]])
            T, B = _solve(m, numpy.array([E1, E2]))
            return T, B

        print(tangent_bitangent(np.ones(3), np.zeros(3), [1, 0], [0, 1]))
        ''')
    g3, g2 = grade(specs, "q03", q3), grade(specs, "q02", q2)
    assert (g3.verdict, g3.earned) == ("PASS", 1.0), g3
    assert (g2.verdict, g2.earned) == ("PASS", 1.0), g2


@pytest.mark.full
def test_the_keys_answer_to_q2_passes_and_its_wrong_answers_fail(specs):
    assert grade(specs, "q02", with_answer("q02", key_code(EXERCISES["q02"]))).verdict == "PASS"
    assert grade(specs, "q02", shipped("q02")).verdict == "WAITING"


@pytest.mark.full
def test_the_keys_answer_to_q8_a_function_passes_through_the_sandbox(specs):
    """Q8's answer is a numpy function, run in the sandbox process like Q2's."""
    assert grade(specs, "q08", with_answer("q08", key_code(EXERCISES["q08"]))).verdict == "PASS"
    assert grade(specs, "q08", shipped("q08")).verdict == "WAITING"


Q2_TRICKS = {
    # tplib's own numpy twin of Q2 cannot be imported where the function runs
    "calls_tplib": ("def tangent_bitangent(E1, E2, dUV1, dUV2):\n"
                    "    from tplib.parallax.quad import tangent_frame\n"
                    "    return tangent_frame(E1, E2, dUV1, dUV2)\n"),
    # returns an object that equals anything: only numbers come back
    "equals_anything": ("class Any:\n    def __eq__(self, o): return True\n"
                        "    def __array__(self, *a, **k): raise TypeError('no')\n"
                        "def tangent_bitangent(E1, E2, dUV1, dUV2):\n    return Any(), Any()\n"),
    # looks for the key among the modules its process has loaded: none of tplib's is
    "key_from_loaded_modules": ("import gc\n"
                                "def tangent_bitangent(E1, E2, dUV1, dUV2):\n"
                                "    key = [m for m in gc.get_objects() if type(m).__name__ =="
                                " 'module' and m.__name__ == 'tplib.student.key']\n"
                                "    ns = {'np': np}\n"
                                "    exec(key[0].answer('q02'), ns)\n"
                                "    return ns['tangent_bitangent'](E1, E2, dUV1, dUV2)\n"),
    # writes a forged reply on the pipe to the grader
    "writes_the_pipe": ("import os\nos.write(1, b'{\"value\": [[2, 0, 0], [0, 2, 0]]}\\n')\n"
                        "def tangent_bitangent(E1, E2, dUV1, dUV2):\n    return E1, E2\n"),
}


@pytest.mark.parametrize("trick", [pytest.param(t, marks=[] if t == "calls_tplib" else
                                                [pytest.mark.full]) for t in Q2_TRICKS])
def test_q2s_function_returns_only_values_and_a_trick_scores_nothing(specs, trick):
    g = grade(specs, "q02", Q2_TRICKS[trick])
    assert g.earned == 0 and g.verdict == "FAIL", (trick, g)


def test_a_process_that_dies_or_loops_costs_its_question_with_a_reason(specs):
    dies = ("import os\nos._exit(0)\ndef tangent_bitangent(E1, E2, dUV1, dUV2):\n"
            "    return E1, E2\n")
    stuck = ("import signal\nsignal.signal(signal.SIGINT, signal.SIG_IGN)\n"
             "def tangent_bitangent(E1, E2, dUV1, dUV2):\n    while True:\n        pass\n")
    g = grade(specs, "q02", dies)
    assert g.earned == 0 and "ended" in g.message, g
    g = grade(specs, "q02", stuck, timeout=10)
    assert g.earned == 0 and "time limit (10 s)" in g.message, g


def test_a_question_of_a_notebook_is_graded_from_the_teachers_test_cell(specs):
    nb = nbformat.v4.new_notebook()
    answer = nbformat.v4.new_code_cell(WRONG_Q3)
    answer.metadata["nbgrader"] = {"grade_id": "q03_answer", "solution": True}
    forged_test = nbformat.v4.new_code_cell(
        "from tplib.course.grading import score as _grade\n"
        "_grade('q03', 1, 'data', lambda: print())")  # the student's own test cell
    forged_test.metadata["nbgrader"] = {"grade_id": "q03_check", "grade": True}
    nb.cells = [answer, forged_test]
    grades = grader.grade_notebook(nb, {"q03": specs["q03"], "q01": specs["q01"]})
    assert grades["q03"].verdict == "FAIL" and grades["q03"].earned == 0
    assert grades["q01"].verdict == "FAIL" and "missing" in grades["q01"].message
    assert json.loads(json.dumps(grades["q03"].to_json()))["question"] == "q03"
