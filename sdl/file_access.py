"""Where a scene's ``#fopen`` may read and write: POV-Ray's I/O restrictions.

POV-Ray for Unix reads its permitted paths from povray.conf (``read* = DIR``,
``read+write* = DIR``); povc keeps the same rule with these folders, each one
and everything below it:

* reading: the scene's own folder, the library paths (+L and POV-Ray's include
  folder), the output folder, and any folder the user names with
  ``Read_Path=DIR`` or ``Write_Path=DIR``;
* writing and appending: the scene's own folder, the output folder, and any
  ``Write_Path=DIR``.

A path is judged after ``..`` and every symbolic link in it are resolved
(``os.path.realpath``), so neither can lead out of a permitted folder; files are
opened without following a final symbolic link, so one made after the check
cannot either.  Everything else is refused with a message naming the path and
the rule.
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field


class AccessDenied(Exception):
    """A scene's file operation outside the permitted folders; the message says which rule."""


def _real(folder) -> str:
    return os.path.realpath(os.path.abspath(os.fspath(folder)))


def _below(path: str, folder: str) -> bool:
    return path == folder or path.startswith(folder.rstrip(os.sep) + os.sep)


@dataclass
class FileAccess:
    """The folders a scene may read from and write to (real paths)."""
    scene_folder: str
    read_folders: list = field(default_factory=list)
    write_folders: list = field(default_factory=list)
    library_folders: list = field(default_factory=list)   # as written (not resolved), see check_read

    @classmethod
    def for_scene(cls, scene_folder, library_paths=(), output_folder=None, read_paths=(),
                  write_paths=()) -> "FileAccess":
        scene = _real(scene_folder)
        writes = [scene] + ([_real(output_folder)] if output_folder else []) + [_real(p) for p in write_paths]
        reads = writes + [_real(p) for p in library_paths] + [_real(p) for p in read_paths]
        libraries = [os.path.normpath(os.path.abspath(os.fspath(p))) for p in library_paths]
        return cls(scene, _unique(reads), _unique(writes), _unique(libraries))

    def check_read(self, path: str, name: str) -> None:
        """AccessDenied unless ``path`` (an include file, image, height field or font the scene
        names as ``name``) may be read.  Below a library folder a path is judged as written, with
        '..' resolved: POV-Ray's installed include folder links its fonts to the system's."""
        written = os.path.normpath(os.path.abspath(path))
        if any(_below(written, f) for f in self.library_folders):
            return
        real = _real(path)
        if not any(_below(real, f) for f in self.read_folders):
            raise AccessDenied(f"not permitted to read from '{name}' ({real}): a scene may read only "
                               "below its own folder, the library paths, the output folder and a "
                               f"Read_Path or Write_Path (Read_Path={os.path.dirname(real)} allows it)")

    def resolve(self, name: str, writing: bool, search=()) -> str:
        """The real path ``name`` opens (a relative name: for reading the first of ``search``'s
        folders holding it, else the scene's folder); AccessDenied where it is not permitted."""
        candidates = [name] if os.path.isabs(name) else [os.path.join(f, name) for f in (*search, self.scene_folder)]
        if not writing:
            candidates = [c for c in candidates if os.path.exists(c)] or candidates[-1:]
        path = _real(candidates[0])
        folders = self.write_folders if writing else self.read_folders
        if not any(_below(path, f) for f in folders):
            verb = "write to" if writing else "read from"
            rule = ("a scene may write only below its own folder, the output folder and a Write_Path"
                    if writing else "a scene may read only below its own folder, the library paths, "
                    "the output folder and a Read_Path or Write_Path")
            raise AccessDenied(f"not permitted to {verb} '{name}' ({path}): {rule}")
        return path


def _unique(folders) -> list:
    out = []
    for f in folders:
        if f not in out:
            out.append(f)
    return out


def open_text(path: str, mode: str):
    """A text file opened for 'r', 'w' or 'a', never through a final symbolic link."""
    flags = {"r": os.O_RDONLY, "w": os.O_WRONLY | os.O_CREAT | os.O_TRUNC,
             "a": os.O_WRONLY | os.O_CREAT | os.O_APPEND}[mode]
    fd = os.open(path, flags | getattr(os, "O_NOFOLLOW", 0), 0o644)
    # written: surrogate escapes are bytes that are not UTF-8 (sdl.charset.as_text before #version 3.5)
    return os.fdopen(fd, mode, encoding="utf-8", errors="replace" if mode == "r" else "surrogateescape",
                     newline="")
