"""One quantity over the whole frame, from the tracer's own work on every primary ray.

* ``depth``: the distance to the closest hit (the integrator's ``closest_hit``, as a render finds it);
* ``normals``: at isosurface hits, the angle in degrees between the normal by forward differences
  (POV-Ray's) and the exact gradient, from the shape's own ``gradient``;
* ``steps``: how many times each pixel's isosurface searches evaluated the function;
* ``gradient``: the largest slope between consecutive evaluations of each pixel's searches
  (where it exceeds max_gradient the search may have stepped over a root: holes);
* ``iterations``: how many fractal iterations each pixel's julia search ran (the escape steps of
  every point it iterated, summed), from the search's numpy twin, which the shape keeps beside the
  compiled one.

``steps``, ``gradient`` and ``iterations`` run each shape's real search on all the primary rays at once, with
a listener on its function; each evaluated point is given back to its pixel by projecting it into
the image (so they need a perspective or orthographic camera).
"""
from __future__ import annotations

from dataclasses import dataclass

import types

import numpy as np

from . import integrator
from .explain_tree import image_points
from .prepared_scene import PreparedScene
from .shapes import julia as julia_module
from .shapes.isosurface import Isosurface
from .shapes.julia import JuliaFractal
from .tolerances import MAX_DISTANCE
from .transform import IDENTITY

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
    o, d, traced = scene.camera.primary_rays(width, height)
    values = np.full(width * height, np.nan)
    isos = placements(scene.objects)
    limits = [(iso.origin, iso.max_gradient) for iso, _ in isos]
    if kind in ("depth", "normals"):
        hit = integrator.closest_hit(ps, o, d, ps.min_hit, MAX_DISTANCE)
        found = hit.found & traced
        if kind == "depth":
            values[found] = hit.t[found]
        else:
            _normal_angles(isos, hit, o, d, found, values)
    else:
        kinematic = "orthographic" if scene.camera.orthographic else scene.camera.kind
        if kinematic not in ("perspective", "orthographic"):
            raise ValueError(f"--map {kind} needs a perspective or orthographic camera (this one is {kinematic})")
        if kind == "iterations":
            _iteration_map(placements(scene.objects, JuliaFractal), scene.camera, width, height, o, d, values)
        else:
            _search_maps(isos, scene.camera, width, height, o, d, kind, values)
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


def _pixels(camera, width, height, world, p):
    """The pixel (row-major index) each object-space point on a primary ray lies on; -1 where none."""
    pix = image_points(camera, width, height, world.point(p))
    ok = np.all(np.isfinite(pix), axis=1)
    col = np.clip(np.floor(np.where(ok, pix[:, 0], 0)).astype(np.int64), 0, width - 1)
    row = np.clip(np.floor(np.where(ok, pix[:, 1], 0)).astype(np.int64), 0, height - 1)
    return np.where(ok, row * width + col, -1)


def _iteration_map(fractals, camera, width, height, o, d, values):
    total = np.zeros(width * height)
    for julia, world in fractals:
        lo, ld = world.inverse_point(o), world.inverse_vector(d)
        points, steps = [], []
        own = julia._iterate

        def listening(p, stack, direction=None, own=own):
            inside, step, norm = own(p, stack, direction)
            points.append(np.array(p, float))
            steps.append(np.minimum(step, julia.iterations))
            return inside, step, norm

        module_compiled = julia_module.compiled
        julia_module.compiled = types.SimpleNamespace(load=lambda: None)    # the numpy twin, this once
        julia._iterate = listening
        try:
            julia.crossings(lo, ld)
        finally:
            julia_module.compiled = module_compiled
            del julia._iterate
        if points:
            ray = _pixels(camera, width, height, world, np.concatenate(points))
            ok = ray >= 0
            np.add.at(total, ray[ok], np.concatenate(steps)[ok])
    values[total > 0] = total[total > 0]


def _search_maps(isos, camera, width, height, o, d, kind, values):
    count = np.zeros(width * height)
    slope = np.full(width * height, np.nan)
    for iso, world in isos:
        lo, ld = world.inverse_point(o), world.inverse_vector(d)
        evaluated = []
        own = iso.f

        def listening(p, own=own, evaluated=evaluated):
            evaluated.append(np.array(p, float))
            return own(p)

        iso.f = listening
        before = iso.gradient_found
        try:
            iso.crossings(lo, ld)
        finally:
            del iso.f
            iso.gradient_found = before
        if not evaluated:
            continue
        p = np.concatenate(evaluated)
        ray = _pixels(camera, width, height, world, p)
        ok = ray >= 0
        ray, p = ray[ok], p[ok]
        np.add.at(count, ray, 1)
        if kind == "gradient":
            f = iso.f(p) - iso.threshold
            length = np.linalg.norm(ld[ray], axis=1)
            t = np.einsum("ij,ij->i", p - lo[ray], ld[ray]) / length ** 2
            order = np.lexsort((t, ray))
            ray, t, f, length = ray[order], t[order], f[order], length[order]
            same = (ray[1:] == ray[:-1]) & (t[1:] - t[:-1] > 0)
            with np.errstate(divide="ignore", invalid="ignore"):
                s = np.abs(f[1:] - f[:-1]) / (length[1:] * (t[1:] - t[:-1]))
            r, s = ray[1:][same], s[same]
            best = np.full(width * height, -np.inf)
            np.maximum.at(best, r, s)
            met = np.isfinite(best)
            slope[met] = np.fmax(slope[met], best[met])
    if kind == "steps":
        values[count > 0] = count[count > 0]
    else:
        values[:] = slope
