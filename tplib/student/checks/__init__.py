"""tplib.student.checks."""
