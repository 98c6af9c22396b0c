"""Arrays of rays whose rows remember which primary ray they are, through a shape's own search.

A shape's batched search takes rays as (N, 3) arrays and compacts them as it
goes (``o[rows]``, ``o + t[:, None] * d``), then evaluates its function (or
iterates its fractal) at points made of those rows.  To say which pixel each
evaluated point belongs to, whatever the camera, ``tagged`` gives the rays a
``ray`` index per row that row selection and row-wise arithmetic carry along,
so a listener on the shape's function reads, for every point it is given, the
primary ray it lies on: nothing about the search changes, and no camera has to
be inverted.

Only arrays derived row for row from the tagged rays carry meaningful tags;
``ray_of`` refuses points whose tags do not match them one to one rather than
guess.
"""
from __future__ import annotations

import numpy as np


class RayRows(np.ndarray):
    """An ndarray whose first axis is rays, each row tagged with its primary ray's index (``ray``)."""

    ray: np.ndarray | None

    def __array_finalize__(self, source):
        self.ray = getattr(source, "ray", None)

    def __getitem__(self, key):
        out = super().__getitem__(key)
        if isinstance(out, RayRows) and self.ray is not None:
            rows = key[0] if isinstance(key, tuple) else key
            if rows is Ellipsis:
                rows = slice(None)
            out.ray = self.ray[rows]
        return out


def tagged(rays, index=None) -> RayRows:
    """``rays`` (N, ...) as RayRows, row i tagged ``index[i]`` (default i)."""
    out = np.array(rays, dtype=np.float64).view(RayRows)
    out.ray = np.arange(len(out)) if index is None else np.asarray(index, np.int64)
    return out


def ray_of(points) -> np.ndarray:
    """The primary ray index (N,) of each row of ``points`` made from tagged rays."""
    tags = getattr(points, "ray", None)
    if tags is None or np.ndim(tags) != 1 or len(tags) != len(points):
        raise ValueError("these points were not made row for row from tagged rays")
    return np.asarray(tags, np.int64)


def plain(a) -> np.ndarray:
    """The same numbers as a plain ndarray (what compiled code and the function evaluators take)."""
    return np.asarray(a).view(np.ndarray)
