"""Which folders a scene may read from: POV-Ray's ``restricted`` file I/O, as its shipped
``povray.conf`` sets it.

A scene reads include files, images, height fields and fonts only from its own
folder, the working folder, the library paths (``+L``), POV-Ray's include and
example folders, the user's home, ``/tmp`` and the folders the user permits
with ``Read_Path=DIR``.  Anything else (``/etc/shadow``, ``/proc/self/environ``,
``../../secret``) is refused by name before it is opened, so no part of such a
file can reach a message or the picture.  Paths are compared after symbolic
links and ``..`` are resolved.
"""
from __future__ import annotations

import os

# povray.conf's read* folders besides the scene's own and the library paths.
_SHIPPED_READ_FOLDERS = ("/usr/share/doc/povray/examples", "/usr/share/povray-3.7", "/etc/povray",
                         "/tmp")


class ReadPolicy:
    """The folders (resolved) under which a scene may read files."""

    def __init__(self, folders, installed=()):
        home = os.path.expanduser("~")
        every = [*folders, *installed, os.getcwd(), *_SHIPPED_READ_FOLDERS, *([home] if home != "/" else [])]
        self.roots = tuple(dict.fromkeys(os.path.realpath(f) for f in every if f))
        # POV-Ray's installed include folders link their fonts to the system's: links there are
        # the installer's, so a path under them is judged as written (with '..' resolved)
        self.installed = tuple(os.path.normpath(os.path.abspath(f)) for f in installed)

    def allows(self, path: str) -> bool:
        real = os.path.realpath(path)
        written = os.path.normpath(os.path.abspath(path))
        return (any(_under(real, root) for root in self.roots)
                or any(_under(written, root) for root in self.installed))

    def refusal(self, path: str, what: str) -> str:
        """The message for a file outside the permitted folders."""
        folder = os.path.dirname(os.path.realpath(path)) or "/"
        return (f"reading the {what} '{path}' is not permitted: it is outside the scene's folder, "
                f"the library paths and the permitted folders (allow it with Read_Path={folder})")



def _under(path: str, root: str) -> bool:
    return path == root or path.startswith(root.rstrip(os.sep) + os.sep)
