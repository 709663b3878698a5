"""What each notebook shows: one module per notebook, named after it
(``from tplib.lessons import marching_cubes_passes as lesson`` in ``03_marching_cubes_passes``),
holding every name the notebook calls besides the student's side and the engine.

Their pictures, measurements and panels are made in :mod:`.part1` (Q1-Q4), :mod:`.part2`
(Q5-Q12) and :mod:`.diagrams` (pictures that explain); :mod:`.figure_book` writes every figure
of the lab (``python -m tplib figures``).
"""
