"""tplib.lessons.part1."""
