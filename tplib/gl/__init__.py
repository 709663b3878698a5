"""tplib's GL layer: the one offscreen context, its thread, shader loading and the passes.

Everything that touches moderngl lives here or is called through :func:`call`, which runs it
on the GL thread.  See :mod:`tplib.gl.context` for why.
"""
from .cache import ContextCache
from .context import (GLContextLostError, GLForkedError, GLUnavailableError, Limits, backend_name, call, limits,
                      on_gl_thread)
from .programs import (UniformError, compute, declared_uniforms, live_programs, program, set_uniforms,
                       source_uniforms)
from .diagnostics import ShaderDiagnostic, ShaderError, strip_comments
from .shaders import load_source, read_shader, shader_lines, shader_root, snippet_after
from . import environment, loops
from .student_code import expression_body
from .passes import (Scope, fullscreen_pass, layered_pass, read_records, read_texture,
                     render_pass, transform_feedback)
from .objects import live_objects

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
