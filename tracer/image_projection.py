"""Where a world point appears in the image, for every camera, found with the camera's own rays.

A camera makes a ray for every image point (``Camera.rays_through``, or a mesh
camera's ``MeshCamera.rays``); this module runs that map backwards by search
instead of writing each camera type's inverse a second time: a point is seen
at the image point whose ray passes through it.  The rays of a coarse grid of
image points give a start (the ray pointing closest to the point), and Gauss-
Newton steps on the pixel coordinates, each asking the camera for rays at
nearby image points, close in until the ray's direction is the direction to
the point.  A mesh camera's rays jump from face to face, so its answer is the
centre of the pixel whose ray points closest, within the angle between
neighbouring pixels' rays.

Focal blur and a camera ``normal`` are left out: the picture is drawn through
the camera type's pinhole rays.
"""
from __future__ import annotations

import numpy as np

GRID = 64                       # coarse start: at most GRID columns of image points (rows in proportion)
STEPS = 12                      # Gauss-Newton steps
DELTA = 1e-3                    # pixels: the finite-difference step of the Jacobian
SEEN = 1e-7                     # |unit(p - o) - d| at which the point is on the ray
CHUNK = 1 << 20                 # point-ray pairs compared at once


def camera_rays(camera, width: int, height: int, px, py):
    """Origins, unit directions (N, 3) and whether each is made (N,) of the camera's ray through image
    points (px, py) in pixel units (a mesh camera's first ray, POV-Ray's ``rays_per_pixel`` aside)."""
    if camera.mesh is not None:
        return camera.mesh.rays(width, height, np.ravel(px), np.ravel(py), 0)
    return camera.rays_through(width, height, px, py)


def image_points(camera, width: int, height: int, points) -> np.ndarray:
    """Where world points (N, 3) appear in a width x height image of ``camera``, in pixel units
    (the centre of pixel (i, j) is (i + 0.5, j + 0.5)); NaN where no ray of the camera meets them."""
    points = np.atleast_2d(np.asarray(points, float))
    if camera.mesh is not None:
        return _mesh_pixels(camera, width, height, points)
    cols = min(GRID, width)
    rows = max(1, round(cols * height / width))
    gx, gy = np.meshgrid((np.arange(cols) + 0.5) * width / cols - 0.5, (np.arange(rows) + 0.5) * height / rows - 0.5)
    start = _nearest(camera, width, height, gx.ravel(), gy.ravel(), points)
    return _refine(camera, width, height, points, start)


def _nearest(camera, width, height, gx, gy, points):
    """The image point (N, 2) of the grid (gx, gy) whose ray points closest to each point; NaN: none ahead."""
    o, d, made = camera_rays(camera, width, height, gx, gy)
    o, d, gx, gy = o[made], d[made], gx[made], gy[made]
    out = np.full((len(points), 2), np.nan)
    step = max(1, CHUNK // max(len(o), 1))      # points at a time: a (step, rays, 3) array stays small
    for lo in range(0, len(points), step):
        chunk = points[lo:lo + step]
        to = chunk[:, None, :] - o[None, :, :]
        dist = np.linalg.norm(to, axis=2)
        cos = np.einsum("pgk,gk->pg", to, d) / np.where(dist > 0, dist, 1.0)
        best = np.argmax(cos, axis=1)
        ahead = cos[np.arange(len(chunk)), best] > 0
        out[lo:lo + step] = np.where(ahead[:, None], np.stack([gx[best], gy[best]], axis=1), np.nan)
    return out


def _miss(camera, width, height, q, points):
    """unit(p - o) - d (N, 3) for the rays through pixel-space points q (N, 2); NaN where none is made."""
    o, d, made = camera_rays(camera, width, height, q[:, 0], q[:, 1])
    to = points - o
    length = np.linalg.norm(to, axis=1)
    e = to / np.where(length > 0, length, 1.0)[:, None] - d
    e[~made] = np.nan
    return e


def _refine(camera, width, height, points, q):
    """Gauss-Newton on the pixel coordinates q (N, 2) until each ray passes through its point."""
    q = q.copy()
    live = np.all(np.isfinite(q), axis=1)
    err = np.full(len(q), np.inf)
    for _ in range(STEPS):
        rows = np.nonzero(live)[0]
        if not len(rows):
            break
        p, at = points[rows], q[rows]
        e = _miss(camera, width, height, at, p)
        err[rows] = np.linalg.norm(e, axis=1)
        jac = np.stack([(_miss(camera, width, height, at + step, p) - _miss(camera, width, height, at - step, p))
                        / (2 * DELTA) for step in (np.array([DELTA, 0.0]), np.array([0.0, DELTA]))], axis=2)
        jtj = np.einsum("nki,nkj->nij", jac, jac)
        jte = np.einsum("nki,nk->ni", jac, e)
        ok = np.all(np.isfinite(jtj), axis=(1, 2)) & np.all(np.isfinite(jte), axis=1) \
            & (np.abs(np.linalg.det(np.where(np.isfinite(jtj), jtj, 0.0))) > 1e-300)
        step = np.zeros_like(at)
        if ok.any():
            step[ok] = np.linalg.solve(jtj[ok], -jte[ok][:, :, None])[:, :, 0]
        q[rows] = at + step
        live[rows[~ok | (err[rows] < 1e-13)]] = False
    final = np.all(np.isfinite(q), axis=1)
    if final.any():
        rows = np.nonzero(final)[0]
        err[rows] = np.linalg.norm(_miss(camera, width, height, q[rows], points[rows]), axis=1)
    q[~(err < SEEN)] = np.nan
    return q + 0.5


def _mesh_pixels(camera, width, height, points):
    """A mesh camera: the centre of the pixel whose ray points closest, if within a pixel's angle."""
    gx, gy = np.meshgrid(np.arange(width, dtype=float), np.arange(height, dtype=float))
    gx, gy = gx.ravel(), gy.ravel()
    q = _nearest(camera, width, height, gx, gy, points)
    o, d, made = camera_rays(camera, width, height, gx, gy)
    # the typical angle between neighbouring pixels' rays
    grid = d.reshape(height, width, 3)
    pair = made.reshape(height, width)[:, 1:] & made.reshape(height, width)[:, :-1]
    cos = np.clip(np.einsum("ijk,ijk->ij", grid[:, 1:], grid[:, :-1])[pair], -1.0, 1.0)
    spacing = float(np.median(np.arccos(cos))) if cos.size else np.pi
    out = np.full((len(points), 2), np.nan)
    ok = np.all(np.isfinite(q), axis=1)
    if ok.any():
        rows = np.nonzero(ok)[0]
        index = (q[rows, 1].astype(np.int64) * width + q[rows, 0].astype(np.int64))
        to = points[rows] - o[index]
        cos = np.einsum("ij,ij->i", to, d[index]) / np.maximum(np.linalg.norm(to, axis=1), 1e-300)
        near = np.arccos(np.clip(cos, -1.0, 1.0)) <= 1.5 * spacing
        out[rows[near]] = q[rows[near]] + 0.5
    return out
