"""Photon map files: POV-Ray 3.7's ``photons { load_file }`` format (its photonsortingtask.cpp).

A file is the surface photons, then the media photons, each as a 32-bit count followed by that many
20-byte records: the location (three single-precision floats), the RGBE colour (four bytes), the
kd-tree's split byte, the incoming direction's theta and phi (signed bytes) and a byte of padding
(little-endian, as POV-Ray writes them from memory on this machine).  Files saved by POV-Ray keep
its kd-tree's order, and povc writes its photons in that order too (``kd_order.py``), so that
POV-Ray can load povc's files; POV-Ray estimates a gather radius from photons picked by their
place in the file, walking the tree the file lays out, and so does povc (``kd_search.py``).
"""
from __future__ import annotations

import numpy as np

PHOTON = np.dtype([("point", "<f4", 3), ("rgbe", "u1", 4), ("info", "u1"), ("angles", "i1", 2), ("pad", "u1")])
assert PHOTON.itemsize == 20


class PhotonFileError(ValueError):
    """A photon map file that is not POV-Ray's format."""


def read_surface_photons(path):
    """(locations (N, 3), RGBE bytes (N, 4), theta and phi bytes (N, 2), split bytes (N,)) of the
    surface photons in the photon map file ``path``, and how many media photons follow them."""
    surface, media = read_photons(path)
    return (*surface, len(media[0]))


def read_photons(path):
    """The surface photons and the media photons of the photon map file ``path``: each (locations
    (N, 3), RGBE bytes (N, 4), theta and phi bytes (N, 2), kd-tree split bytes (N,)), in the
    file's order."""
    data = np.fromfile(path, np.uint8)
    surface, end = _records(data, 0, path, "surface")
    if end >= len(data):        # older files end here (POV-Ray reads both)
        return surface, _columns(np.zeros(0, PHOTON))
    return surface, _records(data, end, path, "media")[0]


def _records(data, at, path, kind):
    """(the photons of the count and records at byte ``at``, as columns; the byte after them)."""
    count, at = _count(data, at, path)
    end = at + count * PHOTON.itemsize
    if end > len(data):
        raise PhotonFileError(f"photon map file '{path}' ends inside its {count} {kind} photons")
    return _columns(data[at:end].view(PHOTON)), end


def _columns(photons):
    return (photons["point"].astype(np.float64), photons["rgbe"].copy(), photons["angles"].copy(),
            photons["info"].copy())


def _count(data, at, path):
    if at + 4 > len(data):
        raise PhotonFileError(f"photon map file '{path}' has no photon count")
    count = int(data[at:at + 4].view("<i4")[0])
    if count < 0:
        raise PhotonFileError(f"photon map file '{path}' has a negative photon count")
    return count, at + 4


def write_photons(path, surface, media=None) -> None:
    """Write the surface photons and the media photons (each: locations (N, 3), RGBE bytes (N, 4),
    theta and phi bytes (N, 2), and split bytes (N,), already in POV-Ray's kd-tree order:
    ``kd_order``; ``media`` None: none) to the photon map file ``path``."""
    with open(path, "wb") as f:
        for part in (surface, media):
            point, rgbe, angles, info = part if part is not None else (np.zeros((0, 3)), 0, 0, 0)
            photons = np.zeros(len(point), PHOTON)
            photons["point"] = np.asarray(point, np.float32)
            photons["rgbe"], photons["angles"], photons["info"] = rgbe, angles, info
            f.write(np.int32(len(point)).astype("<i4").tobytes())
            f.write(photons.tobytes())
