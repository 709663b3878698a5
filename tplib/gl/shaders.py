"""GLSL loading: one file per stage under ``shaders/``, ``#include`` with ``#line`` bookkeeping,
student snippets, and :class:`ShaderError` pointing at the original file and line.

How lines are tracked
---------------------
The expanded source is made of *segments*: runs of lines from one origin (a shader file, an
included file, a student's snippet).  Before each segment tplib writes ``#line N`` with
``N = origin_index * LINE_BLOCK + local_line``.  Whatever the driver does with GLSL's
source-string numbers (Mesa prints ``0`` for all of them), the line number it reports encodes
both the origin and the line inside it, so an error is mapped back exactly.

Directives understood by tplib (not GLSL)
-----------------------------------------
``#include "common/lighting.glsl"``  path relative to the shader root; each file once.
``#snippet NAME``                    replaced by the snippet ``NAME`` given by the caller
                                     (a student's code); its lines are numbered 1, 2, ...

Student code is checked before it reaches the compiler
------------------------------------------------------
A snippet is the student's own text, so what the compiler cannot report on the right line is
refused here, on the student's line (:class:`ShaderError`, owner = the snippet's name):
``#line`` and ``#version`` (they would break the numbering above), non-ASCII characters outside
comments (Mesa reports them as "unexpected end of file"), an unclosed ``/*`` (reported at the
end of the whole source otherwise), an ``#include`` of a missing file, and a ``#define`` of a
name the template uses.  Above :data:`MAX_SNIPPET_CHARS` characters or
:data:`MAX_SNIPPET_LINES` lines a snippet is refused with ``ValueError``.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

LINE_BLOCK = 100_000
_INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"\s*$')
_SNIPPET = re.compile(r"^\s*#\s*snippet\s+(\w+)\s*$")
# Mesa: "0:12(3): error: ..."   NVIDIA: "0(12) : error C0000: ..."   AMD/Intel: "ERROR: 0:12: ..."
_LOG_LINE = re.compile(
    r"(?:^|\s)(?:\d+:(?P<mesa>\d+)\(\d+\)|\d+\((?P<nv>\d+)\)|(?P<amd_error>ERROR):\s*\d+:(?P<amd>\d+))"
    r"\s*:\s*(?P<msg>.*)"
)
# the severity that opens a Mesa or NVIDIA message: "error:", "preprocessor error:",
# "error C1008:"; anything else ("warning: `error_sum' used uninitialized") is not an error
_ERROR_WORD = re.compile(r"^(?:preprocessor\s+)?error(?:\s+C\d+)?\s*:\s*", re.IGNORECASE)

SNIPPET_LABEL = "your code"
# what the student reads for the snippets of the density pass: which of the two inputs it is
SNIPPET_LABELS = {"density": "your density", "library": "your library"}
# the GL thread's stack (8 MiB by default) let Mesa's compiler crash near 120 kB; on the GL
# thread's large stack (tplib.gl.context.GL_THREAD_STACK) this size compiles
MAX_SNIPPET_CHARS = 200_000
MAX_SNIPPET_LINES = LINE_BLOCK - 1  # the line numbering encodes the origin above this
_DIRECTIVE = re.compile(r"^\s*#\s*(line|version)\b")
_DEFINE = re.compile(r"^\s*#\s*define\s+(\w+)")
_COMMENT = re.compile(r"//[^\n]*|/\*.*?\*/", re.DOTALL)


def strip_comments(text: str) -> str:
    """``text`` with every comment blanked by spaces (newlines kept), so positions and line
    numbers stay those of the original.  An unclosed ``/*`` is left as it is."""
    return _COMMENT.sub(lambda m: re.sub(r"[^\n]", " ", m.group()), text)


def shader_root() -> Path:
    """The folder holding tplib's GLSL files: inside the installed package, or the checkout's."""
    here = Path(__file__).resolve().parent.parent  # tplib/
    for candidate in (here / "shaders", here.parent / "shaders"):
        if candidate.is_dir():
            return candidate
    raise FileNotFoundError(
        f"tplib's shader folder was not found; looked in {here / 'shaders'} and "
        f"{here.parent / 'shaders'}. Reinstall tplib from its checkout (pip install -e . there), "
        f"or build its wheel there, which ships the shaders (pip install .)."
    )


_extra_dirs: list[Path] = []


def add_search_dir(path) -> None:
    """Look for shader files in ``path`` too, after tplib's own folder (your own shaders)."""
    path = Path(path).resolve()
    if not path.is_dir():
        raise FileNotFoundError(f"{path} is not a folder")
    if path not in _extra_dirs:
        _extra_dirs.append(path)


def search_path() -> list[Path]:
    """Where shader files are looked up, in order."""
    return [shader_root(), *_extra_dirs]


@dataclass
class _Origin:
    label: str  # what the student reads: "shaders/parallax/quad.frag" or "your density"
    lines: list[str]
    is_snippet: bool = False
    owner: str | None = None  # the snippet's name ("density", "library", ...)


@dataclass
class Source:
    """An expanded GLSL source and the table that maps its line numbers back to origins."""

    text: str
    origins: list[_Origin] = field(default_factory=list)
    snippets_used: set[str] = field(default_factory=set)
    files: list[Path] = field(default_factory=list)  # every file read: the stage, its includes
    # the template line that follows each snippet -> that snippet's origin, where a syntax
    # error at the end of the student's code (a missing ';') is reported by the compiler
    after_snippet: dict[tuple[int, int], _Origin] = field(default_factory=dict)

    def locate(self, reported_line: int) -> tuple[_Origin, int]:
        index, local = divmod(reported_line, LINE_BLOCK)
        if 0 <= index < len(self.origins):
            return self.origins[index], local
        return self.origins[0], reported_line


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


class _AfterFile(str):
    """Snippet text made of a shader file, then the student's code (see :func:`snippet_after`)."""

    file: str
    file_lines: int


def snippet_after(name: str, code: str) -> str:
    """The text of shader file ``name`` followed by ``code``, as one snippet whose errors are
    still numbered as the student wrote them.

    For a library that needs shared GLSL before the student's own (the noise functions):
    the result is a ``str`` (search it, hash it as usual), and :func:`load_source` reports a
    line of the file as that file's line and line 1 of ``code`` as line 1 of the snippet.
    """
    if not isinstance(code, str):
        raise TypeError(f"snippet code must be GLSL source as a str, got {type(code).__name__}")
    prelude = read_shader(name).rstrip("\n")
    text = _AfterFile(prelude + "\n" + code)
    text.file, text.file_lines = name, prelude.count("\n") + 1
    return text


def read_shader(name: str) -> str:
    """The text of one file under the shader search path (for notebooks that show the code).

    Raises
    ------
    ValueError
        ``name`` is absolute or goes up with ``..``: only files under the shader folders
        are read.
    FileNotFoundError
        No such file in the search path.
    """
    return _resolve(name).read_text(encoding="utf-8")


def shader_lines(name: str, first: str, last: str | None = None) -> str:
    """An excerpt of a shader file, for a notebook to show the lines that do the work.

    Parameters
    ----------
    name : str
        File under the shader search path, e.g. ``"parallax/quad.vert"``.
    first : str
        Text of the first line to show (the first line containing it).
    last : str, optional
        Text of the last line to show (the next line containing it); default: ``first``'s line.

    Returns
    -------
    str
        A header naming the file and line numbers, then the lines.
    """
    path = _resolve(name)
    lines = path.read_text(encoding="utf-8").splitlines()
    start = next((i for i, line in enumerate(lines) if first in line), None)
    if start is None:
        raise ValueError(f"no line of {name} contains {first!r}")
    end = start
    if last is not None:
        end = next((i for i in range(start, len(lines)) if last in lines[i]), None)
        if end is None:
            raise ValueError(f"no line of {name} after line {start + 1} contains {last!r}")
    return f"--- {_label(path)}, lines {start + 1}-{end + 1}\n" + "\n".join(lines[start:end + 1])


def _resolve(name: str) -> Path:
    if not isinstance(name, str):
        raise TypeError(f"a shader file name must be a str, got {type(name).__name__}")
    relative = Path(name)
    if relative.is_absolute() or ".." in relative.parts or not name.strip():
        raise ValueError(f"shader file {name!r} must be a path relative to the shader folder, "
                         "without '..', e.g. 'common/phong.glsl'")
    for root in search_path():
        path = (root / relative).resolve()
        if path.is_file() and path.is_relative_to(root):
            return path
    raise FileNotFoundError(
        f"shader file {name!r} not found in the shader search path: "
        f"{', '.join(str(d) for d in search_path())}"
    )


def _label(path: Path) -> str:
    for root in search_path():
        if path.is_relative_to(root):
            return f"{root.name}/{path.relative_to(root).as_posix()}"
    return str(path)


def load_source(name: str, snippets: dict[str, str] | None = None,
                defines: dict[str, object] | None = None) -> Source:
    """Expand one stage file: resolve ``#include`` and ``#snippet``, add ``#define`` lines.

    Parameters
    ----------
    name : str
        Path under the shader root, e.g. ``"marching_cubes/build_density.frag"``.
    snippets : dict, optional
        ``{NAME: glsl_text}`` for each ``#snippet NAME`` line.  Text must be ``str``.
    defines : dict, optional
        ``{MACRO: value}`` written as ``#define MACRO value`` after ``#version``.

    Returns
    -------
    Source
        The text to compile and the table that maps its lines back to files and snippets.

    Raises
    ------
    FileNotFoundError
        A stage or included file is not in the search path (the message lists it).
    TypeError
        A snippet is not a ``str``.
    ValueError
        No ``#version`` first line, an ``#include`` cycle, or a ``#snippet`` with no code.
    """
    snippets = dict(snippets or {})
    for key, text in snippets.items():
        if not isinstance(text, str):
            raise TypeError(
                f"snippet {key!r} must be GLSL source as a str, got {type(text).__name__}"
            )
    source = Source(text="")
    out: list[str] = []
    included: set[Path] = set()
    used: set[str] = set()

    def emit_origin(origin: _Origin) -> int:
        source.origins.append(origin)
        return len(source.origins) - 1

    def expand(path: Path, stack: tuple[Path, ...]) -> None:
        label = _label(path)
        lines = path.read_text(encoding="utf-8").splitlines()
        index = emit_origin(_Origin(label, lines))
        start = 0
        if not stack:  # the stage file: #version first, then the defines
            if not lines or not lines[0].lstrip().startswith("#version"):
                raise ValueError(f"{label}: the first line must be '#version ...'")
            out.append(lines[0])
            if defines:
                d_lines = [f"#define {k} {v}" for k, v in defines.items()]
                d_index = emit_origin(_Origin("<defines>", d_lines))
                out.append(f"#line {d_index * LINE_BLOCK + 1}")
                out.extend(source.origins[d_index].lines)
            start = 1
        out.append(f"#line {index * LINE_BLOCK + start + 1}")
        for number, line in enumerate(lines[start:], start=start + 1):
            inc = _INCLUDE.match(line)
            snip = _SNIPPET.match(line)
            if inc:
                target = _resolve(inc.group(1))
                if target in stack:
                    raise ValueError(f"{label}, line {number}: #include cycle through {inc.group(1)}")
                if target not in included:
                    included.add(target)
                    expand(target, stack + (path,))
                out.append(f"#line {index * LINE_BLOCK + number + 1}")
            elif snip:
                key = snip.group(1)
                if key not in snippets:
                    raise ValueError(f"{label}, line {number}: no code given for snippet {key!r}")
                used.add(key)
                s_index = expand_snippet(key, stack + (path,))
                out.append(f"#line {index * LINE_BLOCK + number + 1}")
                # the compiler meets the end of the student's code at the next line of code
                code_after = strip_comments("\n".join(lines[number:])).splitlines()
                next_code = next((number + 1 + i for i, text in enumerate(code_after)
                                  if text.strip()), number + 1)
                source.after_snippet[(index, next_code)] = source.origins[s_index]
            else:
                out.append(line)

    def expand_snippet(key: str, stack: tuple[Path, ...]) -> int:
        """Write snippet ``key`` (numbered 1, 2, ... as the student wrote it); its index."""
        text = snippets[key]
        if isinstance(text, _AfterFile):  # a shader file first, numbered as that file
            prelude = _resolve(text.file)
            included.add(prelude)  # its edits invalidate cached programs too
            p_lines = text.split("\n")[:text.file_lines]
            out.append(f"#line {emit_origin(_Origin(_label(prelude), p_lines)) * LINE_BLOCK + 1}")
            out.extend(p_lines)
            text = "\n".join(text.split("\n")[text.file_lines:])
        lines = text.splitlines() or [""]
        origin = _Origin(SNIPPET_LABELS.get(key, SNIPPET_LABEL), lines, is_snippet=True,
                         owner=key)
        index = emit_origin(origin)
        _check_snippet(origin)
        out.append(f"#line {index * LINE_BLOCK + 1}")
        for number, line in enumerate(_compilable(lines), start=1):
            inc = _INCLUDE.match(line)
            if not inc:
                out.append(line)
                continue
            try:
                target = _resolve(inc.group(1))
            except (FileNotFoundError, ValueError) as exc:
                raise _refused(origin, number, None, str(exc)) from None
            if target not in included:
                included.add(target)
                expand(target, stack)
            out.append(f"#line {index * LINE_BLOCK + number + 1}")
        return index

    top = _resolve(name)
    included.add(top)
    expand(top, ())
    _check_defines(source.origins)
    source.snippets_used = used
    source.files = sorted(included)
    source.text = "\n".join(out) + "\n"
    return source


def _refused(origin: _Origin, line: int, column: int | None, message: str) -> ShaderError:
    """A :class:`ShaderError` raised before compiling, on the student's line."""
    text = origin.lines[line - 1].strip() if 1 <= line <= len(origin.lines) else ""
    where = f"{origin.label}, line {line}" + (f", column {column}" if column else "")
    diagnostic = ShaderDiagnostic("source", origin.label, line, text, message, True, origin.owner)
    return ShaderError(f"GLSL refused in {where}: {message}", [diagnostic], log="")


def _check_snippet(origin: _Origin) -> None:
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
        raise _refused(origin, line, None, "this '/*' comment is never closed: add '*/'")
    _check_balance(origin, code)
    for number, line in enumerate(code.splitlines(), start=1):
        directive = _DIRECTIVE.match(line)
        if directive:
            raise _refused(origin, number, None,
                           f"'#{directive.group(1)}' is not allowed in {origin.label}: tplib "
                           "sets the GLSL version and numbers your lines itself; remove it")
        for column, char in enumerate(line, start=1):
            if ord(char) > 127:
                raise _refused(origin, number, column,
                               f"column {column}: the character {char!r} is not ASCII; GLSL "
                               "code is ASCII only (write it in a // comment if you need it)")


_PAIRS = {")": "(", "}": "{"}
_CONDITIONAL = re.compile(r"^\s*#\s*(if|ifdef|ifndef|endif)\b")


def _check_balance(origin: _Origin, code: str) -> None:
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
                raise _refused(origin, number, None, "this '#endif' has no '#if' before it")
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
                    raise _refused(origin, number, None,
                                   f"this '{char}' closes nothing opened in {origin.label}")
                open_at.pop()
    if open_at:
        char, number = open_at[-1]
        closer = {v: k for k, v in _PAIRS.items()}[char]
        raise _refused(origin, number, None, f"this '{char}' is never closed: add '{closer}'")
    if conditionals:
        raise _refused(origin, conditionals[-1], None, "this '#if' has no '#endif'")


def _compilable(lines: list[str]) -> list[str]:
    """The student's lines as sent to the compiler: non-ASCII inside comments (French
    accents) become spaces, which no compiler chokes on; the lines shown stay the student's."""
    text = "\n".join(lines)
    if text.isascii():
        return lines
    kept = strip_comments(text)
    return ["".join(c if c.isascii() or k != " " else " " for c, k in zip(line, blank))
            for line, blank in zip(lines, kept.split("\n"))]


def _check_defines(origins: list[_Origin]) -> None:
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
                raise _refused(origin, number, None,
                               f"'#define {name}' changes `{name}`, which {used[0].label} uses "
                               f"(line {used[1]}); give your macro another name")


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
        code = strip_comments("\n".join(origin.lines)).splitlines()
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
