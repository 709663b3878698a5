"""The course's steps inside ``nbgrader autograde`` (named in the ``nbgrader_config.py`` that
``python -m tplib release`` writes).

* :class:`SurvivingExecute` runs the notebook as nbgrader's Execute does, but a kernel that dies
  (``os._exit`` in a cell, a crash) or a cell that stays stuck past the time limit (one that
  ignores the interrupt: nbclient then times out waiting for its output) stops the run there instead of failing the notebook: the cells after
  it are left without outputs, and the cell where it stopped says why.
* :class:`CleanGrades` then grades every question from its answer cell's text
  (:func:`tplib.course.grader.grade_notebook`) and writes each test cell's output: the points
  (what nbgrader's SaveAutoGrades, next, stores in the gradebook), the verdict and its reason
  (what the feedback and the formgrader show), and the grade as JSON
  (:data:`tplib.course.grader.GRADE_MIME`)
  (what ``python -m tplib class-report`` reads).
"""
from __future__ import annotations

import nbformat
from nbclient.exceptions import CellTimeoutError, DeadKernelError
from nbconvert.preprocessors import ClearMetadataPreprocessor
from nbgrader.preprocessors import (AssignLatePenalties, CheckCellMetadata, Execute,
                                    IgnorePattern, LimitOutput, NbGraderPreprocessor,
                                    SaveAutoGrades)
from traitlets import Float, Integer

from tplib.course import grader, submission
from tplib.i18n import _



class SurvivingExecute(Execute):
    """nbgrader's Execute, which keeps what ran when the kernel dies or stays stuck."""

    def preprocess(self, nb, resources=None, km=None):
        self._stopped = None
        return super().preprocess(nb, resources, km)

    def preprocess_cell(self, cell, resources, index):
        if self._stopped is not None or cell.cell_type != "code":
            return cell, resources
        try:
            return super().preprocess_cell(cell, resources, index)
        except DeadKernelError:
            self._stop(cell, _("The kernel died running this cell; the cells after it did not "
                               "run. Each question is still graded from its answer cell."))
        except CellTimeoutError:
            self._stop(cell, _("This cell ran past the time limit ({seconds} s) and the kernel "
                               "did not stop; the cells after it did not run. Each question is "
                               "still graded from its answer cell.").format(seconds=self.timeout))
        return cell, resources

    def _stop(self, cell, message: str) -> None:
        self._stopped = message
        self.shutdown_kernel = "immediate"  # a stuck kernel would not answer a shutdown
        self.log.warning("tplib: %s", message)
        cell.setdefault("outputs", []).append(nbformat.v4.new_output(
            "error", ename="NotebookStopped", evalue=message, traceback=[message]))


class CleanGrades(NbGraderPreprocessor):
    """Each test cell's output replaced by the grade computed from the answer cell's text; the
    checks and the answers' forms are read from the gradebook's copy of the teacher's test
    cells."""

    timeout = Float(grader.TIMEOUT, help="seconds the grading of one question may take"
                    ).tag(config=True)

    jobs = Integer(2, help="questions graded at once").tag(config=True)

    def preprocess(self, nb, resources):
        from nbgrader.api import Gradebook

        info = resources["nbgrader"]
        with Gradebook(info["db_url"]) as gradebook:  # the teacher's test cells, as released
            notebook = gradebook.find_notebook(info["notebook"], info["assignment"])
            specs = {}
            for cell in notebook.source_cells:
                if not cell.name.endswith("_check"):
                    continue
                spec = submission.question_spec(cell.source or "")
                if spec is not None and cell.name == f"{spec.question}_check":
                    specs[spec.question] = spec
        grades = grader.grade_notebook(nb, specs, timeout=self.timeout, jobs=self.jobs)
        grades = self._handouts(grades, info["student"])
        from tplib import i18n

        i18n.set_language(grader.notebook_language(nb))  # the feedback in the notebook's words
        for cell in nb.cells:
            grade_id = cell.get("metadata", {}).get("nbgrader", {}).get("grade_id", "")
            question = grade_id[:-len("_check")] if grade_id.endswith("_check") else None
            if question not in grades:
                continue
            grade = grades[question]
            cell.outputs = [grade.output()]
            self.log.info("tplib: %s %s (%g of %g)", question, grade.verdict, grade.earned,
                          grade.points)
        return nb, resources

    def _handouts(self, grades: dict, student: str) -> dict:
        """A question whose lines the teacher handed out earns 0 (the course's ledger,
        :mod:`tplib.course.handouts`)."""
        import dataclasses

        from nbgrader.coursedir import CourseDirectory

        from tplib.course.handouts import earned

        root = CourseDirectory(config=self.config).root
        out = {}
        for question, grade in grades.items():
            points = earned(root, student, question, grade.earned)
            out[question] = grade if points == grade.earned else dataclasses.replace(
                grade, earned=points, message=grade.message + "\n\n" + _(
                    "The teacher handed out this question's lines: it earns 0."))
        return out


#: nbgrader's autograde steps (nbgrader 0.9's Autograde.autograde_preprocessors) with
#: :class:`SurvivingExecute` for its Execute and :class:`CleanGrades` right after it: the
#: course's ``c.Autograde.autograde_preprocessors``
PREPROCESSORS = [SurvivingExecute, CleanGrades, IgnorePattern, ClearMetadataPreprocessor,
                 LimitOutput, SaveAutoGrades, AssignLatePenalties, CheckCellMetadata]
