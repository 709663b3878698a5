"""``program[name]`` for a uniform a program lacks: a shader edited on disk that leaves a
uniform unused still draws, as GL draws it, with one warning naming the uniform and the file
(it gave a bare ``KeyError: 'self_shadow'``, then a ``UniformError``); a name no file declares
names the uniforms there are."""
import shutil
import warnings

import numpy as np
import pytest

import tplib.gl as gl
import tplib.parallax as px
from tplib.gl import programs, shaders

pytestmark = pytest.mark.gl


@pytest.fixture
def edited_shaders(tmp_path, monkeypatch):
    """A copy of shaders/ standing for the student's edited checkout."""
    root = tmp_path / "shaders"
    shutil.copytree(shaders.shader_root(), root)
    forget = lambda: gl.call(lambda ctx: programs._cache.clear(ctx))  # noqa: E731
    forget()  # a program compiled from the original files earlier in the run
    monkeypatch.setattr(shaders, "shader_root", lambda: root)
    yield root
    forget()  # none compiled from the copy outlives it


def test_a_uniform_left_unused_by_an_edited_shader_draws_with_one_warning(edited_shaders):
    frag = edited_shaders / "parallax" / "quad.frag"
    text = frag.read_text()
    assert "if (self_shadow && mode >= 4)" in text
    plain = px.render("pom", size=32, self_shadow=False)
    frag.write_text(text.replace("if (self_shadow && mode >= 4)", "if (false && mode >= 4)"))
    with pytest.warns(UserWarning, match="never uses it") as caught:
        edited = px.render("pom", size=32, self_shadow=True)  # set, and ignored by the edit
    (warning,) = [w for w in caught if "never uses it" in str(w.message)]
    assert "'self_shadow'" in str(warning.message) and "parallax/quad.frag" in str(warning.message)
    np.testing.assert_array_equal(edited, plain)  # drawn as the edit says: no self-shadow
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # said once per program and name
        px.render("pom", size=32, self_shadow=True)


def test_an_undeclared_uniform_lists_the_ones_there_are():
    def lookup(ctx):
        prog = gl.program(ctx, vertex="emit_points.vert", geometry="emit_points.geom",
                          varyings=("tag",))
        try:
            prog["no_such_uniform"]
        except gl.UniformError as exc:
            return str(exc)

    message = gl.call(lookup)
    assert "no uniform 'no_such_uniform'" in message and "emit_points.vert" in message
