"""tplib.lessons."""
