"""What a student's snippet may hold, checked before it reaches the compiler.

A snippet is the student's own text, so what the compiler cannot report on the right line is
refused here, on the student's line (:class:`ShaderError`, owner = the snippet's name):
``#line`` and ``#version`` (they would break tplib's numbering), non-ASCII characters outside
comments (Mesa reports them as "unexpected end of file"), an unclosed ``/*`` (reported at the
end of the whole source otherwise), unbalanced brackets or ``#if``, and a ``#define`` of a name
the template uses.  Above :data:`MAX_SNIPPET_CHARS` characters or :data:`MAX_SNIPPET_LINES`
lines a snippet is refused with ``ValueError``.
"""
from __future__ import annotations

import re

from tplib.gl import loops as _loops
from tplib.gl.context import known_limits
from tplib.gl.diagnostics import LINE_BLOCK, Origin, ShaderDiagnostic, ShaderError, strip_comments
from tplib.gl.words import N_, _

SNIPPET_LABEL = N_("your code")
# what the student reads for the snippets of the density pass: which of the two inputs it is
# (looked up in the catalogue where a source is made: tplib.gl.shaders)
SNIPPET_LABELS = {"density": N_("your density"), "library": N_("your library")}
# the GL thread's stack (8 MiB by default) let Mesa's compiler crash near 120 kB; on the GL
# thread's large stack (tplib.gl.context.GL_THREAD_STACK) this size compiles
MAX_SNIPPET_CHARS = 200_000
MAX_SNIPPET_LINES = LINE_BLOCK - 1  # the line numbering encodes the origin above this
_DIRECTIVE = re.compile(r"^\s*#\s*(line|version)\b")
_DEFINE = re.compile(r"^\s*#\s*define\s+(\w+)")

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
    visible = "\n".join(line.rstrip() for line in visible.rstrip().splitlines())
    visible = visible[:-1].rstrip() if visible.endswith(";") else visible
    if not visible.strip():
        raise ValueError("the expression is only a ';' or a comment: give a GLSL expression "
                         "such as '1.0 - length(ws)'")
    body = _Expression(f"return {visible};")
    body.shown = code.splitlines()
    return body


def refused(origin: Origin, line: int, column: int | None, message: str) -> ShaderError:
    """A :class:`ShaderError` raised before compiling, on the student's line."""
    text = origin.lines[line - 1].strip() if 1 <= line <= len(origin.lines) else ""
    where = (_("{label}, line {line}, column {column}") if column else
             _("{label}, line {line}")).format(label=origin.label, line=line, column=column)
    diagnostic = ShaderDiagnostic("source", origin.label, line, text, message, True, origin.owner)
    return ShaderError(_("GLSL refused in {where}: {message}").format(where=where,
                                                                       message=message),
                       [diagnostic], log="")


def check_snippet(origin: Origin) -> None:
    """What the compiler would report on the wrong line, refused on the student's line."""
    text = "\n".join(origin.lines)
    if len(text) > MAX_SNIPPET_CHARS or len(origin.lines) > MAX_SNIPPET_LINES:
        raise ValueError(
            f"{origin.label} has {len(text)} characters in {len(origin.lines)} lines; the most "
            f"tplib compiles is {MAX_SNIPPET_CHARS} characters and {MAX_SNIPPET_LINES} lines "
            "(write a loop or a function instead of repeating terms)")
    code = strip_comments(text)
    unclosed = code.find("/*")
    if unclosed >= 0:
        line = code.count("\n", 0, unclosed) + 1
        raise refused(origin, line, None, _("this '/*' comment is never closed: add '*/'"))
    _check_balance(origin, code)
    check_macro_growth(origin, code)
    check_loops(origin, code)
    for number, line in enumerate(code.splitlines(), start=1):
        directive = _DIRECTIVE.match(line)
        if directive:
            raise refused(origin, number, None,
                          _("'#{directive}' is not allowed in {label}: tplib sets the GLSL "
                            "version and numbers your lines itself; remove it").format(
                              directive=directive.group(1), label=origin.label))
        for column, char in enumerate(line, start=1):
            if ord(char) > 127:
                raise refused(origin, number, column,
                              _("column {column}: the character {char!r} is not ASCII; GLSL "
                                "code is ASCII only (write it in a // comment if you need it)"
                                ).format(column=column, char=char))


def check_loops(origin: Origin, code: str) -> None:
    """A loop that never ends is refused on its line; so is, on llvmpipe, code whose loops
    provably run more than :data:`tplib.gl.loops.LOOP_LIMIT` iterations in all (llvmpipe
    would stop them silently: :mod:`tplib.gl.loops`)."""
    found = _loops.loops_in(code)
    for loop in _loops.walk(found):
        if loop.endless:
            raise refused(origin, loop.line, None,
                          _("this '{kind}' loop never ends: {why}").format(
                              kind=loop.kind, why=loop.endless))
    lim = known_limits()
    total = _loops.total_iterations(found)
    if lim is not None and lim.software and total is not None and total > _loops.LOOP_LIMIT:
        first = found[0]
        raise refused(origin, first.line, None,
                      _("the loops of {label} run {total} iterations in all, and llvmpipe "
                        "(this machine's OpenGL) stops a shader's loops after {limit}, "
                        "silently, which would give a wrong surface: run fewer iterations (a "
                        "coarser step, or fewer terms)").format(
                          label=origin.label, total=total, limit=_loops.LOOP_LIMIT))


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
    for number, line in enumerate(code.splitlines(), start=1):
        definition = _DEFINITION.match(line)
        size = expanded(definition.group(3) if definition else line)
        if definition:
            sizes[definition.group(1)] = size
        else:
            total += size
        if size > limit or total > limit:
            what = (_("'#define {name}' expands to").format(name=definition.group(1))
                    if definition else
                    _("{label} expands, up to this line, to").format(label=origin.label))
            raise refused(origin, number, None,
                          _("{what} about {size:,} characters once its macros are replaced, "
                            "more than the {limit:,} tplib compiles (each macro that uses "
                            "another twice doubles the text): write a function or a loop "
                            "instead").format(what=what, size=max(size, total), limit=limit))


def unknown_loops(code: str) -> list[int]:
    """The lines of the loops of ``code`` whose iteration count its text does not give."""
    return [loop.line for loop in _loops.walk(_loops.loops_in(strip_comments(code)))
            if loop.count is None and loop.endless is None]


_PAIRS = {")": "(", "}": "{"}
_CONDITIONAL = re.compile(r"^\s*#\s*(if|ifdef|ifndef|endif)\b")


def _check_balance(origin: Origin, code: str) -> None:
    """Braces, parentheses and ``#if``/``#endif`` must pair up inside one snippet: otherwise
    the compiler reports the end of the whole source, or a template line."""
    open_at: list[tuple[str, int]] = []
    conditionals: list[int] = []
    for number, line in enumerate(code.splitlines(), start=1):
        directive = _CONDITIONAL.match(line)
        if directive:
            if directive.group(1) != "endif":
                conditionals.append(number)
            elif not conditionals:
                raise refused(origin, number, None, _("this '#endif' has no '#if' before it"))
            else:
                conditionals.pop()
            continue
        if line.lstrip().startswith("#"):  # '#error (', '#define F(x)': not code brackets
            continue
        for char in line:
            if char in "({":
                open_at.append((char, number))
            elif char in _PAIRS:
                if not open_at or open_at[-1][0] != _PAIRS[char]:
                    raise refused(origin, number, None,
                                  _("this '{char}' closes nothing opened in {label}").format(
                                      char=char, label=origin.label))
                open_at.pop()
    if open_at:
        char, number = open_at[-1]
        closer = {v: k for k, v in _PAIRS.items()}[char]
        raise refused(origin, number, None, _("this '{char}' is never closed: add '{closer}'"
                                              ).format(char=char, closer=closer))
    if conditionals:
        raise refused(origin, conditionals[-1], None, _("this '#if' has no '#endif'"))


def compilable(lines: list[str]) -> list[str]:
    """The student's lines as sent to the compiler: non-ASCII inside comments (French
    accents) become spaces, which no compiler chokes on; the lines shown stay the student's."""
    text = "\n".join(lines)
    if text.isascii():
        return lines
    kept = strip_comments(text)
    return ["".join(c if c.isascii() or k != " " else " " for c, k in zip(line, blank))
            for line, blank in zip(lines, kept.split("\n"))]


def check_defines(origins: list[Origin]) -> None:
    """A student ``#define`` of a name the template uses would rewrite the template."""
    template = [(o, n, line) for o in origins if not o.is_snippet
                for n, line in enumerate(o.lines, start=1)]
    for origin in origins:
        if not origin.is_snippet:
            continue
        for number, line in enumerate(strip_comments("\n".join(origin.lines)).splitlines(), 1):
            define = _DEFINE.match(line)
            if not define:
                continue
            name = define.group(1)
            used = next(((o, n) for o, n, text in template
                         if re.search(rf"\b{name}\b", strip_comments(text))), None)
            if used:
                raise refused(origin, number, None,
                              _("'#define {name}' changes `{name}`, which {label} uses (line "
                                "{line}); give your macro another name").format(
                                  name=name, label=used[0].label, line=used[1]))


