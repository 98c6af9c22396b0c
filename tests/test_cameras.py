"""Every POV-Ray 3.7 camera type: rays for chosen pixels worked out by hand, the SDL's
rules and refusals, and one small scene per type against POV-Ray at 320x240."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from compare.metrics import difference_metrics
from sdl import SceneError, load_scene, parse_text
from tracer import render
from tracer.camera import Camera

SCENES = Path(__file__).parent / "data" / "cameras"
S = math.sqrt(0.5)


def ray(camera: Camera, u: float, v: float, size: int = 100):
    """(origin, unit direction, traced) of the ray through image point (u, v) in [-1/2, 1/2]."""
    px, py = (u + 0.5) * size - 0.5, (0.5 - v) * size - 0.5
    o, d, traced = camera.rays_through(size, size, [px], [py])
    return o[0], d[0], bool(traced[0])


def square(kind, **kw) -> Camera:
    """A camera at <1, 2, 3> with unit right x, up y, direction z (up 2 long where asked)."""
    up = kw.pop("up", (0, 1, 0))
    return Camera(np.array([1.0, 2, 3]), np.array([0.0, 0, 1]), np.array(up, float), np.array([1.0, 0, 0]),
                  kind=kind, **kw)


@pytest.mark.parametrize("kind, kw, u, v, origin, direction", [
    ("perspective", {}, 0.25, -0.5, (1, 2, 3), (0.25, -0.5, 1)),
    ("orthographic", {}, 0.25, -0.5, (1.25, 1.5, 3), (0, 0, 1)),
    # fisheye: the radius in the image is the angle off the direction (180 degrees across)
    ("fisheye", {"angle": 180}, 0.25, 0.0, (1, 2, 3), (S, 0, S)),
    ("fisheye", {"angle": 180}, 0.0, -0.5, (1, 2, 3), (0, -1, 0)),
    ("fisheye", {"angle": 90}, 0.0, 0.5, (1, 2, 3), (0, S, S)),
    # ultra_wide_angle: the angles across and up, sine of each and product of cosines
    ("ultra_wide_angle", {"angle": 180}, 0.5, 0.0, (1, 2, 3), (1, 0, 0)),
    ("ultra_wide_angle", {"angle": 180}, 0.25, 0.25, (1, 2, 3), (S, S, 0.5)),
    # panoramic: half a turn across (right at the right edge), the tangent of the height up
    ("panoramic", {}, 0.0, 0.0, (1, 2, 3), (0, 0, 1)),
    ("panoramic", {}, 0.5, 0.0, (1, 2, 3), (1, 0, 0)),
    ("panoramic", {}, -0.5, 0.0, (1, 2, 3), (-1, 0, 0)),
    ("panoramic", {}, 0.0, 0.25, (1, 2, 3), (0, 1, 1)),
    # cylinders: 1 and 3 turn about up, 2 and 4 about right; 3 and 4 move the origin along the axis
    ("cylinder 1", {"angle": 180, "up": (0, 2, 0)}, 0.5, 0.25, (1, 2, 3), (1, 0.5, 0)),
    ("cylinder 3", {"angle": 180, "up": (0, 2, 0)}, 0.5, 0.25, (1, 2.5, 3), (1, 0, 0)),
    ("cylinder 2", {"angle": 180}, 0.25, 0.5, (1, 2, 3), (0.25, 1, 0)),
    ("cylinder 4", {"angle": 180}, 0.25, 0.5, (1.25, 2, 3), (0, 1, 0)),
    ("cylinder 2", {"angle": 90}, 0.0, 0.25, (1, 2, 3), (0, math.sin(math.pi / 8), math.cos(math.pi / 8))),
    # spherical: turned up about right, then across about up
    ("spherical", {}, 0.25, 0.0, (1, 2, 3), (1, 0, 0)),
    ("spherical", {}, 0.0, 0.25, (1, 2, 3), (0, S, S)),
    ("spherical", {}, 0.5, 0.0, (1, 2, 3), (0, 0, -1)),
    ("spherical", {"h_angle": 90, "v_angle": 90}, 0.5, 0.0, (1, 2, 3), (S, 0, S)),
    # omnimax (square frame): its lens polynomial in the radius
    ("omnimax", {}, 0.0, 0.0, (1, 2, 3), (0, 0, 1)),
    ("omnimax", {}, 0.25, 0.0, (1, 2, 3), (math.sin(0.70185888), 0, math.cos(0.70185888))),
])
def test_ray_direction_for_a_pixel(kind, kw, u, v, origin, direction):
    o, d, traced = ray(square(kind, **kw), u, v)
    assert traced
    np.testing.assert_allclose(o, origin, atol=1e-12)
    np.testing.assert_allclose(d, np.asarray(direction) / np.linalg.norm(direction), atol=1e-7)


@pytest.mark.parametrize("kind, u, v", [
    ("fisheye", 0.45, 0.45),        # outside the circle
    ("omnimax", 0.45, 0.45),
    ("omnimax", 0.0, -0.5),         # below the frame's 45-degree cut
])
def test_no_ray_outside_the_lens(kind, u, v):
    assert not ray(square(kind, angle=180), u, v)[2]


@pytest.mark.parametrize("kernels", ["", "hits"])      # the whole-path kernel, the numpy stages
def test_fisheye_corner_renders_black(monkeypatch, kernels):
    monkeypatch.setenv("POVC_KERNELS", kernels)
    scene = load_scene(SCENES / "fisheye.pov", width=40, height=30)
    image, _ = render(scene, 40, 30, workers=1)
    assert np.all(image[0, 0, :3] == 0) and image[15, 20, :3].max() > 0


# ------------------------------------------------------------------------ the SDL
def test_camera_types_and_angles_from_sdl():
    cam = parse_text("camera { spherical angle 300 location <0, 1, -2> }").camera
    assert (cam.kind, cam.h_angle, cam.v_angle) == ("spherical", 300, 150)
    cam = parse_text("camera { spherical angle 300, 160 }").camera
    assert (cam.h_angle, cam.v_angle) == (300, 160)
    cam = parse_text("camera { fisheye angle 200 look_at <0, 0, 5> }").camera
    assert (cam.kind, cam.angle) == ("fisheye", 200)
    assert np.allclose(cam.direction, (0, 0, 1))       # angle leaves a fisheye's direction alone
    cam = parse_text("camera { cylinder 3 rotate 90*y }").camera
    assert cam.kind == "cylinder 3" and np.allclose(cam.direction, (1, 0, 0))
    assert parse_text("camera { ultra_wide_angle }").camera.angle == 90     # POV-Ray's default
    assert parse_text("camera { panoramic aperture 0.5 focal_point 1 }").camera.kind == "panoramic"


@pytest.mark.parametrize("text, message", [
    ("camera {\n  cylinder 5 }", "t.pov:2:3: Invalid cylinder camera type, valid are types 1 to 4."),
    ("camera { fisheye angle -5 }", "t.pov:1:1: Negative viewing angle"),
    ("camera { fisheye angle 90, 45 }", "t.pov:1:1: only a spherical camera's angle takes two values"),
    ("camera { mesh_camera { 1 0 mesh { triangle { 0, x, y } } } aperture 0.4 blur_samples 20 }",
     "t.pov:1:1: focal blur on a mesh_camera of distribution 0 takes a mesh for each of its 20 blur samples"),
    ("camera { fisheye direction <0, 0.2, 1> aperture 0.4 blur_samples 20 }", "t.pov:1:1: focal blur on a fisheye camera whose vectors are not perpendicular"),
])
def test_camera_refusals(text, message):
    with pytest.raises(SceneError, match=message):
        parse_text(text, "t.pov")


# ------------------------------------------------------------------ against POV-Ray
@pytest.mark.parametrize("name", sorted(p.stem for p in SCENES.glob("*.pov")))
def test_camera_scene_matches_povray_at_320x240(render_both, name):
    reference, ours = render_both(SCENES / f"{name}.pov", 320, 240)
    m = difference_metrics(reference, ours)
    print(f"camera {name} at 320x240:", m)
    assert m["pct_within_2_255"] >= 99.5, m
    assert reference.std() > 10
