"""A student's text at the GL layer's boundary: its lines as the student counts them, and the
characters no compiler reports on the right line.

Lines
-----
The student counts the lines of their cell's string, which Python and the GLSL compiler both
end at ``\\n`` (``\\r\\n`` and a lone ``\\r`` are line ends too, for the compiler: they become
``\\n`` here).  ``str.splitlines`` also ends a line at U+2028, U+2029, U+0085, a form feed, a
vertical tab and ``\\x1c``-``\\x1e``: pasted into a ``//`` comment, one of those ended the
comment there, the rest compiled as code, and every later line was numbered one too far.  So a
snippet's lines are :func:`student_lines`, never ``splitlines``.

Characters
----------
Outside comments GLSL is ASCII: a NUL byte ends the source for the driver (reported as
"unexpected end of file"), ``\\x01`` is an "invalid token" on a line that looks empty, U+2212
is not a minus.  :func:`check_characters` refuses each, naming it (``U+0000 NUL``), its line and
its column.  Form feed and vertical tab are GLSL's whitespace and stay allowed; inside comments
any character is allowed (French accents): :func:`compilable` turns those into spaces for the
compiler, on the same line.
"""
from __future__ import annotations

import re
import unicodedata

from tplib.gl.diagnostics import Origin, refused, strip_comments
from tplib.gl.messages import _

_LINE_END = re.compile(r"\r\n?")
_PLAIN = re.compile(r"[ -~\t]*")
_NOT_PLAIN = re.compile(r"[^ -~\t]")
_WHITESPACE = "\t\f\v"  # GLSL's whitespace besides the space and the line end
# the names Unicode gives no control character: the ASCII ones, DEL and U+0085
_CONTROL_NAMES = ("NUL SOH STX ETX EOT ENQ ACK BEL BS HT LF VT FF CR SO SI DLE DC1 DC2 DC3 DC4 "
                  "NAK SYN ETB CAN EM SUB ESC FS GS RS US").split()


def student_lines(text: str) -> list[str]:
    """The lines of ``text`` as the student and the compiler count them: ended by ``\\n``,
    ``\\r\\n`` or ``\\r`` only; a final line end starts no line of its own (as with
    ``splitlines``), and an empty text is one empty line."""
    lines = _LINE_END.sub("\n", text).split("\n")
    if len(lines) > 1 and lines[-1] == "":
        lines.pop()
    return lines


def character_name(char: str) -> str:
    """``U+0000 NUL``, ``U+2028 LINE SEPARATOR``: the code point and its name."""
    code = ord(char)
    if code < 32:
        name = _CONTROL_NAMES[code]
    elif code == 0x7F:
        name = "DEL"
    elif code == 0x85:
        name = "NEXT LINE"
    else:
        name = unicodedata.name(char, "")
    return f"U+{code:04X} {name}".rstrip()


def invisible(char: str) -> bool:
    """Whether ``char`` shows as nothing, or as a line end, in an editor."""
    return unicodedata.category(char) in ("Cc", "Cf", "Zl", "Zp") or char == "\u00a0"


def check_characters(origin: Origin) -> None:
    """Refuse, on its line and column, the first character outside comments that GLSL does
    not read: a control character, a line or paragraph separator, anything not ASCII."""
    code = strip_comments("\n".join(origin.lines))
    for number, line in enumerate(code.split("\n"), start=1):
        for column, char in enumerate(line, start=1):
            if " " <= char <= "~" or char in _WHITESPACE:
                continue
            name = character_name(char)
            if invisible(char):
                message = _("column {column} holds an invisible character, {name}, that GLSL "
                            "does not read (pasted text brings such characters): delete it, or "
                            "retype the line").format(column=column, name=name)
            else:
                message = _("column {column}: the character {char!r} ({name}) is not ASCII; "
                            "GLSL code is ASCII only (write it in a // comment if you need "
                            "it)").format(column=column, char=char, name=name)
            raise refused(origin, number, column, message)


def compilable(lines: list[str]) -> list[str]:
    """The student's lines as sent to the compiler, once :func:`check_characters` passed
    them: every character that is not printable ASCII or a tab (inside comments: French
    accents, pasted separators, a NUL; anywhere: a form feed, a vertical tab) becomes a space,
    on the same line; the lines shown stay the student's."""
    return [line if _PLAIN.fullmatch(line) else _NOT_PLAIN.sub(" ", line) for line in lines]
