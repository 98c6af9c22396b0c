"""The camera vectors in POV-Ray's own arithmetic (parse.cpp's angle and look_at, vector.h's VLength
summed left to right and VNormalize by the reciprocal), bit for bit: a ray grazing a plane lands on
one side of a pattern's cell boundary or the other by its last bit (advanced/wineglass's quilted
floor: 96.9% of pixels matched POV-Ray at 160x120 with numpy's norms, 99.3% now).  The oracle is
parse.cpp's sequence written out in plain floats."""
import math

import numpy as np
import pytest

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
