"""A banded still's finished bands kept on disk, so ``--resume`` does not trace them again.

``povc render big.pov -o big.png --cluster ...`` keeps each band that comes
back in ``big.png.bands/`` (one ``.npy`` of its float64 pixels, bit for
bit, and its stats) until the image is written, when the folder goes.  An
interrupted or failed run leaves it; ``--resume`` then takes the bands
whose job is the same -- the same scene files, options and
``--robust-isosurfaces`` (:func:`fingerprint`) -- and sends only the
others.  A folder of another job is emptied first.
"""
from __future__ import annotations

import hashlib
import json
import os
import shutil
from pathlib import Path

import numpy as np

from .bundle import SceneBundle

JOB_FILE = "job.json"


def fingerprint(bundle: SceneBundle, options, robust: bool) -> str:
    """What decides a band's pixels: the scene's files (names and bytes), its options, the
    robust isosurface search."""
    digest = hashlib.sha256()
    for name, data in (("scene", bundle.scene.encode()), *bundle.files):
        digest.update(f"{name}\0{len(data)}\0".encode())
        digest.update(data)
    digest.update(repr(options).encode())
    digest.update(b"robust" if robust else b"plain")
    return digest.hexdigest()


class BandStore:
    """The bands of one job kept in ``folder`` (``rows`` is the list of (first, last) rows)."""

    def __init__(self, folder: Path, job: str):
        self.folder, self.job = Path(folder), job

    def _name(self, first: int, last: int) -> Path:
        return self.folder / f"rows-{first}-{last}"

    def finished(self, rows, resume: bool) -> dict[int, tuple[np.ndarray, dict]]:
        """Band index -> (pixels, stats) of the bands kept from this job when ``resume``;
        the folder is made ready for this job either way (another job's bands go)."""
        kept = {}
        try:
            same = json.loads((self.folder / JOB_FILE).read_text()).get("job") == self.job
        except (OSError, ValueError):
            same = False
        if same and resume:
            for k, (first, last) in enumerate(rows):
                try:
                    pixels = np.load(self._name(first, last).with_suffix(".npy"),
                                     allow_pickle=False)
                    stats = json.loads(self._name(first, last).with_suffix(".json").read_text())
                except (OSError, ValueError):
                    continue
                kept[k] = pixels, stats
        else:
            shutil.rmtree(self.folder, ignore_errors=True)
        self.folder.mkdir(parents=True, exist_ok=True)
        self._replace(self.folder / JOB_FILE, json.dumps({"job": self.job}).encode())
        return kept

    def keep(self, first: int, last: int, pixels: np.ndarray, stats: dict) -> None:
        """One band that came back; its stats last (a band is kept only when both are there)."""
        name = self._name(first, last)
        part = name.with_suffix(".part.npy")
        np.save(part, pixels, allow_pickle=False)
        os.replace(part, name.with_suffix(".npy"))
        self._replace(name.with_suffix(".json"), json.dumps(stats).encode())

    def remove(self) -> None:
        """The image is written: the bands go."""
        shutil.rmtree(self.folder, ignore_errors=True)

    @staticmethod
    def _replace(path: Path, data: bytes) -> None:
        part = path.with_name(f".{path.name}.part")
        part.write_bytes(data)
        os.replace(part, path)
