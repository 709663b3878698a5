"""tplib.student."""
