"""tplib.display."""
