"""Which scenes a suite runs: ``.pov`` files named or found in folders, or POV-Ray's own.

POV-Ray's distribution scenes (``/usr/share/povray-3.7/scenes``, Debian's
povray-examples) are all taken except animations -- a scene whose
same-named ``.ini`` renders more than one frame -- and include-only files
(a ``.pov`` another distribution file ``#include``\\ s).
"""
from __future__ import annotations

import os
import re
from dataclasses import dataclass
from pathlib import Path

from .depends import strip_comments

DISTRIBUTION_CANDIDATES = ("/usr/share/povray-3.7/scenes", "/usr/share/doc/povray/examples",
                           "/usr/local/share/povray-3.7/scenes")

_FRAME = re.compile(r"^\s*(Initial|Final)_Frame\s*=\s*(-?\d+)", re.IGNORECASE | re.MULTILINE)
_INCLUDE_POV = re.compile(r'#\s*include\s*"([^"]+\.pov)"', re.IGNORECASE)


@dataclass(frozen=True)
class SceneEntry:
    """A scene to run: its file and the name it goes by in reports."""

    path: Path
    name: str


@dataclass(frozen=True)
class Skipped:
    """A scene left out, and why."""

    name: str
    why: str


def _unique(paths: list[Path], root: Path | None) -> list[SceneEntry]:
    """Entries named by their path below ``root`` (or as given), in order, no duplicates."""
    entries, seen = [], set()
    for path in paths:
        resolved = path.resolve()
        if resolved in seen:
            continue
        seen.add(resolved)
        try:
            name = resolved.relative_to(root).as_posix() if root else path.as_posix()
        except ValueError:
            name = path.as_posix()
        entries.append(SceneEntry(path, name))
    return entries


def find_scenes(targets) -> list[SceneEntry]:
    """The ``.pov`` files named in ``targets``, and those found (recursively) in folders.

    Raises FileNotFoundError for a target that does not exist.
    """
    paths = []
    for target in map(Path, targets):
        if target.is_dir():
            paths += sorted(target.rglob("*.pov"))
        elif target.is_file():
            paths.append(target)
        else:
            raise FileNotFoundError(f"no such scene or folder: {target}")
    return _unique(paths, None)


def distribution_root() -> Path | None:
    """POV-Ray's example scenes folder (``$POVC_POVRAY_SCENES`` wins), or None."""
    given = os.environ.get("POVC_POVRAY_SCENES")
    candidates = [given] if given else list(DISTRIBUTION_CANDIDATES)
    for c in candidates:
        if c and Path(c).is_dir():
            return Path(c).resolve()
    return None


def is_animation(scene: Path) -> bool:
    """Whether the scene's same-named ``.ini`` asks for more than one frame."""
    ini = scene.with_suffix(".ini")
    if not ini.is_file():
        return False
    frames = {k.lower(): int(v) for k, v in _FRAME.findall(ini.read_text(encoding="latin-1"))}
    return frames.get("final", 1) > frames.get("initial", 1)


def distribution_scenes(root: Path, limit: int | None = None
                        ) -> tuple[list[SceneEntry], list[Skipped]]:
    """POV-Ray's example scenes under ``root`` worth rendering, and those skipped.

    ``limit`` takes that many, spread evenly over the sorted list (so every
    folder is sampled), instead of all.
    """
    root = Path(root).resolve()
    every = sorted(root.rglob("*.pov"))
    included = set()
    for path in every + sorted(root.rglob("*.inc")):
        text = strip_comments(path.read_text(encoding="latin-1"))
        for name in _INCLUDE_POV.findall(text):
            included.add((path.parent / name).resolve())
    keep, skipped = [], []
    for path in every:
        name = path.relative_to(root).as_posix()
        if path.resolve() in included:
            skipped.append(Skipped(name, "include-only (another scene includes it)"))
        elif is_animation(path):
            skipped.append(Skipped(name, "animation (its .ini renders several frames)"))
        else:
            keep.append(path)
    if limit is not None and 0 <= limit < len(keep):
        step = len(keep) / limit if limit else 1
        keep = [keep[int(i * step)] for i in range(limit)]
    return _unique(keep, root), skipped
