"""The table of every question's exercise: its check, the reference answer and the typical wrong
answers by name (shared by tests/student/test_checks.py and tests/gl/test_bad_glsl.py)."""
import numpy as np
from tplib.student import key as _key
from tplib.student import answers
from tplib.marching_cubes.densities import terms
from tplib.student.checks import passes as mc
from tplib.student.checks import shading as sh
from tplib.student.checks import shapes as shape
from tplib.student.checks import quad as px


def lab(question):
    """The lab's own lines of a GLSL exercise: the teacher's key."""
    return _key.answer(question)


def tangent_frame(e1, e2, d1, d2):
    det = d1[0] * d2[1] - d2[0] * d1[1]
    return (d2[1] * e1 - d1[1] * e2) / det, (-d2[0] * e1 + d1[0] * e2) / det


def determinant_sign(e1, e2, d1, d2):  # det written ΔU2·ΔV1 − ΔU1·ΔV2
    t, b = tangent_frame(e1, e2, d1, d2)
    return -t, -b


def normalised_before_use(e1, e2, d1, d2):  # T and B normalised before use
    t, b = tangent_frame(e1, e2, d1, d2)
    return t / np.linalg.norm(t), b / np.linalg.norm(b)


TRIPLANAR = ("vec3 w = abs(n) / (abs(n.x) + abs(n.y) + abs(n.z));\n"
             "return w.x * texture(surface_texture, p.yz).rgb\n"
             "     + w.y * texture(surface_texture, p.xz).rgb\n"
             "     + w.z * texture(surface_texture, p.xy).rgb;")
HELPER_CALLED = ("vec3 w = triplanar_weights(n, sharpness);\n"
                 "return w.x * texture(surface_texture, p.yz).rgb\n"
                 "     + w.y * texture(surface_texture, p.xz).rgb\n"
                 "     + w.z * texture(surface_texture, p.xy).rgb;")
GRADIENT = ("vec3 g;\nfor (int i = 0; i < 3; ++i) {\n    vec3 e = vec3(0.0);\n    e[i] = h[i];\n"
            "    g[i] = (sample_density(ws + e) - sample_density(ws - e)) / (2.0 * h[i]);\n}\n"
            "return -normalize(g);")
NORMAL = ("vec3 n = normalize(texture(normal_tex, uv).rgb * 2.0 - 1.0);\n"
          "colour = phong(base, n, light_dir, view_dir, 32.0);")
SHAPE = terms.compose({n: 1.0 for n in terms.REPORT_STEPS["falloff"]})[0]
SPACES = {"vf_text_coords": ("texture", "none"), "vf_frag_pos": ("world", "model"),
          "vf_tangent_light_pos": ("tangent", "TBN"), "vf_tangent_view_pos": ("tangent", "TBN"),
          "vf_tangent_frag_pos": ("tangent", "TBN")}
UNITS = {"density": 2, "case_triangles": 0, "triangle_table": 1}  # the key's (test_q07s_key_...)

# question: (check, reference answers, {wrong answer's name: (answer, words of its hint)})
EXERCISES = {
    "q01": (px.check_normal_lighting, [lab("q01"), NORMAL], {
        "no *2-1 decode": (NORMAL.replace(" * 2.0 - 1.0", ""), "lean the same way"),
        "light in world space": (NORMAL.replace("light_dir, view_dir",
                                                "normalize(light_pos - vf_frag_pos), view_dir"),
                                 "tangent space"),
        "normal not normalised": (NORMAL.replace("normalize(texture(normal_tex, uv).rgb * 2.0 - 1.0)",
                                                 "texture(normal_tex, uv).rgb * 2.0 - 1.0"),
                                  "shorter than 1"),
    }),
    "q02": (px.check_tangent_frame, [tangent_frame], {
        "sign of the determinant": (determinant_sign, "wrong sign"),
        "T normalised before use": (normalised_before_use, "you normalised T and B"),
        "no return": (lambda e1, e2, d1, d2: None, "returned None"),
    }),
    "q03": (px.check_varying_spaces, [SPACES], {
        "the report's object space for vf_frag_pos": ({**SPACES, "vf_frag_pos": ("object", "model")},
                                                      "4 of 5 varyings right"),
        "object space for the tangent vectors": (
            {**SPACES, "vf_tangent_light_pos": ("object", "TBN")}, "4 of 5 varyings right"),
        "fragment position by TBN": ({**SPACES, "vf_frag_pos": ("world", "TBN")}, "4 of 5 varyings right"),
        "the report's object space for the texture coordinates": (
            {**SPACES, "vf_text_coords": ("object", "none")}, "4 of 5 varyings right"),
    }),
    "q04": (px.check_parallax_offset, [lab("q04")], {
        "offset added": (lab("q04").replace("- p", "+ p"), "the wrong way"),
        "no division by viewDir.z": ("text_coords -= viewDir.xy * (height * height_scale);",
                                     "does not grow enough at a grazing"),
        "height missing": ("text_coords -= viewDir.xy / viewDir.z * height_scale;",
                           "the same on the tile faces"),
    }),
    "q05": (mc.check_case_index, [lab("q05")], {
        "> for >=": (lab("q05").replace(">=", ">"), "exactly at density 0"),
        "reversed bit order": (lab("q05").replace("1 << c", "1 << (7 - c)"), "bit order is reversed"),
        "inverted bits": (lab("q05").replace(">=", "<"), "inverted"),
    }),
    "q06": (mc.check_slice_layer, [lab("q06")], {
        "off by one slice": ("v_slice = gl_InstanceID + slice_offset + 1;", "layer 0 ← nothing"),
        "the loop of draws forgotten": ("v_slice = gl_InstanceID;", "slice_offset"),
        "all in layer 0": ("v_slice = slice_offset;", "every quad writes layer 0"),
    }),
    "q07": (mc.check_texture_units, [UNITS], {
        "units swapped": ({**UNITS, "case_triangles": 1, "triangle_table": 0}, "two units swapped"),
        "the declaration order guessed": ({"density": 0, "case_triangles": 1, "triangle_table": 2},
                                          "0 of 3 samplers right"),
        "a sampler left out": ({"density": 2, "case_triangles": 0}, "left out triangle_table"),
    }),
    "q08": (mc.check_integer_table, [3030], {  # the key's count (test_q08s_key_...)
        "filtering is harmless": (0, "the measurement says otherwise"),
        "texelFetch only faster": (0, "not only faster"),
        "every entry counted": (4096, "not every entry"),
    }),
    "q09": (sh.check_gradient_glsl, [lab("q09"), GRADIENT], {
        "pointing inward (the report's normalize(grad))": (GRADIENT.replace("-normalize(g)", "normalize(g)"),
                                                           "point inward"),
        "not normalised": (GRADIENT.replace("return -normalize(g);", "return -g;"), "normalise it"),
        "one-sided difference": (GRADIENT.replace("sample_density(ws - e)) / (2.0 * h[i])",
                                                  "sample_density(ws)) / h[i]"), "one side only"),
        "the radius guessed": ("return normalize(ws);", "most in their"),
    }),
    "q10": (sh.check_edge_interpolation, [lab("q10"), "t = da / (da - db);"], {
        "midpoint": ("t = 0.5;", "midpoint"),
        "1 - t": ("t = db / (db - da);", "1 − t"),
        "t outside [0, 1]": ("t = da / (db - da);", "leaves its edge"),
        "da + db": ("t = da / (da + db);", "leaves its edge"),
    }),
    "q11": (shape.check_density_shape, [SHAPE], {
        "a term's sign (the hollow centre's)": (
            SHAPE.replace("f += 1.0 * (\n        -(", "f += -1.0 * (\n        -("), "wrong sign"),
        "the falloff missing": (terms.compose({n: 1.0 for n in terms.REPORT_STEPS["helix"]})[0],
                                "everything but one term"),
    }),
    # calling the lab's helper triplanar_weights (the weights the exercise asks for) is wrong,
    # by its name or through a macro (test_key.py)
    "q12": (sh.check_triplanar_blend, [lab("q12"), TRIPLANAR], {
        "the lab's triplanar_weights called": (HELPER_CALLED, "calls triplanar_weights"),
        "x weight with the xy projection": (
            TRIPLANAR.replace("p.yz", "p.QQ").replace("w.z * texture(surface_texture, p.xy)",
                                                      "w.z * texture(surface_texture, p.yz)")
            .replace("p.QQ", "p.xy"), "which projection"),
        "abs missing": (TRIPLANAR.replace("abs(n) /", "n /"), "the wall faces −x"),
        "weights not normalised": (TRIPLANAR.replace(" / (abs(n.x) + abs(n.y) + abs(n.z))", ""),
                                   "add up to"),
        "the report's signed weights": (TRIPLANAR.replace("abs(n) / (abs(n.x) + abs(n.y) + abs(n.z))",
                                                          "n / (n.x + n.y + n.z)"), "their signs"),
    }),
}
CASES = [(q, name) for q, (_, _, wrong) in EXERCISES.items() for name in wrong]
GLSL = [q for q in EXERCISES if q in answers.BLOCKS or q == "q11"]
