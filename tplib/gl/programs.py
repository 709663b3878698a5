"""Compiled programs, built from stage files and cached on the GL thread.

A slider that re-renders must not recompile (about 0.2 s a pipeline on llvmpipe), and a
student who edits a snippet many times must not pile up programs: the cache keeps the most
recently used :data:`CACHE_SIZE` programs and releases the others.  A student who edits a
shader file (``shaders/`` of an editable install, or a folder of their own) gets it
recompiled at the next render: each entry remembers the files it was built from and their
modification times.  The key of an entry holds the lines that filled the exercise blocks
(:func:`tplib.gl.shaders.set_block_source`), so a student's answer that passed gets its own
program, and going back to the lines before it finds their program again.
"""
from __future__ import annotations

import os
import re
import warnings

import moderngl

from tplib.gl import rawgl
from tplib.gl.cache import ContextCache
from tplib.gl.context import on_gl_thread
from tplib.gl.objects import release_on_failure
from tplib.gl.diagnostics import ShaderError, diagnose, strip_comments
from tplib.gl.messages import _
from tplib.gl.shaders import Source, _compiled_source

CACHE_SIZE = 64
_STAGES = ("vertex_shader", "geometry_shader", "fragment_shader")
# entries (files, stamp, program): the files it was built from and their stamp when it was
_cache = ContextCache("programs", CACHE_SIZE, release=lambda entry: entry[2].release())
# "uniform vec3 origin;"  "layout(location = 2) uniform float a, b[3];"  (not uniform blocks)
_UNIFORM = re.compile(r"\buniform\s+([^;{}]*);")


def _freeze(d):
    return tuple(sorted((d or {}).items()))


def set_uniforms(program, values: dict) -> None:
    """Set each of ``values`` (``{name: value}``) that ``program`` still has.

    The compiler drops a uniform the code does not use (in one mode, or a density that
    ignores ``ws``), and setting a dropped one would raise: such names are skipped quietly.
    A name that the program's source does not declare at all is a misspelling: it is skipped
    with a ``UserWarning``, once per program and name (as vispy.gloo does).
    """
    for name, value in values.items():
        member = program.get(name, None)
        if member is not None:
            member.value = value
        else:
            _warn_undeclared(program, name)


def declared_uniforms(program) -> frozenset | None:
    """The uniform names declared in the source of a program built by :func:`program` or
    :func:`compute` (``None`` for a program made another way)."""
    extra = getattr(program, "extra", None)
    return extra.get("declared") if isinstance(extra, dict) else None


def _warn_undeclared(program, name: str) -> None:
    declared = declared_uniforms(program)
    if declared is None or name in declared or name.split("[")[0] in declared:
        return
    warned = program.extra.setdefault("warned", set())
    if name in warned:
        return
    warned.add(name)
    warnings.warn(f"uniform {name!r} is not declared by {program.extra['files']}, so setting it "
                  f"does nothing; its uniforms are {sorted(declared)}", UserWarning, stacklevel=3)


def source_uniforms(*sources) -> frozenset:
    """The uniform names that GLSL sources declare (each a :class:`Source` of
    :func:`load_source` or a str), in any branch of their ``#if``: the names
    :func:`set_uniforms` checks a misspelling against."""
    return _declared(src if isinstance(src, Source) else Source(text=src) for src in sources)


def _declared(sources) -> frozenset:
    names = set()
    for src in sources:
        for match in _UNIFORM.finditer(strip_comments(src.text)):
            declarators = match.group(1).split(",")
            first = declarators[0].split("=")[0].split("[")[0].split()
            names.update(first[-1:])  # "highp vec3 origin" -> "origin"
            for more in declarators[1:]:
                names.update(more.split("=")[0].split("[")[0].split()[:1])
    return frozenset(names)


class UniformError(KeyError):
    """``program[name]`` for a uniform the program does not have (never declared, or dropped
    by the compiler where a student's snippet is in the program): its message names the
    uniform, the shader files and why; ``name`` is the uniform's name alone."""

    def __init__(self, message: str, name: str = ""):
        super().__init__(message)
        self.name = name

    def __str__(self) -> str:  # KeyError would show the message in quotes
        return str(self.args[0])


def _missing_uniform(obj, name) -> UniformError:
    extra = obj.extra if isinstance(obj.extra, dict) else {}
    files = extra.get("files", "the shader")
    declared = extra.get("declared") or frozenset()
    if str(name).split("[")[0] in declared:
        why = (f"{files} declares uniform {name!r} but never uses it, so the compiler dropped "
               f"it. If you edited {files}, use {name!r} again where the original does, or "
               "restore the file (git checkout -- shaders/)")
    else:
        why = (f"{files} has no uniform {name!r}; its uniforms are {sorted(declared)}. If you "
               f"edited {files}, restore the declaration (git checkout -- shaders/)")
    return UniformError(why, str(name))


class _Dropped:
    """What ``program[name]`` gives for a uniform that the program's files declare and the
    compiler dropped, in a program of files alone: setting it does nothing, as in GL."""

    def __init__(self, name: str):
        self.name, self.value = name, None

    def write(self, data) -> None:
        """Ignore ``data``, as GL ignores a value for a uniform it dropped."""


def _dropped(obj, name) -> _Dropped | None:
    """A :class:`_Dropped` for ``name``, warning once per program and name, when the program
    was made from files alone (a shader edited on disk may leave a uniform unused, and GL draws
    without it); None when a student's snippet is in it (the check says what the code does not
    read) or when no file declares ``name``."""
    extra = obj.extra if isinstance(obj.extra, dict) else {}
    if extra.get("snippets") or str(name).split("[")[0] not in (extra.get("declared") or ()):
        return None
    warned = extra.setdefault("warned", set())
    if name not in warned:
        warned.add(name)
        warnings.warn(_("{files} declares uniform {name!r} but never uses it, so the compiler "
                        "dropped it and the value tplib gives it changes nothing (the picture "
                        "is drawn without it). If you edited {files}, that is what your edit "
                        "does.").format(files=extra.get("files", "the shader"), name=str(name)),
                      UserWarning, stacklevel=3)
    return _Dropped(str(name))


class _Lookups:
    """``program[name]`` for a uniform the program lacks: :class:`_Dropped` when its files
    declare it (a program of files alone), :class:`UniformError` otherwise, instead of a
    bare ``KeyError``."""

    def __getitem__(self, name):
        try:
            return super().__getitem__(name)
        except KeyError:
            dropped = _dropped(self, name)
            if dropped is None:
                raise _missing_uniform(self, name) from None
            return dropped

    def __setitem__(self, name, value):
        self[name].value = value


class _Program(_Lookups, moderngl.Program):
    pass


class _ComputeShader(_Lookups, moderngl.ComputeShader):
    pass


def _tag(obj, sources, names, snippets=None):
    """Record what :func:`set_uniforms` needs to tell a misspelt uniform from a dropped one,
    and make ``obj[name]`` say which file lacks ``name`` (:class:`UniformError`), or, in a
    program of files alone, ignore a dropped one (:func:`_dropped`)."""
    obj.extra = {"declared": _declared(sources),
                 "files": " + ".join(f for f in names.values() if f), "warned": set(),
                 "snippets": bool(snippets)}
    if type(obj) is moderngl.Program:
        obj.__class__ = _Program
    elif type(obj) is moderngl.ComputeShader:
        obj.__class__ = _ComputeShader
    return obj


def program(ctx: moderngl.Context, *, vertex: str, fragment: str | None = None,
            geometry: str | None = None, snippets: dict[str, str] | None = None,
            defines: dict[str, object] | None = None, varyings: tuple[str, ...] = ()):
    """A linked program from stage files under ``shaders/`` (cached).

    Parameters
    ----------
    vertex, fragment, geometry : str
        Stage files, e.g. ``"parallax/quad.vert"``.
    snippets : dict, optional
        Student code for ``#snippet NAME`` lines; errors are reported on its own lines.
    defines : dict, optional
        ``#define`` values written after ``#version``.
    varyings : tuple of str
        Outputs captured by transform feedback, in order.

    Returns
    -------
    moderngl.Program
        Owned by the cache: do not release it.

    Raises
    ------
    ShaderError
        On a compile or link error, naming the original file (or "your code") and line.
    """
    _require_gl_thread("program")
    names = dict(zip(_STAGES, (vertex, geometry, fragment)))
    sources = {stage: _compiled_source(file, snippets, defines)
               for stage, file in names.items() if file}
    _check_snippets(snippets, sources.values(), names)
    # keyed on the final source: the lines that fill the exercise blocks change when a
    # student's answer passes (tplib.gl.shaders.set_block_source)
    key = ("program", vertex, fragment, geometry, _freeze(snippets), _freeze(defines),
           tuple(varyings), tuple(src.blocks for src in sources.values()))
    cached = _lookup(ctx, key)
    if cached is not None:
        return cached
    def link(sources):
        texts = {stage: src.text for stage, src in sources.items()}
        failed = rawgl.precompile(texts, tuple(varyings))  # the long part, GIL released
        if failed is not None:  # moderngl's own words, without compiling again
            raise moderngl.Error(failed)
        rawgl.checkpoint()  # interrupted meanwhile: not moderngl's compile too (GIL held)
        return release_on_failure(lambda: ctx.program(**texts, varyings=tuple(varyings)))

    try:
        prog = link(sources)
    except moderngl.Error as exc:
        error = _shader_error(str(exc), sources, names)
        sources = _without_passed_blocks(sources, names, snippets, defines, error)
        try:
            prog = link(sources)
        except moderngl.Error:
            raise error from None
    return _remember(ctx, key, _tag(prog, sources.values(), names, snippets), sources.values())


def compute(ctx: moderngl.Context, name: str, *, snippets: dict[str, str] | None = None,
            defines: dict[str, object] | None = None):
    """A compute shader from one file under ``shaders/`` (cached).

    Parameters
    ----------
    name : str
        The stage file, e.g. ``"marching_cubes/compute/count.comp"``.
    snippets, defines : dict, optional
        As for :func:`program`.

    Returns
    -------
    moderngl.ComputeShader
        Owned by the cache: do not release it.

    Raises
    ------
    ShaderError
        On a compile error, naming the original file (or "your code") and line.
    """
    _require_gl_thread("compute")
    source = _compiled_source(name, snippets, defines)
    _check_snippets(snippets, [source], {"compute_shader": name})
    key = ("compute", name, _freeze(snippets), _freeze(defines), source.blocks)  # as program()
    cached = _lookup(ctx, key)
    if cached is not None:
        return cached
    def build(source):
        failed = rawgl.precompile({"compute_shader": source.text})  # GIL released
        if failed is not None:  # moderngl's own words, without compiling again
            raise moderngl.Error(failed)
        rawgl.checkpoint()  # interrupted meanwhile: not moderngl's compile too (GIL held)
        return release_on_failure(lambda: ctx.compute_shader(source.text))

    try:
        shader = build(source)
    except moderngl.Error as exc:
        error = _shader_error(str(exc), {"compute_shader": source}, {"compute_shader": name})
        source = _without_passed_blocks({"compute_shader": source}, {"compute_shader": name},
                                        snippets, defines, error)["compute_shader"]
        try:
            shader = build(source)
        except moderngl.Error:
            raise error from None
    return _remember(ctx, key, _tag(shader, [source], {"compute_shader": name}, snippets),
                     [source])


def _without_passed_blocks(sources, names, snippets, defines, error):
    """The sources again with the blocks a student's passed answers filled given the lines
    that depend on no answer (the lab without that step), when the program did not compile with them:
    a student's lines can pass their check in one stage and not compile in another (a name
    that only the exercise's stage declares).  Warns, naming the first error; raises
    ``error`` when no block changes."""
    again = {stage: _compiled_source(names[stage], snippets, defines, blocks="key")
             for stage in sources}
    if all(again[stage].text == sources[stage].text for stage in sources):
        raise error
    warnings.warn(f"your passed lines do not compile in {', '.join(n for n in names.values() if n)} "
                  f"({error}); this program draws without them there instead", UserWarning,
                  stacklevel=4)
    return again


def _require_gl_thread(what: str) -> None:
    # the context is current on the GL thread only: used elsewhere it draws garbage or crashes
    if not on_gl_thread():
        raise RuntimeError(
            f"tplib.gl.{what} was called outside the GL thread; call it inside a function "
            f"run by tplib.gl.call(fn, ...), which passes the context as fn's first argument"
        )


def _check_snippets(snippets, sources, names):
    used = set().union(*(s.snippets_used for s in sources))
    unused = set(snippets or {}) - used
    if unused:
        files = ", ".join(f for f in names.values() if f)
        raise ValueError(f"no '#snippet' line for {sorted(unused)} in {files}")


def _shader_error(log: str, sources: dict[str, Source], names: dict[str, str]) -> ShaderError:
    kind = "link" if "Linker" in log else "compile"
    diagnostics = diagnose(log, sources)
    files = ", ".join(f for f in names.values() if f)
    if diagnostics and diagnostics[0].in_snippet:
        d = diagnostics[0]
        summary = f"GLSL {kind} error in {d.file}, line {d.line}: {d.message}"
    else:
        summary = f"GLSL {kind} error in {files}"
    return ShaderError(summary, diagnostics, log)


def _stamp(files) -> tuple:
    """What identifies the files' contents cheaply: path, modification time and size."""
    stamps = []
    for path in files:
        try:
            st = os.stat(path)
        except OSError:
            return ()  # gone: never equal to a stored stamp, so the program is rebuilt
        stamps.append((str(path), st.st_mtime_ns, st.st_size))
    return tuple(stamps)


def _lookup(ctx, key):
    """The cached object for ``key`` if its files are unchanged, else None (the stale one
    released)."""
    entry = _cache.get(ctx, key)
    if entry is None:
        return None
    files, stamp, obj = entry
    if _stamp(files) != stamp:
        _cache.discard(ctx, key)
        return None
    return obj


def _remember(ctx, key, obj, sources):
    files = sorted({f for src in sources for f in src.files})
    _cache.put(ctx, key, (files, _stamp(files), obj))
    return obj


def live_programs(ctx: moderngl.Context) -> list[tuple[dict[str, str], moderngl.Program]]:
    """The render programs compiled for ``ctx`` and alive in the cache, oldest first.

    Returns
    -------
    list of (dict, moderngl.Program)
        For each program, ``{"vertex": file, "geometry": file, "fragment": file}`` (stages it
        has) and the program itself (to list its uniforms, on the GL thread).
    """
    rows = []
    for key, (_, _, prog) in _cache.items(ctx):
        if key[0] == "program":
            files = dict(zip(("vertex", "fragment", "geometry"), key[1:4]))
            rows.append(({stage: f for stage, f in files.items() if f}, prog))
    return rows


def cached_count() -> int:
    """How many programs the cache holds (for leak tests)."""
    return len(_cache)
