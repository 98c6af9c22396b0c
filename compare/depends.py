"""The files a POV-Ray scene depends on, found by scanning its text.

``#include "name"`` directives are followed recursively.  Like POV-Ray, a
relative name is looked up in the scene's folder (POV-Ray's working folder
when compare runs it), then in each library path, trying the name as given,
then with ``.inc`` and ``.pov`` appended.  Any other string literal that
names an existing file in those folders (an ``image_map`` PNG, a
``#fopen``'d data file) is hashed too, but not scanned.

An ``#include`` of a computed name (``#include concat(...)``) cannot be
resolved statically; then every ``.inc`` file in the scene's folder and the
non-system library paths is hashed, so the cache errs on the side of
re-rendering.
"""
from __future__ import annotations

import hashlib
import re
from pathlib import Path

# String literals and comments, so that comments can be dropped and strings kept.
_TOKENS = re.compile(r'"(?:[^"\\\n]|\\.)*"|//[^\n]*|/\*.*?\*/', re.DOTALL)
_INCLUDE = re.compile(r'#\s*include\s*("(?:[^"\\\n]|\\.)*")?')
_STRING = re.compile(r'"((?:[^"\\\n]|\\.)*)"')
INCLUDE_EXTENSIONS = ("", ".inc", ".pov")


def _digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def strip_comments(text: str) -> str:
    """The text with ``//`` and ``/* */`` comments blanked, string literals kept."""
    return _TOKENS.sub(lambda m: m.group(0) if m.group(0).startswith('"') else " ", text)


def resolve(name: str, search_dirs, extensions=("",)) -> Path | None:
    """The file POV-Ray would open for ``name``, or None."""
    path = Path(name)
    bases = [path] if path.is_absolute() else [Path(d) / path for d in search_dirs]
    for base in bases:
        for ext in extensions:
            candidate = base.with_name(base.name + ext) if ext else base
            try:
                if candidate.is_file():
                    return candidate.resolve()
            except (OSError, ValueError):  # names no file system would take
                return None
    return None


def scene_files(scene, search_dirs, *, system_dirs=()) -> list[list[str]]:
    """``[label, sha256]`` for the scene and everything it references, in a stable order.

    Labels are the names as written in the scene (the scene itself is
    ``"<scene>"``), so the same scene in another folder gives the same list.
    Unresolvable includes appear with the digest ``"missing"``.  The
    parameters are :func:`referenced_files`'.
    """
    found = referenced_files(scene, search_dirs, system_dirs=system_dirs)
    return [[label, "missing" if path is None else _digest(path)] for label, path in found.items()]


def referenced_files(scene, search_dirs, *, system_dirs=()) -> dict[str, Path | None]:
    """The scene and every file it references: label -> resolved path (None: not found),
    sorted by label.

    Parameters
    ----------
    scene : path-like
        The ``.pov`` file.
    search_dirs : sequence of path-like
        Folders to resolve relative names in, in POV-Ray's order: the scene's
        folder, the ``+L`` paths, POV-Ray's include folder.
    system_dirs : sequence of path-like
        Folders not globbed for a computed ``#include`` (POV-Ray's own).
    """
    scene = Path(scene).resolve()
    found: dict[str, Path | None] = {}
    seen: set[Path] = set()
    dynamic = False
    todo = [("<scene>", scene)]
    while todo:
        label, path = todo.pop()
        if path in seen:
            continue
        seen.add(path)
        found[label] = path
        text = strip_comments(path.read_text(encoding="latin-1"))
        includes = set()
        for m in _INCLUDE.finditer(text):
            if m.group(1) is None:
                dynamic = True
                continue
            name = m.group(1)[1:-1]
            includes.add(name)
            target = resolve(name, search_dirs, INCLUDE_EXTENSIONS)
            if target is None:
                found.setdefault(f"#include {name}", None)
            else:
                todo.append((f"#include {name}", target))
        for m in _STRING.finditer(text):
            name = m.group(1)
            if name and name not in includes and len(name) < 4096:
                target = resolve(name, search_dirs)
                if target is not None and target not in seen:
                    found.setdefault(f"file {name}", target)
    if dynamic:
        skip = {Path(d).resolve() for d in system_dirs}
        for d in search_dirs:
            if Path(d).resolve() in skip:
                continue
            for inc in sorted(Path(d).glob("*.inc")):
                found.setdefault(f"glob {inc.resolve()}", inc.resolve())
    return {label: found[label] for label in sorted(found)}
