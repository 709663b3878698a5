"""The GL layer under hostile input and its structure: the GL thread's
stack, failed compiles that release their programs, the shader reader kept in its folders,
Mesa's shader cache, a lost context, the misspelt-uniform warning, the per-context cache."""
import ast
import ctypes
import os
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest

import tplib.gl as gl
from tplib.gl import programs, shaders, student_code
from tplib.gl.cache import ContextCache

GL_DIR = Path(gl.__file__).parent


def _run(code: str, **env) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          env={**os.environ, **env}, timeout=600)


# -- structure ------------------------------------------------------------------

def _imports(path: Path) -> set[str]:
    """Modules of tplib that ``path`` imports, at module level or inside functions."""
    package = "tplib." + ".".join(path.relative_to(GL_DIR.parent).with_suffix("").parts[:-1])
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.rsplit(".", node.level - 1)[0] if node.level > 1 else package
                module = f"{base}.{node.module}" if node.module else base
                names = [f"{module}.{a.name}" for a in node.names] if not node.module else [module]
                found.update(names)
            elif node.module and node.module.startswith("tplib"):
                found.add(node.module)
        elif isinstance(node, ast.Import):
            found.update(a.name for a in node.names if a.name.startswith("tplib"))
    return found


def test_gl_imports_nothing_of_tplib_outside_gl_and_has_no_cycle():
    graph = {}
    for path in GL_DIR.glob("*.py"):
        name = "tplib.gl" if path.stem == "__init__" else f"tplib.gl.{path.stem}"
        deps = _imports(path)
        outside = {d for d in deps if not (d == "tplib.gl" or d.startswith("tplib.gl."))}
        assert not outside, f"{name} imports {outside}"
        graph[name] = {d for d in deps if (GL_DIR / f"{d.rsplit('.', 1)[-1]}.py").exists()
                       and d.count(".") == 2} - {name}
    # depth-first search for a cycle (tplib.gl itself is the package: not a dependency)
    state = {}

    def visit(node, path):
        state[node] = "open"
        for dep in graph.get(node, ()):
            assert state.get(dep) != "open", f"import cycle: {' -> '.join(path + [dep])}"
            if dep not in state:
                visit(dep, path + [dep])
        state[node] = "done"

    for node in graph:
        if node not in state and node != "tplib.gl":
            visit(node, [node])
    assert "tplib.gl.rawgl" in graph and not graph["tplib.gl.rawgl"]  # leaf: imports nothing


def test_doctor_lives_outside_gl():
    assert not (GL_DIR / "doctor.py").exists()
    from tplib.doctor import doctor

    lines = []
    assert doctor(lines.append) == 0 and any("OK" in line for line in lines)


# -- 1: the GL thread's stack, and the size limit ------------------------------------------

@pytest.mark.full  # ~11 s: a 120 kB density compiled in a fresh process
def test_a_density_that_overflowed_the_old_stack_compiles_in_a_fresh_process():
    """20 000 terms (120 kB) killed the process with SIGSEGV on an 8 MiB thread stack."""
    code = ("import tplib.marching_cubes as mc\n"
            "v = mc.build_density('1.0 - length(ws)' + ' + 0.0' * 20000, bounds=((-1,)*3, (1,)*3),"
            " cells=2)\n"
            "print(float(v[1, 1, 1]), float(v[0, 0, 0]))")
    proc = _run(code)
    assert proc.returncode == 0, proc.stderr[-2000:]
    centre, corner = map(float, proc.stdout.split())
    assert centre == 1.0 and abs(corner - (1 - 3 ** 0.5)) < 1e-6


def test_a_source_above_the_limit_is_refused_with_the_limit():
    too_long = "1.0" + " + 0.0" * (student_code.MAX_SNIPPET_CHARS // 6)
    with pytest.raises(ValueError, match=f"the most tplib compiles is {student_code.MAX_SNIPPET_CHARS} "
                                         "characters"):
        gl.load_source("snippet.frag", snippets={"body": too_long})


# -- 5: a failed compile releases its program ----------------------------------------------

def test_one_hundred_typos_leave_the_driver_objects_flat():
    def typos(ctx):
        before = gl.live_objects()
        for i in range(100):
            with pytest.raises(gl.ShaderError):
                gl.program(ctx, vertex="common/fullscreen.vert", fragment="snippet.frag",
                           snippets={"body": f"return p.x + undeclared_{i};"})
        for i in range(20):
            with pytest.raises(gl.ShaderError):
                gl.compute(ctx, "marching_cubes/compute/signs.comp",
                           snippets={"density": f"return typo_{i};", "library": ""})
        return before, gl.live_objects()

    before, after = gl.call(typos)
    assert after == before


def test_release_on_failure_keeps_objects_that_were_alive_before():
    def build(ctx):
        keep = ctx.program(vertex_shader="#version 430\nvoid main() { gl_Position = vec4(0); }")
        try:
            with pytest.raises(ValueError):
                gl.objects.release_on_failure(lambda: (ctx.program(
                    vertex_shader="#version 430\nvoid main() { gl_Position = vec4(1); }"),
                    (_ for _ in ()).throw(ValueError("after the build"))))
            return bool(gl.rawgl.function("glIsProgram", ctypes.c_ubyte, ctypes.c_uint)(keep.glo))
        finally:
            keep.release()

    assert gl.call(build)


# -- 10: the shader reader stays in its folders --------------------------------------------

@pytest.mark.parametrize("name", ["../../../../etc/passwd", "/etc/passwd", "common/../../README.md",
                                  "", "   "])
def test_read_shader_refuses_paths_out_of_the_shader_folders(name):
    with pytest.raises(ValueError, match="relative to the shader folder, without '..'"):
        gl.read_shader(name)
    with pytest.raises(ValueError):
        gl.shader_lines(name, "x")


def test_read_shader_refuses_a_link_that_leads_out(tmp_path):
    folder = tmp_path / "mine"
    folder.mkdir()
    (folder / "escape.glsl").symlink_to("/etc/hostname")
    shaders.add_search_dir(folder)
    try:
        with pytest.raises(FileNotFoundError):
            gl.read_shader("escape.glsl")
    finally:
        shaders._extra_dirs.remove(folder.resolve())


# -- 12: Mesa's shader cache ----------------------------------------------------------------

def test_mesa_writes_no_shader_cache_outside_a_private_one_removed_once_its_process_ended(
        tmp_path):
    env = {k: v for k, v in os.environ.items()
           if not k.startswith("MESA_") and k != "TPLIB_PRIVATE_SHADER_CACHE"}
    (tmp_path / "tmp").mkdir()
    env.update(HOME=str(tmp_path), XDG_CACHE_HOME=str(tmp_path / "cache"),
               TMPDIR=str(tmp_path / "tmp"))
    code = ("import os, tplib.marching_cubes as mc\n"
            "mc.build_density('1.0 - length(ws) + 0.25', bounds=((-1,)*3, (1,)*3), cells=2)\n"
            "d = os.environ['MESA_SHADER_CACHE_DIR']\n"
            "print(os.environ['MESA_SHADER_CACHE_DISABLE'], d, sum(len(f) for _, _, f in os.walk(d)))")
    runs = []
    for _ in range(2):
        proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                              env=env, timeout=600)
        assert proc.returncode == 0, proc.stderr[-2000:]
        assert "shader cache" not in proc.stderr, proc.stderr  # Mesa never lost its folder
        runs.append(proc.stdout.split())
    (disable, first, files), (_, second, _) = runs
    assert disable == "false" and Path(first).parent == tmp_path / "tmp"
    assert int(files) > 1  # the cache was used (its index and at least one program)
    written = [p for p in tmp_path.rglob("*") if p.is_file()]
    # only the second process's cache is left: the first's went when the second started
    assert written and all(Path(second) in p.parents for p in written), written


def test_a_cache_choice_of_the_environment_stands(tmp_path):
    env = {k: v for k, v in os.environ.items()
           if not k.startswith("MESA_") and k != "TPLIB_PRIVATE_SHADER_CACHE"}
    env.update(MESA_SHADER_CACHE_DISABLE="true")
    code = ("import os, tplib.gl as gl\n"
            "print(os.environ['MESA_SHADER_CACHE_DISABLE'], gl.rawgl.shader_cache_dir)")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env,
                          timeout=600)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert proc.stdout.split() == ["true", "None"]


# -- 11: a lost context is made again -------------------------------------------------------

def test_a_reset_context_is_made_again_and_the_next_call_works():
    code = """
import tplib.gl as gl, tplib.gl.rawgl as raw
import tplib.marching_cubes as mc
B = ((-1.2,) * 3, (1.2,) * 3)
before = mc.build_density('1.0 - length(ws)', bounds=B, cells=4)
first = gl.call(lambda ctx: id(ctx))
real, resets = raw.graphics_reset_status, [0x8253]  # GL_GUILTY_CONTEXT_RESET, once
raw.graphics_reset_status = lambda: resets.pop() if resets else real()
try:
    gl.call(lambda ctx: None)
except gl.GLContextLostError as exc:
    print('lost:', 'made a new context' in str(exc))
print('new context:', gl.call(lambda ctx: id(ctx)) != first)
print('same result:', (mc.build_density('1.0 - length(ws)', bounds=B, cells=4) == before).all())
"""
    proc = _run(code)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert proc.stdout.split("\n")[:3] == ["lost: True", "new context: True", "same result: True"]


# -- misspelt uniforms, the cache helper ------------------------------------------

def test_set_uniforms_warns_once_about_a_name_no_program_declares():
    def run(ctx):
        prog = gl.program(ctx, vertex="common/fullscreen.vert", fragment="snippet.frag",
                          snippets={"body": "return p.x;"})
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            for _ in range(3):
                gl.set_uniforms(prog, {"scael": 2.0})
        return [str(w.message) for w in caught], sorted(gl.declared_uniforms(prog))

    messages, declared = gl.call(run)
    assert len(messages) == 1 and "'scael' is not declared" in messages[0]
    assert "snippet.frag" in messages[0] and str(declared) in messages[0]


def test_set_uniforms_is_quiet_about_a_declared_uniform_the_compiler_dropped():
    def run(ctx):
        # a density that ignores ws makes the compiler drop 'spacing': setting a uniform that
        # is declared but unused must not warn
        prog = gl.program(ctx, vertex="common/slice.vert", geometry="common/slice.geom",
                          fragment="marching_cubes/build_density.frag",
                          snippets={"density": "return 1.0;", "library": ""})
        assert prog.get("spacing", None) is None  # dropped: the density ignores ws
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            gl.set_uniforms(prog, {"spacing": (1.0, 1.0, 1.0), "origin": (0.0, 0.0, 0.0)})
        return caught

    assert gl.call(run) == []


class _Object:
    def __init__(self, log, name):
        self.log, self.name = log, name

    def release(self):
        self.log.append(self.name)


def test_context_cache_releases_the_least_recently_used_and_a_contexts_entries():
    released, ctx_a, ctx_b = [], object(), object()
    cache = ContextCache("test", maxsize=2)
    cache.put(ctx_a, "one", _Object(released, "one"))
    cache.put(ctx_a, "two", _Object(released, "two"))
    assert cache.get(ctx_a, "one").name == "one"  # now the most recent
    made = cache.get_or_make(ctx_b, "three", lambda: _Object(released, "three"))
    assert released == ["two"] and len(cache) == 2 and made.name == "three"
    assert cache.get_or_make(ctx_b, "three", lambda: 1 / 0) is made  # a hit makes nothing
    cache.put(ctx_a, "one", _Object(released, "one again"))  # a replaced value is released
    assert released == ["two", "one"]
    cache.clear(ctx_b)
    assert released == ["two", "one", "three"] and [k for k, _ in cache.items(ctx_a)] == ["one"]
    cache.discard(ctx_a, "one")
    assert released[-1] == "one again" and len(cache) == 0
    with pytest.raises(ValueError, match="maxsize"):
        ContextCache("bad", maxsize=0)


def test_context_cache_keeps_contexts_apart_and_releases_tuples_and_dicts_whole():
    released, ctx_a, ctx_b = [], object(), object()
    cache = ContextCache("test", maxsize=2)
    pair = cache.get_or_make(ctx_a, "quad",
                             lambda: (_Object(released, "1a"), _Object(released, "1b")))
    other = cache.get_or_make(ctx_b, "quad", lambda: {"t": _Object(released, "b")})
    assert cache.get(ctx_b, "quad") is other and cache.get(ctx_a, "quad") is pair
    cache.get_or_make(ctx_a, "more", lambda: _Object(released, "more"))  # evicts b's, the oldest
    assert released == ["b"]
    cache.clear(ctx_a)
    assert sorted(released) == ["1a", "1b", "b", "more"] and len(cache) == 0
    assert cache.get(ctx_a, "quad", default="none") == "none"


def test_every_cache_of_gl_objects_is_a_context_cache():
    """One cache helper: the parts' caches are ContextCaches, so a lost context's
    clear_all reaches them, and no module outside gl/cache.py keys anything by id(ctx)."""
    from tplib.marching_cubes.compute_path import workspace as _compute
    from tplib.marching_cubes.densities import noise
    from tplib.parallax import renderer
    for cache in (_compute.WORKSPACE, noise._uploaded, renderer._textures, renderer._vbo):
        assert isinstance(cache, ContextCache) and cache in gl.cache.caches()
    root = GL_DIR.parent
    keyed = sorted(str(p.relative_to(root)) for p in root.rglob("*.py")
                   for node in ast.walk(ast.parse(p.read_text()))
                   if isinstance(node, ast.Call) and getattr(node.func, "id", None) == "id"
                   and [getattr(a, "id", None) for a in node.args] == ["ctx"])
    assert keyed == ["gl/cache.py"] * len(keyed) and keyed, keyed
    assert not (root / "_workspace.py").exists()


def test_program_cache_is_a_context_cache_bounded_by_its_size():
    assert isinstance(programs._cache, ContextCache)
    assert programs._cache.maxsize == programs.CACHE_SIZE


# -- 11: llvmpipe's loop limit (documented in tplib.gl.context) -----------------------------

def test_llvmpipe_cuts_a_loop_at_65535_iterations():
    if not gl.limits().software:
        pytest.skip("the loop limit is llvmpipe's; a GPU driver runs the loop (or hangs)")
    import tplib.marching_cubes as mc

    # a loop tplib cannot count (a counted one above the limit is refused: test_gl_loops)
    body = "float x = 0.0;\nint i = 0;\nwhile (i < 100000) { i++; x += 1.0; }\nreturn x;"
    with pytest.warns(UserWarning, match="65 535 iterations"):
        volume = mc.build_density(body, bounds=((-1,) * 3, (1,) * 3), cells=1)
    assert np.all(volume == 65535.0)  # not 100000: cut by the driver, silently
