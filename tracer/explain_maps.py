"""One quantity over the whole frame, from the tracer's own work on every primary ray.

* ``depth``: the distance to the closest hit (the integrator's ``closest_hit``, as a render finds it);
* ``normals``: at isosurface hits, the angle in degrees between the normal by forward differences
  (POV-Ray's) and the exact gradient, from the shape's own ``gradient``;
* ``steps``: how many times each pixel's isosurface searches evaluated the function;
* ``gradient``: the largest slope |h(b) - h(a)| / (|D| (b - a)) of the pieces each pixel's searches
  looked at, as the search measures it against max_gradient (where it exceeds max_gradient the
  search may have stepped over a root: holes; robust isosurfaces do not use the bound and are left out);
* ``iterations``: how many fractal iterations each pixel's julia search ran (the escape steps of
  every point it iterated, summed), counted by the fractal's own search kernel.

``steps``, ``gradient`` and ``iterations`` run each shape's real search on all the primary rays at once, with
listeners on its function and its bookkeeping (``tracer/explain_search.py``); the rays are
``tracer/ray_tags.py`` arrays, so every evaluated point and every piece names its pixel, whatever the
camera.  The primary rays are the camera's own (``tracer/image_projection.camera_rays``: a mesh
camera's first ray; focal blur and a camera normal left out).
"""
from __future__ import annotations

import multiprocessing
from dataclasses import dataclass

import numpy as np

from . import integrator
from .explain_search import UNSEARCHED, Listener, searching
from .image_projection import camera_rays
from .prepared_scene import PreparedScene
from .ray_tags import ray_of, tagged
from .scheduler import default_workers
from .shapes.isosurface import Isosurface
from .shapes.julia import JuliaFractal
from .tolerances import MAX_DISTANCE
from .transform import IDENTITY

BATCH = 4096                   # rays per numpy search: small enough for its arrays to stay in cache

MAPS = {"depth": "distance to the closest hit (t)",
        "normals": "forward differences vs exact gradient (degrees)",
        "steps": "isosurface function evaluations per pixel",
        "gradient": "largest slope met by the isosurface search",
        "iterations": "julia fractal iterations per pixel"}


@dataclass
class FrameMap:
    kind: str
    values: np.ndarray         # (height, width), NaN where the quantity does not apply
    label: str
    limits: list               # per isosurface: (its origin, its max_gradient), for the colour bar


def placements(objects, kind=Isosurface):
    """Every (shape of type ``kind``, its object-to-world transform) of the scene tree, instances included."""
    out = []

    def visit(node, outer):
        world = node.transform.then(outer) if node.transform is not IDENTITY else outer
        if isinstance(node, kind):
            out.append((node, world))
        for child in node.children():
            visit(child, world)

    for obj in objects:
        visit(obj, IDENTITY)
    return out


def frame_map(scene, width: int, height: int, kind: str) -> FrameMap:
    """The map ``kind`` (a key of MAPS) of a width x height frame."""
    if kind not in MAPS:
        raise ValueError(f"no map {kind!r} (maps: {', '.join(MAPS)})")
    ps = PreparedScene(scene)
    px, py = np.meshgrid(np.arange(width, dtype=float), np.arange(height, dtype=float))
    o, d, traced = camera_rays(scene.camera, width, height, px.ravel(), py.ravel())
    values = np.full(width * height, np.nan)
    isos = placements(scene.objects)
    limits = [(iso.origin, iso.max_gradient) for iso, _ in isos if not iso.robust]
    if kind in ("depth", "normals"):
        hit = integrator.closest_hit(ps, o, d, ps.min_hit, MAX_DISTANCE)
        found = hit.found & traced
        if kind == "depth":
            values[found] = hit.t[found]
        else:
            _normal_angles(isos, hit, o, d, found, values)
    elif kind == "iterations":
        _iteration_map(placements(scene.objects, JuliaFractal), o, d, traced, values)
    else:
        _search_maps(isos, o, d, traced, kind, values)
    return FrameMap(kind, values.reshape(height, width), MAPS[kind], limits)


def _normal_angles(isos, hit, o, d, found, values):
    points = o + np.where(found, hit.t, 0.0)[:, None] * d
    for iso, world in isos:
        rows = np.nonzero(found & (hit.leaf == iso.leaf_id))[0]
        if not len(rows):
            continue
        local = world.inverse_point(points[rows])
        # an instanced isosurface: the placement whose container holds the point
        lo, hi = iso.local_bounds()
        span = np.max(hi - lo)
        inside = np.all((local >= lo - 1e-6 * span) & (local <= hi + 1e-6 * span), axis=1)
        rows, local = rows[inside], local[inside]
        if not len(rows):
            continue
        method = iso.normal_method
        try:
            iso.normal_method = "forward"
            a = iso.gradient(local)
            iso.normal_method = "exact"
            b = iso.gradient(local)
        finally:
            iso.normal_method = method
        a = a / np.linalg.norm(a, axis=1, keepdims=True)
        b = b / np.linalg.norm(b, axis=1, keepdims=True)
        cos = np.clip(np.einsum("ij,ij->i", a, b), -1.0, 1.0)
        values[rows] = np.degrees(np.arccos(cos))


def _object_rays(world, o, d, traced):
    """The traced primary rays in a placement's object space, each row tagged with its pixel."""
    pixels = np.nonzero(traced)[0]
    return tagged(world.inverse_point(o[pixels]), pixels), tagged(world.inverse_vector(d[pixels]), pixels)


def _iteration_map(fractals, o, d, traced, values):
    total = np.zeros(len(o))
    for julia, world in fractals:
        lo, ld = _object_rays(world, o, d, traced)
        batches = [slice(a, a + BATCH) for a in range(0, len(lo), BATCH)]
        _JOB.update(julia=julia, lo=lo, ld=ld, size=len(o))
        try:
            workers = default_workers(int(traced.sum()))
            if workers > 1 and len(batches) > 1:
                # forked workers, as a render of this size has: each inherits the shape and the rays
                with multiprocessing.get_context("fork").Pool(workers) as pool:
                    for pixels, counts in pool.imap_unordered(_iterations_run, batches):
                        total[pixels] += counts
            else:
                for batch in batches:
                    pixels, counts = _iterations_run(batch)
                    total[pixels] += counts
        finally:
            _JOB.clear()
    values[total > 0] = total[total > 0]


_JOB = {}                      # the julia map's shape and tagged rays, for its forked workers


def _iterations_run(batch):
    """The iterations the julia search ran for each ray of one batch (the fractal's own kernel
    counts them): (pixels, counts)."""
    julia, lo, ld = _JOB["julia"], _JOB["lo"][batch], _JOB["ld"][batch]
    return ray_of(lo), julia.search_iterations(lo, ld).astype(np.float64)


class _PerPixel(Listener):
    """Evaluations and the steepest slope of the pieces looked at, per pixel."""

    def __init__(self, n):
        self.count = np.zeros(n)
        self.slope = np.full(n, -np.inf)

    def values(self, ray, points, value):
        np.add.at(self.count, ray, 1)

    def pieces(self, ray, search, piece, fate, length):
        with np.errstate(divide="ignore", invalid="ignore"):
            slope = np.abs(piece[:, 3] - piece[:, 1]) / (length * piece[:, 4])
        seen = (fate != UNSEARCHED) & np.isfinite(slope)
        np.maximum.at(self.slope, ray[seen], slope[seen])


def _search_maps(isos, o, d, traced, kind, values):
    heard = _PerPixel(len(o))
    for iso, world in isos:
        if kind == "gradient" and iso.robust:
            continue
        with searching(iso, heard):
            iso.crossings(*_object_rays(world, o, d, traced))
    if kind == "steps":
        met = heard.count > 0
        values[met] = heard.count[met]
    else:
        met = np.isfinite(heard.slope)
        values[met] = heard.slope[met]
