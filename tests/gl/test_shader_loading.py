"""Shader loading: includes, snippets, and errors mapped back to the right file and line."""
import os
import subprocess
import sys

import pytest

import tplib.gl as gl

pytestmark = pytest.mark.gl


def test_include_is_expanded_once_with_line_bookkeeping():
    src = gl.load_source("start/first_picture.frag")
    assert src.text.startswith("#version 430\n")
    assert src.text.count("vec3 phong(") == 1
    assert "#include" not in src.text


def test_error_in_included_file_names_that_file_and_line():
    with pytest.raises(gl.ShaderError) as info:
        gl.call(lambda ctx: gl.program(ctx, vertex="common/fullscreen.vert",
                                       fragment="broken_include.frag"))
    err = info.value
    assert err.file.endswith("glsl/broken_common.glsl")
    assert err.line == 4
    assert err.source_line == "vec3 wrong = y;"
    assert "broken_common.glsl, line 4" in str(err)


def test_error_in_student_snippet_is_reported_on_the_students_line():
    code = "float a = p.x;\nfloat b = a * 2.0;\nvec2 c = b;\nreturn a;"
    with pytest.raises(gl.ShaderError) as info:
        gl.call(lambda ctx: gl.program(ctx, vertex="common/fullscreen.vert",
                                       fragment="snippet.frag", snippets={"body": code}))
    err = info.value
    assert err.file == "your code"
    assert err.line == 3
    assert err.source_line == "vec2 c = b;"
    assert str(err).startswith("GLSL compile error in your code, line 3")


def test_a_good_snippet_is_the_code_that_runs():
    import numpy as np

    def render(ctx):
        prog = gl.program(ctx, vertex="common/fullscreen.vert", fragment="snippet.frag",
                          snippets={"body": "float a = p.x;\nreturn a * 0.25;"})
        with gl.Scope() as scope:
            vao = scope.track(ctx.vertex_array(prog, []))
            return gl.render_pass(ctx, lambda: vao.render(vertices=3), (8, 2), dtype="f4")

    image = gl.call(render)  # student(gl_FragCoord.xy): pixel centres are at x + 0.5
    np.testing.assert_allclose(image[..., 0], np.tile((np.arange(8) + 0.5) * 0.25, (2, 1)))


def test_template_error_after_a_long_snippet_keeps_the_template_line():
    code = "float a = p.x;\n" + "a += 1.0;\n" * 5 + "return a;"  # valid: 7 lines
    with pytest.raises(gl.ShaderError) as info:
        gl.call(lambda ctx: gl.program(ctx, vertex="common/fullscreen.vert",
                                       fragment="snippet_broken_after.frag",
                                       snippets={"body": code}))
    err = info.value
    assert not any(d.in_snippet for d in err.diagnostics)
    assert err.file.endswith("glsl/snippet_broken_after.frag")
    assert err.line == 9
    assert err.source_line.startswith("void main()")


def test_missing_shader_file_names_the_search_path():
    with pytest.raises(FileNotFoundError) as info:
        gl.load_source("parallax/no_such_stage.frag")
    assert "no_such_stage.frag" in str(info.value)
    assert str(gl.shader_root()) in str(info.value)


def test_snippet_must_be_a_string():
    with pytest.raises(TypeError, match="must be GLSL source as a str"):
        gl.load_source("snippet.frag", snippets={"body": 3.0})


def test_unused_snippet_is_refused():
    with pytest.raises(ValueError, match="no '#snippet' line"):
        gl.call(lambda ctx: gl.program(ctx, vertex="common/fullscreen.vert",
                                       fragment="gradient.frag", snippets={"body": "x"}))


def test_unknown_backend_is_refused_with_the_choices():
    code = "import tplib.gl as gl; gl.limits()"
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          env={**os.environ, "TPLIB_GL_BACKEND": "vulkan"})
    assert proc.returncode != 0
    assert "TPLIB_GL_BACKEND='vulkan'" in proc.stderr and "'egl'" in proc.stderr


def test_shader_lines_quotes_the_file_with_line_numbers():
    text = gl.shader_lines("common/slice.vert", "void main()", "}")
    lines = text.splitlines()
    source = gl.read_shader("common/slice.vert").splitlines()
    first = source.index("void main() {") + 1
    assert lines[0] == f"--- shaders/common/slice.vert, lines {first}-{len(source)}"
    assert lines[1:] == source[first - 1:]
    with pytest.raises(ValueError, match="no line of common/slice.vert contains"):
        gl.shader_lines("common/slice.vert", "no such text")
    # a file of another search folder is named after that folder, not after shaders/
    assert gl.shader_lines("snippet.frag", "float student").startswith("--- glsl/snippet.frag, lines 5-5")


def test_missing_semicolon_at_the_end_of_a_snippet_points_at_the_students_last_line():
    code = "float a = p.x;\nreturn a * 2.0"  # no ';' on line 2
    with pytest.raises(gl.ShaderError) as info:
        gl.call(lambda ctx: gl.program(ctx, vertex="common/fullscreen.vert",
                                       fragment="snippet.frag", snippets={"body": code}))
    err = info.value
    assert err.file == "your code" and err.line == 2
    assert err.source_line == "return a * 2.0"
    assert "';' missing" in err.message


# diagnose() on the log formats of other drivers, with a hand-made Source: origin 0 is the
# template (its line 3 is the one after the snippet), origin 1 the student's two lines.
def _hand_made_source():
    from tplib.gl.diagnostics import Origin as _Origin
    from tplib.gl.shaders import Source

    template = _Origin("shaders/t.frag", ["#version 430", "float f() {", "}", "void main() {}"])
    student = _Origin("your code", ["float a = 1.0;", "return a + b;"], is_snippet=True)
    source = Source(text="", origins=[template, student])
    source.after_snippet[(0, 3)] = student
    return source


STUDENT_LINE_2 = gl.diagnostics.LINE_BLOCK + 2  # what '#line' makes the driver print


@pytest.mark.parametrize("log", [
    f"0:{STUDENT_LINE_2}(12): error: `b' undeclared",                 # Mesa
    f"0({STUDENT_LINE_2}) : error C1008: undefined variable \"b\"",     # NVIDIA
    f"ERROR: 0:{STUDENT_LINE_2}: 'b' : undeclared identifier",        # AMD, Intel, Apple
], ids=["mesa", "nvidia", "amd"])
def test_diagnose_maps_each_drivers_format_to_the_students_line(log):
    text = f"GLSL Compiler failed\n\nfragment_shader\n===============\n{log}\n"
    (d,) = gl.diagnostics.diagnose(text, {"fragment_shader": _hand_made_source()})
    assert (d.file, d.line, d.source_line, d.in_snippet) == ("your code", 2, "return a + b;", True)
    assert d.stage == "fragment shader"
    assert "b" in d.message and not d.message.lower().startswith(("error", "c1008"))


@pytest.mark.parametrize("log", [
    "0:3(1): error: syntax error, unexpected '}', expecting ',' or ';'",
    "0(3) : error C0000: syntax error, unexpected '}', expecting ',' or ';' at token \"}\"",
    "ERROR: 0:3: '}' : syntax error syntax error",
], ids=["mesa", "nvidia", "amd"])
def test_diagnose_puts_a_syntax_error_after_the_snippet_on_its_last_line(log):
    (d,) = gl.diagnostics.diagnose(f"fragment_shader\n{log}\n", {"fragment_shader": _hand_made_source()})
    assert (d.file, d.line, d.source_line) == ("your code", 2, "return a + b;")
    assert "';' missing" in d.message


@pytest.mark.parametrize("log", [
    "0:3(5): warning: `error_sum' used uninitialized",
    "0(3) : warning C7050: \"error_sum\" might be used before being initialized",
    "WARNING: 0:3: 'error_sum' : variable may be used uninitialized",
    "ERROR: 1 compilation errors.  No code generated.",
], ids=["mesa", "nvidia", "amd", "amd-summary"])
def test_diagnose_leaves_out_warnings_that_mention_error(log):
    assert gl.diagnostics.diagnose(f"fragment_shader\n{log}\n",
                               {"fragment_shader": _hand_made_source()}) == []


def test_diagnose_reads_the_stage_headers_and_mesa_preprocessor_errors():
    vertex = _hand_made_source()
    log = ("vertex_shader\n=============\n0:2(1): warning: unused\n"
           "fragment_shader\n===============\n0:4(1): preprocessor error: #error stop here\n")
    (d,) = gl.diagnostics.diagnose(log, {"vertex_shader": vertex, "fragment_shader": vertex})
    assert (d.stage, d.line, d.message) == ("fragment shader", 4, "#error stop here")


def test_a_warning_naming_error_does_not_hide_the_real_error():
    """Mesa warns about `error_sum` (line 1) before the real error (line 3)."""
    code = "float error_sum;\nfloat a = error_sum * p.x;\nvec2 c = a;\nreturn a;"
    with pytest.raises(gl.ShaderError) as info:
        gl.call(lambda ctx: gl.program(ctx, vertex="common/fullscreen.vert",
                                       fragment="snippet.frag", snippets={"body": code}))
    assert [(d.line, d.source_line) for d in info.value.diagnostics] == [(3, "vec2 c = a;")]
    assert str(info.value).startswith("GLSL compile error in your code, line 3")


def test_an_edited_shader_file_is_recompiled_and_the_old_program_released(tmp_path, monkeypatch):
    monkeypatch.setattr(gl.shaders, "_extra_dirs", [*gl.shaders._extra_dirs, tmp_path])
    stage = tmp_path / "edit_me.frag"

    def write(value, mtime_ns):
        stage.write_text(f"#version 430\nout vec4 color;\nvoid main() {{ color = vec4({value}); }}\n")
        os.utime(stage, ns=(mtime_ns, mtime_ns))  # a distinct time even on a coarse clock

    def render(ctx):
        prog = gl.program(ctx, vertex="common/fullscreen.vert", fragment="edit_me.frag")
        with gl.Scope() as scope:
            vao = scope.track(ctx.vertex_array(prog, []))
            image = gl.render_pass(ctx, lambda: vao.render(vertices=3), (4, 4), dtype="f4")
        return float(image.mean()), gl.live_objects()["Program"]

    write("0.25", 1_000_000_000)
    first, programs = gl.call(render)
    write("0.75", 2_000_000_000)
    second, programs_after = gl.call(render)
    assert (first, second) == (0.25, 0.75)
    assert programs_after == programs  # the stale program was released, not kept


def test_program_outside_the_gl_thread_is_refused_with_the_way_in():
    ctx = gl.call(lambda ctx: ctx)  # only to show the misuse: never use ctx off the GL thread
    with pytest.raises(RuntimeError, match=r"outside the GL thread.*tplib.gl.call\(fn"):
        gl.program(ctx, vertex="common/fullscreen.vert", fragment="gradient.frag")
    with pytest.raises(RuntimeError, match="tplib.gl.compute was called outside the GL thread"):
        gl.compute(ctx, "marching_cubes/compute/count.comp")
