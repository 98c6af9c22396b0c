"""POV-Ray 3.7's warps: maps of pattern-space points (N, 3) -> (N, 3), applied before a pattern.

A pigment (or a texture's pattern) keeps its transforms and warps in one
ordered list, as POV-Ray does: a warp written later is applied earlier (it
goes in front), consecutive transforms are one entry, and the pigment's own
(classic) turbulence always comes last (``PatternPigment.pattern_values``).
:func:`warp_points` applies such a list; each warp here is a small class
whose ``warp_points`` maps points.  The parameters are POV-Ray's, with its
defaults (``sdl/compiler/warps.py`` reads them from the scene).
"""
from __future__ import annotations

import copy
from functools import lru_cache

import numpy as np

from .. import noise
from ..transform import IDENTITY, Transform

# POV-Ray clamps every coordinate of a warped point to this
COORDINATE_LIMIT = 1.0e17
# below this a black hole's repeat along an axis is no repeat
EPSILON = 1.0e-10
TWO_PI = 2.0 * np.pi


def warp_points(steps, p) -> np.ndarray:
    """Points (N, 3) taken through ``steps`` in order: a Transform's inverse, or a warp's map."""
    p = np.asarray(p, dtype=np.float64)
    for step in steps:
        p = step.inverse_point(p) if isinstance(step, Transform) else step.warp_points(p)
    return np.clip(p, -COORDINATE_LIMIT, COORDINATE_LIMIT)


class WarpedSpace:
    """Something a point reaches through a transform and a list of warps (a pigment, a texture
    pattern): ``transform`` (its space -> the parent's) holds the transforms written after the last
    warp and is undone first; ``warps`` follow in order (warps, and the transforms written before
    them)."""
    transform: Transform = IDENTITY
    warps: tuple = ()

    def warped(self, warp):
        """A copy with ``warp`` written after everything so far: it acts on the point first."""
        out = copy.copy(self)
        out.warps = (warp,) + ((self.transform,) if self.transform is not IDENTITY else ()) + self.warps
        out.transform = IDENTITY
        return out

    def warped_point(self, p, tail=()):
        """Parent-space points (N, 3) in this space: the transform and warps undone in order, then ``tail``."""
        if self.transform is not IDENTITY:
            p = self.transform.inverse_point(p)
        steps = self.warps + tuple(tail)
        return warp_points(steps, p) if steps else p

    def linear_transform(self) -> Transform:
        """This space -> the parent's through the transforms alone, the warps skipped (what POV-Ray
        turns a warped pattern's normals by)."""
        out = self.transform
        for t in self.warps:
            if isinstance(t, Transform):
                out = t.then(out)
        return out


class Warp:
    """A warp: ``warp_points`` maps points (N, 3) to points (N, 3)."""
    name = "warp"

    def warp_points(self, p) -> np.ndarray:
        raise NotImplementedError

    def __repr__(self):
        return f"{type(self).__name__}({vars(self)})"


class RepeatWarp(Warp):
    """``repeat <width along one axis> [offset <v>] [flip <v>]``: the slab at 0 copied along the
    axis, block k moved by k * offset; odd blocks mirrored in the axes ``flip`` names."""
    name = "repeat"

    def __init__(self, axis: int, width: float, offset=(0.0, 0.0, 0.0), flip=(1.0, 1.0, 1.0)):
        self.axis, self.width = int(axis), float(width)
        self.offset = np.asarray(offset, dtype=np.float64)
        self.flip = np.asarray(flip, dtype=np.float64)        # -1 where mirrored, else 1

    def warp_points(self, p):
        a, width = self.axis, self.width
        # POV-Ray keeps the block number in single precision
        block = np.floor(p[:, a] / width).astype(np.float32).astype(np.float64)
        out = p.copy()
        out[:, a] = p[:, a] - block * width
        odd = (block.astype(np.int64) & 1) == 1
        mirrored = out * self.flip
        if self.flip[a] < 0:
            mirrored[:, a] += width
        out = np.where(odd[:, None], mirrored, out)
        return out + block[:, None] * self.offset


@lru_cache(maxsize=None)
def warp_randoms() -> np.ndarray:
    """POV-Ray's 32768 uniform numbers in [0, 1) for black holes' uncertainty: the first outputs of
    the Mersenne Twister mt19937 with its default seed (5489), each divided by 2^32."""
    raw = np.random.RandomState(5489).randint(0, 2 ** 32, size=32768, dtype=np.uint32)
    return raw.astype(np.float64) / 2.0 ** 32


def hash3d(i, j, k) -> np.ndarray:
    """POV-Ray's Hash3d of integer lattice coordinates (arrays), through the noise hash table."""
    h = noise.tables()[1]
    return h[h[h[np.asarray(i) & 0xFFF] ^ (np.asarray(j) & 0xFFF)] ^ (np.asarray(k) & 0xFFF)]


class BlackHoleWarp(Warp):
    """``black_hole <center>, radius [strength s] [falloff f] [inverse] [type t] [repeat <v>]
    [turbulence <v>]``: points within radius pulled towards the centre (pushed, inverse) by
    min(1, ((radius - d) / radius)^falloff * strength) of their distance d; with repeat, a hole in
    every block of that size, each moved by up to ``turbulence`` (a fixed random per block)."""
    name = "black_hole"

    def __init__(self, center, radius: float):
        self.center = np.asarray(center, dtype=np.float64).copy()
        self.radius = float(radius)
        self.strength, self.falloff, self.inverted, self.type = 1.0, 2.0, False, 0
        self.repeat = np.zeros(3)               # the block size per axis (used when ``repeats``)
        self.uncertainty = np.zeros(3)          # the turbulence: how far each block's hole may move
        self.repeats = self.uncertain = False

    def check_repeat(self) -> list:
        """POV-Ray's corrections to a repeated hole (made as each repeat or turbulence is read):
        the centre at least a radius from the block's corner, the block large enough; the
        warnings it gives."""
        warnings = []
        if not self.repeats:
            return warnings
        for a, axis in enumerate("XYZ"):
            if self.repeat[a] <= 0.0:
                continue
            self.center[a] = max(self.center[a], self.radius)
            least = self.center[a] + self.radius + self.uncertainty[a]
            if self.repeat[a] < least:
                self.repeat[a] = least
                warnings.append(f"Black Hole repeat vector {axis} too small ; increased to {least:g}")
            if self.repeat[a] < EPSILON:
                warnings.append(f"Black Hole repeat vector {axis} is less than {EPSILON:f} ; ignored")
                self.repeat[a] = 0.0
        return warnings

    def warp_points(self, p):
        center = np.broadcast_to(self.center, p.shape).copy()
        if self.repeats:
            blocks = np.zeros(p.shape, dtype=np.int64)
            for a in range(3):
                if self.repeat[a] >= EPSILON:
                    blocks[:, a] = np.floor(p[:, a] / self.repeat[a]).astype(np.int64)
            if self.uncertain:
                seed = hash3d(blocks[:, 0], blocks[:, 1], blocks[:, 2])
                rands = warp_randoms()
                for a in range(3):
                    center[:, a] += rands[(seed + a) % len(rands)] * self.uncertainty[a]
            center += blocks * self.repeat
        delta = p - center
        length = np.sqrt(np.einsum("ij,ij->i", delta, delta))
        inside = length < self.radius
        if self.type != 0 or not inside.any():
            return p
        out = p.copy()
        closeness = (self.radius - length[inside]) / self.radius      # 1 at the centre, 0 on the rim
        strength = np.minimum(np.power(closeness, self.falloff) * self.strength, 1.0)
        out[inside] += delta[inside] * (-strength if self.inverted else strength)[:, None]
        return out


class TurbulenceWarp(Warp):
    """``turbulence <v> [octaves n] [omega w] [lambda l]``: the point moved by v times the
    fractal vector noise (POV-Ray's turbulence warp, apart from a pigment's own turbulence)."""
    name = "turbulence"

    def __init__(self, turbulence, octaves: int = 6, omega: float = 0.5, lam: float = 2.0):
        self.turbulence = np.broadcast_to(np.asarray(turbulence, dtype=np.float64), (3,)).copy()
        self.octaves, self.omega, self.lam = int(min(max(octaves, 1), 10)), float(omega), float(lam)

    def warp_points(self, p):
        return noise.turbulence_warp(p, self.turbulence, self.octaves, self.omega, self.lam)


def _oriented(u, v, w, orientation) -> np.ndarray:
    """The mapped coordinates (u, v, w) turned so that POV-Ray's orientation vector takes the place
    of +z (its own blend of the axes, which is a rotation only for the unit axes)."""
    ox, oy, oz = orientation
    if ox == 0.0 and oy == 0.0 and oz == 1.0:
        return np.stack([u, v, w], axis=1)
    return np.stack([ox * w + oy * u + oz * u, ox * v - oy * w + oz * v, -ox * u + oy * v + oz * w], axis=1)


def _turns_about_y(x, z, length):
    """The angle about +y from +x towards +z in [0, 2 pi), as POV-Ray takes it (acos of x / length)."""
    with np.errstate(invalid="ignore", divide="ignore"):
        theta = np.arccos(np.clip(x / length, -1.0, 1.0))
    theta = np.where(z < 0.0, TWO_PI - theta, theta)
    return np.where(z == 0.0, np.where(x > 0.0, 0.0, np.pi), theta)


def _distance_scale(values, distance, dist_exp):
    """``values`` times distance^dist_exp (unchanged for 0)."""
    if dist_exp == 0.0:
        return values
    return values * (distance if dist_exp == 1.0 else np.power(distance, dist_exp))


class MappingWarp(Warp):
    """The warps that wrap a plane around a shape: ``orientation`` (a unit vector) and ``dist_exp``."""

    def __init__(self, orientation=(0.0, 0.0, 1.0), dist_exp: float = 0.0):
        self.orientation = tuple(float(c) for c in orientation)
        self.dist_exp = float(dist_exp)


class CylindricalWarp(MappingWarp):
    """``cylindrical``: (angle about y in turns, y, distance from the y axis); the axis stays."""
    name = "cylindrical"

    def warp_points(self, p):
        x, y, z = p[:, 0], p[:, 1], p[:, 2]
        length = np.sqrt(x * x + z * z)
        theta = _distance_scale(_turns_about_y(x, z, length) / TWO_PI, length, self.dist_exp)
        return np.where((length == 0.0)[:, None], p, _oriented(theta, y, length, self.orientation))


class SphericalWarp(MappingWarp):
    """``spherical``: (longitude in turns, latitude from the south pole in halves, distance from
    the origin); the origin stays."""
    name = "spherical"

    def warp_points(self, p):
        distance = np.sqrt(np.einsum("ij,ij->i", p, p))
        safe = np.where(distance == 0.0, 1.0, distance)
        x, y, z = p[:, 0] / safe, p[:, 1] / safe, p[:, 2] / safe
        phi = 0.5 + np.arcsin(np.clip(y, -1.0, 1.0)) / np.pi
        length = np.sqrt(x * x + z * z)
        theta = np.where(length == 0.0, 0.0, _turns_about_y(x, z, length) / TWO_PI)
        theta = _distance_scale(theta, distance, self.dist_exp)
        phi = _distance_scale(phi, distance, self.dist_exp)
        return np.where((distance == 0.0)[:, None], p, _oriented(theta, phi, distance, self.orientation))


class ToroidalWarp(MappingWarp):
    """``toroidal [major_radius r]``: (turns about y, turns about the torus' tube, distance from its
    core circle of radius r in the x-z plane); the y axis stays."""
    name = "toroidal"

    def __init__(self, orientation=(0.0, 0.0, 1.0), dist_exp: float = 0.0, major_radius: float = 1.0):
        super().__init__(orientation, dist_exp)
        self.major_radius = float(major_radius)

    def warp_points(self, p):
        x, y, z = p[:, 0], p[:, 1], p[:, 2]
        around = np.sqrt(x * x + z * z)
        theta = _turns_about_y(x, z, around) / TWO_PI
        across = around - self.major_radius
        length = np.sqrt(across * across + y * y)
        with np.errstate(invalid="ignore", divide="ignore"):
            phi = np.arccos(np.clip(-across / length, -1.0, 1.0))
        phi = np.where(y > 0.0, TWO_PI - phi, phi) / TWO_PI
        theta = _distance_scale(theta, length, self.dist_exp)
        phi = _distance_scale(phi, length, self.dist_exp)
        return np.where((around == 0.0)[:, None], p, _oriented(theta, phi, length, self.orientation))


class PlanarWarp(Warp):
    """``planar [<normal>, distance]``: every point onto the plane z = distance (x and y kept),
    then turned by the orientation as the mapping warps are."""
    name = "planar"

    def __init__(self, orientation=(0.0, 0.0, 1.0), offset: float = 0.0):
        self.orientation = tuple(float(c) for c in orientation)
        self.offset = float(offset)

    def warp_points(self, p):
        return _oriented(p[:, 0], p[:, 1], np.full(len(p), self.offset), self.orientation)


class CubicWarp(Warp):
    """``cubic``: the faces of a cube about the origin unfolded onto the x-y plane as a cross
    (a box's uv mapping), z the distance along the face's axis."""
    name = "cubic"

    def warp_points(self, p):
        x, y, z = p[:, 0], p[:, 1], p[:, 2]
        ax, ay, az = np.abs(x), np.abs(y), np.abs(z)
        third = 1.0 / 3.0
        with np.errstate(invalid="ignore", divide="ignore"):
            # (condition, u, v, depth) per face, tested in POV-Ray's order
            faces = [
                ((x >= 0) & (x >= ay) & (x >= az), 0.75 - 0.25 * (z / x + 1.0) / 2.0,
                 third + third * (y / x + 1.0) / 2.0, x),
                ((y >= 0) & (y >= ax) & (y >= az), 0.25 + 0.25 * (x / y + 1.0) / 2.0,
                 1.0 - third * (z / y + 1.0) / 2.0, y),
                ((z >= 0) & (z >= ax) & (z >= ay), 0.25 + 0.25 * (x / z + 1.0) / 2.0,
                 third + third * (y / z + 1.0) / 2.0, z),
                ((x < 0) & (x <= -ay) & (x <= -az), 0.25 * (z / -x + 1.0) / 2.0,
                 third + third * (y / -x + 1.0) / 2.0, -x),
                ((y < 0) & (y <= -ax) & (y <= -az), 0.25 + 0.25 * (x / -y + 1.0) / 2.0,
                 third * (z / -y + 1.0) / 2.0, -y),
            ]
            out = np.stack([1.0 - 0.25 * (x / -z + 1.0) / 2.0, third + third * (y / -z + 1.0) / 2.0, -z], axis=1)
        done = np.zeros(len(p), dtype=bool)
        for cond, u, v, depth in faces:
            take = cond & ~done
            out[take] = np.stack([u[take], v[take], depth[take]], axis=1)
            done |= take
        return out
