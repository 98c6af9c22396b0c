"""Photon map files: POV-Ray 3.7's ``photons { load_file }`` format (its photonsortingtask.cpp).

A file is the surface photons, then the media photons, each as a 32-bit count followed by that many
20-byte records: the location (three single-precision floats), the RGBE colour (four bytes), the
kd-tree's split byte, the incoming direction's theta and phi (signed bytes) and a byte of padding
(little-endian, as POV-Ray writes them from memory on this machine).  Files saved by POV-Ray keep
its kd-tree's order, and povc writes its photons in that order too (``kd_order.py``), so that
POV-Ray can load povc's files; povc builds its own tree over the photons it reads.
"""
from __future__ import annotations

import numpy as np

PHOTON = np.dtype([("point", "<f4", 3), ("rgbe", "u1", 4), ("info", "u1"), ("angles", "i1", 2), ("pad", "u1")])
assert PHOTON.itemsize == 20


class PhotonFileError(ValueError):
    """A photon map file that is not POV-Ray's format."""


def read_surface_photons(path):
    """(locations (N, 3), RGBE bytes (N, 4), theta and phi bytes (N, 2)) of the surface photons in
    the photon map file ``path``, and how many media photons follow them."""
    data = np.fromfile(path, np.uint8)
    count, at = _count(data, 0, path)
    end = at + count * PHOTON.itemsize
    if end > len(data):
        raise PhotonFileError(f"photon map file '{path}' ends inside its {count} surface photons")
    photons = data[at:end].view(PHOTON)
    media = _count(data, end, path)[0] if end < len(data) else 0   # older files end here (POV-Ray reads both)
    return photons["point"].astype(np.float64), photons["rgbe"].copy(), photons["angles"].copy(), media


def _count(data, at, path):
    if at + 4 > len(data):
        raise PhotonFileError(f"photon map file '{path}' has no photon count")
    count = int(data[at:at + 4].view("<i4")[0])
    if count < 0:
        raise PhotonFileError(f"photon map file '{path}' has a negative photon count")
    return count, at + 4


def write_photons(path, point, rgbe, angles, info) -> None:
    """Write photons (locations (N, 3), RGBE bytes (N, 4), theta and phi bytes (N, 2)), already in
    POV-Ray's kd-tree order with its split bytes ``info`` (``kd_order``), to the photon map file
    ``path``, with no media photons."""
    photons = np.zeros(len(point), PHOTON)
    photons["point"] = np.asarray(point, np.float32)
    photons["rgbe"], photons["angles"], photons["info"] = rgbe, angles, info
    with open(path, "wb") as f:
        f.write(np.int32(len(point)).astype("<i4").tobytes())
        f.write(photons.tobytes())
        f.write(np.int32(0).astype("<i4").tobytes())
