"""Fixtures and options shared by the unit tests.

* ``-m gl`` / ``-m "not gl"``: the tests that run OpenGL (modules marked ``pytestmark =
  pytest.mark.gl``) or the plain-numpy ones.
* Every ``gl`` test is checked for leaked GL objects of the kinds no cache keeps (vertex arrays,
  samplers); ``@pytest.mark.no_leak_check`` opts a test out.  ``assert_no_gl_leak`` checks
  every kind over repeated rounds, after a warm-up that fills the caches.
* ``--update-references`` rewrites ``tests/reference/*.png`` from this run's pictures.
* ``@pytest.mark.full``: a whole parametrised table or a slow end-to-end test.  The default run
  (the README's ``pytest``) skips it, saying why; CI (``CI=true``) and ``TPLIB_FULL_TESTS=1``
  run it.  A table keeps a representative sample in the default run (:mod:`full_tables`).
"""
import os
from pathlib import Path

import pytest

import reference_images
import tplib.gl as gl

TEST_SHADERS = Path(__file__).parent / "glsl"


def pytest_addoption(parser):
    parser.addoption("--update-references", action="store_true", default=False,
                     help="write tests/reference/*.png from this run's pictures instead of "
                          "comparing with them")


def pytest_configure(config):
    config.addinivalue_line("markers", "gl: the test runs OpenGL through tplib.gl "
                                       "(deselect with -m 'not gl')")
    config.addinivalue_line("markers", "no_leak_check: skip the automatic check that a gl test "
                                       "leaves no uncached GL object behind")
    config.addinivalue_line("markers", "full: a whole table or a slow end-to-end test, run in CI "
                                       "(CI=true) and with TPLIB_FULL_TESTS=1")
    reference_images.UPDATE = config.getoption("--update-references")


def run_full_tests() -> bool:
    """True in CI (``CI=true``) or with ``TPLIB_FULL_TESTS=1``: the ``full`` tests run too."""
    return (os.environ.get("CI", "").strip().lower() == "true"
            or os.environ.get("TPLIB_FULL_TESTS", "").strip() == "1")


FULL_SKIP_REASON = ("a full-table or slow end-to-end test: run with TPLIB_FULL_TESTS=1 "
                    "(CI=true runs it)")


FULL_NOTEBOOKS = ("03_marching_cubes_passes.ipynb", "05_density_functions.ipynb",
                  "06_triplanar_texturing.ipynb", "07_under_the_hood.ipynb")
"""Notebooks the README's run leaves to CI (the four longest: 260 of the notebooks' 350 s,
measured with --durations on a loaded machine); their code's unit tests still run.  A
notebook named on the command line (``pytest notebooks/03_...``) always runs."""

NOTEBOOK_SKIP_REASON = ("a long notebook, run in CI (CI=true) and with TPLIB_FULL_TESTS=1; "
                        "or name it: pytest notebooks/NAME.ipynb")


FRENCH_SKIP_REASON = ("a French notebook, run in CI (CI=true) and with TPLIB_FULL_TESTS=1: its "
                      "code is the English notebook's (tests/notebooks/test_french_edition.py), "
                      "and tests/notebooks/test_french_outputs.py runs 00-02 and 04 in every "
                      "run; or name it: pytest notebooks/fr/NAME.ipynb")
"""The French edition under nbval: CI's, as the longest English notebooks are."""


LONGEST_FIRST = ("test_course.py", "test_hub.py",  # CI's longest: nbgrader's whole lab, the hub
                 "test_grader.py", "test_class_report.py",  # a process per graded question
                 "test_browser.py", "test_first_contact.py", "11_marching_cubes_further.ipynb",
                 "test_exercises_as_shipped.py", "test_preview.py", "10_parallax_further.ipynb")
"""Test files handed to the two test processes first (the longest of CI's run, then of the
README's, from ``--durations``): a long file started last would run on alone while the other
process idles."""


def pytest_collection_modifyitems(config, items):
    # a stable sort: each file's tests (a notebook's cells) keep their order
    first = {name: i for i, name in enumerate(LONGEST_FIRST)}
    items.sort(key=lambda item: first.get(item.path.name, len(first)))
    if run_full_tests():
        return
    skip = pytest.mark.skip(reason=FULL_SKIP_REASON)
    named = {Path(arg.split("::")[0]).name for arg in config.args}
    notebook_skip = pytest.mark.skip(reason=NOTEBOOK_SKIP_REASON)
    french_skip = pytest.mark.skip(reason=FRENCH_SKIP_REASON)
    for item in items:
        if item.get_closest_marker("full") is not None:
            item.add_marker(skip)
        elif item.path.name in FULL_NOTEBOOKS and item.path.name not in named:
            item.add_marker(notebook_skip)
        elif (item.path.suffix == ".ipynb" and item.path.parent.name == "fr"
              and not {item.path.name, "fr"} & named):
            item.add_marker(french_skip)


UNCACHED_KINDS = ("VertexArray", "Sampler")
"""GL object kinds no tplib cache keeps: any left alive after a test is a leak."""


@pytest.fixture(autouse=True)
def _gl_leak_check(request):
    """After each ``gl`` test, the live vertex arrays and samplers are as many as before."""
    if (request.node.get_closest_marker("gl") is None
            or request.node.get_closest_marker("no_leak_check") is not None):
        yield
        return
    before = {k: v for k, v in live_gl_objects().items() if k in UNCACHED_KINDS}
    yield
    after = {k: v for k, v in live_gl_objects().items() if k in UNCACHED_KINDS}
    assert after == before, f"GL objects leaked by the test: {before} -> {after}"


@pytest.fixture(autouse=True)
def _key_lines_in_the_blocks():
    """Every test starts and ends with no student's passed lines in the shaders' exercise
    blocks: a check that passed in one test draws the later pictures with its answer
    (tplib.student.blocks), which must not change another test's pictures."""
    from tplib.student import blocks as _blocks
    yield
    if _blocks._passed or any(_blocks.passed_dir().glob("q*.glsl")):
        _blocks.forget()


@pytest.fixture(scope="session", autouse=True)
def test_shader_dir():
    """Test-only GLSL files live in tests/glsl and are found after tplib's own."""
    gl.shaders.add_search_dir(TEST_SHADERS)
    return TEST_SHADERS


def live_gl_objects() -> dict[str, int]:
    """The driver's count of live GL objects, per kind (:func:`tplib.gl.live_objects`)."""
    return gl.call(lambda ctx: gl.live_objects())


@pytest.fixture
def assert_no_gl_leak():
    """A leak check: ``assert_no_gl_leak(work, rounds)`` calls ``work(0)`` once (programs and
    caches are made), then ``work(1)`` ... ``work(rounds)``, and asserts the driver's count of
    live GL objects did not change.  Returns the count, for checks that it sees real objects.
    """
    def check(work, rounds: int = 3) -> dict[str, int]:
        work(0)
        before = live_gl_objects()
        for i in range(1, rounds + 1):
            work(i)
        after = live_gl_objects()
        assert after == before, f"GL objects leaked: {before} -> {after}"
        return before

    return check
