"""Reading POV-Ray INI files into the ordered settings they hold.

An INI file is a list of ``Key=Value`` lines, lines of command-line
switches (``+W320 +H240``), plain names (a ``.pov`` scene, a folder ending
in ``/``, another INI file) and ``[Section]`` headers, with ``;`` or ``#``
starting a comment.  As in POV-Ray, the lines before the first section are
always read; with ``file.ini[Section]`` the named section (case-insensitive)
is read too, and every other section is skipped.  Values end at a space, a
comma (another value for the same key follows), ``;`` or ``#`` unless
quoted.  Unlike POV-Ray, a section named but missing from the file is an
error, not an empty read: a typo there would silently change a render.

This module only reads; what each setting means is :mod:`compare.options`'.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path


class IniError(ValueError):
    """A malformed INI line or a missing file or section: ``FILE:LINE: message``."""


@dataclass(frozen=True)
class IniEntry:
    """One setting from an INI file, in file order.

    ``kind`` is ``"option"`` (``key``, ``value``), ``"switch"`` (``key`` is the
    whole switch, ``+W320``) or ``"name"`` (``key`` is a file or folder name).
    ``where`` is ``FILE:LINE``, for messages.
    """

    kind: str
    key: str
    value: str | None
    where: str


_SECTION_SPEC = re.compile(r"^(.*?)\[([^\]]*)\]$", re.DOTALL)
_KEY = re.compile(r"[A-Za-z0-9_]+")


def split_spec(spec: str) -> tuple[str, str | None]:
    """``"render.ini[Fast]"`` -> ``("render.ini", "Fast")``; no section -> ``(spec, None)``."""
    if "[" not in spec:
        return spec, None
    m = _SECTION_SPEC.match(spec)
    if not m:
        raise IniError(f"{spec}: an INI section needs a closing ']'")
    return m.group(1), m.group(2)


def _value(text: str, i: int, where: str, key: str) -> tuple[str, int]:
    """One value starting at ``text[i]`` (quoted or bare) and the index after it."""
    if i < len(text) and text[i] in "\"'":
        end = text.find(text[i], i + 1)
        if end < 0:
            raise IniError(f"{where}: the value of {key} has no closing quote")
        return text[i + 1:end], end + 1
    m = re.compile(r"[^\s,;#\"']*").match(text, i)
    return m.group(0), m.end()


def _option_line(line: str, where: str) -> list[IniEntry]:
    m = _KEY.match(line)
    rest = line[m.end():].lstrip(" \t")
    if not rest.startswith("="):
        raise IniError(f"{where}: expected 'Key=Value', got {line.strip()!r}")
    key = m.group(0)
    i = len(line) - len(rest) + 1
    entries = []
    while True:
        while i < len(line) and line[i] in " \t":
            i += 1
        value, i = _value(line, i, where, key)
        if value == "":
            raise IniError(f"{where}: {key}= has no value")
        entries.append(IniEntry("option", key, value, where))
        while i < len(line) and line[i] in " \t":
            i += 1
        if i < len(line) and line[i] == ",":
            i += 1
            continue
        return entries


def _words_line(line: str, where: str) -> list[IniEntry]:
    """A line of switches and names: ``+W320 +H240 "my scene.pov"`` (up to a comment)."""
    entries, i = [], 0
    while i < len(line):
        c = line[i]
        if c in " \t":
            i += 1
        elif c in ";#":
            break
        elif c in "\"'":
            value, i = _value(line, i, where, "the name")
            entries.append(IniEntry("name", value, None, where))
        else:
            m = re.compile(r"[^\s;#\"']*").match(line, i)
            word, i = m.group(0), m.end()
            if i < len(line) and line[i] in "\"'" and word[:1] in "+-":
                value, i = _value(line, i, where, word)    # +L"a folder"
                word += value
            if word[:1] in "+-":
                entries.append(IniEntry("switch", word, None, where))
            elif re.fullmatch(r"[A-Za-z0-9_]+=\S+", word):     # +KC Declare=A=1, as POV-Ray reads it
                key, value = word.split("=", 1)
                entries.append(IniEntry("option", key, value, where))
            elif "=" in word:
                raise IniError(f"{where}: expected 'Key=Value', got {line.strip()!r}")
            else:
                entries.append(IniEntry("name", word, None, where))
    return entries


def parse_ini(text: str, filename: str, section: str | None = None) -> list[IniEntry]:
    """The settings of an INI file's text, in order (see the module docstring).

    Raises
    ------
    IniError
        For a malformed line, or a ``section`` the file does not have.
    """
    entries, reading, found = [], True, section is None
    for number, raw in enumerate(text.splitlines(), start=1):
        where = f"{filename}:{number}"
        line = raw.strip()
        if not line or line[0] in ";#":
            continue
        if line[0] == "[":
            end = line.find("]")
            if end < 0:
                raise IniError(f"{where}: a section header needs a closing ']'")
            name = line[1:end]
            reading = section is not None and name.lower() == section.lower()
            found = found or reading
            continue
        if not reading:
            continue
        if _KEY.match(line) and _KEY.match(line).end() < len(line) \
                and line[_KEY.match(line).end():].lstrip(" \t").startswith("="):
            entries += _option_line(line, where)
        else:
            entries += _words_line(line, where)
    if not found:
        raise IniError(f"{filename}: no section [{section}] in this INI file")
    return entries


def read_ini(spec: str) -> tuple[Path, list[IniEntry]]:
    """Read ``file.ini`` or ``file.ini[Section]``: (the file's path, its settings)."""
    name, section = split_spec(spec)
    path = Path(name)
    try:
        text = path.read_text(errors="replace")
    except OSError as e:
        raise IniError(f"cannot open INI file '{name}': {e.strerror or e}") from None
    return path, parse_ini(text, name, section)
