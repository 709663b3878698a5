"""Every argument has a bound checked before the work starts:
bounds that are not numbers, that overflow float32 or are thinner than its resolution; a world
of too many blocks; #define lines that double the text."""
import time

import numpy as np
import pytest

import tplib.gl as gl
import tplib.marching_cubes as mc
from tplib.validate import finite, is_number

SPHERE = "1.0 - length(ws)"


@pytest.mark.parametrize("bounds, match", [
    ((("123", "4", "5"), (6, 7, 8)), "bounds xmin must be a number, got '123'"),
    (((0, 0, 0), ("1", 1, 1)), "bounds xmax must be a number"),
    (((True, 0, 0), (2, 1, 1)), "bounds xmin must be a number, got True"),
    (((0, np.bool_(False), 0), (1, 1, 1)), "bounds ymin must be a number"),
    (((-1e39,) * 3, (1e39,) * 3), "32-bit floats"),
    (((-1e308,) * 3, (1e308,) * 3), "32-bit floats"),
    (((-3e38,) * 3, (3e38,) * 3), "32-bit floats"),  # each fits; the width does not
    (((1000.0, 0, 0), (1000.0001, 1, 1)), "finer than the GPU's 32-bit floats"),
    (((0.0, 0, 0), (1e-44, 1, 1)), "finer than the GPU's 32-bit floats"),
])
def test_bad_bounds_are_refused_naming_the_problem(bounds, match):
    with pytest.raises(ValueError, match=match) as info:
        mc.extract(SPHERE, bounds=bounds, cells=8)
    assert "NaN" not in str(info.value) and "infinite" not in str(info.value)


def test_numpy_bounds_and_a_box_just_wide_enough_work():
    bounds = (np.array([-1.2, -1.2, -1.2]), (np.float32(1.2), np.int64(2), 1.2))
    assert len(mc.extract(SPHERE, bounds=bounds, cells=8).points) > 0
    narrow = ((1000.0, -1.2, -1.2), (1000.0 + 8 * 4.1 * 6.2e-5, 1.2, 1.2))
    mc.build_density(SPHERE, bounds=narrow, cells=(8, 4, 4))  # accepted: corners distinct


def test_a_huge_world_is_refused_at_once():
    start = time.perf_counter()
    with pytest.raises(ValueError, match="at most 4,096 blocks"):
        mc.build_world(blocks=(200, 200, 200), progress=False)
    with pytest.raises(ValueError, match="134,217,728 cells"):
        mc.build_world(blocks=(4, 4, 4), block_cells=256, progress=False)
    # refused before a block is made (it used to grow past 2.4 GB in 90 s)
    assert time.perf_counter() - start < 30


def _doubling(lines: int) -> str:
    return "#define A0 (ws.x + 1.0)\n" + "".join(
        f"#define A{i} (A{i - 1} + A{i - 1})\n" for i in range(1, lines))


@pytest.mark.gl
def test_doubling_defines_are_refused_on_the_line_that_crosses_the_limit():
    with pytest.raises(gl.ShaderError, match="#define A14' expands to") as info:
        mc.build_density(f"{SPHERE} + 0.0 * A20", bounds=((-1,) * 3, (1,) * 3), cells=2,
                         library=_doubling(21))
    assert info.value.owner == "library" and info.value.line == 15


@pytest.mark.gl
def test_a_few_defines_still_compile():
    volume = mc.build_density(f"{SPHERE} + 0.0 * A4", bounds=((-1,) * 3, (1,) * 3), cells=2,
                              library=_doubling(5))
    assert volume[1, 1, 1] == pytest.approx(1.0)


def test_numpy_scalars_are_numbers():
    assert finite("x", np.int64(225)) == 225.0 and finite("x", np.float32(0.5)) == 0.5
    for slip in (True, np.bool_(True), "3"):
        with pytest.raises(ValueError, match="must be a number"):
            finite("x", slip)
    assert is_number(np.int64(3)) and is_number(np.float32(1)) and not is_number(np.bool_(1))
