"""The shader text a notebook's code cell prints, read from the cell's source without a kernel
(shared by the tests that look for answers on the page)."""
from __future__ import annotations

import ast

from tplib.gl import shaders
from tplib.student import answers


def printed_shader_text(source: str) -> str:
    """The shader text a code cell prints through ``read_shader``, ``shader_lines`` or
    ``answers.listing`` calls with literal arguments (evaluated here, without GL)."""
    try:
        tree = ast.parse(source)
    except SyntaxError:
        return ""
    shown = []
    for node in ast.walk(tree):
        if not isinstance(node, ast.Call):
            continue
        func = node.func
        name = func.attr if isinstance(func, ast.Attribute) else getattr(func, "id", "")
        args = node.args
        if not args or not all(isinstance(a, ast.Constant) and isinstance(a.value, str)
                               for a in args) or node.keywords:
            continue
        values = [a.value for a in args]
        if name == "read_shader":
            shown.append(shaders.read_shader(*values))
        elif name == "shader_lines":
            shown.append(shaders.shader_lines(*values))
        elif name == "listing" and isinstance(func, ast.Attribute) and \
                getattr(func.value, "id", "") == "answers":
            shown.append(answers.listing(*values))
    return "\n".join(shown)
