"""Figure of the start notebook."""
from tplib.lessons.figure_book import figure
from tplib.lessons.start_here import first_picture


@figure("q00_first_picture", "The first offscreen picture: a Phong-lit sphere (00_start_here)")
def _first_picture():
    return first_picture(45.0, 256)
