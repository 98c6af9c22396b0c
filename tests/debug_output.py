"""The ``#debug`` lines of a scene, from POV-Ray and from povc, for line-by-line comparisons.

Scenes written for these comparisons mark each line they print with a leading ``|``
(``#debug concat("|", ..., "\\n")``); POV-Ray's own messages never start with one.
"""
from __future__ import annotations

import contextlib
import io
import subprocess
from pathlib import Path

import sdl

MARK = "|"


def marked(text: str) -> list[str]:
    return [line for line in text.splitlines() if line.startswith(MARK)]


def povray_log(povray, scene: Path, *extra) -> str:
    """Everything POV-Ray prints for ``scene`` (parsed in its own folder, rendered 8x8): its
    #debug lines, warnings and, where it stops, its parse error."""
    proc = subprocess.run([povray.exe, "-D", "+W8", "+H8", "-GR", "-GS", "-GW", "+FN",
                           f"+O{scene.parent / 'povray-debug.png'}", *extra, scene.name],
                          cwd=scene.parent, capture_output=True, text=True, errors="replace", timeout=120)
    return proc.stdout + proc.stderr


def povray_lines(povray, scene: Path, *extra) -> list[str]:
    """POV-Ray's marked #debug lines for ``scene``; it must parse without error."""
    log = povray_log(povray, scene, *extra)
    assert "Parse Error" not in log, log[-2000:]
    return marked(log)


def povc_lines(scene: Path, **kw) -> list[str]:
    """povc's marked #debug lines for ``scene`` (compiled, not rendered)."""
    out = io.StringIO()
    with contextlib.redirect_stderr(out):
        sdl.load_scene(str(scene), width=8, height=8, **kw)
    return marked(out.getvalue())


def write_scene(folder: Path, name: str, body: str) -> Path:
    """``body`` as ``folder/name`` with a camera (POV-Ray parses a scene without one too)."""
    path = folder / name
    path.write_text(body + "\ncamera { location -5 look_at 0 }\n")
    return path
