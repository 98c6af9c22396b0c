"""Primary rays of every POV-Ray 3.7 camera type, one scalar kernel per type.

Each type's function takes the image point (``u`` right, ``v`` up, both in
[-1/2, 1/2] across the image) and the camera's row (``layout.CAMERA``) and
returns the ray's origin and (not yet unit) direction, or ``False`` where
POV-Ray makes no ray (outside a fisheye's or an omnimax's circle: the pixel
stays black and transparent).  ``camera_ray`` picks the type; the tile kernel
(``paths.camera_rays``) and the numpy path's batch (``camera_rays_at``) both
call it, so the rays are made in one place.  Each type's coordinates of the
image point (its angles, or its distance along a cylinder's axis) are one
helper, which both its ray and ``normal_point`` read: a camera ``normal``
is evaluated at those two numbers (x0, y0, 0), as POV-Ray's CreateCameraRay
evaluates it at whatever its type left in them.

The non-perspective types that POV-Ray normalises (fisheye, omnimax,
ultra_wide_angle, cylinder 1-4) use unit right, up and direction and the
lengths of right and up as the aspect; panoramic and spherical use the
vectors as they are.  ``angle`` is in degrees.
"""

import math

from ..jit import kernel
from ..layout import (CAMERA, CYLINDER_1, CYLINDER_2, CYLINDER_3, CYLINDER_4, FISHEYE, OMNIMAX, ORTHOGRAPHIC,
                      PANORAMIC, SPHERICAL, ULTRA_WIDE_ANGLE)

BOUND_TAN = 2.0e10              # POV-Ray's BOUND_HUGE: the panoramic camera's tangent at the poles
OMNIMAX_RATIO = 1.283458        # the omnimax frame's width over its height


@kernel(inline=True)
def _vec(camera, field):
    return camera[field], camera[field + 1], camera[field + 2]


@kernel(inline=True)
def _length(x, y, z):
    """POV-Ray's VLength: the squares added x, y, then z (not ``vector.norm2``'s order): a camera ray
    normalised with it is POV-Ray's to the last bit, which decides on which side of a plane a hit
    of it rounds (advanced/wineglass's quilted floor at y = 0: 99.27% -> 100% of pixels)."""
    return math.sqrt((x * x + y * y) + z * z)


@kernel(inline=True)
def _size(camera, field):
    x, y, z = _vec(camera, field)
    return _length(x, y, z)


@kernel(inline=True)
def _unit(camera, field):
    x, y, z = _vec(camera, field)
    n = _length(x, y, z)
    return x / n, y / n, z / n


@kernel(inline=True)
def _combine(a, ax, ay, az, b, bx, by, bz, c, cx, cy, cz):
    """a (ax, ay, az) + b (bx, by, bz) + c (cx, cy, cz)."""
    return a * ax + b * bx + c * cx, a * ay + b * by + c * cy, a * az + b * bz + c * cz


@kernel(inline=True)
def _axis_rotation(px, py, pz, ax, ay, az, angle):
    """Point p turned by ``angle`` (radians) about the axis a, as POV-Ray's axis rotation turns it."""
    n = _length(ax, ay, az)
    ax, ay, az = ax / n, ay / n, az / n
    c, s = math.cos(angle), math.sin(angle)
    dot = (px * ax + py * ay + pz * az) * (1.0 - c)
    return (px * c + (ay * pz - az * py) * s + ax * dot,
            py * c + (az * px - ax * pz) * s + ay * dot,
            pz * c + (ax * py - ay * px) * s + az * dot)


@kernel(inline=True)
def perspective_ray(camera, u, v):
    ox, oy, oz = _vec(camera, CAMERA.LOCATION)
    rx, ry, rz = _vec(camera, CAMERA.RIGHT)
    ux, uy, uz = _vec(camera, CAMERA.UP)
    dx, dy, dz = _vec(camera, CAMERA.DIRECTION)
    # summed left to right, as POV-Ray combines them: the last bits decide hits exactly on a surface
    return True, ox, oy, oz, (dx + u * rx) + v * ux, (dy + u * ry) + v * uy, (dz + u * rz) + v * uz


@kernel(inline=True)
def orthographic_ray(camera, u, v):
    ox, oy, oz = _vec(camera, CAMERA.LOCATION)
    rx, ry, rz = _vec(camera, CAMERA.RIGHT)
    ux, uy, uz = _vec(camera, CAMERA.UP)
    dx, dy, dz = _vec(camera, CAMERA.DIRECTION)
    return True, (ox + u * rx) + v * ux, (oy + u * ry) + v * uy, (oz + u * rz) + v * uz, dx, dy, dz


@kernel(inline=True)
def _polar_angle(x, y, rad):
    """The angle of (x, y) (at distance ``rad`` from the centre) in the right-up plane, as POV-Ray
    finds it: from asin, so in [-pi/2, 3pi/2)."""
    if rad == 0.0:
        return 0.0
    if x < 0.0:
        return math.pi - math.asin(y / rad)
    return math.asin(y / rad)


@kernel(inline=True)
def _fisheye_angles(camera, u, v):
    """(inside the circle, the polar angle phi, the angle theta off the direction) of a fisheye."""
    x = 2.0 * u * _size(camera, CAMERA.RIGHT)
    y = 2.0 * v * _size(camera, CAMERA.UP)
    rad = math.sqrt(x * x + y * y)
    return rad <= 1.0, _polar_angle(x, y, rad), rad * camera[CAMERA.ANGLE] * math.pi / 360.0


@kernel(inline=True)
def _omnimax_angles(camera, u, v):
    """(inside the circle, phi, theta) of the omnimax lens: a polynomial in the radius, the frame
    fitted to the image's aspect."""
    aspect = _size(camera, CAMERA.RIGHT) / _size(camera, CAMERA.UP)
    x, y = 2.0 * u, 2.0 * v
    if aspect > 1.0:
        if aspect > OMNIMAX_RATIO:
            x *= aspect / OMNIMAX_RATIO
            y = (y - 1.0) / OMNIMAX_RATIO + 1.0
        else:
            y = (y - 1.0) / aspect + 1.0
    else:
        y /= aspect
    rad = math.sqrt(x * x + y * y)
    theta = 1.411269 * rad - 0.09439 * rad ** 3 + 0.25674 * rad ** 5
    return rad <= 1.0, _polar_angle(x, y, rad), theta


@kernel(inline=True)
def _panoramic_angles(u, v):
    """(the angle across, from the right vector, the height angle) of a panoramic camera."""
    return (0.5 - u) * math.pi, math.pi * v


@kernel(inline=True)
def _ultra_wide_angles(camera, u, v):
    """(the angle across, the angle up) of an ultra_wide_angle camera: ``angle`` across, up scaled
    by the image's aspect."""
    aspect = _size(camera, CAMERA.UP) / _size(camera, CAMERA.RIGHT)
    return u * math.radians(camera[CAMERA.ANGLE]), v * math.radians(camera[CAMERA.ANGLE]) * aspect


@kernel(inline=True)
def _cylinder_coordinates(camera, u, v, vertical):
    """(the turn about the cylinder's axis, the distance along it) of the cylinder cameras: the axis
    up (vertical, 1 and 3) or right (2 and 4)."""
    if vertical:
        return u * math.radians(camera[CAMERA.ANGLE]), v * _size(camera, CAMERA.UP)
    return v * math.radians(camera[CAMERA.ANGLE]), u * _size(camera, CAMERA.RIGHT)


@kernel(inline=True)
def _spherical_angles(camera, u, v):
    """(the angle across, the angle up) of a spherical camera: ``H_ANGLE`` and ``V_ANGLE`` degrees."""
    return u * math.radians(camera[CAMERA.H_ANGLE]), v * math.radians(camera[CAMERA.V_ANGLE])


@kernel(inline=True)
def _polar_ray(camera, phi, theta):
    """The ray at angle ``theta`` off the direction, at polar angle ``phi`` in the right-up plane."""
    rx, ry, rz = _unit(camera, CAMERA.RIGHT)
    ux, uy, uz = _unit(camera, CAMERA.UP)
    dx, dy, dz = _unit(camera, CAMERA.DIRECTION)
    s = math.sin(theta)
    return _combine(math.cos(phi) * s, rx, ry, rz, math.sin(phi) * s, ux, uy, uz, math.cos(theta), dx, dy, dz)


@kernel(inline=True)
def fisheye_ray(camera, u, v):
    """A circle of ``angle`` degrees across, its radius proportional to the angle off the direction."""
    ox, oy, oz = _vec(camera, CAMERA.LOCATION)
    inside, phi, theta = _fisheye_angles(camera, u, v)
    if not inside:
        return False, ox, oy, oz, 0.0, 0.0, 0.0
    dx, dy, dz = _polar_ray(camera, phi, theta)
    return True, ox, oy, oz, dx, dy, dz


@kernel(inline=True)
def omnimax_ray(camera, u, v):
    """The omnimax dome's lens: a polynomial in the radius, the frame cut 45 degrees below."""
    ox, oy, oz = _vec(camera, CAMERA.LOCATION)
    inside, phi, theta = _omnimax_angles(camera, u, v)
    if not inside:
        return False, ox, oy, oz, 0.0, 0.0, 0.0
    if math.sin(phi) * math.sin(theta) < math.tan(135.0 * math.pi / 180.0) * math.cos(theta):
        return False, ox, oy, oz, 0.0, 0.0, 0.0
    dx, dy, dz = _polar_ray(camera, phi, theta)
    return True, ox, oy, oz, dx, dy, dz


@kernel(inline=True)
def panoramic_ray(camera, u, v):
    """Half a turn across (cylindrical: the tangent of the height up the up vector)."""
    ox, oy, oz = _vec(camera, CAMERA.LOCATION)
    across, height = _panoramic_angles(u, v)
    if abs(math.pi / 2 - abs(height)) < 1e-10:
        t = BOUND_TAN if height > 0.0 else -BOUND_TAN
    else:
        t = math.tan(height)
    rx, ry, rz = _vec(camera, CAMERA.RIGHT)
    ux, uy, uz = _vec(camera, CAMERA.UP)
    fx, fy, fz = _vec(camera, CAMERA.DIRECTION)
    dx, dy, dz = _combine(math.cos(across), rx, ry, rz, t, ux, uy, uz, math.sin(across), fx, fy, fz)
    return True, ox, oy, oz, dx, dy, dz


@kernel(inline=True)
def ultra_wide_angle_ray(camera, u, v):
    ox, oy, oz = _vec(camera, CAMERA.LOCATION)
    x, y = _ultra_wide_angles(camera, u, v)
    rx, ry, rz = _unit(camera, CAMERA.RIGHT)
    ux, uy, uz = _unit(camera, CAMERA.UP)
    fx, fy, fz = _unit(camera, CAMERA.DIRECTION)
    dx, dy, dz = _combine(math.sin(x), rx, ry, rz, math.sin(y), ux, uy, uz, math.cos(x) * math.cos(y), fx, fy, fz)
    return True, ox, oy, oz, dx, dy, dz


@kernel(inline=True)
def cylinder_ray(camera, u, v, vertical, parallel):
    """The four cylinder cameras: the axis vertical (1, 3) or horizontal (2, 4); the rays from one
    point (1, 2) or from points along the axis (3, 4)."""
    ox, oy, oz = _vec(camera, CAMERA.LOCATION)
    rx, ry, rz = _unit(camera, CAMERA.RIGHT)
    ux, uy, uz = _unit(camera, CAMERA.UP)
    dx, dy, dz = _unit(camera, CAMERA.DIRECTION)
    turn, along = _cylinder_coordinates(camera, u, v, vertical)
    if vertical:
        ax, ay, az, tx, ty, tz = ux, uy, uz, rx, ry, rz
    else:
        ax, ay, az, tx, ty, tz = rx, ry, rz, ux, uy, uz
    ray_x, ray_y, ray_z = _combine(math.sin(turn), tx, ty, tz, math.cos(turn), dx, dy, dz, 0.0, 0.0, 0.0, 0.0)
    if parallel:
        return True, ox + along * ax, oy + along * ay, oz + along * az, ray_x, ray_y, ray_z
    return True, ox, oy, oz, ray_x + along * ax, ray_y + along * ay, ray_z + along * az


@kernel(inline=True)
def spherical_ray(camera, u, v):
    """``H_ANGLE`` degrees across and ``V_ANGLE`` up: the direction turned about right, then about up."""
    ox, oy, oz = _vec(camera, CAMERA.LOCATION)
    dx, dy, dz = _vec(camera, CAMERA.DIRECTION)
    rx, ry, rz = _vec(camera, CAMERA.RIGHT)
    ux, uy, uz = _vec(camera, CAMERA.UP)
    across, up = _spherical_angles(camera, u, v)
    px, py, pz = _axis_rotation(dx, dy, dz, rx, ry, rz, -up)
    px, py, pz = _axis_rotation(px, py, pz, ux, uy, uz, across)
    return True, ox, oy, oz, px, py, pz


@kernel(inline=True)
def camera_ray(camera, u, v):
    """(traced, origin, unit direction) of the camera's ray through image point (u, v)."""
    kind = int(camera[CAMERA.KIND])
    if kind == ORTHOGRAPHIC:
        traced, ox, oy, oz, dx, dy, dz = orthographic_ray(camera, u, v)
    elif kind == FISHEYE:
        traced, ox, oy, oz, dx, dy, dz = fisheye_ray(camera, u, v)
    elif kind == OMNIMAX:
        traced, ox, oy, oz, dx, dy, dz = omnimax_ray(camera, u, v)
    elif kind == PANORAMIC:
        traced, ox, oy, oz, dx, dy, dz = panoramic_ray(camera, u, v)
    elif kind == ULTRA_WIDE_ANGLE:
        traced, ox, oy, oz, dx, dy, dz = ultra_wide_angle_ray(camera, u, v)
    elif kind == CYLINDER_1 or kind == CYLINDER_2 or kind == CYLINDER_3 or kind == CYLINDER_4:
        traced, ox, oy, oz, dx, dy, dz = cylinder_ray(camera, u, v, kind == CYLINDER_1 or kind == CYLINDER_3,
                                                      kind == CYLINDER_3 or kind == CYLINDER_4)
    elif kind == SPHERICAL:
        traced, ox, oy, oz, dx, dy, dz = spherical_ray(camera, u, v)
    else:
        traced, ox, oy, oz, dx, dy, dz = perspective_ray(camera, u, v)
    if not traced:          # a harmless ray along the direction: its pixel is set black by the caller
        dx, dy, dz = _vec(camera, CAMERA.DIRECTION)
    length = _length(dx, dy, dz)
    if length > 0:
        inverse = 1.0 / length          # POV-Ray normalises by multiplying with the reciprocal
        dx, dy, dz = dx * inverse, dy * inverse, dz * inverse
    return traced, ox, oy, oz, dx, dy, dz


@kernel(inline=True)
def normal_point(camera, u, v):
    """The point (x0, y0) at which a camera ``normal`` is evaluated (as (x0, y0, 0)) for the ray through
    image point (u, v): the type's own coordinates of it (perspective, orthographic: u, v; fisheye,
    omnimax: phi, theta; cylinders: across, along in the image's order; the others: their angles)."""
    kind = int(camera[CAMERA.KIND])
    if kind == FISHEYE:
        _, x0, y0 = _fisheye_angles(camera, u, v)
    elif kind == OMNIMAX:
        _, x0, y0 = _omnimax_angles(camera, u, v)
    elif kind == PANORAMIC:
        x0, y0 = _panoramic_angles(u, v)
    elif kind == ULTRA_WIDE_ANGLE:
        x0, y0 = _ultra_wide_angles(camera, u, v)
    elif kind == CYLINDER_1 or kind == CYLINDER_3:
        x0, y0 = _cylinder_coordinates(camera, u, v, True)
    elif kind == CYLINDER_2 or kind == CYLINDER_4:
        y0, x0 = _cylinder_coordinates(camera, u, v, False)
    elif kind == SPHERICAL:
        x0, y0 = _spherical_angles(camera, u, v)
    else:
        x0, y0 = u, v
    return x0, y0


@kernel(inline=True)
def image_point(width, height, px, py):
    """Image coordinates (u right, v up, in [-1/2, 1/2]) of the centre of pixel point (px, py),
    rounded as POV-Ray's are: v counted up from the bottom row, then centred."""
    return (px + 0.5) / width - 0.5, ((height - 1.0) - (py - 0.5)) / height - 0.5


def camera_rays_at(camera, width, height, px, py, o, d, traced):
    """Rays through image points (``px``, ``py``) in pixel units (pixel (i, j) spans [i, i+1) x
    [j, j+1)): origins ``o``, unit directions ``d``, and whether POV-Ray makes each (``traced``)."""
    for i in range(px.shape[0]):
        u, v = image_point(width, height, px[i], py[i])
        t, o[i, 0], o[i, 1], o[i, 2], d[i, 0], d[i, 1], d[i, 2] = camera_ray(camera, u, v)
        traced[i] = 1 if t else 0


def camera_normal_points(camera, width, height, px, py, points):
    """The points (N, 3) at which a camera ``normal`` is evaluated for the rays through image points
    (``px``, ``py``) in pixel units (``normal_point``, z 0)."""
    for i in range(px.shape[0]):
        u, v = image_point(width, height, px[i], py[i])
        points[i, 0], points[i, 1] = normal_point(camera, u, v)
        points[i, 2] = 0.0
