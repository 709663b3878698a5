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
``#begin snippet NAME`` ... ``#end snippet``
                                     an exercise's hook: the caller's code for ``NAME``
                                     replaces the block; without it, the block source's lines
                                     (:func:`set_block_source`: tplib's lab without that
                                     step, or the student's own lines once they passed); without a block
                                     source, the block's own lines (a comment: the blank)

A snippet is checked before it reaches the compiler (:mod:`tplib.gl.student_code`; it may not
``#include``: the stage files include what they need), and the
driver's log is mapped back to origins by :mod:`tplib.gl.diagnostics`.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

from tplib.gl.diagnostics import LINE_BLOCK, Origin, ShaderError, strip_comments
from tplib.gl.student_code import SNIPPET_LABEL, SNIPPET_LABELS, check_defines, check_snippet
from tplib.gl.student_text import compilable, student_lines

_INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"\s*$')
_SNIPPET = re.compile(r"^\s*#\s*snippet\s+(\w+)\s*$")
_BEGIN = re.compile(r"^\s*#\s*begin\s+snippet\s+(\w+)\s*$")
_END = re.compile(r"^\s*#\s*end\s+snippet\s*$")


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
_block_source = None  # callable(name) -> GLSL lines or None: what fills a block nobody gave
_block_generation = 0


def set_block_source(fn) -> None:
    """Register ``fn(name, passed) -> str | None``: the lines that fill a ``#begin snippet
    NAME`` block when the caller gives no code for ``NAME`` (``None``: the block's own lines).

    ``passed`` is False when the loader wants lines that depend on nothing a student did (the
    program did not compile with the others): tplib gives the lab without that step then, and with
    ``passed=True`` the student's own lines once their answer passed.  tplib registers its
    source when it is imported; the GL layer itself knows no answer.
    """
    global _block_source
    if fn is not None and not callable(fn):
        raise TypeError(f"a block source must be callable(name, passed) -> str | None, "
                        f"got {fn!r}")
    _block_source = fn
    block_source_changed()


def block_source_changed() -> None:
    """Say that the block source now gives other lines (a student's answer passed), so that
    what was made with the old ones is made again (see :func:`block_generation`)."""
    global _block_generation
    _block_generation += 1


def block_generation() -> int:
    """A number that changes whenever the block source's lines may have changed: part of
    the key of any cache of results computed by the passes."""
    return _block_generation


def _block_lines(name: str, passed: bool) -> str | None:
    text = _block_source(name, passed) if _block_source is not None else None
    if text is not None and not isinstance(text, str):
        raise TypeError(f"the block source gave {type(text).__name__} for block {name!r}, "
                        "not a str")
    return text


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
class Source:
    """An expanded GLSL source and the table that maps its line numbers back to origins."""

    text: str
    origins: list[Origin] = field(default_factory=list)
    snippets_used: set[str] = field(default_factory=set)
    files: list[Path] = field(default_factory=list)  # every file read: the stage, its includes
    # (block name, lines) of each block the block source filled (set_block_source)
    blocks: tuple = ()
    # the template line that follows each snippet -> that snippet's origin, where a syntax
    # error at the end of the student's code (a missing ';') is reported by the compiler
    after_snippet: dict[tuple[int, int], Origin] = field(default_factory=dict)

    def locate(self, reported_line: int) -> tuple[Origin, int]:
        index, local = divmod(reported_line, LINE_BLOCK)
        if 0 <= index < len(self.origins):
            return self.origins[index], local
        return self.origins[0], reported_line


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

    An exercise block (``#begin snippet NAME``) the caller gives no code for keeps its own
    lines, the blank: what :func:`tplib.gl.program` compiles there instead (the lab without
    that step, or a student's passed answer) is never handed out.

    Parameters
    ----------
    name : str
        Path under the shader root, e.g. ``"marching_cubes/build_density.frag"``.
    snippets : dict, optional
        ``{NAME: glsl_text}`` for each ``#snippet NAME`` line or block.  Text must be ``str``.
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
    return _compiled_source(name, snippets, defines, blocks=None)


def _compiled_source(name: str, snippets: dict[str, str] | None = None,
                     defines: dict[str, object] | None = None, *,
                     blocks: str | None = "passed") -> Source:
    """:func:`load_source` as the programs compile it: ``blocks`` says what fills a block the
    caller gives no code for: the block source's lines for a student's passed answers
    (``"passed"``), its lines that depend on no answer (``"key"``, see
    :func:`set_block_source`), or the block's own (None)."""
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
    filled_blocks: list[tuple[str, str]] = []

    def emit_origin(origin: Origin) -> int:
        source.origins.append(origin)
        return len(source.origins) - 1

    def expand(path: Path, stack: tuple[Path, ...]) -> None:
        label = _label(path)
        lines = path.read_text(encoding="utf-8").splitlines()
        index = emit_origin(Origin(label, lines))
        start = 0
        if not stack:  # the stage file: #version first, then the defines
            if not lines or not lines[0].lstrip().startswith("#version"):
                raise ValueError(f"{label}: the first line must be '#version ...'")
            out.append(lines[0])
            if defines:
                d_lines = [f"#define {k} {v}" for k, v in defines.items()]
                d_index = emit_origin(Origin("<defines>", d_lines))
                out.append(f"#line {d_index * LINE_BLOCK + 1}")
                out.extend(source.origins[d_index].lines)
            start = 1
        out.append(f"#line {index * LINE_BLOCK + start + 1}")
        skip_to = 0  # the #end snippet line of a block the caller's code replaced
        for number, line in enumerate(lines[start:], start=start + 1):
            if number <= skip_to:
                continue
            inc = _INCLUDE.match(line)
            snip = _SNIPPET.match(line)
            begin = _BEGIN.match(line)
            filled = None
            if begin:
                filled = snippets.get(begin.group(1))
                if filled is None:
                    filled = (None if blocks is None else
                              _block_lines(begin.group(1), blocks == "passed"))
            if begin and filled is None:
                out.append("")  # the block's own lines follow, numbered as in the file
            elif begin:
                key = begin.group(1)
                end = _block_end(lines, number, label)
                if key in snippets:
                    used.add(key)
                else:
                    filled_blocks.append((key, filled))
                s_index = expand_snippet(key, filled,
                                         from_source=key not in snippets)
                out.append(f"#line {index * LINE_BLOCK + end + 1}")
                # a missing ';' is reported at the next statement, past any '#endif'
                after = next((n for n in range(end + 1, len(lines) + 1)
                              if lines[n - 1].strip() and not lines[n - 1].lstrip()
                              .startswith(("#", "//"))), end + 1)
                source.after_snippet[(index, after)] = source.origins[s_index]
                skip_to = end
            elif _END.match(line):
                out.append("")
            elif inc:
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
                s_index = expand_snippet(key, snippets[key])
                out.append(f"#line {index * LINE_BLOCK + number + 1}")
                # the compiler meets the end of the student's code at the next line of code
                code_after = strip_comments("\n".join(lines[number:])).splitlines()
                next_code = next((number + 1 + i for i, text in enumerate(code_after)
                                  if text.strip()), number + 1)
                source.after_snippet[(index, next_code)] = source.origins[s_index]
            else:
                out.append(line)

    def expand_snippet(key: str, text: str, from_source: bool = False) -> int:
        """Write ``text``, the code of snippet ``key`` (numbered 1, 2, ... as the student wrote
        it); its index.  Lines ``from_source`` (the block source's) are compiled but never
        quoted in an error: their origin keeps blank lines."""
        if isinstance(text, _AfterFile):  # a shader file first, numbered as that file
            prelude = _resolve(text.file)
            included.add(prelude)  # its edits invalidate cached programs too
            p_lines = text.split("\n")[:text.file_lines]
            out.append(f"#line {emit_origin(Origin(_label(prelude), p_lines)) * LINE_BLOCK + 1}")
            out.extend(p_lines)
            text = "\n".join(text.split("\n")[text.file_lines:])
        lines = student_lines(text)
        shown = getattr(text, "shown", None) or lines  # an expression_body: the student's text
        label = SNIPPET_LABELS.get(key, SNIPPET_LABEL)
        if from_source:
            label, shown = f"the lines of block {key}", [""] * len(lines)
        origin = Origin(label, shown, is_snippet=True, owner=key)
        index = emit_origin(origin)
        check_snippet(origin)
        out.append(f"#line {index * LINE_BLOCK + 1}")
        out.extend(compilable(lines))  # no '#include' in it: check_snippet refused those
        return index

    top = _resolve(name)
    included.add(top)
    expand(top, ())
    check_defines(source.origins)
    source.snippets_used = used
    source.blocks = tuple(filled_blocks)
    source.files = sorted(included)
    source.text = "\n".join(out) + "\n"
    return source


def _block_end(lines: list[str], begin: int, label: str) -> int:
    """The line number of the ``#end snippet`` closing the block opened at line ``begin``."""
    for number in range(begin + 1, len(lines) + 1):
        if _END.match(lines[number - 1]):
            return number
        if _BEGIN.match(lines[number - 1]):
            break
    raise ValueError(f"{label}, line {begin}: '#begin snippet' without its '#end snippet'")
