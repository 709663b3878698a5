"""Make the pictures of the finished lab that notebook 03 shows before the student can draw
them (tplib/lessons/part2/stored/), from the teacher's key: run in the course's checkout, after
editing teacher/key/ or the pictures' code.

    python tools/make_stored_pictures.py [OUT]     # default: tplib/lessons/part2/stored

Each picture is :data:`tplib.lessons.part2.pass_outputs.STORED_PICTURES`' function drawn with the key in
every block, written as a palette PNG (small: the repository keeps it).
"""
from __future__ import annotations

import os
import sys
from pathlib import Path

os.environ["TPLIB_DRAW_WITH_KEY"] = "1"  # before tplib: the passes draw the finished lab

from tplib.lessons.part2.pass_outputs import STORED_PICTURES  # noqa: E402
from tplib.lessons.part2.stored import FOLDER  # noqa: E402
from tplib.student.blocks import forget  # noqa: E402

COLOURS = 64  #: the palette of a stored picture (its charts and slices have few colours)


def write(out: Path) -> list[Path]:
    """Write every stored picture as ``NAME.png`` into ``out``."""
    from PIL import Image

    forget()  # no student's passed lines: the key in every block
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for name, draw in STORED_PICTURES.items():
        path = out / f"{name}.png"
        image = Image.fromarray(draw()[..., :3]).quantize(COLOURS, dither=Image.Dither.NONE)
        image.save(path, optimize=True)
        written.append(path)
    return written


if __name__ == "__main__":
    for p in write(Path(sys.argv[1]) if len(sys.argv) > 1 else FOLDER):
        print(p, p.stat().st_size, "bytes")
