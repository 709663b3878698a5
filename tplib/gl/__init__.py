"""tplib's GL layer: the one offscreen context, its thread, shader loading and the passes.

Everything that touches moderngl lives here or is called through :func:`call`, which runs it
on the GL thread.  See :mod:`tplib.gl.context` for why.
"""
from tplib.gl.cache import ContextCache
from tplib.gl.context import (GLContextLostError, GLForkedError, GLUnavailableError, Limits, backend_name, call, limits,
                      on_gl_thread)
from tplib.gl.programs import (UniformError, compute, declared_uniforms, live_programs, program, set_uniforms,
                       source_uniforms)
from tplib.gl.diagnostics import ShaderDiagnostic, ShaderError, strip_comments
from tplib.gl.shaders import load_source, read_shader, shader_lines, shader_root, snippet_after
from tplib.gl import environment, loops
from tplib.gl.student_code import expression_body
from tplib.gl.passes import (Scope, fullscreen_pass, layered_pass, read_records, read_texture,
                     render_pass, transform_feedback)
from tplib.gl.objects import live_objects

__all__ = [
    "ContextCache", "GLContextLostError", "GLForkedError", "GLUnavailableError", "Limits", "Scope",
    "ShaderDiagnostic", "ShaderError", "backend_name", "call", "compute", "declared_uniforms",
    "expression_body",
    "fullscreen_pass", "layered_pass", "limits", "live_objects", "live_programs", "load_source",
    "on_gl_thread", "program", "read_records", "read_shader", "read_texture", "render_pass",
    "set_uniforms", "shader_lines", "shader_root", "snippet_after", "source_uniforms",
    "strip_comments",
    "transform_feedback", "UniformError",
]
