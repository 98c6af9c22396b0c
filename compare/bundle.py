"""A scene and the files it reads, packed to travel to a machine that has not got them.

Cluster workers may not share the submitting machine's filesystem, so a
unit of work carries its scene: the ``.pov`` file and every include, image,
font or data file :mod:`compare.depends` finds in the scene's folder and
its ``+L`` folders, as bytes under relative names.  POV-Ray's own include
folder is not packed (every worker has POV-Ray installed), nor are files a
scene names by absolute path (they need a shared filesystem).

On the worker :func:`unpacked` writes the files into a fresh temporary
folder -- names are checked to stay inside it -- and says where the scene
and its library folders landed; :meth:`Unpacked.restore` turns the
worker's paths in a message (``FILE:LINE:COL: ...``) back into the
submitting machine's.  Nothing is unpickled from disk: the bytes travel in
the cluster engine's own messages.
"""
from __future__ import annotations

import contextlib
import shutil
import tempfile
from dataclasses import dataclass, replace
from pathlib import Path, PurePosixPath

from .depends import referenced_files
from .options import RenderOptions
from .povray import include_dir

# The most a scene's files may weigh, packed (a larger scene needs a shared filesystem).
MAX_BYTES = 512 * 1024 * 1024


class BundleError(ValueError):
    """A scene's files cannot travel (too big, or a name that would leave its folder)."""


@dataclass(frozen=True)
class SceneBundle:
    """A scene's files: ``files`` maps ``"<root k>/relative/name"`` to bytes.

    Root 0 is the scene's folder, root k the k-th ``+L`` folder; ``roots``
    are those folders on the submitting machine, ``scene`` the scene's name
    under root 0.
    """

    scene: str
    roots: tuple[str, ...]
    files: tuple[tuple[str, bytes], ...]

    @property
    def size(self) -> int:
        return sum(len(data) for _, data in self.files)


def _system_dirs() -> list[Path]:
    found = include_dir()
    return [found] if found else []


def pack(scene, options: RenderOptions) -> SceneBundle:
    """Pack ``scene`` with every file it references under its folder and ``options``' +L folders."""
    scene = Path(scene).resolve()
    roots = [scene.parent, *(Path(p).resolve() for p in options.library_paths)]
    system = _system_dirs()
    found = referenced_files(scene, [*roots, *system], system_dirs=system)
    files, total = {}, 0
    for path in found.values():
        if path is None:
            continue
        for k, root in enumerate(roots):
            if path.is_relative_to(root):
                name = f"{k}/{path.relative_to(root).as_posix()}"
                if name not in files:
                    data = path.read_bytes()
                    total += len(data)
                    if total > MAX_BYTES:
                        raise BundleError(f"{scene}: its files weigh more than {MAX_BYTES >> 20} MiB; "
                                          "render it where they are (--jobs)")
                    files[name] = data
                break
    return SceneBundle(scene=scene.name, roots=tuple(str(r) for r in roots),
                       files=tuple(sorted(files.items())))


@dataclass(frozen=True)
class Unpacked:
    """Where a bundle landed on this machine."""

    scene: Path
    roots: tuple[Path, ...]
    bundle: SceneBundle

    def options(self, options: RenderOptions) -> RenderOptions:
        """``options`` with their +L folders moved to where the bundle put them."""
        return replace(options, library_paths=tuple(str(r) for r in self.roots[1:]))

    def restore(self, text: str) -> str:
        """``text`` with this machine's folders named as on the submitting machine."""
        if not isinstance(text, str):
            return text
        # the longest first: a library folder may lie inside the scene's folder
        for here, there in sorted(zip(self.roots, self.bundle.roots), key=lambda p: -len(str(p[0]))):
            text = text.replace(str(here), there)
        return text


def _safe_name(name: str) -> PurePosixPath:
    path = PurePosixPath(name)
    if path.is_absolute() or ".." in path.parts or len(path.parts) < 2 or not path.parts[0].isdigit():
        raise BundleError(f"a packed file name leaves its folder: {name!r}")
    return path


@contextlib.contextmanager
def unpacked(bundle: SceneBundle):
    """Write ``bundle`` into a temporary folder for the duration of the block; yields :class:`Unpacked`."""
    top = Path(tempfile.mkdtemp(prefix="povc-bundle-"))
    try:
        roots = tuple(top / str(k) for k in range(len(bundle.roots)))
        for root in roots:
            root.mkdir()
        for name, data in bundle.files:
            path = _safe_name(name)
            k = int(path.parts[0])
            if k >= len(roots):
                raise BundleError(f"a packed file names no folder of the bundle: {name!r}")
            target = roots[k].joinpath(*path.parts[1:])
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_bytes(data)
        yield Unpacked(roots[0] / bundle.scene, roots, bundle)
    finally:
        shutil.rmtree(top, ignore_errors=True)
