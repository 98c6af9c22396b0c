"""The camera vectors in POV-Ray's own arithmetic (parse.cpp's angle and look_at, vector.h's VLength
summed left to right and VNormalize by the reciprocal), bit for bit: a ray grazing a plane lands on
one side of a pattern's cell boundary or the other by its last bit (advanced/wineglass's quilted
floor: 96.9% of pixels matched POV-Ray at 160x120 with numpy's norms, 99.3% with the camera's
vectors so, 100% once each pixel's ray is normalised with VLength too: tracepixel.cpp
CreateCameraRay).  The oracle is parse.cpp's and tracepixel.cpp's sequences written out in plain floats."""
import math

import numpy as np
import pytest

from compare.metrics import difference_metrics
from sdl import parse_text

M_PI_360 = 0.00872664625997164788


def _length(v):
    return math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])


def _scaled(v, k):
    return [v[0] * k, v[1] * k, v[2] * k]


def _cross(b, c):
    return [b[1] * c[2] - b[2] * c[1], b[2] * c[0] - b[0] * c[2], b[0] * c[1] - b[1] * c[0]]


def povray_vectors(location, look_at, angle, right):
    """(direction, up, right) as POV-Ray 3.7 sets them for ``location``, ``angle``, ``up y``, ``right``
    and ``look_at`` (sky y)."""
    direction, up, sky = [0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]
    direction = _scaled(direction, 1.0 / _length(direction))
    direction = _scaled(direction, _length(right) / math.tan(angle * M_PI_360) / 2.0)
    d_len, u_len, r_len = _length(direction), _length(up), _length(right)
    d = [look_at[k] - location[k] for k in range(3)]
    d = _scaled(d, 1.0 / _length(d))
    r = _cross(sky, d)
    r = _scaled(r, 1.0 / _length(r))
    u = _cross(d, r)
    return _scaled(d, d_len), _scaled(u, u_len), _scaled(r, r_len)


@pytest.mark.parametrize("location, look_at, angle", [
    ((50.0, 55.0, -75.0), (-10.0, 18.0, 0.0), 65.0),        # advanced/wineglass
    ((0.0, 3.0, -6.0), (0.0, 0.5, 0.0), 55.0),
    ((-7.3, 2.1, -4.4), (0.7, 0.2, 1.9), 38.5),
])
def test_camera_vectors_are_povrays_to_the_bit(location, look_at, angle):
    text = (f"camera {{ location <{location[0]}, {location[1]}, {location[2]}> angle {angle} up y "
            f"right x*image_width/image_height look_at <{look_at[0]}, {look_at[1]}, {look_at[2]}> }}")
    camera = parse_text(text, "c.pov", width=160, height=120).camera
    direction, up, right = povray_vectors(location, look_at, angle, [160 / 120, 0.0, 0.0])
    np.testing.assert_array_equal(camera.direction, direction)
    np.testing.assert_array_equal(camera.up, up)
    np.testing.assert_array_equal(camera.right, right)


def povray_ray(direction, right, up, width, height, column, row):
    """CreateCameraRay's perspective ray through pixel (column, row): VLinComb3, then VNormalize."""
    x0 = (column + 0.5) / width - 0.5
    y0 = ((height - 1) - (row - 0.5)) / height - 0.5
    d = [1.0 * direction[k] + x0 * right[k] + y0 * up[k] for k in range(3)]
    return _scaled(d, 1.0 / _length(d))


WINEGLASS_CAMERA = ("camera { location <50.0, 55.0, -75.0> angle 65 up y right x*image_width/image_height "
                    "look_at <-10.0, 18.0, 0.0> }")


def test_camera_rays_are_povrays_to_the_bit():
    camera = parse_text(WINEGLASS_CAMERA, "c.pov", width=160, height=120).camera
    columns, rows = np.meshgrid(np.arange(160.0), np.arange(120.0))
    _, d, _ = camera.rays_through(160, 120, columns.ravel(), rows.ravel())
    expected = [povray_ray(camera.direction, camera.right, camera.up, 160, 120, c, r)
                for c, r in zip(columns.ravel(), rows.ravel())]
    np.testing.assert_array_equal(d, expected)


def test_the_wineglass_quilted_floor_matches_povray_at_160x120(render_both, tmp_path):
    """advanced/wineglass's floor alone: where a hit's y on the plane rounds below or above 0, the
    quilted normal's cell is the one below or above (99.28% of pixels matched before: the rays normalised
    with the squares added x, z, y)."""
    scene = tmp_path / "quilted_floor.pov"
    scene.write_text("#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n" + WINEGLASS_CAMERA + "\n"
                     "light_source { <10.0, 50.0, 35.0> rgb 1 }\nlight_source { <-35.0, 30.0, -150.0> rgb 1 }\n"
                     "fog { distance 200 color rgb 0 }\n"
                     "plane { y, 0.0 texture { pigment { rgb <0, 0, 0.6> } normal { quilted 0.45 control0 1 "
                     "control1 1 scale <0.45, 1, 0.45> } } }\n")
    reference, ours = render_both(scene, 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] == 100.0, m
