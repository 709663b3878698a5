"""Compiler messages mapped back to where the student can read them.

tplib numbers the expanded source so that each reported line encodes its origin (see
:mod:`tplib.gl.shaders`); :func:`diagnose` reads a driver's log with that table, and moves an
error that the template reports but the student caused (a redefined ``main``, a recursion at
"line 0") to the student's line.  :class:`ShaderError` is what callers catch.
"""
from __future__ import annotations

import re
from dataclasses import dataclass

LINE_BLOCK = 100_000  # reported line = origin index * LINE_BLOCK + line in that origin
# Mesa: "0:12(3): error: ..."   NVIDIA: "0(12) : error C0000: ..."   AMD/Intel: "ERROR: 0:12: ..."
_LOG_LINE = re.compile(
    r"(?:^|\s)(?:\d+:(?P<mesa>\d+)\(\d+\)|\d+\((?P<nv>\d+)\)|(?P<amd_error>ERROR):\s*\d+:(?P<amd>\d+))"
    r"\s*:\s*(?P<msg>.*)"
)
# the severity that opens a Mesa or NVIDIA message: "error:", "preprocessor error:",
# "error C1008:"; anything else ("warning: `error_sum' used uninitialized") is not an error
_ERROR_WORD = re.compile(r"^(?:preprocessor\s+)?error(?:\s+C\d+)?\s*:\s*", re.IGNORECASE)

_COMMENT = re.compile(r"//[^\n]*|/\*.*?\*/", re.DOTALL)


def strip_comments(text: str) -> str:
    """``text`` with every comment blanked by spaces (newlines kept), so positions and line
    numbers stay those of the original.  An unclosed ``/*`` is left as it is."""
    return _COMMENT.sub(lambda m: re.sub(r"[^\n]", " ", m.group()), text)



@dataclass
class Origin:
    """A run of lines from one place: a shader file, or a student's snippet."""

    label: str  # what the student reads: "shaders/parallax/quad.frag" or "your density"
    lines: list[str]
    is_snippet: bool = False
    owner: str | None = None  # the snippet's name ("density", "library", ...)


@dataclass(frozen=True)
class ShaderDiagnostic:
    """One compiler message, mapped back to where the student can read it."""

    stage: str
    file: str
    line: int | None
    source_line: str
    message: str
    in_snippet: bool
    owner: str | None = None  # the snippet's name when in_snippet ("density", "library", ...)

    def __str__(self) -> str:
        where = f"{self.file}, line {self.line}" if self.line else self.file
        text = f"{where} ({self.stage}): {self.message}"
        if self.source_line:
            text += f"\n    {self.line:>4} | {self.source_line}"
        return text


class ShaderError(Exception):
    """A GLSL compile or link error, reported against the original file and line.

    Attributes
    ----------
    diagnostics : list of ShaderDiagnostic
        Every error message, mapped back.  The first is also exposed as ``file``, ``line``,
        ``source_line`` and ``message``.
    log : str
        The driver's raw log.
    """

    def __init__(self, summary: str, diagnostics: list[ShaderDiagnostic], log: str):
        self.diagnostics = diagnostics
        self.log = log
        first = diagnostics[0] if diagnostics else None
        self.file = first.file if first else None
        self.line = first.line if first else None
        self.source_line = first.source_line if first else ""
        self.message = first.message if first else summary
        self.owner = first.owner if first else None
        body = "\n".join(str(d) for d in diagnostics) or log.strip()
        super().__init__(f"{summary}\n{body}")


def refused(origin: Origin, line: int, column: int | None, message: str) -> ShaderError:
    """A :class:`ShaderError` raised before compiling, on the student's line (and column)."""
    text = origin.lines[line - 1].strip() if 1 <= line <= len(origin.lines) else ""
    where = f"{origin.label}, line {line}" + (f", column {column}" if column else "")
    diagnostic = ShaderDiagnostic("source", origin.label, line, text, message, True, origin.owner)
    return ShaderError(f"GLSL refused in {where}: {message}", [diagnostic], log="")


# "function `main' redefined", "`float f(float)' has static recursion", "'x' : redefinition"
_QUOTED_NAME = re.compile(r"[`'\"](?:\w+\s+)?(\w+)\s*(?:\([^)]*\))?['\"]")


def _retarget(diagnostic: ShaderDiagnostic, source: Source) -> ShaderDiagnostic:
    """A template-level error caused by the student (a redefinition of the template's
    ``main``, recursion reported at line 0) moved to the student's line that causes it."""
    m = _QUOTED_NAME.search(diagnostic.message)
    if not m:
        return diagnostic
    name = m.group(1)
    definition = re.compile(rf"^\s*(?:\w+\s+)+{name}\s*(?:\(|=|;|\[)|^\s*#\s*define\s+{name}\b")
    prototype = re.compile(rf"\b{name}\s*\([^)]*\)\s*;")
    for origin in source.origins:
        if not origin.is_snippet:
            continue
        code = strip_comments("\n".join(origin.lines)).split("\n")
        found = [i for i, text in enumerate(code, 1) if definition.search(text)]
        bodies = [i for i in found if not prototype.search(code[i - 1])]  # not 'float g(float);'
        line = (bodies or found or [None])[0]
        if line is None:
            continue
        if "recursion" in diagnostic.message:
            message = (f"`{name}` is recursive (it calls itself, directly or through another "
                       "function), which GLSL does not allow; write it as a loop")
        elif diagnostic.line:
            message = (f"`{name}` is defined by {diagnostic.file} (line {diagnostic.line}); give "
                       f"yours another name ({diagnostic.message})")
        else:
            message = diagnostic.message
        return ShaderDiagnostic(diagnostic.stage, origin.label, line,
                                origin.lines[line - 1].strip(), message, True, origin.owner)
    return diagnostic


def diagnose(log: str, sources: dict[str, Source]) -> list[ShaderDiagnostic]:
    """Map each error line of a moderngl/driver log back to its origin.

    Parameters
    ----------
    log : str
        The text of moderngl's exception: one section per stage, headed by the stage name
        (``fragment_shader``), or ``Program`` for the link log.  Error lines in the formats of
        Mesa (``0:12(3): error: ...``), NVIDIA (``0(12) : error C1008: ...``) and AMD, Intel
        and Apple (``ERROR: 0:12: ...``) are understood; warnings are left out.
    sources : dict
        moderngl's stage names (``vertex_shader``, ...) to their :class:`Source`.

    Returns
    -------
    list of ShaderDiagnostic
        The errors, those in the student's own code first.
    """
    diagnostics: list[ShaderDiagnostic] = []
    position: dict[int, int] = {}  # id(diagnostic) -> where it is in the expanded source
    stage = next(iter(sources))
    for raw in log.splitlines():
        if raw.strip() in sources:
            stage = raw.strip()
            continue
        if raw.strip() == "Program":  # the link log: its line numbers belong to no one stage
            stage = None
            continue
        m = _LOG_LINE.search(raw)
        if not m or stage is None:
            continue
        message = m.group("msg").strip()
        if m.group("amd_error") is None:
            severity = _ERROR_WORD.match(message)
            if severity is None:  # a warning or a note
                continue
            message = message[severity.end():]
        reported = int(m.group("mesa") or m.group("nv") or m.group("amd"))
        origin, local = sources[stage].locate(reported)
        if origin.is_snippet and local > len(origin.lines):  # reported past the last line
            local = max((i for i, line in enumerate(origin.lines, 1) if line.strip()), default=1)
        snippet = sources[stage].after_snippet.get(divmod(reported, LINE_BLOCK))
        if snippet is not None and "syntax error" in message.lower():
            # the compiler saw the end of the student's code only at the template's next line
            origin = snippet
            local = max((i for i, line in enumerate(snippet.lines, 1) if line.strip()), default=1)
            message += " (found just after your last line: is a ';' missing?)"
        text = origin.lines[local - 1].strip() if 1 <= local <= len(origin.lines) else ""
        diagnostic = ShaderDiagnostic(stage.replace("_", " "), origin.label, local, text,
                                      message, origin.is_snippet, origin.owner)
        if not origin.is_snippet:
            diagnostic = _retarget(diagnostic, sources[stage])
        diagnostics.append(diagnostic)
        labels = [o.label for o in sources[stage].origins]
        position[id(diagnostic)] = (labels.index(diagnostic.file) * LINE_BLOCK
                                    + (diagnostic.line or 0)) if diagnostic.file in labels else 0
    # the student's own lines first: that is where they will look
    # (the compiler goes top to bottom: the first is the one to fix first, even when a
    # template-level error was moved to the student's line)
    diagnostics.sort(key=lambda d: (not d.in_snippet, position[id(d)]))
    return diagnostics
