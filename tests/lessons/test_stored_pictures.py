"""The pictures of the finished lab stored for notebook 03 (tplib.lessons.part2.stored) are
current: each is what the key draws now (this run draws with the key), within the palette's
rounding; each is small; a student's page shows it, with its note, while the answer waits."""
import numpy as np
import pytest

from tplib.lessons.part2 import stored
from tplib.lessons.part2.pass_outputs import STORED_PICTURES
from tplib.student import blocks

pytestmark = pytest.mark.gl

MOST_BYTES = 40_000  #: the repository keeps them: a picture stays small


def test_every_stored_picture_has_what_draws_it():
    assert sorted(STORED_PICTURES) == sorted(stored.NAMES)


@pytest.mark.parametrize("name", stored.NAMES)
def test_the_stored_picture_is_what_the_key_draws(name):
    blocks.forget()  # the key in every block (this run's setting)
    drawn = STORED_PICTURES[name]()[..., :3].astype(int)
    kept = stored.stored_picture(name).astype(int)
    assert kept.shape == drawn.shape, "run python tools/make_stored_pictures.py"
    assert np.abs(kept - drawn).mean() < 2.0, "run python tools/make_stored_pictures.py"
    assert (stored.FOLDER / f"{name}.png").stat().st_size < MOST_BYTES


def test_an_unknown_picture_is_refused():
    with pytest.raises(ValueError, match="no stored picture 'q99'"):
        stored.stored_picture("q99")


@pytest.fixture
def student(monkeypatch, tmp_path):
    """A student's process: no key drawn, nothing passed; what the passes cached is made
    again before and after (the caches know the blocks' generation, not this setting)."""
    monkeypatch.delenv("TPLIB_DRAW_WITH_KEY", raising=False)
    monkeypatch.setenv("TPLIB_PASSED_DIR", str(tmp_path))
    blocks._passed.clear()
    blocks.shaders.block_source_changed()
    yield
    monkeypatch.undo()
    blocks.shaders.block_source_changed()


def test_before_q5_the_cases_figure_is_the_stored_one_with_its_note(student):
    import tplib.marching_cubes as mc
    from tplib.lessons.part2.pass_outputs import cases_figure

    passes = mc.extract_passes(mc.SPHERE, bounds=mc.SPHERE_BOUNDS, cells=8)
    shown = cases_figure(passes)
    kept = stored.stored_picture("q05_cases")
    assert shown.shape[1] == kept.shape[1] and shown.shape[0] > kept.shape[0]  # the note under
    assert np.array_equal(shown[:kept.shape[0]], kept)
