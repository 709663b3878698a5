"""The GL layer's words in French: an error in a student's GLSL says « votre code, ligne N » or
« votre densité, ligne N » when the language is French (gl/words.py, the lookup tplib installs),
and stays "your code, line N" in English.  Only the driver's own message stays the driver's."""
import pytest

import tplib.gl as gl
import tplib.marching_cubes as mc
from tplib import i18n

pytestmark = pytest.mark.gl

BOUNDS = ((-1.2,) * 3, (1.2,) * 3)


@pytest.fixture
def french():
    i18n.set_language("fr")
    yield
    i18n.set_language(None)


def _error(density):
    with pytest.raises(gl.ShaderError) as caught:
        mc.build_density(density, bounds=BOUNDS, cells=4)
    return caught.value


def test_a_compile_error_names_the_students_line_in_french(french):
    error = _error("float f = 1.0 - length(ws)\nreturn f;")
    text = str(error)
    assert text.startswith("erreur de compilation GLSL dans votre densité, ligne ")
    assert "votre densité, ligne" in str(error.diagnostics[0])
    assert "your" not in text and "line " not in text


def test_a_refused_snippet_says_why_in_french(french):
    error = _error("return 1.0; /* never closed")
    assert str(error).startswith("GLSL refusé dans votre densité, ligne 1\u00a0: ce commentaire "
                                 "'/*' n'est jamais fermé\u00a0: ajoutez '*/'")
    loop = _error("float s = 0.0; for (int i = 0; i < 10; ) s += 1.0; return s;")
    assert "ne s'arrête jamais" in str(loop) and "rien ne modifie 'i'" in str(loop)


def test_in_english_the_words_are_as_before():
    error = _error("return 1.0; /* never closed")
    assert str(error).startswith("GLSL refused in your density, line 1: this '/*' comment is "
                                 "never closed")
