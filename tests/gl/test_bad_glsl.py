"""Bad GLSL through every public entry point that takes GLSL.

Each row of :data:`DENSITY_KINDS`, :data:`LIBRARY_KINDS` and :data:`EXERCISE_KINDS` is one kind
of mistake, with what the student must be told: the exception type, whose input holds the error
(``density``, ``library`` or the exercise's snippet; ``None`` for a refusal that is about the
argument, not a line) and the line they wrote it on.  Every kind runs through every entry point
that takes that input, and after each bad call the next good call must give the reference
result of that entry point (computed once per entry point and compared exactly).
"""
import numpy as np
import pytest

from full_tables import sampled  # the whole tables in CI (conftest: 'full')

import tplib.gl as gl
import tplib.marching_cubes as mc
import tplib.parallax as px
from tplib.gl.student_code import MAX_SNIPPET_CHARS, MAX_SNIPPET_LINES
from tplib.marching_cubes.densities import terms
from tplib.student.checks import quad as parallax

BOUNDS = ((-1.2,) * 3, (1.2,) * 3)
GOOD = "1.0 - length(ws)"
CELLS = 4


def _mesh(mesh):
    return (np.asarray(mesh.points).copy(), np.asarray(mesh.faces).copy())


def _world(world):
    return _mesh(world.mesh)


def _passes(p):
    return (p.volume.copy(), p.records.copy(), p.vertices.copy())


# name -> (call(density, library), what of its result is compared)
ENTRY_POINTS = {
    "build_density": (lambda d, lib: mc.build_density(d, library=lib, bounds=BOUNDS, cells=CELLS),
                      np.copy),
    "list_triangles": (lambda d, lib: mc.list_triangles(d, library=lib, bounds=BOUNDS,
                                                        cells=CELLS), np.copy),
    "gen_vertices": (lambda d, lib: mc.gen_vertices(d, bounds=BOUNDS, cells=CELLS,
                                                    options=mc.SurfaceOptions(library=lib)),
                     np.copy),
    "extract": (lambda d, lib: mc.extract(d, bounds=BOUNDS, cells=CELLS,
                                          options=mc.SurfaceOptions(library=lib)), _mesh),
    "extract(method='compute')": (lambda d, lib: mc.extract(d, bounds=BOUNDS, cells=CELLS,
                                                            options=mc.SurfaceOptions(library=lib, method="compute")), _mesh),
    "extract_passes": (lambda d, lib: mc.extract_passes(d, bounds=BOUNDS, cells=CELLS,
                                                        options=mc.SurfaceOptions(library=lib)), _passes),
    "picture": (lambda d, lib: mc.picture(d, bounds=BOUNDS, cells=CELLS, size=(16, 16),
                                          options=mc.SurfaceOptions(library=lib)), np.copy),
    "build_world": (lambda d, lib: mc.build_world(d, blocks=(1, 1, 1), block_cells=CELLS,
                                                  progress=False,
                                                  options=mc.SurfaceOptions(library=lib)), _world),
}
# terms.evaluate_plane takes a density *body* (statements with 'return'), no library
PLANE = (lambda body: terms.evaluate_plane(body, (-1, -1, 0), (2, 0, 0), (0, 2, 0), (4, 4)))

# (id, density, exception, owner, line); owner None: the whole argument is refused
DENSITY_KINDS = [
    ("undeclared name in an expression", "1.0 - length(p)", gl.ShaderError, "density", 1),
    ("misspelt function", "1.0 - lenght(ws)", gl.ShaderError, "density", 1),
    ("wrong argument count", "1.0 - length(ws, ws)", gl.ShaderError, "density", 1),
    ("bad swizzle", "1.0 - ws.w", gl.ShaderError, "density", 1),
    ("vec3 where a float is expected", "return ws;", gl.ShaderError, "density", 1),
    ("vec4 from a vec3", "vec4(ws).x", gl.ShaderError, "density", 1),
    ("matrix times wrong vector", "(mat3(1.0) * vec4(1.0)).x", gl.ShaderError, "density", 1),
    ("bool arithmetic", "true + 1.0", gl.ShaderError, "density", 1),
    ("texture of a vec3", "texture(ws, ws).x", gl.ShaderError, "density", 1),
    ("unclosed parenthesis", "1.0 - length(ws", gl.ShaderError, "density", 1),
    ("extra parenthesis", "1.0 - length(ws))", gl.ShaderError, "density", 1),
    ("unclosed parenthesis on line 2", "1.0\n- length(ws", gl.ShaderError, "density", 2),
    ("declaration as an expression", "float r = 1.0", gl.ShaderError, "density", 1),
    ("undeclared on line 2", "float r = length(ws);\nreturn 1.0 - q;", gl.ShaderError,
     "density", 2),
    ("undeclared on line 3", "float r = length(ws);\nfloat s = r;\nreturn t;", gl.ShaderError,
     "density", 3),
    ("missing ';' at the end", "float r = length(ws);\nreturn 1.0 - r", gl.ShaderError,
     "density", 2),
    ("missing ';' before a line", "float r = length(ws)\nreturn 1.0 - r;", gl.ShaderError,
     "density", 2),
    ("vec2 from a vec3", "vec2 a = ws;\nreturn a.x;", gl.ShaderError, "density", 1),
    ("int from a float", "int i = 1.5;\nreturn 1.0;", gl.ShaderError, "density", 1),
    ("redeclared variable", "float r = 1.0;\nfloat r = 2.0;\nreturn r;", gl.ShaderError,
     "density", 2),
    ("assignment to a const", "const float a = 1.0;\na = 2.0;\nreturn a;", gl.ShaderError,
     "density", 2),
    ("constant index out of range", "float a[2];\na[3] = 1.0;\nreturn a[0];", gl.ShaderError,
     "density", 2),
    ("break outside a loop", "break;\nreturn 1.0;", gl.ShaderError, "density", 1),
    ("continue outside a loop", "float r = 1.0;\ncontinue;\nreturn r;", gl.ShaderError,
     "density", 2),
    ("return with no value", "return;", gl.ShaderError, "density", 1),
    ("function defined in the body", "float f(float x) { return x; }\nreturn f(1.0);",
     gl.ShaderError, "density", 1),
    ("uniform declared in the body", "uniform float k;\nreturn k;", gl.ShaderError, "density", 1),
    ("unclosed brace", "if (ws.x > 0.0) {\nreturn 1.0;", gl.ShaderError, "density", 1),
    ("extra closing brace", "return 1.0;\n}", gl.ShaderError, "density", 2),
    ("extra brace in the middle", "float r = 1.0;\n}\nreturn r;", gl.ShaderError, "density", 2),
    ("unclosed comment", "1.0 - length(ws) /* the sphere", gl.ShaderError, "density", 1),
    ("unclosed comment on line 2", "float r = length(ws);\n/* radius\nreturn 1.0 - r;",
     gl.ShaderError, "density", 2),
    ("#line directive", "float r = length(ws);\n#line 40\nreturn 1.0 - r;", gl.ShaderError,
     "density", 2),
    ("#version directive", "#version 450\nreturn 1.0 - length(ws);", gl.ShaderError,
     "density", 1),
    ("non-ASCII operator", "1.0 − length(ws)", gl.ShaderError, "density", 1),
    ("non-ASCII identifier on line 2", "float r = length(ws);\nfloat rayon² = r;\nreturn r;",
     gl.ShaderError, "density", 2),
    ("#include of a missing file", '#include "no_such_file.glsl"\nreturn 1.0;', gl.ShaderError,
     "density", 1),
    ("#include out of the shader folder", 'float r = 1.0;\n#include "../../etc/passwd"\nreturn r;',
     gl.ShaderError, "density", 2),
    ("#include of an absolute path", '#include "/etc/passwd"\nreturn 1.0;', gl.ShaderError,
     "density", 1),
    ("#define of the template's ws", "#define ws vec3(0.0)\nreturn 1.0;", gl.ShaderError,
     "density", 1),
    ("#define of the template's origin", "float r = 1.0;\n#define origin r\nreturn r;",
     gl.ShaderError, "density", 2),
    ("#if with no #endif", "#if 1\nreturn 1.0;", gl.ShaderError, "density", 1),
    ("#endif with no #if", "float r = 1.0;\n#endif\nreturn r;", gl.ShaderError, "density", 2),
    ("#error", "#error this density is not finished\nreturn 1.0;", gl.ShaderError, "density", 1),
    ("noise with a missing argument", "Noise_MQ(ws)", gl.ShaderError, "density", 1),
    ("empty", "", ValueError, None, None),
    ("only spaces", "   \n  ", ValueError, None, None),
    ("only a ';'", ";", ValueError, None, None),
    ("only a comment", "// the sphere", ValueError, None, None),
    ("not a str", 3.0, TypeError, None, None),
    ("longer than the limit", "1.0" + " + 0.0" * (MAX_SNIPPET_CHARS // 6), ValueError, None, None),
    ("more lines than the limit", "1.0" + "\n" * MAX_SNIPPET_LINES + "- length(ws)", ValueError,
     None, None),
]

# (id, library, exception, owner, line); the density is the good one
LIBRARY_KINDS = [
    ("undeclared name in a function", "float f(float x) {\n  return x * k;\n}", gl.ShaderError,
     "library", 2),
    ("missing ';' at the end", "float k = 2.0", gl.ShaderError, "library", 1),
    ("missing ';' on line 1 of 2", "float k = 2.0\nfloat j = 1.0;", gl.ShaderError, "library", 2),
    ("wrong return type", "float f() { return vec2(1.0); }", gl.ShaderError, "library", 1),
    ("redefined global", "float k = 1.0;\nfloat k = 2.0;", gl.ShaderError, "library", 2),
    ("main defined", "void main() {}", gl.ShaderError, "library", 1),
    ("main defined on line 2", "float k = 1.0;\nfloat main() { return k; }", gl.ShaderError,
     "library", 2),
    ("density_at defined", "float density_at(vec3 p) { return 1.0; }", gl.ShaderError,
     "library", 1),
    ("template uniform redeclared", "uniform float origin;", gl.ShaderError, "library", 1),
    ("template output redeclared", "out float density;", gl.ShaderError, "library", 1),
    ("#define of ws", "#define ws vec3(0.0)", gl.ShaderError, "library", 1),
    ("#define of spacing", "float k;\n#define spacing 2.0", gl.ShaderError, "library", 2),
    ("recursion", "float f(float x) { return f(x); }", gl.ShaderError, "library", 1),
    ("recursion on line 3",
     "float k = 1.0;\n\nfloat f(float x) {\n  return x > 0.0 ? f(x - 1.0) : k;\n}",
     gl.ShaderError, "library", 3),
    ("mutual recursion", "float g(float x);\nfloat f(float x) { return g(x); }\n"
     "float g(float x) { return f(x); }", gl.ShaderError, "library", 2),
    ("#include of a missing file", '#include "no_such_file.glsl"', gl.ShaderError, "library", 1),
    ("#include with '..'", 'float k;\n#include "../README.md"', gl.ShaderError, "library", 2),
    ("#version directive", "#version 450", gl.ShaderError, "library", 1),
    ("#line directive", "float k;\n#line 1", gl.ShaderError, "library", 2),
    ("non-ASCII character", "float k = 1.0; float é = k;", gl.ShaderError, "library", 1),
    ("unclosed comment", "float k = 1.0;\n/* helpers\nfloat j;", gl.ShaderError, "library", 2),
    ("unclosed brace", "float f(float x) {\n  return x;", gl.ShaderError, "library", 1),
    ("extra closing brace", "float k;\n}", gl.ShaderError, "library", 2),
    ("#if with no #endif", "#ifdef FOO\nfloat k;", gl.ShaderError, "library", 1),
    ("#error", "#error unfinished library", gl.ShaderError, "library", 1),
    ("statement at global scope", "return 1.0;", gl.ShaderError, "library", 1),
    ("#extension after code", "float k;\n#extension GL_EXT_no_such : require", gl.ShaderError,
     "library", 2),
    ("not a str", 12, TypeError, None, None),
    ("longer than the limit", "float k;\n" * (MAX_SNIPPET_CHARS // 9 + 1), ValueError, None, None),
]

# (id, code, exception, owner, line) for the parallax offset exercise (Q4)
EXERCISE_KINDS = [
    ("undeclared name", "vec2 p = viewDir.xy * depth;\ntext_coords -= p;", gl.ShaderError,
     "parallax_offset", 1),
    ("missing ';' at the end", "vec2 p = viewDir.xy * height;\ntext_coords -= p",
     gl.ShaderError, "parallax_offset", 2),
    ("vec3 into a vec2", "vec2 p = viewDir;\ntext_coords -= p;", gl.ShaderError,
     "parallax_offset", 1),
    ("#version directive", "#version 450\ntext_coords -= viewDir.xy;", gl.ShaderError,
     "parallax_offset", 1),
    ("non-ASCII character", "vec2 p = viewDir.xy × height;", gl.ShaderError,
     "parallax_offset", 1),
    ("unclosed comment", "vec2 p = viewDir.xy; /* TODO\ntext_coords -= p;", gl.ShaderError,
     "parallax_offset", 1),
    ("extra closing brace", "text_coords -= viewDir.xy;\n}", gl.ShaderError, "parallax_offset", 2),
    ("#include of a missing file", '#include "nope.glsl"', gl.ShaderError, "parallax_offset", 1),
]

_references: dict = {}


def _reference(name):
    """The entry point's result for the good density, computed once per session."""
    if name not in _references:
        call, keep = ENTRY_POINTS[name]
        _references[name] = keep(call(GOOD, ""))
    return _references[name]


def _same(a, b):
    if isinstance(a, tuple):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    return np.array_equal(a, b)


def _assert_refused(exc_info, exception, owner, line, text):
    err = exc_info.value
    assert type(err) is exception, f"{type(err).__name__}: {err}"
    if exception is gl.ShaderError:
        assert err.owner == owner, str(err)
        assert err.line == line, str(err)
        label = {"density": "your density", "library": "your library"}.get(owner, "your code")
        assert err.file == label and f"{label}, line {line}" in str(err), str(err)
        # the student's own line is quoted, as they wrote it (not as tplib wrapped it)
        assert err.source_line == text.splitlines()[line - 1].strip(), str(err)


@pytest.mark.parametrize("entry", list(ENTRY_POINTS))
@pytest.mark.parametrize("kind", sampled(DENSITY_KINDS, 3, ids=[k[0] for k in DENSITY_KINDS]))
def test_bad_density(kind, entry):
    _, density, exception, owner, line = kind
    call, keep = ENTRY_POINTS[entry]
    reference = _reference(entry)
    with pytest.raises(Exception) as info:
        call(density, "")
    _assert_refused(info, exception, owner, line, density)
    assert _same(keep(call(GOOD, "")), reference)


@pytest.mark.parametrize("entry", list(ENTRY_POINTS))
@pytest.mark.parametrize("kind", sampled(LIBRARY_KINDS, 3, ids=[k[0] for k in LIBRARY_KINDS]))
def test_bad_library(kind, entry):
    _, library, exception, owner, line = kind
    call, keep = ENTRY_POINTS[entry]
    reference = _reference(entry)
    with pytest.raises(Exception) as info:
        call(GOOD, library)
    _assert_refused(info, exception, owner, line, library)
    assert _same(keep(call(GOOD, "")), reference)


BODY_KINDS = [k for k in DENSITY_KINDS if isinstance(k[1], str) and "return" in k[1]
              and k[2] is gl.ShaderError]


@pytest.mark.parametrize("kind", BODY_KINDS, ids=[k[0] for k in BODY_KINDS])
def test_bad_body_in_the_density_plane(kind):
    _, body, exception, owner, line = kind
    reference = _references.setdefault("plane", PLANE("return " + GOOD + ";"))
    with pytest.raises(Exception) as info:
        PLANE(body)
    _assert_refused(info, exception, owner, line, body)
    assert np.array_equal(PLANE("return " + GOOD + ";"), reference)


GOOD_OFFSET = "vec2 p = viewDir.xy / viewDir.z * (height * height_scale);\ntext_coords -= p;"


@pytest.mark.parametrize("kind", EXERCISE_KINDS, ids=[k[0] for k in EXERCISE_KINDS])
def test_bad_exercise_code(kind):
    _, code, exception, owner, line = kind
    reference = _references.setdefault("offset", parallax.run_parallax_offset(GOOD_OFFSET))
    with pytest.raises(Exception) as info:
        parallax.run_parallax_offset(code)
    _assert_refused(info, exception, owner, line, code)
    # the check never raises: it quotes the error, on the student's line
    verdict = parallax.check_parallax_offset(code)
    assert not verdict.passed and f"your code, line {line}" in verdict.message
    assert np.array_equal(parallax.run_parallax_offset(GOOD_OFFSET), reference)
    assert parallax.check_parallax_offset(GOOD_OFFSET).passed


def test_the_table_is_large_enough():
    kinds = {k[0] for k in DENSITY_KINDS} | {"library: " + k[0] for k in LIBRARY_KINDS}
    assert len(kinds) >= 60


NOISE = "Noise_MQ(ws, noiseVol0) - length(ws)"  # gets shaders/common/noise.glsl before the library


@pytest.mark.parametrize("entry", list(ENTRY_POINTS))
def test_a_library_error_keeps_its_line_when_the_noise_file_comes_first(entry):
    call, keep = ENTRY_POINTS[entry]
    reference = _reference(entry)
    with pytest.raises(gl.ShaderError) as info:
        call(NOISE, "float k = 1.0;\nfloat j = q;")
    _assert_refused(info, gl.ShaderError, "library", 2, "float k = 1.0;\nfloat j = q;")
    assert _same(keep(call(GOOD, "")), reference)


# every GLSL exercise check (Q1-Q12, the table of tests/student/test_checks.py): a check
# never raises; its FAIL names the student's line; the right answer passes after it
def _glsl_checks():
    import exercise_table as table

    return {q: table.EXERCISES[q] for q in table.GLSL}


# (id, code made from the right answer, line of the mistake counted from the answer's end)
CHECK_KINDS = [
    ("unclosed comment", lambda right: right + "\n/* not finished", 1),
    ("#version", lambda right: right + "\n#version 450", 1),
    ("non-ASCII", lambda right: right + "\nfloat x = 1.0 × 2.0;", 1),
    ("extra brace", lambda right: right + "\n}", 1),
    ("#include of a missing file", lambda right: right + '\n#include "nope.glsl"', 1),
    ("undeclared name", lambda right: right + "\nfloat broken = undefined_name;", 1),
    # was a link error about 'outtripos' (Q5, Q9), "never reads 'in_tripos'" (Q10)
    ("for loop missing its increment",
     lambda right: right + "\nfor (int k = 0; k < 3; ) { float unused = 1.0; }", 1),
]


@pytest.mark.parametrize("question", sorted(_glsl_checks()))
@pytest.mark.parametrize("kind", sampled(CHECK_KINDS, 2, ids=[k[0] for k in CHECK_KINDS]))
def test_bad_glsl_in_an_exercise_check_fails_on_the_students_line(kind, question):
    check, rights, _ = _glsl_checks()[question]
    _, make, after = kind
    code = make(rights[-1])
    line = rights[-1].count("\n") + 1 + after
    verdict = check(code)  # never raises
    assert not verdict.passed, verdict.message
    assert any(f"your {what}, line {line}" in verdict.message for what in ("code", "density")), \
        verdict.message
    assert check(rights[-1]).passed


# -- impossible arguments and densities that are not finite --------

NAN, INF = float("nan"), float("inf")
SPHERE_NAN = "sqrt(1.0 - dot(ws, ws))"  # NaN wherever |ws| > 1: 100 % NaN normals before
_AXIS = np.linspace(-1.2, 1.2, CELLS + 1)
# numpy's count of the corners where 1 - |ws|² < 0 (the GPU must count the same)
SPHERE_NAN_COUNT = int((np.sum(np.stack(np.meshgrid(_AXIS, _AXIS, _AXIS)) ** 2, axis=0) > 1).sum())
NAN_VOLUME = np.where(np.arange(125).reshape(5, 5, 5) == 62, np.nan, 1.0)  # NaN at (2, 2, 2)


def _picture(size=(16, 16), **camera):
    return mc.picture(GOOD, bounds=BOUNDS, cells=CELLS, size=size,
                      camera=mc.OrbitCamera(**camera))


def _extract(density, **options):
    return mc.extract(density, bounds=BOUNDS, cells=CELLS, options=mc.SurfaceOptions(**options))


# (id, call, exception, text the message must hold); after each, the next good call of the
# entry point it went through ("picture" or "extract") gives the reference result
ARGUMENT_KINDS = [
    ("picture: NaN pitch", lambda: _picture(pitch=NAN), ValueError, "pitch must be a finite"),
    ("picture: NaN yaw", lambda: _picture(yaw=NAN), ValueError, "yaw must be a finite"),
    ("picture: pitch 95", lambda: _picture(pitch=95), ValueError, "pitch must be from -89 to 89"),
    ("picture: distance -5", lambda: _picture(distance=-5), ValueError,
     "distance must be positive"),
    ("picture: NaN distance", lambda: _picture(distance=NAN), ValueError,
     "distance must be a finite"),
    ("picture: infinite distance", lambda: _picture(distance=INF), ValueError,
     "distance must be a finite"),
    ("picture: size (8.9, 8.9)", lambda: _picture(size=(8.9, 8.9)), ValueError,
     "size must be integers"),
    ("picture: size ('64', '64')", lambda: _picture(size=("64", "64")), ValueError,
     "size must be integers"),
    ("picture: size (64,)", lambda: _picture(size=(64,)), ValueError,
     "size must be (width, height)"),
    ("uniforms: the pass's origin", lambda: _extract(GOOD, uniforms={"origin": 5.0}), ValueError,
     "uniforms= cannot set 'origin': the passes set it"),
    ("uniforms: the pass's spacing", lambda: _extract(GOOD, uniforms={"spacing": (1, 1, 1)}),
     ValueError, "uniforms= cannot set 'spacing'"),
    ("uniforms: noise volume and grid", lambda: _extract(GOOD, uniforms={"noiseVol0": 1,
                                                                         "cells": 2}),
     ValueError, "uniforms= cannot set 'cells', 'noiseVol0'"),
    ("uniforms: a list", lambda: _extract(GOOD, uniforms=[1, 2]), TypeError,
     "uniforms must be a dict"),
    ("uniforms: one number for a vec3", lambda: _extract(
        "1.0 - length(ws - c)", library="uniform vec3 c;", uniforms={"c": 5.0}), ValueError,
     "uniform 'c' holds 3 numbers, got 1"),
    ("uniforms: two numbers for a vec3", lambda: _extract(
        "1.0 - length(ws - c)", library="uniform vec3 c;", uniforms={"c": (1, 2)},
        method="compute"), ValueError, "uniform 'c' holds 3 numbers, got 2"),
    ("uniforms: a str value", lambda: _extract(GOOD, uniforms={"k": "0.5"}), ValueError,
     "uniform 'k' must be a finite number"),
    ("density: NaN outside the unit ball", lambda: _extract(SPHERE_NAN), ValueError,
     f"your density is NaN or infinite at {SPHERE_NAN_COUNT} of 125 samples (the first at "
     "corner (0, 0, 0), ws = (-1.2, -1.2, -1.2))"),
    ("density: NaN, compute path", lambda: _extract(SPHERE_NAN, method="compute"), ValueError,
     f"your density is NaN or infinite at {SPHERE_NAN_COUNT} of 125 samples"),
    ("density: infinite on a plane", lambda: _extract("1.0 / ws.x", method="compute"),
     ValueError, "NaN or infinite at 25 of 125 samples (the first at corner (2, 0, 0), "
     "ws = (0, -1.2, -1.2))"),
    ("density: NaN in a picture", lambda: mc.picture(SPHERE_NAN, bounds=BOUNDS, cells=CELLS,
                                                     size=(16, 16)), ValueError,
     f"your density is NaN or infinite at {SPHERE_NAN_COUNT} of 125"),
    ("density: NaN in list_triangles", lambda: mc.list_triangles(SPHERE_NAN, bounds=BOUNDS,
                                                                 cells=CELLS), ValueError,
     f"your density is NaN or infinite at {SPHERE_NAN_COUNT} of 125"),
    ("density: NaN in gen_vertices", lambda: mc.gen_vertices(SPHERE_NAN, bounds=BOUNDS,
                                                             cells=CELLS), ValueError,
     f"your density is NaN or infinite at {SPHERE_NAN_COUNT} of 125"),
    ("density: NaN in the world", lambda: mc.build_world(SPHERE_NAN, blocks=(1, 1, 1),
                                                         block_cells=CELLS, progress=False),
     ValueError, "your density is NaN or infinite at"),
    ("density: NaN in a numpy volume", lambda: _extract(NAN_VOLUME), ValueError,
     "the density volume is NaN or infinite at 1 of 125 samples (the first at corner "
     "(2, 2, 2), ws = (0, 0, 0))"),
    ("parallax: size (64,)", lambda: px.render(size=(64,)), ValueError,
     "size must be (width, height)"),
    ("parallax: height_scale '0.1'", lambda: parallax.run_parallax_offset(
        GOOD_OFFSET, height_scale="0.1"), ValueError, "height_scale must be a number"),
    ("parallax: height_scale NaN", lambda: parallax.run_parallax_offset(
        GOOD_OFFSET, height_scale=NAN), ValueError, "height_scale must be a finite number"),
]


@pytest.mark.parametrize("kind", ARGUMENT_KINDS, ids=[k[0] for k in ARGUMENT_KINDS])
def test_impossible_argument(kind):
    name, call, exception, text = kind
    entry = "picture" if name.startswith("picture") else "extract"
    reference = _reference(entry)
    with pytest.raises(Exception) as info:
        call()
    assert type(info.value) is exception, f"{type(info.value).__name__}: {info.value}"
    assert text in str(info.value), str(info.value)
    call_good, keep = ENTRY_POINTS[entry]
    assert _same(keep(call_good(GOOD, "")), reference)


def test_a_pass_uniform_is_one_the_stage_files_declare():
    """uniforms= refuses exactly what the density's passes set: origin and spacing of pass 1,
    the compute path's grid, the noise volumes; a student's own name stays allowed."""
    from tplib.marching_cubes import grid
    taken = grid.pass_uniforms()
    assert {"origin", "spacing", "corners", "cells", "noiseVol0", "noiseVol3"} <= taken
    assert not {"k", "c", "w_sphere"} & taken
    mesh = _extract("1.0 - length(ws - c)", library="uniform vec3 c;", uniforms={"c": (0.1,) * 3})
    ws = np.stack(np.meshgrid(_AXIS, _AXIS, _AXIS, indexing="ij"), axis=-1)
    expected = _extract((1.0 - np.linalg.norm(ws - 0.1, axis=-1)).astype(np.float32))
    assert mesh.n_cells == expected.n_cells > 0
    assert np.allclose(mesh.points, expected.points, atol=1e-5)


def test_build_density_returns_the_non_finite_samples_to_be_counted():
    """Pass 1 alone only samples: the NaN come back where numpy says they are (notebook 05
    counts the report's unguarded term's infinite corners this way)."""
    volume = mc.build_density(SPHERE_NAN, bounds=BOUNDS, cells=CELLS)
    ws = np.stack(np.meshgrid(_AXIS, _AXIS, _AXIS, indexing="ij"), axis=-1)
    assert np.array_equal(np.isnan(volume), np.sum(ws ** 2, axis=-1) > 1)
    assert np.count_nonzero(np.isnan(volume)) == SPHERE_NAN_COUNT


def test_a_nan_free_density_with_the_fix_gives_a_surface():
    """The fix the NaN message suggests works: a clamped sqrt is finite everywhere."""
    mesh = _extract("sqrt(max(1.0 - dot(ws, ws), 0.0)) - 0.5", method="compute")
    assert mesh.n_cells > 0
    assert np.isfinite(np.asarray(mesh.point_data["Normals"])).all()
