"""What a snippet may ask of the GPU (tplib.gl.resources): its variables hold at most
MAX_LOCAL_COMPONENTS numbers, refused on the declaration's line before compiling (a 4-line Q1
answer with ``float a[100000]`` took 30 s and 3.2 GB); a storage block, sampler or other
binding tplib owns is refused naming its binding (an SSBO at binding 0 read tplib's buffers)."""
import subprocess
import sys

import numpy as np
import pytest

import tplib.gl as gl
import tplib.marching_cubes as mc
from tplib.gl.resources import MAX_LOCAL_COMPONENTS, local_components

B = ((-1.2,) * 3, (1.2,) * 3)
GOOD = "1.0 - length(ws)"


@pytest.mark.parametrize("code, expected", [
    ("float a[100000];", [("a", 1, 100000, "float[100000]")]),
    ("vec4 b[10][2];", [("b", 1, 80, "vec4[10][2]")]),
    ("#define N 1000\nfloat a[N * 4];", [("a", 2, 4000, "float[4000]")]),
    ("const int N = 300;\nvec3 p[N];", [("N", 1, 1, "int"), ("p", 2, 900, "vec3[300]")]),
    ("struct S { vec3 p; float w; };\nS s[100];", [("s", 2, 400, "S[100]")]),
    ("float a[] = float[](1.0, 2.0, f(3.0, 4.0));", [("a", 1, 3, "float[3]")]),
    ("float[3] a, b[2];", [("a", 1, 3, "float[3]"), ("b", 1, 6, "float[3][2]")]),
    ("mat4 m = mat4(1.0);\nfor (int i = 0; i < 4; i++) { m[i] = vec4(0.0); }",
     [("m", 1, 16, "mat4"), ("i", 2, 1, "int")]),
    ("uniform float u[100000];\nfloat f(float x[100000]) { return x[0]; }", []),
    ("float a[K];", []),  # a template's name: the compiler's to check
])
def test_the_numbers_a_declaration_holds_are_read_from_its_text(code, expected):
    assert list(local_components(code)) == expected


# a fresh process: were the limit gone, this is what took 30 s and 3.2 GB per check
BIG_ARRAYS = f"""
import time
from tplib.student.checks import quad as px
for n in (100000, 4000000):
    code = (f"float a[{{n}}];\\n"
            f"a[int(uv.x * {{n - 1}}.0)] = 1.0;\\n"
            "vec3 n = normalize(texture(normal_tex, uv).rgb * 2.0 - 1.0) * a[int(uv.y)];\\n"
            "colour = phong(base, n, light_dir, view_dir, 32.0);")
    start = time.perf_counter()
    verdict = px.check_normal_lighting(code)
    print("SECONDS", f"{{time.perf_counter() - start:.2f}}")
    print("VERDICT", verdict.message.split(chr(10))[0])
"""


@pytest.mark.gl
def test_a_big_array_in_a_q1_answer_fails_on_its_line_naming_the_limit():
    proc = subprocess.run([sys.executable, "-c", BIG_ARRAYS], capture_output=True, text=True,
                          timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    verdicts = [line for line in proc.stdout.splitlines() if line.startswith("VERDICT")]
    assert len(verdicts) == 2, proc.stdout
    for verdict, n in zip(verdicts, (100000, 4000000)):
        assert "your code, line 1" in verdict and f"{n:,} numbers" in verdict, verdict
        assert f"{MAX_LOCAL_COMPONENTS:,}" in verdict and "MAX_LOCAL_COMPONENTS" in verdict


@pytest.mark.gl
def test_variables_past_the_limit_in_all_are_refused_where_they_pass_it():
    half = MAX_LOCAL_COMPONENTS // 8 + 1  # vec4s: each declaration a little over half
    body = f"vec4 a[{half}];\nvec4 b[{half}];\nreturn {GOOD};"
    with pytest.raises(gl.ShaderError) as info:
        mc.build_density(body, bounds=B, cells=4)
    assert (info.value.owner, info.value.line) == ("density", 2), str(info.value)
    assert f"{8 * half:,} numbers" in str(info.value)
    # just below: compiles
    fits = f"float a[{MAX_LOCAL_COMPONENTS - 1}];\na[0] = 0.0;\nreturn {GOOD} + a[0];"
    assert mc.build_density(fits, bounds=B, cells=4).shape == (5, 5, 5)


BINDINGS = [
    ("layout(std430, binding = 0) buffer Extra { float extra[]; };", "binding 0",
     "storage buffer block `Extra`"),
    ("float k;\nbuffer Extra { float extra[]; };", "binding 0", "storage buffer block"),
    ("layout(binding = 3) uniform sampler2D picture;", "binding 3", "sampler (sampler2D)"),
    ("layout(std140) uniform Block { float k; };", "binding 0", "uniform block `Block`"),
    ("layout(r32f, binding = 1) uniform image3D volume;", "binding 1", "image (image3D)"),
    ("layout(binding = 0, offset = 0) uniform atomic_uint n;", "binding 0", "atomic counter"),
]


@pytest.mark.gl
@pytest.mark.parametrize("method", ["transform_feedback", "compute"])
@pytest.mark.parametrize("library, binding, what", BINDINGS, ids=[b[2] for b in BINDINGS])
def test_a_binding_tplib_owns_is_refused_on_each_path(library, binding, what, method):
    density = GOOD + " + 0.0 * k" if "float k" in library else GOOD
    with pytest.raises(gl.ShaderError) as info:
        mc.extract(density, bounds=B, cells=6,
                   options=mc.SurfaceOptions(library=library, method=method))
    err = info.value
    assert err.owner == "library" and err.line == library.count("\n") + 1, str(err)
    assert binding in str(err) and what in str(err), str(err)


@pytest.mark.gl
def test_a_plain_uniform_in_a_library_is_still_allowed():
    got = mc.build_density(f"{GOOD} + k", library="uniform float k;", uniforms={"k": 0.0},
                           bounds=B, cells=4)
    np.testing.assert_array_equal(got, mc.build_density(GOOD, bounds=B, cells=4))
