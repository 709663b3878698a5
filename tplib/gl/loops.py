"""The loops of a student's GLSL, counted before the compiler sees them.

llvmpipe stops a shader invocation's loops after :data:`LOOP_LIMIT` iterations *in all* (its
loops share one counter: two loops of 40 000 iterations stop at 65 534 together, and a loop of
300 inside a loop of 300 at about 65 100), silently, where a GPU runs them all or hangs.  A
surface made from such a density is wrong with no error.  So, before compiling:

* a loop that never ends (``for (;;)``, ``while (true)``, a ``for`` or ``while`` whose
  condition's variable nothing changes, such as one missing its ``i++``, and with no
  ``break``, ``return`` or ``discard`` in it) is refused on its line, everywhere;
* where every loop has literal bounds (``for (int i = 0; i < 4000; i++)``), their iterations are
  added up (a nested loop's multiplied by its parents'): above the limit, on llvmpipe, the code
  is refused on the loop's line;
* a loop whose count cannot be read from its text is :attr:`Loop.count` ``None``: the caller
  decides (the density pass warns on llvmpipe).
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field

from tplib.gl.messages import _
from tplib.gl.resources import split_top_level

LOOP_LIMIT = 65_535
"""Loop iterations llvmpipe runs in one shader invocation before it stops them, silently."""

_KEYWORD = re.compile(r"\b(for|while|do)\b")
_NUMBER = r"([+-]?\d+)[uU]?"
_INIT = re.compile(rf"^\s*(?:(?:const\s+)?(?:int|uint)\s+)?(\w+)\s*=\s*{_NUMBER}\s*$")
_CONDITION = re.compile(rf"^\s*(\w+)\s*(<=|<|>=|>|!=)\s*{_NUMBER}\s*$")
_STEP = re.compile(rf"^\s*(?:(\w+)\s*(\+\+|--)|(\+\+|--)\s*(\w+)|(\w+)\s*([+-])=\s*{_NUMBER})\s*$")
_ALWAYS = re.compile(r"^\s*(true|1|\(\s*true\s*\))?\s*$")


@dataclass
class Loop:
    """One loop of the code: where it starts, how many times it runs, what it holds."""

    line: int  # 1-based, in the code given
    kind: str  # "for", "while" or "do"
    count: int | None  # iterations, when the text says; None otherwise
    endless: str | None = None  # why it never ends, when it does not
    inner: list["Loop"] = field(default_factory=list)

    def total(self) -> int | None:
        """Iterations of this loop and of those inside it, all runs counted (None: unknown)."""
        inside = [loop.total() for loop in self.inner]
        if self.count is None or None in inside:
            return None
        return self.count * (1 + sum(inside))


def _matching(code: str, start: int, opening: str, closing: str) -> int:
    """The index of the bracket closing the one at ``start`` (len(code) if none)."""
    depth = 0
    for index in range(start, len(code)):
        if code[index] == opening:
            depth += 1
        elif code[index] == closing:
            depth -= 1
            if depth == 0:
                return index
    return len(code)


def _body_end(code: str, start: int) -> int:
    """Where the statement that starts at or after ``start`` ends (a block or up to ``;``)."""
    index = start
    while index < len(code) and code[index].isspace():
        index += 1
    if index < len(code) and code[index] == "{":
        return _matching(code, index, "{", "}")
    keyword = _KEYWORD.match(code, index)
    if keyword and keyword.group(1) != "do":  # a loop as the body: its header, then its body
        paren = code.find("(", keyword.end())
        return _body_end(code, _matching(code, paren, "(", ")") + 1)
    end = code.find(";", index)
    return len(code) if end < 0 else end


def _split_header(header: str) -> list[str]:
    """A ``for`` header's three parts: split at each ``;`` outside brackets."""
    return split_top_level(header, ";")


# calls that never change their arguments (GLSL's constructors and common built-ins)
_PURE_CALLS = frozenset(
    "float int uint bool double vec2 vec3 vec4 ivec2 ivec3 ivec4 uvec2 uvec3 uvec4 bvec2 bvec3 "
    "bvec4 mat2 mat3 mat4 abs sign floor ceil fract mod min max clamp mix step smoothstep sqrt "
    "inversesqrt pow exp exp2 log log2 sin cos tan asin acos atan length distance dot cross "
    "normalize texture textureLod texelFetch imageLoad noise Noise_LQ Noise_MQ Noise_HQ".split())


# words followed by '(' that are statements, not calls: 'if (texelFetch(..., c) ...)' changes
# nothing (read as a call, it made a loop missing its 'c++' look ended)
_NOT_CALLS = frozenset("if while for switch return".split())


def _changes(name: str, text: str) -> bool:
    """Whether ``text`` may change the variable ``name``: assigned, stepped, or passed to a
    function that is not one of GLSL's pure built-ins (it may take it ``inout``)."""
    if re.search(rf"(\+\+|--)\s*\b{name}\b|\b{name}\b\s*(\+\+|--|(?:<<|>>|[-+*/%&|^])?=(?!=))",
                 text):
        return True
    return any(call.group(1) not in _PURE_CALLS and call.group(1) not in _NOT_CALLS
               for call in re.finditer(rf"(\w+)\s*\([^;{{}}]*\b{name}\b", text))


_LEAVES = re.compile(r"\b(break|return|discard)\b")


def _leaves(body: str) -> bool:
    """Whether ``body`` may leave its loop by itself: a ``break``, ``return`` or ``discard``
    (one inside a nested loop counted too: a guess on the side of not refusing)."""
    return bool(_LEAVES.search(body))


def _for_count(init: str, condition: str, step: str) -> int | None:
    start, test, move = _INIT.match(init), _CONDITION.match(condition), _STEP.match(step)
    if not (start and test and move):
        return None
    name, first = start.group(1), int(start.group(2))
    if test.group(1) != name:
        return None
    stepped = move.group(1) or move.group(4) or move.group(5)
    if stepped != name:
        return None
    if move.group(2) or move.group(3):
        delta = 1 if "+" in (move.group(2) or move.group(3)) else -1
    else:
        delta = int(move.group(7)) * (1 if move.group(6) == "+" else -1)
    op, bound = test.group(2), int(test.group(3))
    if delta == 0:
        return None
    span = {"<": bound - first, "<=": bound - first + 1, ">": first - bound,
            ">=": first - bound + 1, "!=": abs(bound - first)}[op]
    if span <= 0:
        return 0
    if (op in ("<", "<=") and delta < 0) or (op in (">", ">=") and delta > 0):
        return None  # moves away from its bound: ends only by overflow (endless, in effect)
    if op == "!=" and (span % abs(delta) or (bound - first) * delta < 0):
        return None
    return -(-span // abs(delta))


def loops_in(code: str) -> list[Loop]:
    """The loops of ``code`` (comments already blanked), outermost first, nested ones inside.

    Returns
    -------
    list of Loop
        The top-level loops; each holds the loops of its body in ``inner``.
    """
    found: list[tuple[int, int, Loop]] = []  # (start, end of body, loop)
    for match in _KEYWORD.finditer(code):
        kind, at = match.group(1), match.start()
        line = code.count("\n", 0, at) + 1
        if kind == "do":
            end = _body_end(code, match.end())
            tail = re.match(r"\s*while\s*\(", code[end + 1:])
            condition = ""
            if tail:
                paren = end + 1 + tail.end() - 1
                condition = code[paren + 1:_matching(code, paren, "(", ")")]
            always = _ALWAYS.match(condition) and condition.strip()
            loop = Loop(line, "do", None,
                        "its 'while' condition is always true"
                        if always and not _leaves(code[match.end():end + 1]) else None)
            found.append((at, end, loop))
            continue
        if kind == "while" and re.search(r"}\s*$", code[:at]) and _closes_do(code, at, found):
            continue  # the 'while' of a do ... while, counted with its 'do'
        paren = code.find("(", match.end())
        if paren < 0 or code[match.end():paren].strip():
            continue
        close = _matching(code, paren, "(", ")")
        header = code[paren + 1:close]
        end = _body_end(code, close + 1)
        body = code[close + 1:end + 1]
        if kind == "while":
            endless = None
            test = _CONDITION.match(header)
            if _ALWAYS.match(header):
                endless = _("its condition is always true: it never ends")
            elif test and not _changes(test.group(1), body):
                endless = _("nothing in it changes '{name}', so its condition never becomes "
                            "false").format(name=test.group(1))
            if _leaves(body):
                endless = None
            found.append((at, end, Loop(line, "while", None, endless)))
            continue
        parts = _split_header(header)
        if len(parts) != 3:
            continue
        init, condition, step = parts
        endless = None
        if _ALWAYS.match(condition):
            endless = _("it has no condition that ends it")
        else:
            test = _CONDITION.match(condition)
            name = test.group(1) if test else None
            if name and not _changes(name, step) and not _changes(name, body):
                endless = _("nothing changes '{name}', so its condition never becomes false "
                            "(is '{name}++' missing?)").format(name=name)
        if _leaves(body):
            endless = None
        found.append((at, end, Loop(line, "for", _for_count(init, condition, step), endless)))
    return _nest(found)


def _closes_do(code: str, at: int, found) -> bool:
    """Whether the ``while`` at ``at`` is the tail of a ``do`` loop already found."""
    return any(loop.kind == "do" and end < at and not code[end + 1:at].strip()
               for _, end, loop in found)


def _nest(found) -> list[Loop]:
    top: list[tuple[int, int, Loop]] = []
    stack: list[tuple[int, int, Loop]] = []
    for start, end, loop in sorted(found, key=lambda f: f[0]):
        while stack and start > stack[-1][1]:
            stack.pop()
        if stack:
            stack[-1][2].inner.append(loop)
        else:
            top.append((start, end, loop))
        stack.append((start, end, loop))
    return [loop for _, _, loop in top]


def total_iterations(loops: list[Loop]) -> int | None:
    """All iterations of ``loops`` in one run of the code (None when one count is unknown)."""
    totals = [loop.total() for loop in loops]
    return None if None in totals else sum(totals)


def walk(loops: list[Loop]):
    """Every loop, nested ones included, in the order of the text."""
    for loop in loops:
        yield loop
        yield from walk(loop.inner)
