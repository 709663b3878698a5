"""What the predictions of notebooks 04-06 are checked against: each named function
measures the passes, and agrees with what theory or numpy says independently."""
import time

import numpy as np
import pytest

from tplib.marching_cubes.densities import terms
from tplib.lessons.part2 import accuracy
from tplib.lessons.part2 import density_study
from tplib.lessons.part2 import panels as lesson_panels


def test_naive_stretch_share_counts_the_steep_normals():
    normals = np.array([(0, 0, 1), (1, 0, 0), (0.6, 0, 0.8), (0.0, 0.9, -0.3)])
    # 1/|n.z| = 1, inf, 1.25, 3.3 (a normal need not be unit: |n.z| / |n|)
    assert accuracy.naive_stretch_share({"normal": normals}, 2.0) == pytest.approx(0.5)
    assert accuracy.naive_stretch_share({"normal": normals}, 1.1) == pytest.approx(0.75)


def test_brightness_ratio_reads_the_surface_pixels_only():
    background = np.zeros((8, 8, 4), np.uint8)
    off = background.copy()
    off[2:6, 2:6, :3] = 200
    on = off.copy()
    on[2:6, 2:6, :3] = 100
    assert accuracy.brightness_ratio(off, on) == pytest.approx(0.5)


def test_weights_outside_share_signed_against_abs():
    share = accuracy.weights_outside_share([(-1.0, 0.0, 0.0), (-0.6, 0.8, 0.0)])
    assert share == {"signed": 0.5, "abs": 0.0}


def test_terms_table_lists_every_term():
    table = density_study.terms_table()
    assert all(f"<code>{name}</code>" in table for name in terms.TERMS)


@pytest.mark.gl
def test_the_sphere_predictions_follow_the_order_of_the_errors():
    # linear vertices: error ∝ cell size² (ratio near 4); midpoint: ∝ cell size (near 2)
    assert accuracy.distance_ratio("linear") > 8 ** 0.5 > accuracy.distance_ratio("midpoint")
    assert accuracy.distance_falls("linear") == "four times"
    assert accuracy.distance_falls("midpoint") == "twice"
    # the gradient normals move no vertex: only the vertices round the outline
    e = accuracy.sphere_mode_errors(12)
    assert e["midpoint", "face"]["max_distance"] == e["midpoint", "gradient"]["max_distance"]
    assert accuracy.what_rounds_the_outline(12) == "vertices"


@pytest.mark.gl
def test_the_density_predictions_agree_with_the_numpy_twins():
    # the cone's twin is negative on its axis below the tip: the solid is outside
    assert terms.TERMS["cone"].twin(np.array([0.0, -1.0, 0.0])) < 0
    assert density_study.cone_solid_side() == "outside"
    assert density_study.pillars_without_horizontal() == "thicker"
    assert density_study.falloff_weight_effect(2.0) == "shrinks"
    assert density_study.falloff_weight_effect(0.5) == "swells"
    assert density_study.noise_only_adds() == "only adds"   # unsigned noise is ≥ 0


@pytest.mark.gl
def test_the_sphere_panel_measures_what_it_draws():
    box = lesson_panels.sphere_panel(cells=8, size=(64, 64))
    controls, measured = box.children[0].children[0].children, box.children[1]
    faceted = measured.value
    assert "8³ cells" in faceted
    controls[1].value = "gradient"          # the normals toggle: redrawn (maybe on a thread)
    deadline = time.monotonic() + 30
    while measured.value == faceted and time.monotonic() < deadline:
        time.sleep(0.05)
    assert measured.value != faceted and "8³ cells" in measured.value


@pytest.mark.gl
def test_occlusion_darkens_the_rocks_tunnel_and_leaves_an_open_floor_lit():
    """06's table: gen_vertices' occ, median per zone of the rock, falls from the outside to
    the tunnel of the hollow centre; on an open floor (nothing above it) every ray escapes."""
    from tplib.lessons.part2.views import rock_surface
    from tplib.marching_cubes import surface_cache as shading
    from tplib.marching_cubes.options import SurfaceOptions

    zones = accuracy.occlusion_by_zone(rock_surface(cells=32, occlusion_rays=16))
    tunnel, ring, outside = (z["occ"] for z in zones)
    assert tunnel < ring < outside and outside > 0.85 and tunnel < 0.75, zones
    assert all(z["occ2"] == pytest.approx(z["occ"] ** 2, abs=0.05) for z in zones)
    floor = shading.surface("return 0.2 - ws.z;", bounds=((-1.0,) * 3, (1.0,) * 3), cells=16,
                            options=SurfaceOptions(occlusion_rays=16))
    inner = np.all(np.abs(floor["position"][:, :2]) < 0.5, axis=1)
    assert np.median(floor["occlusion"][inner]) > 0.95
    with pytest.raises(ValueError, match="no vertex"):
        accuracy.occlusion_by_zone(floor, zones=((5.0, 6.0),))
