"""Where photons leave a light and where they go, as POV-Ray 3.7 shoots them at a target
(its PhotonShootingTask, ShootingDirection and LightTargetCombo).

Photons leave on rings around the direction to the target's bounding sphere: ring k at theta =
k dtheta, its photons phi apart in steps of dtheta / sin(theta) from a random start, both
jittered (one draw for the ring, two per photon).  What a ring means depends on the light:

* a point light or spotlight: theta is an angle away from the direction to the sphere's centre,
  dtheta = atan(spread), spread = spacing x the target's multiplier / the distance, out to the
  sphere's angular radius;
* a ``parallel`` (and ``cylinder``) light: every photon goes along the light's direction, and
  theta is a radius: photons start on the plane through the light across its direction, at
  distance theta (dtheta = spread, not divided by a distance) from the point facing the sphere's
  centre, out to the sphere's radius, each ring's circle dphi = dtheta / theta apart;
* with ``photons { area_light }`` on an area light (not a parallel one), each direction drawn is
  shot from every point of the grid (its corners at +-axis / 2, no jitter, no circular or orient),
  each aiming its ring at the sphere's centre from where it is, carrying 1 / (size1 x size2) of
  the light; the spread is widened by sqrt(size1 x size2) (on parallel area lights too, which
  still shoot from one point).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .targets import Target

EPSILON = 1e-10


@dataclass
class Emitted:
    """The photons of one light at one target in shooting order: where each starts (N, 3), its unit
    direction (N, 3), the ring it is on (N,) and the share of the light it carries (N,); the rings'
    theta (R,) and the draws each took (R,); the spread, and the last theta of the rings."""
    origin: np.ndarray
    d: np.ndarray
    ring: np.ndarray
    share: np.ndarray
    thetas: np.ndarray
    draws: np.ndarray
    spread: float
    maxtheta: float


def area_photons(light) -> bool:
    """Whether the light shoots from every point of its area grid (POV-Ray: area lights with
    ``photons { area_light }``, not parallel ones)."""
    return light.area is not None and _asks_area(light) and not light.parallel


def _asks_area(light) -> bool:
    flags = getattr(light, "photons", None)
    return flags is not None and flags.area_light


def _frame(axis, toward):
    """Unit vectors (N, 3) across ``axis`` (N, 3): POV-Ray's "left", the cross of the axis with z,
    or with y where the (unit) direction ``toward`` the sphere is within 0.1 of the z axis."""
    near_z = np.abs(np.abs(toward[:, 2]) - 1.0) < 0.1
    up = np.where(near_z[:, None], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0])
    left = np.cross(axis, up)
    return left / np.linalg.norm(left, axis=1, keepdims=True)


def rotated(v, axis, angle):
    """Vectors ``v`` (N, 3) turned by ``angle`` (N,) about unit axes ``axis`` (N, 3 or 3,):
    POV-Ray's axis rotation."""
    axis = np.broadcast_to(axis, v.shape)
    c, s = np.cos(angle)[:, None], np.sin(angle)[:, None]
    along = np.einsum("ij,ij->i", v, axis)[:, None]
    return v * c + np.cross(axis, v) * s + along * axis * (1.0 - c)


def _rings(dtheta, maxtheta, parallel, jitter, rand):
    """POV-Ray's rings: (each photon's jittered theta (P,) and phi (P,), its ring (P,), the rings'
    theta (R,), the draws each ring took (R,)); ``rand`` advances past them all."""
    thetas, draws, jt, jp, ring = [], [], [], [], []
    theta, k = 0.0, 0
    while theta < maxtheta:
        if theta < EPSILON:
            dphi = 2.0 * np.pi
        else:
            dphi = dtheta / theta if parallel else dtheta / np.sin(theta)
        minphi = -np.pi + dphi * rand.next() * 0.5
        maxphi = np.pi - dphi / 2.0 + (minphi + np.pi)
        phis = []
        phi = minphi
        while phi < maxphi:
            phis.append(phi)
            phi += dphi
        r = rand.take(2 * len(phis)).reshape(-1, 2)
        jp.append(np.array(phis) + dphi * (r[:, 0] - 0.5) * jitter)
        jt.append(theta + dtheta * (r[:, 1] - 0.5) * jitter)
        ring.append(np.full(len(phis), k))
        thetas.append(theta)
        draws.append(1 + 2 * len(phis))
        theta += dtheta
        k += 1
    if not thetas:
        return np.zeros(0), np.zeros(0), np.zeros(0, np.int64), np.zeros(0), np.zeros(0, np.int64)
    return (np.concatenate(jt), np.concatenate(jp), np.concatenate(ring), np.array(thetas),
            np.array(draws, dtype=np.int64))


def _grid_points(light) -> np.ndarray:
    """The area grid's points (K, 3), the first axis's index outer (POV-Ray's order)."""
    area = light.area
    u = (np.arange(area.size1) / (area.size1 - 1) - 0.5) if area.size1 > 1 else np.zeros(1)
    v = (np.arange(area.size2) / (area.size2 - 1) - 0.5) if area.size2 > 1 else np.zeros(1)
    offsets = u[:, None, None] * area.axis1 + v[None, :, None] * area.axis2
    return np.asarray(light.location, np.float64) + offsets.reshape(-1, 3)


def emitted(light, target: Target, spacing, jitter, rand) -> Emitted:
    """The photons ``light`` shoots at ``target``, POV-Ray's rings in order (``rand`` advances past
    them all)."""
    center = np.asarray(light.location, np.float64)
    toctr = target.center - center
    dist = float(np.linalg.norm(toctr))
    toctr = toctr / dist if dist > 0 else np.array([0.0, 0.0, 1.0])
    spread = target.density * spacing
    rad = target.radius
    parallel = bool(light.parallel)
    if not parallel:
        # POV-Ray divides by the distance, even where the light is inside the sphere
        spread /= dist if dist > 0 else rad
    if light.area is not None and _asks_area(light):
        spread *= float(np.sqrt(light.area.size1 * light.area.size2))
    if parallel:
        dtheta, maxtheta = spread, rad
    else:
        dtheta = float(np.arctan(spread))
        maxtheta = float(np.arcsin(rad / dist)) if dist >= rad else np.pi
    jt, jp, ring, thetas, draws = _rings(dtheta, maxtheta, parallel, jitter, rand)
    if parallel:
        axis = np.asarray(light.direction, np.float64)
        left = _frame(axis[None, :], toctr[None, :])[0]
        # the point of the light's plane facing the sphere's centre, and out from it by theta
        base = target.center - axis * (float(axis @ toctr) * dist)
        origin = base + rotated(np.outer(jt, left), axis, jp)
        d = np.broadcast_to(axis, origin.shape).copy()
        share = np.ones(len(jt))
    elif area_photons(light):
        grid = _grid_points(light)                       # (K, 3)
        to = target.center - grid
        gdist = np.linalg.norm(to, axis=1)
        to = to / np.where(gdist > 0, gdist, 1.0)[:, None]
        gleft = _frame(to, to)
        degenerate = np.abs(gdist) < EPSILON
        to[degenerate], gleft[degenerate] = [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]
        k = len(grid)
        # each direction drawn, from every grid point in turn
        st, ct = np.repeat(np.sin(jt), k)[:, None], np.repeat(np.cos(jt), k)[:, None]
        to_all, left_all = np.tile(to, (len(jt), 1)), np.tile(gleft, (len(jt), 1))
        d = rotated(-st * left_all + ct * to_all, to_all, np.repeat(jp, k))
        origin = np.tile(grid, (len(jt), 1))
        ring = np.repeat(ring, k)
        share = np.full(len(d), 1.0 / k)
    else:
        left = _frame(toctr[None, :], toctr[None, :])[0]
        v = -np.sin(jt)[:, None] * left + np.cos(jt)[:, None] * toctr
        d = rotated(v, toctr, jp)
        origin = np.broadcast_to(center, d.shape).copy()
        share = np.ones(len(jt))
    return Emitted(origin, d, ring, share, thetas, draws, spread, maxtheta)


def projected_start(projector, origin, d, min_hit):
    """Photons through a light's ``projected_through`` object: (whether each photon from ``origin``
    along unit ``d`` meets the object, and the distance (N,) to where it leaves it for the last
    time, where POV-Ray starts the photon; the others are not shot)."""
    crossings = projector.intervals(origin, d).t
    if not crossings.shape[1]:
        return np.zeros(len(origin), bool), np.zeros(len(origin))
    crossings = np.where(np.isfinite(crossings) & (crossings > min_hit), crossings, -np.inf)
    last = crossings.max(axis=1)
    meets = np.isfinite(last)
    return meets, np.where(meets, last, 0.0)
