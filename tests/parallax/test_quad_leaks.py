"""Rendering, varyings, the frame readback and the exercise checks release what they make."""
import pytest
import tplib.parallax as px
from tplib.student.checks.quad import check_parallax_offset

pytestmark = pytest.mark.gl


def _everything(i):
    px.render("pom", size=32, height_scale=0.01 * i, self_shadow=True)
    px.read_varying("tangent", size=16)
    px.shifted_text_coords("pom", size=16, height_scale=0.01 * i)
    px.shader_frame(float(i))
    check_parallax_offset("text_coords -= viewDir.xy;")


def test_no_gl_object_left_behind(assert_no_gl_leak):
    # programs, the quad's buffer and the textures are made once, then cached
    before = assert_no_gl_leak(_everything, rounds=5)
    assert before["Texture"] >= 3 and before["Program"] >= 2  # the counts do see GL objects
