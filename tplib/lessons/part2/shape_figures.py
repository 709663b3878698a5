"""Figures of Q9–Q12 (``04``–``06`` notebooks): each is one setting of a notebook's widgets."""
from __future__ import annotations

from tplib.lessons.figure_book import figure
from tplib.marching_cubes import surface_cache as shading
from tplib.marching_cubes.densities import terms
from tplib.camera import OrbitCamera
from tplib.marching_cubes.options import SurfaceOptions
from tplib.marching_cubes.passes.render import Style, render

SIZE = (320, 320)
COARSE_SPHERE_GRID = dict(bounds=((-1.25,) * 3, (1.25,) * 3), cells=12)  # the faults show
COMPOSITE_CAMERA = OrbitCamera(yaw=35.0, pitch=20.0, up="z")  # the pillars stand along z


def composite_body(step: str) -> str:
    """The GLSL body of one picture of the report's composite (see ``terms.REPORT_STEPS``)."""
    return terms.compose({name: 1.0 for name in terms.REPORT_STEPS[step]},
                         noise=terms.noise_term(**terms.REPORT_NOISE))[0]


def _sphere(interpolation, normals):
    options = SurfaceOptions(interpolation=interpolation, normals=normals)
    v = shading.surface("1.0 - length(ws)", options=options, **COARSE_SPHERE_GRID)
    return render(v, size=SIZE, camera=OrbitCamera(yaw=30.0, pitch=25.0))


def _shape(body, cells=64, occlusion_rays=0, up="y", style=Style()):
    # the lab's passes draw the lab's figures (the compute path gives the same triangles in
    # another order, which can tip a pixel where two triangles meet at equal depth)
    options = SurfaceOptions(occlusion_rays=occlusion_rays, method="transform_feedback")
    v = shading.surface(body, bounds=terms.SHAPE_BOUNDS, cells=cells, options=options)
    camera = COMPOSITE_CAMERA if up == "z" else OrbitCamera(yaw=30.0, pitch=25.0)
    return render(v, size=SIZE, camera=camera, style=style)


@figure("q09_gradient_normals", "Q9: gradient normals on midpoint vertices: smooth shading, still a "
        "notched outline (04_normals_and_interpolation)", needs=("q05", "q06", "q09"))
def _q09():
    return _sphere("midpoint", "gradient")


@figure("q10_smooth_sphere", "Q10: linear interpolation + gradient normals: the smooth sphere "
        "(04_normals_and_interpolation)", needs=("q05", "q06", "q09", "q10"))
def _q10():
    return _sphere("linear", "gradient")


@figure("q11_cylinder", "Q11: density 1.5 − length(ws.xz − (1, 1)): a cylinder "
        "(05_density_functions)", needs=("q05", "q06"))
def _q11_cylinder():
    return _shape(terms.compose({"cylinder": 1.0})[0])


@figure("q11_cone", "Q11: density dot((0.7, 0.3), (length(ws.xz), ws.y)): a cone "
        "(05_density_functions)", needs=("q05", "q06"))
def _q11_cone():
    return _shape(terms.compose({"cone": 1.0})[0])


def _step(step, title):
    @figure(f"q11_{step}", title, needs=("q05", "q06"))
    def make():
        return _shape(composite_body(step), up="z", occlusion_rays=16 if step == "noise" else 0)
    make.__qualname__ = f"q11_{step}"
    return make


_step("pillars", "Q11: four vertical pillars and a horizontal one, 1/length − 1 each "
      "(05_density_functions)")
_step("hollow_centre", "Q11: … minus a pillar at the centre: a hollow core (05_density_functions)")
_step("helix", "Q11: … plus the helix dot((cos z, sin z), ws.xy) (05_density_functions)")
_step("falloff", "Q11: … minus length(ws.xy)²: the outside closed off (05_density_functions)")
_step("noise", "Q11: … plus Noise_MQ_unsigned from tplib's noise volumes, with occlusion "
      "(05_density_functions)")


@figure("q12_naive", "Q12: the texture projected on x, y only: smeared down the steep pillars "
        "(06_triplanar_texturing)", needs=("q05", "q06"))
def _q12_naive():
    return _shape(composite_body("noise"), up="z", occlusion_rays=16,
                  style=Style(texturing="naive", texture_scale=1.5))


@figure("q12_triplanar", "Q12: triplanar, three projections blended by |n|/Σ|n|, occ² · (texture · 0.8 "
        "+ 0.6 · diffuse + 0.3 · specular) (06_triplanar_texturing)", needs=("q05", "q06", "q12"))
def _q12_triplanar():
    return _shape(composite_body("noise"), up="z", occlusion_rays=16,
                  style=Style(texturing="triplanar", texture_scale=1.5))


@figure("q12_triplanar_weights", "Q12: the triplanar weights as RGB: red yz, green xz, blue xy "
        "projection (06_triplanar_texturing)", needs=("q05", "q06", "q12"))
def _q12_weights():
    return _shape(composite_body("noise"), up="z", style=Style(texturing="weights"))
