"""The teacher's side of tplib: an nbgrader course of the lab and the answer document.

* :func:`release`               ``python -m tplib release DIR``: the nbgrader course directory.
* :func:`write_answer_document` ``python -m tplib key --out DIR``: the corrigé.
* :mod:`tplib.course.grading`   what the released notebooks' test cells run.

The commands need the ``teacher`` extra (``pip install "tplib[teacher]"``: nbgrader); the
test cells need only tplib and nbformat (there wherever Jupyter runs a notebook).
"""
from tplib.course.answer_key import write_answer_document
from tplib.course.release import release

__all__ = ["release", "write_answer_document"]
