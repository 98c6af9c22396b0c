"""Which scenes a suite runs: ``.pov`` files named or found in folders, or POV-Ray's own.

POV-Ray's distribution scenes (``/usr/share/povray-3.7/scenes``, Debian's
povray-examples) are all taken except include-only files (a ``.pov``
another distribution file ``#include``\\ s).  An animation -- a scene whose
same-named ``.ini`` renders more than one frame -- comes with that ``.ini``,
whose animation settings the suite applies (:func:`animation_settings`), or
is skipped when the suite is told to compare no frames of animations.
"""
from __future__ import annotations

import os
import re
from dataclasses import dataclass
from pathlib import Path

from . import options as pov_options
from .depends import strip_comments
from .ini import IniError, read_ini

DISTRIBUTION_CANDIDATES = ("/usr/share/povray-3.7/scenes", "/usr/share/doc/povray/examples",
                           "/usr/local/share/povray-3.7/scenes")

_INCLUDE_POV = re.compile(r'#\s*include\s*"([^"]+\.pov)"', re.IGNORECASE)


@dataclass(frozen=True)
class SceneEntry:
    """A scene to run: its file and the name it goes by in reports."""

    path: Path
    name: str
    ini: Path | None = None   # an animation's .ini (its frames and clock: animation_settings)


@dataclass(frozen=True)
class Skipped:
    """A scene left out, and why."""

    name: str
    why: str


def _unique(paths: list[Path], root: Path | None, inis=None) -> list[SceneEntry]:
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
        entries.append(SceneEntry(path, name, (inis or {}).get(path)))
    return entries


def find_scenes(targets) -> list[SceneEntry]:
    """The ``.pov`` files named in ``targets``, and those found (recursively) in folders
    (an animation with its ``.ini``).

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
    return _unique(paths, None, {p: p.with_suffix(".ini") for p in paths if is_animation(p)})


def distribution_root() -> Path | None:
    """POV-Ray's example scenes folder (``$POVC_POVRAY_SCENES`` wins), or None."""
    given = os.environ.get("POVC_POVRAY_SCENES")
    candidates = [given] if given else list(DISTRIBUTION_CANDIDATES)
    for c in candidates:
        if c and Path(c).is_dir():
            return Path(c).resolve()
    return None


def is_animation(scene: Path) -> bool:
    """Whether the scene's same-named ``.ini`` makes it an animation (by POV-Ray's rule,
    :mod:`compare.animation`; ``+KFF20`` counts as ``Final_Frame=20`` does)."""
    ini = scene.with_suffix(".ini")
    if not ini.is_file():
        return False
    try:
        return pov_options.parse(animation_settings(ini)).animation.is_animation
    except (IniError, pov_options.OptionsError):
        return False


def animation_settings(ini: Path) -> list[str]:
    """The settings of an animation's ``.ini`` that make its frames: the animation keys and
    switches, and ``Declare=`` (a scene may depend on one); its size, antialiasing and file
    settings are the suite's to choose.  Raises IniError for a malformed file."""
    keep = []
    for entry in read_ini(str(ini))[1]:
        if entry.kind == "option" and entry.key.lower() in _ANIMATION_KEYS:
            keep.append(f"{entry.key}={entry.value}")
        elif entry.kind == "switch" and re.match(r"^[+-](K(?!LA)|SF|EF|STP)", entry.key, re.I):
            keep.append(entry.key)
    return keep


# The INI keys animation_settings keeps.
_ANIMATION_KEYS = {"initial_frame", "final_frame", "initial_clock", "final_clock", "clock",
                   "cyclic_animation", "subset_start_frame", "subset_end_frame", "frame_step",
                   "declare"}


def distribution_scenes(root: Path, limit: int | None = None, *, animations: bool = True
                        ) -> tuple[list[SceneEntry], list[Skipped]]:
    """POV-Ray's example scenes under ``root`` worth rendering, and those skipped.

    ``limit`` takes that many, spread evenly over the sorted list (so every
    folder is sampled), instead of all.  Animations come with their ``.ini``
    (or are skipped when ``animations`` is False).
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
        elif is_animation(path) and not animations:
            skipped.append(Skipped(name, "animation (its .ini renders several frames)"))
        else:
            keep.append(path)
    if limit is not None and 0 <= limit < len(keep):
        step = len(keep) / limit if limit else 1
        keep = [keep[int(i * step)] for i in range(limit)]
    inis = {p: p.with_suffix(".ini") for p in keep if is_animation(p)}
    return _unique(keep, root, inis), skipped
