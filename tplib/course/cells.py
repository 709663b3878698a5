"""The lab's exercise cells, read from their tags and from the parse of their code.

An exercise cell carries the tags ``exercise`` and ``qNN``; its last statement calls its check
on the student's answer (``check_normal_lighting(my_lighting)``, ``ex.check_case_index(my_case)``).
Nothing here depends on a cell's index or on the notebook's prose: cells move while lessons are
rewritten, their tags and shapes stay.
"""
from __future__ import annotations

import ast
import re
from dataclasses import dataclass

QUESTION_TAG = re.compile(r"q\d\d$")

#: a cell the student fills in: its source is theirs (kept from the submission by nbgrader)
STUDENT_TAGS = ("exercise", "prediction", "hint")


def tags(cell) -> list[str]:
    """The cell's tags (none: an empty list)."""
    return list(cell.get("metadata", {}).get("tags", []))


def question(cell) -> str | None:
    """``"qNN"`` for an exercise cell of question NN (tags ``exercise`` + ``qNN``), else None."""
    names = tags(cell)
    if cell.get("cell_type") != "code" or "exercise" not in names:
        return None
    found = [t for t in names if QUESTION_TAG.match(t)]
    return found[0] if found else None


def python(source: str) -> str:
    """A cell's source as plain Python (IPython's ``%magic`` and ``!shell`` lines turned into
    calls), so that :mod:`ast` can read it."""
    from IPython.core.inputtransformer2 import TransformerManager

    return TransformerManager().transform_cell(source)


def imports(sources) -> dict[str, tuple[str, str | None]]:
    """``{name: (module, attribute or None)}`` for every name bound by a top-level import in
    ``sources`` (the code cells of a notebook, in order; a later import wins)."""
    bound: dict[str, tuple[str, str | None]] = {}
    for source in sources:
        try:
            tree = ast.parse(python(source))
        except SyntaxError:
            continue
        for node in tree.body:
            if isinstance(node, ast.Import):
                for alias in node.names:
                    if alias.asname:
                        bound[alias.asname] = (alias.name, None)
                    else:
                        top = alias.name.split(".")[0]
                        bound[top] = (top, None)
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                for alias in node.names:
                    if alias.name != "*":
                        bound[alias.asname or alias.name] = (node.module, alias.name)
    return bound


@dataclass(frozen=True)
class Exercise:
    """An exercise cell taken apart.

    Attributes
    ----------
    question : str
        ``"qNN"``.
    answer : str
        The cell's source without its check call (its imports stay: later cells use them):
        what the student edits.
    call : str
        The check call, its names imported from tplib given private aliases (``_q01_…``).
    call_imports : tuple of str
        The import lines that bind those aliases.
    variable : str
        The name of the student's answer: the check's first argument.
    """

    question: str
    answer: str
    call: str
    call_imports: tuple[str, ...]
    variable: str


class _Alias(ast.NodeTransformer):
    def __init__(self, names: dict[str, str]):
        self.names = names

    def visit_Name(self, node):
        if node.id in self.names:
            return ast.copy_location(ast.Name(self.names[node.id], node.ctx), node)
        return node


def read_exercise(source: str, question: str, bound: dict[str, tuple[str, str | None]],
                  where: str) -> Exercise:
    """Take an exercise cell apart: its answer, and its check call rebound to tplib.

    Parameters
    ----------
    source : str
        The cell's source.
    question : str
        Its ``qNN`` tag.
    bound : dict
        :func:`imports` of the notebook's code cells up to this one.
    where : str
        The cell's notebook and question, named in errors (``"03_….ipynb, q05"``).

    Raises
    ------
    ValueError
        The cell does not parse, or its last statement is not a call of a check
        (``check_…(answer, …)``) imported from a module.
    """
    code = python(source)
    try:
        tree = ast.parse(code)
    except SyntaxError as exc:
        raise ValueError(f"{where}: the exercise cell does not parse as Python ({exc.msg}, "
                         f"line {exc.lineno}); fix the notebook") from None
    last = tree.body[-1] if tree.body else None
    call = last.value if isinstance(last, ast.Expr) else None
    func = call.func if isinstance(call, ast.Call) else None
    name = func.id if isinstance(func, ast.Name) else func.attr if isinstance(func, ast.Attribute) else ""
    if not name.startswith("check_") or not call.args or not isinstance(call.args[0], ast.Name):
        raise ValueError(f"{where}: the exercise cell's last line must call its check on the "
                         "student's answer, e.g. check_normal_lighting(my_lighting); it ends "
                         f"with {ast.unparse(last) if last else 'nothing'!r}")
    lines = source.splitlines() if len(source.splitlines()) == len(code.splitlines()) \
        else code.splitlines()
    kept = lines[:last.lineno - 1]
    answer = "\n".join(kept).strip("\n")
    here = dict(bound)
    here.update(imports([answer]))
    base = func.id if isinstance(func, ast.Name) else getattr(func.value, "id", None)
    if base not in here:
        raise ValueError(f"{where}: the check {ast.unparse(func)} is not imported from a module "
                         "in the notebook, so the autograder cannot import it again")
    used = sorted({n.id for n in ast.walk(call) if isinstance(n, ast.Name)} & set(here))
    aliases = {n: f"_{question}_{n}" for n in used}
    lines_in = []
    for n in used:
        module, attr = here[n]
        lines_in.append(f"from {module} import {attr} as {aliases[n]}" if attr
                        else f"import {module} as {aliases[n]}")
    rebound = ast.unparse(_Alias(aliases).visit(call))
    return Exercise(question, answer, rebound, tuple(lines_in), call.args[0].id)


def _tuples(value):
    """JSON's lists read back as the tuples the exercise cells write (``(space, matrix)``)."""
    if isinstance(value, list):
        return tuple(_tuples(v) for v in value)
    if isinstance(value, dict):
        return {k: _tuples(v) for k, v in value.items()}
    return value


def answer_code(variable: str, answer, language: str) -> str:
    """An answer as the student writes it in the cell.

    Parameters
    ----------
    variable : str
        The answer's name in the cell (:attr:`Exercise.variable`).
    answer : str or object
        GLSL text (``"glsl"``), Python source (``"python"``: an expression for the value, or
        statements that define ``variable``), or a decoded JSON value (``"json"``).
    language : str
        ``"glsl"``, ``"python"`` or ``"json"``.
    """
    if language == "glsl":
        quotes = '"""' if "'''" in answer else "'''"
        return f"{variable} = {quotes}\n{answer.rstrip()}\n{quotes}"
    if language == "json":
        return f"{variable} = {_tuples(answer)!r}"
    if language == "python":
        try:
            ast.parse(answer.strip(), mode="eval")
        except SyntaxError:
            return answer.rstrip()
        return f"{variable} = {answer.strip()}"
    raise ValueError(f"language must be 'glsl', 'python' or 'json', got {language!r}")


def fill(answer_source: str, variable: str, code: str) -> str:
    """An answer cell's source with the statement that binds ``variable`` (its assignment or
    its ``def``) replaced by ``code``; ``code`` is appended when no statement binds it."""
    lines = answer_source.splitlines()
    for node in reversed(ast.parse(python(answer_source)).body):
        names = ([t.id for t in node.targets if isinstance(t, ast.Name)]
                 if isinstance(node, ast.Assign) else
                 [node.name] if isinstance(node, ast.FunctionDef) else [])
        if variable in names:
            return "\n".join(lines[:node.lineno - 1] + code.splitlines() + lines[node.end_lineno:])
    return answer_source.rstrip("\n") + "\n" + code
