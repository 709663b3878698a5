"""The preprocessor lines of a student's snippet, checked as a whole before compiling.

A snippet is compiled inside a template, so a directive that does not close inside it is
closed by the template's, and the compiler blames the template: an ``#elif`` in Q12's block
was reported at ``render.frag`` line 25, an ``#include "parallax/quad.vert"`` at
``quad.vert`` line 1.  Refused here on the student's line (:func:`check_directives`):

* the conditionals, ``#if``/``#ifdef``/``#ifndef``, ``#elif``, ``#else``, ``#endif``: each group
  opened and closed inside the snippet, in that order (no ``#elif`` after the ``#else``, one
  ``#else``), each ``#if``/``#elif`` with a condition, each ``#ifdef``/``#ifndef`` with a name;
* ``#include``: the stages include the files they need themselves; a snippet is the
  student's own lines;
* ``#line`` and ``#version``: tplib numbers the lines and sets the version itself.
"""
from __future__ import annotations

import re

from tplib.gl.diagnostics import Origin, refused
from tplib.gl.messages import _

_CONDITIONAL = re.compile(r"^\s*#\s*(if|ifdef|ifndef|elif|else|endif)\b(.*)$")
_FORBIDDEN = re.compile(r"^\s*#\s*(line|version|include)\b")
_NAME = re.compile(r"^\s*[A-Za-z_]\w*\s*$")


def check_directives(origin: Origin, code: str) -> None:
    """Refuse, on its line, the first directive of ``code`` (``origin``'s lines, comments
    blanked) that would break the template or be reported on one of its lines."""
    groups: list[list] = []  # [directive, line, line of its #else or None] of each open #if
    for number, line in enumerate(code.split("\n"), start=1):
        forbidden = _FORBIDDEN.match(line)
        if forbidden:
            word = forbidden.group(1)
            if word == "include":
                message = _("'#include' is not allowed in {label}: the shaders include the "
                            "files they need themselves, and what you write here is your own "
                            "lines; write the code you need here instead").format(
                    label=origin.label)
            else:
                message = _("'#{word}' is not allowed in {label}: tplib sets the GLSL version "
                            "and numbers your lines itself; remove it").format(
                    word=word, label=origin.label)
            raise refused(origin, number, None, message)
        directive = _CONDITIONAL.match(line)
        if not directive:
            continue
        word, rest = directive.groups()
        if word in ("if", "elif") and not rest.strip():
            raise refused(origin, number, None, _("this '#{word}' has no condition: write one "
                                                  "after it").format(word=word))
        if word in ("ifdef", "ifndef") and not _NAME.match(rest):
            raise refused(origin, number, None, _("this '#{word}' needs one macro name after "
                                                  "it").format(word=word))
        if word in ("if", "ifdef", "ifndef"):
            groups.append([word, number, None])
            continue
        if not groups:
            raise refused(origin, number, None, _("this '#{word}' has no '#if' before it in "
                                                  "{label}").format(word=word, label=origin.label))
        opened, at, after_else = groups[-1]
        if word == "endif":
            groups.pop()
        elif after_else is not None:
            raise refused(origin, number, None, _(
                "this '#{word}' comes after the '#else' of line {other}, which ends the "
                "choices of the '#{opened}' of line {at}").format(
                word=word, other=after_else, opened=opened, at=at))
        elif word == "else":
            groups[-1][2] = number
    if groups:
        opened, at, _else = groups[-1]
        raise refused(origin, at, None, _("this '#{opened}' has no '#endif' in {label}").format(
            opened=opened, label=origin.label))
