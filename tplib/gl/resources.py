"""What a student's snippet may ask of the GPU, checked before compiling.

Variables
---------
A shader's arrays are per invocation: the compiler unrolls them into registers or scratch for
every pixel, and its time and memory grow with their size.  A 4-line Q1 answer with
``float a[100000]`` indexed by ``uv`` made the check go from 0.5 s to 30 s and 3.2 GB
(``a[4000000]`` passed 22 GB), enough to abort a kernel under a hub's memory limit.  So the
variables a snippet declares (scalars, vectors, matrices, arrays of them, structs of its own)
may hold :data:`MAX_LOCAL_COMPONENTS` numbers in all; the declaration that passes it is refused
on its line.  Sizes are read from the text: literals, the snippet's ``#define`` and
``const int`` names, and arithmetic on them; a size the text does not give (a template's name)
is left to the compiler.

Bindings
--------
tplib binds its own buffers, textures and images for each pass, and the two extraction paths
bind different ones: a storage block, uniform block, sampler, image or atomic counter that a
snippet declares reads whatever tplib bound at its binding (0 when it names none), so a density
with an SSBO at binding 0 gave one mesh on one path and another on the other.  tplib binds
nothing of a snippet's, so :func:`check_bindings` refuses each such declaration on its line,
naming the binding.
"""
from __future__ import annotations

import ast
import operator
import re

from tplib.gl.diagnostics import Origin, refused
from tplib.gl.messages import _

MAX_LOCAL_COMPONENTS = 4096
"""The numbers (floats, ints, bools; a vec4 is 4, a mat4 16) a snippet's variables may hold in
all: far above what the lab's answers use (a cell's 8 corners), far below what stalls the
compiler (``benchmarks/bench_limits.py``, table ``locals``)."""

_SCALARS = {"float": 1, "int": 1, "uint": 1, "bool": 1, "double": 2}
_TYPES = dict(_SCALARS)
for _n in (2, 3, 4):
    _TYPES.update({f"vec{_n}": _n, f"ivec{_n}": _n, f"uvec{_n}": _n, f"bvec{_n}": _n,
                   f"dvec{_n}": 2 * _n, f"mat{_n}": _n * _n, f"dmat{_n}": 2 * _n * _n})
    for _m in (2, 3, 4):
        _TYPES.update({f"mat{_n}x{_m}": _n * _m, f"dmat{_n}x{_m}": 2 * _n * _m})
_QUALIFIERS = re.compile(r"^(?:(?:const|highp|mediump|lowp|precise|invariant|flat|smooth|"
                         r"noperspective|centroid|sample|in|out|inout|uniform|buffer|shared|"
                         r"coherent|volatile|restrict|readonly|writeonly|attribute|varying)\b\s*"
                         r"|layout\s*\([^)]*\)\s*)+")
_NOT_LOCAL = re.compile(r"\b(in|out|inout|uniform|buffer|shared|attribute|varying)\b")
_DECLARATOR = re.compile(r"^\s*([A-Za-z_]\w*)\s*((?:\[[^\]]*\]\s*)*)(=.*)?$", re.DOTALL)
_DIMS = re.compile(r"\[([^\]]*)\]")
_DEFINE = re.compile(r"^\s*#\s*define\s+(\w+)\s+(.+?)\s*$", re.MULTILINE)
_CONST = re.compile(r"\bconst\s+(?:highp\s+|mediump\s+|lowp\s+)?(?:int|uint)\s+(\w+)\s*=\s*"
                    r"([^;]+);")
_STRUCT = re.compile(r"\bstruct\s+(\w+)\s*\{([^}]*)\}")
_OPERATORS = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul,
              ast.FloorDiv: operator.floordiv, ast.Div: operator.floordiv,
              ast.LShift: operator.lshift, ast.Mod: operator.mod}


def _evaluate(text: str, names: dict[str, int]) -> int | None:
    """The value of an integer expression of literals and known names (None: not known)."""
    text = re.sub(r"\b(\d+)[uU]\b", r"\1", text.strip())
    try:
        tree = ast.parse(text.replace("/", "//"), mode="eval").body
    except SyntaxError:
        return None

    def value(node):
        if isinstance(node, ast.Constant) and isinstance(node.value, int):
            return node.value
        if isinstance(node, ast.Name) and node.id in names:
            return names[node.id]
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
            inner = value(node.operand)
            return None if inner is None else (-inner if isinstance(node.op, ast.USub) else inner)
        if isinstance(node, ast.BinOp) and type(node.op) in _OPERATORS:
            left, right = value(node.left), value(node.right)
            if left is None or right is None or (isinstance(node.op, ast.LShift) and right > 62):
                return None
            try:
                return _OPERATORS[type(node.op)](left, right)
            except ZeroDivisionError:
                return None
        return None

    return value(tree)


def split_top_level(text: str, separator: str = ",") -> list[str]:
    """``text`` split at each ``separator`` outside brackets."""
    parts, depth, current = [], 0, []
    for char in text:
        depth += char in "([{"
        depth -= char in ")]}"
        if char == separator and depth == 0:
            parts.append("".join(current))
            current = []
        else:
            current.append(char)
    parts.append("".join(current))
    return parts


def _statements(code: str):
    """``(text, line)`` of each piece of ``code`` between ``;``, ``{`` and ``}`` (outside
    parentheses), ``line`` where its first word is."""
    start, depth, line, counted = 0, 0, 1, 0
    for index, char in enumerate(code + ";"):
        depth += char == "("
        depth -= char == ")"
        if char in ";{}" and depth <= 0:
            piece = code[start:index]
            stripped = piece.lstrip()
            if stripped:
                at = start + len(piece) - len(stripped)
                line += code.count("\n", counted, at)
                counted = at
                yield stripped, line
            start, depth = index + 1, 0


def local_components(code: str):
    """``(name, line, numbers, shown type)`` of each variable ``code`` (comments blanked)
    declares whose size its text gives; uniforms, inputs, outputs, buffers and a function's
    parameters are not the snippet's to size and are left out."""
    names: dict[str, int] = {}
    for name, value in _DEFINE.findall(code):
        found = _evaluate(value, names)
        if found is not None:
            names[name] = found
    for name, value in _CONST.findall(code):
        found = _evaluate(value, names)
        if found is not None:
            names[name] = found
    types = dict(_TYPES)
    no_directives = re.sub(r"^\s*#.*$", lambda m: " " * len(m.group()), code, flags=re.MULTILINE)
    for struct, members in _STRUCT.findall(no_directives):
        size = sum(numbers for _n, _l, numbers, _t in local_components(members))
        types[struct] = max(size, 1)
    body = _STRUCT.sub(lambda m: re.sub(r"[^\n]", " ", m.group()), no_directives)
    for text, line in _statements(body):
        text = re.sub(r"^(?:for|while|if)\s*\(\s*", "", text)
        qualifiers = _QUALIFIERS.match(text)
        if qualifiers:
            if _NOT_LOCAL.search(qualifiers.group()):
                continue
            text = text[qualifiers.end():]
        typed = re.match(r"([A-Za-z_]\w*)\s*((?:\[[^\]]*\]\s*)*)", text)
        if not typed or typed.group(1) not in types or not typed.group(0).strip():
            continue
        kind, type_dims = typed.group(1), _DIMS.findall(typed.group(2))
        rest = text[typed.end():]
        if not rest.strip() or re.match(r"\s*\(", rest):  # a constructor call, not a declaration
            continue
        for declarator in split_top_level(rest):
            parts = _DECLARATOR.match(declarator)
            if not parts or re.match(r"\s*\(", declarator[parts.end(2):] if parts else ""):
                continue
            name, dims, init = parts.group(1), _DIMS.findall(parts.group(2)), parts.group(3)
            sizes = []
            for dim in type_dims + dims:
                if dim.strip():
                    sizes.append(_evaluate(dim, names))
                else:  # unsized: as many as the initialiser gives
                    inner = re.search(r"\((.*)\)\s*$|\{(.*)\}\s*$", init or "", re.DOTALL)
                    items = inner and next(g for g in inner.groups() if g is not None)
                    sizes.append(len(split_top_level(items)) if items and items.strip() else None)
            if None in sizes or any(s < 0 for s in sizes):
                continue
            numbers = types[kind]
            for size in sizes:
                numbers *= size
            shown = kind + "".join(f"[{s}]" for s in sizes)
            yield name, line, numbers, shown


def check_locals(origin: Origin, code: str, limit: int | None = None) -> None:
    """Refuse the declaration that takes the numbers ``code``'s variables hold past ``limit``
    (default :data:`MAX_LOCAL_COMPONENTS`), on its line."""
    limit = MAX_LOCAL_COMPONENTS if limit is None else limit
    total = 0
    for name, line, numbers, shown in local_components(code):
        total += numbers
        if numbers > limit:
            raise refused(origin, line, None, _(
                "`{name}` is {shown}, {numbers:,} numbers, and a snippet's variables may hold "
                "{limit:,} in all (MAX_LOCAL_COMPONENTS): each run of a shader (one per pixel) "
                "has its own copy, and the compiler's time and memory grow with its size, to "
                "minutes and gigabytes for one this big; compute each value where you need it "
                "instead of storing them all").format(
                name=name, shown=shown, numbers=numbers, limit=limit))
        if total > limit:
            raise refused(origin, line, None, _(
                "with `{name}` ({shown}), {label}'s variables hold {total:,} numbers, and a "
                "snippet's may hold {limit:,} in all (MAX_LOCAL_COMPONENTS): each run of a "
                "shader (one per pixel) has its own copy, and the compiler's time and memory "
                "grow with their size; store fewer values, or compute them where you need "
                "them").format(name=name, shown=shown, label=origin.label, total=total,
                                     limit=limit))


_OPAQUE = r"(?:[iu]?(?:sampler|image)\w+|atomic_uint)"
_BINDABLE = re.compile(
    rf"(?P<layout>\blayout\s*\((?P<settings>[^)]*)\)\s*)?(?P<qualifiers>(?:\w+\s+)*?)"
    rf"(?:\b(?P<block>buffer|uniform)\s+(?P<block_name>\w+)\s*\{{|\buniform\s+(?:\w+\s+)*?"
    rf"(?P<opaque>\b{_OPAQUE})\s+(?P<opaque_name>\w+))")
_WHAT = {"buffer": "a storage buffer block", "uniform": "a uniform block",
         "sampler": "a texture sampler", "image": "an image", "atomic_uint": "an atomic counter"}


def check_bindings(origin: Origin, code: str) -> None:
    """Refuse, on its line, a storage or uniform block, sampler, image or atomic counter that
    ``code`` declares: it would read what tplib bound at its binding (see the module)."""
    for found in _BINDABLE.finditer(code):
        binding = re.search(r"\bbinding\s*=\s*(\w+)", found.group("settings") or "")
        number = binding.group(1) if binding else "0"
        if found.group("block"):
            what, name = _WHAT[found.group("block")], found.group("block_name")
        else:
            opaque = found.group("opaque")
            kind = next(k for k in ("atomic_uint", "sampler", "image") if k in opaque)
            what, name = f"{_WHAT[kind]} ({opaque})", found.group("opaque_name")
        line = code.count("\n", 0, found.start("block") if found.group("block")
                          else found.start("opaque")) + 1
        raise refused(origin, line, None, _(
            "{label} declares {what} `{name}` at binding {binding}: tplib binds its own "
            "buffers and textures there for each pass (not the same on each path), and "
            "nothing of yours, so it would read tplib's data; give your values as uniforms "
            "or constants instead").format(label=origin.label, what=what, name=name,
                                           binding=number))
