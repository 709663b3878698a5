"""The teacher's key's lines worth searching for in what a student reads (shared by the tests
that prove no answer sits in the shaders, the notebooks or the README)."""
from __future__ import annotations

import re

from tplib.student import key as _key

# words that say nothing of an answer: a line made of these (and numbers, punctuation,
# one-letter names) is not a reference line worth searching for
KEYWORDS = {"for", "if", "else", "return", "int", "float", "bool", "vec2", "vec3", "vec4",
            "ivec2", "ivec3", "ivec4", "void", "in", "out", "const", "break", "continue",
            "def", "import", "numpy", "np", "None", "True", "False"}
MIN_LENGTH = 12  # shorter lines (without spaces) are ignored


def squeeze(text: str) -> str:
    """``text`` without any whitespace (so that spacing and line wrapping do not matter)."""
    return re.sub(r"\s+", "", text)


def code_lines(text: str, comment: str = "//") -> list[str]:
    """The lines of ``text`` worth searching for: comments and spaces removed, a trailing
    ``;``, ``{`` or ``:`` dropped; a Python ``def`` line (the exercise cell's own), short lines and lines made only of keywords, numbers,
    punctuation and one-letter names left out."""
    out = []
    for line in text.splitlines():
        code = line.split(comment)[0].strip()
        if code.startswith("def "):  # a function's signature is the cell's scaffold (Q2)
            continue
        words = re.findall(r"[A-Za-z_]\w*", code)
        if all(word in KEYWORDS or len(word) == 1 for word in words):
            continue
        code = squeeze(code).rstrip(";{:")
        if len(code) >= MIN_LENGTH:
            out.append(code)
    return out


def key_lines() -> dict[str, list[str]]:
    """``{key file: its lines worth searching for}`` for every code file of the key (the
    ``.json`` answers are numbers and choices: no line of theirs says anything alone)."""
    found = {}
    for name, text in _key.files().items():
        if name.endswith(".glsl"):
            found[name] = code_lines(text)
        elif name.endswith(".py"):
            found[name] = code_lines(text, "#")
    return found


def leaks(text: str) -> list[tuple[str, str]]:
    """``(key file, line)`` of every key line that ``text`` holds (spaces ignored)."""
    flat = squeeze(text)
    return [(name, line) for name, lines in key_lines().items() for line in lines
            if line in flat]
