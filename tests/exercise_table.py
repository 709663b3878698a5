"""The table of every question's exercise: its check, the reference answer and the typical wrong
answers by name (shared by tests/student/test_checks.py and tests/gl/test_bad_glsl.py)."""
import numpy as np
from tplib.student import key as _key
from tplib.student import answers
from tplib.marching_cubes.densities import terms
from tplib.student.checks import binding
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


def _q03_numbers():
    """Q3's vertex worked out in numpy from what the page prints (not the key, not the GPU)."""
    v = px.q3_vertex()
    m3 = v["model"][:3, :3]
    world = m3 @ v["position"] + v["model"][:3, 3]

    def unit(a):
        return a / np.linalg.norm(a)

    tbn = np.stack([unit(m3 @ v["tangent"]), unit(m3 @ v["bitangent"]),
                    unit(np.linalg.inv(m3).T @ v["normal"])])
    right = {"vf_text_coords": v["text_coords"], "vf_frag_pos": world,
             "vf_tangent_light_pos": tbn @ v["light_pos"], "vf_tangent_view_pos": tbn @ v["view_pos"],
             "vf_tangent_frag_pos": tbn @ world}
    light_in_object = (np.linalg.inv(v["model"]) @ [*v["light_pos"], 1.0])[:3]
    return v, right, tbn, light_in_object


Q3, SPACES, Q3_TBN, Q3_LIGHT_IN_OBJECT = _q03_numbers()
CALLS = [("glActiveTexture", "GL_TEXTURE0"), ("glBindTexture", "GL_TEXTURE_3D", "volume"),
         ("glUniform1i", "density", 0), ("glActiveTexture", "GL_TEXTURE1"),
         ("glBindTexture", "GL_TEXTURE_2D", "counts"), ("glUniform1i", "case_triangles", 1),
         ("glActiveTexture", "GL_TEXTURE2"), ("glBindTexture", "GL_TEXTURE_2D", "table"),
         ("glUniform1i", "triangle_table", 2)]


def filtered_read(table):  # Q8: the four texels around the corner before (column, row)
    before = np.roll(table, 1, axis=0)
    return (table + np.roll(table, 1, axis=1) + before + np.roll(before, 1, axis=1)) / 4


def next_neighbours(table):
    after = np.roll(table, -1, axis=0)
    return (table + np.roll(table, -1, axis=1) + after + np.roll(after, -1, axis=1)) / 4


OFFSETS = ("const ivec3 AT[8] = ivec3[8](ivec3(0, 0, 0), ivec3(1, 0, 0), ivec3(1, 1, 0), "
           "ivec3(0, 1, 0),\n    ivec3(0, 0, 1), ivec3(1, 0, 1), ivec3(1, 1, 1), ivec3(0, 1, 1));\n")
CASE = (OFFSETS + "int cube_case = 0;\nfor (int c = 0; c < 8; ++c) {\n"
        "    if (texelFetch(density, cell + AT[c], 0).r >= 0.0) cube_case |= 1 << c;\n}")

# question: (check, reference answers, {wrong answer's name: (answer, words of its hint)})
EXERCISES = {
    "q01": (px.check_normal_lighting, [lab("q01"), NORMAL], {
        "no *2-1 decode": (NORMAL.replace(" * 2.0 - 1.0", ""), "lean the same way"),
        "light in world space": (NORMAL.replace("light_dir, view_dir",
                                                "normalize(light_pos - vf_frag_pos), view_dir"),
                                 "in different spaces"),
        "normal not normalised": (NORMAL.replace("normalize(texture(normal_tex, uv).rgb * 2.0 - 1.0)",
                                                 "texture(normal_tex, uv).rgb * 2.0 - 1.0"),
                                  "shorter than 1"),
    }),
    "q02": (px.check_tangent_frame, [tangent_frame], {
        "sign of the determinant": (determinant_sign, "wrong sign"),
        "T normalised before use": (normalised_before_use, "you normalised T and B"),
        "no return": (lambda e1, e2, d1, d2: None, "returned None"),
    }),
    "q03": (px.check_varying_spaces, [SPACES, lab("q03")], {
        "the report's object space for vf_frag_pos": ({**SPACES, "vf_frag_pos": Q3["position"]},
                                                      "position in object space"),
        "object space for the tangent vectors": (
            {**SPACES, "vf_tangent_light_pos": Q3_LIGHT_IN_OBJECT}, "in object space, along the mesh's"),
        "the frame before the model matrix": (
            {**SPACES, "vf_tangent_view_pos": np.stack([Q3[n] / np.linalg.norm(Q3[n]) for n in
                                                         ("tangent", "bitangent", "normal")])
             @ Q3["view_pos"]}, "before the model matrix turned it"),
        "the frame the other way round": ({**SPACES, "vf_tangent_light_pos": Q3_TBN.T @ Q3["light_pos"]},
                                          "the other way round"),
        "TBN on the object position": ({**SPACES, "vf_tangent_frag_pos": Q3_TBN @ Q3["position"]},
                                       "starts from the position in object space"),
        "no translation": ({**SPACES, "vf_frag_pos": Q3["model"][:3, :3] @ Q3["position"]},
                           "did not move with it"),
    }),
    "q04": (px.check_parallax_offset, [lab("q04")], {
        "offset added": (lab("q04").replace("- p", "+ p"), "the wrong way"),
        "no division by viewDir.z": ("text_coords -= viewDir.xy * (height * height_scale);",
                                     "does not grow enough at a grazing"),
        "height missing": ("text_coords -= viewDir.xy / viewDir.z * height_scale;",
                           "the same on the tile faces"),
    }),
    "q05": (mc.check_case_index, [lab("q05"), CASE], {
        "> for >=": (CASE.replace(">=", ">"), "corners exactly at density 0 count as outside"),
        "reversed bit order": (CASE.replace("1 << c", "1 << (7 - c)"), "bit order is reversed"),
        "inverted bits": (CASE.replace(">=", "<"), "inverted"),
        "corners counted in binary": (CASE.replace("AT[c]", "ivec3(c & 1, (c >> 1) & 1, c >> 2)"),
                                      "count in binary"),
        "one corner read eight times": (CASE.replace("cell + AT[c]", "cell"), "8 different corners"),
    }),
    "q06": (mc.check_slice_layer, [lab("q06")], {
        "off by one slice": ("v_slice = gl_InstanceID + slice_offset + 1;", "layer 0 ← nothing"),
        "the loop of draws forgotten": ("v_slice = gl_InstanceID;", "slice_offset"),
        "all in layer 0": ("v_slice = slice_offset;", "every quad wrote layer 0"),
    }),
    "q07": (binding.check_texture_calls, [CALLS, lab("q07")], {
        "no glActiveTexture": ([c for c in CALLS if c[0] != "glActiveTexture"],
                               "was bound on unit 3, the unit active at that moment"),
        "the enum given to the sampler": (
            [(c[0], c[1], f"GL_TEXTURE{c[2]}") if c[0] == "glUniform1i" else c for c in CALLS],
            "takes an int, the number of a unit"),
        "a number given to glActiveTexture": (
            [(c[0], int(c[1][-1])) if c[0] == "glActiveTexture" else c for c in CALLS],
            "GL_INVALID_ENUM"),
        "the bind before the unit is chosen": (
            [CALLS[i] for i in (1, 0, 2, 4, 3, 5, 7, 6, 8)], "the unit active at that moment"),
        "no sampler uniform set": ([c for c in CALLS if c[0] != "glUniform1i"],
                                   "may not share a unit"),
        "a texture bound to another target": (
            [("glBindTexture", "GL_TEXTURE_2D", "volume") if c[2:] == ("volume",) else c
             for c in CALLS], "a texture keeps its target"),
    }),
    "q08": (mc.check_filtered_read, [filtered_read], {
        "filtering is harmless": (lambda table: table, "as if filtering were harmless"),
        "along a row only": (lambda table: (table + np.roll(table, 1, axis=1)) / 2,
                             "along a row only"),
        "the neighbours after": (next_neighbours, "compared with the centre of texel"),
        "rounded back to an edge number": (lambda table: np.round(filtered_read(table)),
                                           "then rounded"),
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
