"""What POV-Ray 3.7 makes of the characters of strings: ``global_settings { charset }``.

povc reads scene files as UTF-8; POV-Ray reads bytes and turns each string literal into
16-bit characters when it parses it, by the charset set so far (POV-Ray's
``String_To_UCS2``):

- ``ascii``, the default: a byte above 127 becomes a space (before ``#version 3.5`` the
  byte's own code, Latin-1), so "é" (two bytes in UTF-8) is two spaces;
- ``utf8``: the code points (a scene file that starts with a byte above 127, a UTF-8 byte
  order mark, switches to it by itself);
- ``sys``: the system's conversion, which POV-Ray on Unix does not have: every string
  literal that is not empty is an error.

Escapes (``\\n``, ``\\u00e9``) are read after that, so ``"\\u00e9"`` is character 233 under
any charset.  Where a string leaves the language (``#debug``, ``#write``, file names)
POV-Ray makes it 8-bit text again (``UCS2_To_String``): a character above 127 is a space
(before 3.5, its low byte).  Text objects take the characters as they are.
"""
from __future__ import annotations

from .errors import SceneError
from .lexer import unescape

CHARSETS = ("ascii", "utf8", "sys")


class Charset:
    """The charset strings are read with so far: one per scene, shared by the directive
    stream (which reads literals) and the compiler (which sets it and picks font tables)."""

    def __init__(self, name: str = "ascii"):
        self.name = name


def starts_as_utf8(path: str) -> bool:
    """Whether a scene file starts with a byte above 127 (POV-Ray then reads it as UTF-8)."""
    with open(path, "rb") as f:
        first = f.read(1)
    return bool(first) and first[0] > 127


def literal(token, charset: str, version: float) -> str:
    """The characters of a string literal token (its text with the quotes), as POV-Ray reads
    them under ``charset`` at language ``version``."""
    raw = str(token)[1:-1]
    if charset == "sys" and raw:
        raise SceneError.at(token, "Cannot convert system specific text format to Unicode "
                                   "(global_settings { charset sys }: POV-Ray on this system has no such conversion)")
    if charset != "ascii" or raw.isascii():
        return token.data                  # the lexer's reading: the code points, escapes done
    return unescape("".join(c if c.isascii() else _ascii_bytes(c, version) for c in raw))


def _ascii_bytes(c: str, version: float) -> str:
    """A character above 127 under charset ascii: one space per byte (Latin-1 before 3.5)."""
    raw = c.encode("utf-8", "replace")
    return raw.decode("latin-1") if version < 3.5 else " " * len(raw)


def as_text(s: str, version: float, errors: str = "replace") -> str:
    """A string as POV-Ray writes it out (#debug, #write): characters above 127 are spaces;
    before 3.5 each is its low byte, here the text those bytes spell in UTF-8 (bytes that
    spell none: U+FFFD, or with ``errors="surrogateescape"`` kept for a file written so)."""
    if s.isascii():
        return s
    if version < 3.5:
        return bytes(ord(c) & 0xFF for c in s).decode("utf-8", errors)
    return "".join(c if c.isascii() else " " for c in s)
