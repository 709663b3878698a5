"""What a student's snippet may hold, checked before it reaches the compiler.

A snippet is the student's own text, so what the compiler cannot report on the right line is
refused here, on the student's line (:class:`ShaderError`, owner = the snippet's name): a
character GLSL does not read (:mod:`tplib.gl.student_text`, which also gives the snippet's lines
as the student counts them), a directive that would break the template
(:mod:`tplib.gl.directives`), more variables than the compiler handles in reasonable time or a
binding tplib owns (:mod:`tplib.gl.resources`), an unclosed ``/*`` (reported at the end of the
whole source otherwise), unbalanced brackets, a macro that grows past the size limit, a loop
that never ends, and a ``#define`` of a name the template uses.  Above
:data:`MAX_SNIPPET_CHARS` characters or :data:`MAX_SNIPPET_LINES` lines a snippet is refused
with ``ValueError``.
"""
from __future__ import annotations

import re

from tplib.gl import loops as _loops
from tplib.gl.context import known_limits
from tplib.gl.diagnostics import LINE_BLOCK, Origin, refused, strip_comments
from tplib.gl.directives import check_directives
from tplib.gl.resources import check_bindings, check_locals
from tplib.gl.student_text import check_characters, student_lines

SNIPPET_LABEL = "your code"
# what the student reads for the snippets of the density pass: which of the two inputs it is
SNIPPET_LABELS = {"density": "your density", "library": "your library"}
# the GL thread's stack (8 MiB by default) let Mesa's compiler crash near 120 kB; on the GL
# thread's large stack (tplib.gl.context.GL_THREAD_STACK) this size compiles
MAX_SNIPPET_CHARS = 200_000
MAX_SNIPPET_LINES = LINE_BLOCK - 1  # the line numbering encodes the origin above this
_DEFINE = re.compile(r"^\s*#\s*(define|undef)\s+(\w+)")

class _Expression(str):
    """A function body made from an expression; ``shown`` is the student's text."""

    shown: list[str]


def expression_body(code: str) -> str:
    """The GLSL expression ``code`` as a function body, ``return code;``.

    Its comments are dropped (a ``//`` would swallow what follows) and so is a trailing ``;``,
    one line per line of ``code``, so the line numbers stay the student's; an error is quoted
    from ``code`` as written.  An ``int`` expression converts to ``float`` implicitly (GLSL 4).

    Raises
    ------
    ValueError
        ``code`` is only a ``;`` or a comment.
    """
    visible = strip_comments(code)
    visible = "\n".join(line.rstrip() for line in student_lines(visible.rstrip()))
    visible = visible[:-1].rstrip() if visible.endswith(";") else visible
    if not visible.strip():
        raise ValueError("the expression is only a ';' or a comment: give a GLSL expression "
                         "such as '1.0 - length(ws)'")
    body = _Expression(f"return {visible};")
    body.shown = student_lines(code)
    return body


def check_snippet(origin: Origin) -> None:
    """What the compiler would report on the wrong line, refused on the student's line."""
    text = "\n".join(origin.lines)
    if len(text) > MAX_SNIPPET_CHARS or len(origin.lines) > MAX_SNIPPET_LINES:
        raise ValueError(
            f"{origin.label} has {len(text)} characters in {len(origin.lines)} lines; the most "
            f"tplib compiles is {MAX_SNIPPET_CHARS} characters and {MAX_SNIPPET_LINES} lines "
            "(write a loop or a function instead of repeating terms)")
    check_characters(origin)
    code = strip_comments(text)
    unclosed = code.find("/*")
    if unclosed >= 0:
        line = code.count("\n", 0, unclosed) + 1
        raise refused(origin, line, None, "this '/*' comment is never closed: add '*/'")
    check_directives(origin, code)
    _check_balance(origin, code)
    check_macro_growth(origin, code)
    check_bindings(origin, code)
    check_locals(origin, code)
    check_loops(origin, code)


def check_loops(origin: Origin, code: str) -> None:
    """A loop that never ends is refused on its line; so is, on llvmpipe, code whose loops
    provably run more than :data:`tplib.gl.loops.LOOP_LIMIT` iterations in all (llvmpipe
    would stop them silently: :mod:`tplib.gl.loops`)."""
    found = _loops.loops_in(code)
    for loop in _loops.walk(found):
        if loop.endless:
            raise refused(origin, loop.line, None,
                          f"this '{loop.kind}' loop never ends: {loop.endless}")
    lim = known_limits()
    total = _loops.total_iterations(found)
    if lim is not None and lim.software and total is not None and total > _loops.LOOP_LIMIT:
        first = found[0]
        raise refused(origin, first.line, None,
                      f"the loops of {origin.label} run {total} iterations in all, and "
                      f"llvmpipe (this machine's OpenGL) stops a shader's loops after "
                      f"{_loops.LOOP_LIMIT}, silently, which would give a wrong surface: run "
                      "fewer iterations (a coarser step, or fewer terms)")


_DEFINITION = re.compile(r"^\s*#\s*define\s+(\w+)(\([^)]*\))?(.*)$")
_WORD = re.compile(r"\b\w+\b")


def check_macro_growth(origin: Origin, code: str, limit: int | None = None) -> None:
    """Refuse ``#define`` lines whose expansion grows past ``limit`` characters (default
    :data:`MAX_SNIPPET_CHARS`), before the preprocessor expands them: each macro using the
    previous one twice doubles the text, and 21 such lines took 97 s and 5.7 GB to compile.
    The expanded size of each macro is counted (a function-like macro's body as written,
    each use of a known macro counted at that macro's size), and so is the code's."""
    limit = MAX_SNIPPET_CHARS if limit is None else limit
    sizes: dict[str, int] = {}

    def expanded(text: str) -> int:
        return len(text) + sum(sizes[w] - len(w) for w in _WORD.findall(text) if w in sizes)

    total = 0
    for number, line in enumerate(code.split("\n"), start=1):
        definition = _DEFINITION.match(line)
        size = expanded(definition.group(3) if definition else line)
        if definition:
            sizes[definition.group(1)] = size
        else:
            total += size
        if size > limit or total > limit:
            what = (f"'#define {definition.group(1)}' expands to" if definition
                    else f"{origin.label} expands, up to this line, to")
            raise refused(origin, number, None,
                          f"{what} about {max(size, total):,} characters once its macros are "
                          f"replaced, more than the {limit:,} tplib compiles (each macro that "
                          "uses another twice doubles the text): write a function or a loop "
                          "instead")


def unknown_loops(code: str) -> list[int]:
    """The lines of the loops of ``code`` whose iteration count its text does not give."""
    return [loop.line for loop in _loops.walk(_loops.loops_in(strip_comments(code)))
            if loop.count is None and loop.endless is None]


_PAIRS = {")": "(", "}": "{"}


def _check_balance(origin: Origin, code: str) -> None:
    """Braces and parentheses must pair up inside one snippet: otherwise the compiler reports
    the end of the whole source, or a template line (directives: :mod:`tplib.gl.directives`)."""
    open_at: list[tuple[str, int]] = []
    for number, line in enumerate(code.split("\n"), start=1):
        if line.lstrip().startswith("#"):  # '#error (', '#define F(x)': not code brackets
            continue
        for char in line:
            if char in "({":
                open_at.append((char, number))
            elif char in _PAIRS:
                if not open_at or open_at[-1][0] != _PAIRS[char]:
                    raise refused(origin, number, None,
                                   f"this '{char}' closes nothing opened in {origin.label}")
                open_at.pop()
    if open_at:
        char, number = open_at[-1]
        closer = {v: k for k, v in _PAIRS.items()}[char]
        raise refused(origin, number, None, f"this '{char}' is never closed: add '{closer}'")


def check_defines(origins: list[Origin]) -> None:
    """A student ``#define`` of a name the template uses would rewrite the template."""
    template = [(o, n, line) for o in origins if not o.is_snippet
                for n, line in enumerate(o.lines, start=1)]
    for origin in origins:
        if not origin.is_snippet:
            continue
        for number, line in enumerate(strip_comments("\n".join(origin.lines)).split("\n"), 1):
            define = _DEFINE.match(line)
            if not define:
                continue
            word, name = define.groups()
            used = next(((o, n) for o, n, text in template
                         if re.search(rf"\b{name}\b", strip_comments(text))), None)
            if used:
                raise refused(origin, number, None,
                               f"'#{word} {name}' changes `{name}`, which {used[0].label} uses "
                               f"(line {used[1]}); give your macro another name")


