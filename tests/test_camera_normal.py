"""A camera ``normal { }`` on every camera type: POV-Ray evaluates the pattern at (x0, y0, 0), the two
numbers its CreateCameraRay left for the type (u, v on perspective and orthographic cameras, the
angles or the distance along the axis on the others), worked out here by hand for chosen pixels;
and a scene per bending type against POV-Ray at 160x120."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from compare.metrics import difference_metrics
from tracer.camera import Camera

HERE = Path(__file__).parent / "data"
SCENES = HERE / "camera_normals"
LIBRARY = HERE / "cameras"          # their _scene.inc


def square(kind, **kw) -> Camera:
    """A camera at the origin with unit right x, direction z and up y (or the ``up`` given)."""
    up = kw.pop("up", (0, 1, 0))
    return Camera(np.zeros(3), np.array([0.0, 0, 1]), np.array(up, float), np.array([1.0, 0, 0]), kind=kind, **kw)


def point(camera: Camera, u: float, v: float, size: int = 100):
    """The camera normal's point for the ray through image point (u, v) in [-1/2, 1/2]."""
    px, py = (u + 0.5) * size - 0.5, (0.5 - v) * size - 0.5
    return camera.normal_points(size, size, [px], [py])[0]


R = math.radians
FAR = math.pi - math.asin(0.2 / math.hypot(0.5, 0.2))     # fisheye's phi of (-0.5, 0.2), left of the centre


@pytest.mark.parametrize("kind, kw, u, v, expected", [
    ("perspective", {}, 0.25, -0.1, (0.25, -0.1)),
    ("orthographic", {}, 0.25, -0.1, (0.25, -0.1)),
    # fisheye, omnimax: (phi, theta): the polar angle (asin's, so up to 3pi/2) and the angle off the direction
    ("fisheye", {"angle": 180}, 0.25, 0.0, (0.0, math.pi / 4)),
    ("fisheye", {"angle": 180}, -0.25, 0.1, (FAR, math.hypot(0.5, 0.2) * math.pi / 2)),
    ("omnimax", {}, 0.25, 0.0, (0.0, 0.70185888)),
    # panoramic: the angle across from the right vector, the height angle
    ("panoramic", {}, 0.25, 0.1, (0.25 * math.pi, 0.1 * math.pi)),
    # ultra_wide_angle: the angles across and up (up scaled by |up| / |right|)
    ("ultra_wide_angle", {"angle": 120, "up": (0, 2, 0)}, 0.25, 0.1, (0.25 * R(120), 0.1 * R(120) * 2)),
    # cylinders: 1 and 3 (axis up): the turn, the height; 2 and 4 (axis right): the distance across, the turn
    ("cylinder 1", {"angle": 180, "up": (0, 2, 0)}, 0.25, 0.1, (0.25 * math.pi, 0.2)),
    ("cylinder 3", {"angle": 180, "up": (0, 2, 0)}, 0.25, 0.1, (0.25 * math.pi, 0.2)),
    ("cylinder 2", {"angle": 90, "up": (0, 2, 0)}, 0.25, 0.1, (0.25, 0.1 * math.pi / 2)),
    ("cylinder 4", {"angle": 90, "up": (0, 2, 0)}, 0.25, 0.1, (0.25, 0.1 * math.pi / 2)),
    # spherical: the angles across and up
    ("spherical", {"h_angle": 300, "v_angle": 160}, 0.25, 0.1, (0.25 * R(300), 0.1 * R(160))),
])
def test_the_normal_is_evaluated_at_the_types_coordinates(kind, kw, u, v, expected):
    np.testing.assert_allclose(point(square(kind, **kw), u, v), (*expected, 0.0), atol=1e-12)


@pytest.mark.parametrize("name", sorted(p.stem for p in SCENES.glob("*.pov")))
def test_camera_normal_scene_matches_povray_at_160x120(render_both, name):
    reference, ours = render_both(SCENES / f"{name}.pov", 160, 120, library_paths=(LIBRARY,))
    m = difference_metrics(reference, ours)
    print(f"camera normal on {name} at 160x120:", m)
    assert m["pct_within_2_255"] >= 99.5, m
    assert reference.std() > 10
