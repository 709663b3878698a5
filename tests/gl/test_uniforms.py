"""``program[name]`` for a uniform a program lacks names the uniform and the shader files, and
says why (a shader edited on disk that leaves ``self_shadow`` unused gave a
bare ``KeyError: 'self_shadow'``)."""
import shutil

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


def test_a_uniform_left_unused_by_an_edited_shader_is_named_with_its_file(edited_shaders):
    frag = edited_shaders / "parallax" / "quad.frag"
    text = frag.read_text()
    assert "if (self_shadow && mode >= 4)" in text
    frag.write_text(text.replace("if (self_shadow && mode >= 4)", "if (false && mode >= 4)"))
    with pytest.raises(gl.UniformError) as info:
        px.render("pom", size=32)
    message = str(info.value)
    assert "'self_shadow'" in message and "parallax/quad.frag" in message
    assert "never uses it" in message
    assert isinstance(info.value, KeyError)  # code catching KeyError still does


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
