"""What a student submitted, read from the answer cells' text alone: nothing of it is run here.

The grader (:mod:`tplib.course.grader`) takes each question's answer from its answer cell
(``grade_id`` ``qNN_answer``) as text: the last top-level statement of the cell that binds the
answer's name.

* A GLSL answer is that statement's string literal (any quoting; adjacent literals join).
* A data answer is a literal read by :func:`ast.literal_eval` and made only of str, int,
  float, tuple, list and dict (and ``...``, the cell as shipped): an object that equals
  anything is not a literal.
* Q2's Python answer is the cell's source: it runs only in its own process
  (:mod:`tplib.course.sandbox`), which hands back values.

How each question is graded (its check, the name and form of its answer) is read from its
locked test cell (``grade_id`` ``qNN_check``), which nbgrader restores from the teacher's
source before grading: :func:`question_spec`.
"""
from __future__ import annotations

import ast
from dataclasses import dataclass

from tplib.course import cells
from tplib.i18n import _

#: the forms an answer takes, named in the test cell
FORMS = ("glsl", "data", "python")

#: the types a data answer may be made of (bool is not an int here, None is no answer)
PLAIN = (str, int, float, tuple, list, dict)

#: the grading function a test cell calls: ``_grade(question, points, form, lambda: CALL)``
GRADE_CALL = "_grade"


@dataclass(frozen=True)
class QuestionSpec:
    """How one question is graded, read from its test cell.

    Attributes
    ----------
    question : str
        ``"qNN"``.
    points : float
    form : str
        One of :data:`FORMS`.
    call : str
        The check call, e.g. ``_q04_lesson.check_parallax_offset(my_offset)``.
    imports : tuple of str
        The import lines that bind the call's names (tplib's checks).
    variable : str
        The answer's name: the call's first argument.
    """

    question: str
    points: float
    form: str
    call: str
    imports: tuple[str, ...]
    variable: str


def question_spec(test_source: str) -> QuestionSpec | None:
    """The :class:`QuestionSpec` of a test cell's source, or None when the cell holds no
    ``_grade(...)`` call (not a cell of this course).

    Raises
    ------
    ValueError
        The call is there but not of the shape :func:`tplib.course.assignment.test_source`
        writes.
    """
    tree = ast.parse(test_source)
    imports = tuple(ast.unparse(n) for n in tree.body
                    if isinstance(n, (ast.Import, ast.ImportFrom))
                    and not (isinstance(n, ast.ImportFrom) and n.module == "tplib.course.grading"))
    for node in tree.body:
        call = node.value if isinstance(node, ast.Expr) else None
        if not (isinstance(call, ast.Call) and isinstance(call.func, ast.Name)
                and call.func.id == GRADE_CALL):
            continue
        if (len(call.args) != 4 or not isinstance(call.args[3], ast.Lambda)
                or not isinstance(call.args[3].body, ast.Call)
                or not call.args[3].body.args
                or not isinstance(call.args[3].body.args[0], ast.Name)):
            raise ValueError(f"a test cell's {GRADE_CALL}(...) must be "
                             f"{GRADE_CALL}(question, points, form, lambda: check(answer, ...)); "
                             f"got {ast.unparse(call)}")
        question, points, form = (ast.literal_eval(a) for a in call.args[:3])
        if form not in FORMS:
            raise ValueError(f"{question}: the answer's form must be one of {', '.join(FORMS)}, "
                             f"got {form!r}")
        check = call.args[3].body
        return QuestionSpec(question, float(points), form, ast.unparse(check), imports,
                            check.args[0].id)
    return None


class NotALiteral(ValueError):
    """The answer cell does not bind the answer to a literal of the form asked: the message
    says what was found and what to write (shown to the student and the teacher)."""


def _binding(source: str, variable: str):
    """The last top-level statement of ``source`` that binds ``variable``, or None."""
    try:
        tree = ast.parse(cells.python(source))
    except SyntaxError as exc:
        raise NotALiteral(_("the answer cell does not parse as Python ({error}, line {line})")
                          .format(error=exc.msg, line=exc.lineno)) from None
    found = None
    for node in tree.body:
        if isinstance(node, ast.Assign) and any(
                isinstance(t, ast.Name) and t.id == variable for t in node.targets):
            found = node
        elif (isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name)
              and node.target.id == variable and node.value is not None):
            found = node
        elif isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and node.name == variable:
            found = node
    return found


def _plain(value, where: str = "the answer") -> None:
    if value is Ellipsis:
        return
    if isinstance(value, bool) or not isinstance(value, PLAIN):
        raise NotALiteral(_("{where} holds {kind} {value}: write it with str, int, float, "
                            "tuple, list and dict only").format(
            where=where, kind=type(value).__name__, value=repr(value)[:60]))
    if isinstance(value, dict):
        for key, item in value.items():
            _plain(key, where)
            _plain(item, where)
    elif isinstance(value, (tuple, list)):
        for item in value:
            _plain(item, where)


def literal_source(value) -> str:
    """Python source of a plain literal (:data:`PLAIN` and ``...``), read back by
    :func:`ast.literal_eval` (``repr`` would write ``...`` as ``Ellipsis``)."""
    if value is Ellipsis:
        return "..."
    if isinstance(value, dict):
        return "{" + ", ".join(f"{literal_source(k)}: {literal_source(v)}"
                               for k, v in value.items()) + "}"
    if isinstance(value, tuple):
        return "(" + "".join(f"{literal_source(v)}, " for v in value) + ")"
    if isinstance(value, list):
        return "[" + ", ".join(literal_source(v) for v in value) + "]"
    return repr(value)


def read_answer(source: str, variable: str, form: str):
    """The answer of an answer cell, read from its text.

    Parameters
    ----------
    source : str
        The answer cell's source, as submitted.
    variable : str
        The answer's name (:attr:`QuestionSpec.variable`).
    form : str
        ``"glsl"``: the string; ``"data"``: the literal; ``"python"``: the cell's source, once
        it is seen to define ``variable``.

    Raises
    ------
    NotALiteral
        The cell binds no ``variable`` at top level, or binds it to something else than a
        literal of that form.
    """
    node = _binding(source, variable)
    if node is None:
        raise NotALiteral(_("the answer cell does not set {name} (its line '{name} = ...' is "
                            "gone)").format(name=variable))
    if form == "python":
        if not isinstance(node, ast.FunctionDef):
            raise NotALiteral(_("the answer cell must define the function {name} "
                                "(def {name}(...):)").format(name=variable))
        return source
    if isinstance(node, ast.FunctionDef):
        raise NotALiteral(_("{name} must be a literal, not a function").format(name=variable))
    try:
        value = ast.literal_eval(node.value)
    except (ValueError, TypeError, SyntaxError, MemoryError, RecursionError):
        raise NotALiteral(_("{name} is set by an expression ({expression}), not a literal: "
                            "the grader reads the value as written (a string, a number, a "
                            "dict...)").format(name=variable,
                                               expression=ast.unparse(node.value)[:60])) from None
    if form == "glsl":
        if value is Ellipsis:
            return value
        if not isinstance(value, str):
            raise NotALiteral(_("{name} must be GLSL in a string, got {kind}").format(
                name=variable, kind=type(value).__name__))
        return value
    _plain(value, variable)
    return value
