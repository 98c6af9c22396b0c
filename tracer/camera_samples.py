"""The colours of pixels whose camera rays are made in numpy: focal blur, a camera ``normal``, mesh cameras.

The plain camera types' rays come from the compiled kernels
(``Camera.rays_through``); these cameras change or replace them, as POV-Ray's
CreateCameraRay does, in its order: the camera type's ray (or a mesh
camera's, ``tracer/mesh_camera.py``), then focal blur's eye on the aperture
(``tracer/focal_blur.py``), then the normal pattern, evaluated at the camera
type's coordinates of the image point (x0, y0, 0: u, v on perspective and
orthographic cameras, the angles of the bending types), tilting the direction.  POV-Ray takes several samples a
pixel for focal blur (its rounds, adaptive) and for a mesh camera's
``rays_per_pixel`` (averaged over the rays made).
"""
from __future__ import annotations

import numpy as np

from . import focal_blur
from .normals import perturb


def image_coordinates(width: int, height: int, px, py):
    """Image coordinates (u right, v up, in [-1/2, 1/2]) of pixel points (px, py) (pixel (i, j) spans
    [i, i+1) x [j, j+1)), as the camera kernels map them (``kernels/cameras.image_point``)."""
    return (np.asarray(px, float) + 0.5) / width - 0.5, 0.5 - (np.asarray(py, float) + 0.5) / height


def image_plane_rays(camera, d):
    """The perspective rays ``d`` (N, 3, unit) scaled to reach the image plane: direction + u right + v up."""
    normal = np.cross(camera.right, camera.up)
    return d * (np.dot(camera.direction, normal) / (d @ normal))[:, None]


def _along(d, v):
    """The components (N,) of the unit rays ``d`` along ``v``'s direction."""
    return d @ (v / np.linalg.norm(v))


def pinhole_rays(camera, d):
    """The camera type's rays ``d`` (N, 3, unit) at the length POV-Ray makes them before focal blur
    scales them to the focal distance, found from the unit rays: to the image plane (perspective),
    the direction itself (orthographic: POV-Ray's focal blur then starts every ray near the
    location), the direction's length (spherical: turns of it); the others are made of
    perpendicular camera vectors (``sdl/camera.py`` checks), unit ones but for panoramic's:
    unit (fisheye, omnimax, cylinder 3 and 4), sqrt(1 + h^2) with h along the cylinder's axis
    (cylinder 1 and 2), sqrt(1 + sin^2 x sin^2 y) (ultra_wide_angle: sin x, sin y its components
    along right and up), and cos a right + tan h up + sin a direction (panoramic)."""
    kind = "orthographic" if camera.orthographic else camera.kind
    if kind == "perspective":
        return image_plane_rays(camera, d)
    if kind == "orthographic":
        return np.broadcast_to(camera.direction, d.shape)
    if kind == "spherical":
        return d * np.linalg.norm(camera.direction)
    if kind in ("cylinder 1", "cylinder 2"):
        axis = _along(d, camera.up if kind == "cylinder 1" else camera.right)
        return d / np.sqrt(1.0 - axis * axis)[:, None]
    if kind == "ultra_wide_angle":
        k = (_along(d, camera.right) * _along(d, camera.up)) ** 2      # the root of k s^2 - s + 1 = 0 in [1, 2]
        return d * np.sqrt(2.0 / (1.0 + np.sqrt(np.maximum(1.0 - 4.0 * k, 0.0))))[:, None]
    if kind == "panoramic":
        across = (_along(d, camera.right) / np.linalg.norm(camera.right)) ** 2
        ahead = (_along(d, camera.direction) / np.linalg.norm(camera.direction)) ** 2
        return d / np.sqrt(across + ahead)[:, None]
    return d


def sample_rays(camera, width: int, height: int, sx, sy, number: int, generator: int):
    """Origins, unit directions (N, 3) and whether each is made (N,) of ray ``number`` of the pixel
    samples at image points (sx, sy) (pixel units)."""
    if camera.mesh is not None:             # focal blur moves none of its rays: only the samples' points
        o, d, made = camera.mesh.rays(width, height, sx, sy, number)
    else:
        o, d, made = camera.rays_through(width, height, sx, sy)
        if camera.focal_blur is not None:
            o, d = focal_blur.deflected(camera.focal_blur, camera, sx, sy, number, pinhole_rays(camera, d))
    if camera.normal is not None:
        pattern = camera.normal
        if camera.mesh is not None:
            point = np.zeros((len(o), 3))       # POV-Ray's normal sees the image point (0, 0) here
        else:
            point = camera.normal_points(width, height, sx, sy)
        d = perturb(pattern, pattern.transform, d, pattern.transform.inverse_point(point), generator)
    return o, d, made


def pixel_colors(camera, width: int, height: int, px, py, trace, generator: int = 2) -> np.ndarray:
    """Colour and transmittance (N, 4) of pixel points (px, py) (pixel units); ``trace(o, d)`` gives the
    colour and transmittance (K, 4) seen along rays; ``generator`` is the scene's noise generator."""
    px, py = np.ravel(np.asarray(px, float)), np.ravel(np.asarray(py, float))

    def samples(sx, sy, number, rows=None):
        o, d, made = sample_rays(camera, width, height, sx, sy, number, generator)
        return trace(o, d), made

    if camera.focal_blur is not None:
        return focal_blur.pixel_colors(camera.focal_blur, px, py, samples)
    rays = camera.mesh.rays_per_pixel if camera.mesh is not None else 1
    total, made_count = np.zeros((len(px), 4)), np.zeros(len(px))
    for number in range(rays):
        color, made = samples(px, py, number)
        total[made] += color[made]
        made_count += made
    out = total / np.maximum(made_count, 1)[:, None]
    out[made_count == 0] = (0.0, 0.0, 0.0, 1.0)      # no ray: black and transparent
    return out
