"""Test oracle: the lemon from the geometry of its revolved arc, in world space, by marching rays.

A second reading of POV-Ray's lemon (lemon.cpp), written from the shape's description and not
from the tracer's module: the meridian is the arc of the circle of the inner radius through the
two rims, its centre on the far side of the axis (the one of the two centres on the rims'
perpendicular bisector nearer to the axis' other side); an inner radius too small for any such
circle is raised to the circle centred on the axis.  A point is inside when it lies between the
two end planes and within that circle revolved.  Crossings along a ray are where a dense march
of the inside test changes, refined by bisection, so they know nothing of quartics.
"""
import numpy as np


class LemonOracle:
    """The lemon { <apex>, apex_radius, <base>, base_radius, inner_radius } in world units."""

    def __init__(self, apex, apex_radius, base, base_radius, inner_radius):
        self.apex, self.base = np.asarray(apex, float), np.asarray(base, float)
        axis = self.apex - self.base
        self.length = float(np.linalg.norm(axis))
        self.axis = axis / self.length
        rims = np.array([[base_radius, 0.0], [apex_radius, self.length]])   # (distance from axis, height)
        # the circle centred on the axis through both rims
        on_axis = (apex_radius ** 2 + self.length ** 2 - base_radius ** 2) / (2.0 * self.length)
        smallest = np.hypot(base_radius, on_axis)
        self.radius = max(float(inner_radius), smallest)
        middle = rims.mean(axis=0)
        chord = rims[1] - rims[0]
        half = np.linalg.norm(chord) / 2.0
        across = np.array([chord[1], -chord[0]]) / (2.0 * half)        # perpendicular to the chord
        reach = np.sqrt(max(self.radius ** 2 - half ** 2, 0.0))
        centres = [middle + reach * across, middle - reach * across]
        self.centre = min(centres, key=lambda c: c[0])                  # the one across the axis
        self.widest = max(base_radius, apex_radius, self.radius + self.centre[0]
                          if 0.0 <= self.centre[1] <= self.length else 0.0)

    def meridian(self, p):
        """(distance from the axis, height along it) of world points (N, 3)."""
        rel = np.asarray(p, float) - self.base
        height = rel @ self.axis
        return np.linalg.norm(rel - height[:, None] * self.axis, axis=1), height

    def inside(self, p):
        rho, height = self.meridian(p)
        return ((height >= 0.0) & (height <= self.length)
                & (np.hypot(rho - self.centre[0], height - self.centre[1]) < self.radius))

    def surface_distance(self, p):
        """How far world points are from the surface (side or cap), for checking found crossings."""
        rho, height = self.meridian(p)
        side = np.abs(np.hypot(rho - self.centre[0], height - self.centre[1]) - self.radius)
        side = np.where((height >= -1e-9) & (height <= self.length + 1e-9), side, np.inf)
        caps = np.minimum(np.abs(height), np.abs(height - self.length))
        caps = np.where(np.hypot(rho - self.centre[0], height - self.centre[1]) <= self.radius + 1e-9, caps, np.inf)
        return np.minimum(side, caps)

    def outward(self, p):
        """The outward unit normals at world points on the surface (N, 3)."""
        rho, height = self.meridian(p)
        rel = np.asarray(p, float) - self.base
        radial = rel - height[:, None] * self.axis
        radial /= np.where(rho > 0, rho, 1.0)[:, None]
        n = ((rho - self.centre[0])[:, None] * radial + (height - self.centre[1])[:, None] * self.axis)
        n /= np.linalg.norm(n, axis=1)[:, None]
        side_gap = np.abs(np.hypot(rho - self.centre[0], height - self.centre[1]) - self.radius)
        cap_gap = np.minimum(np.abs(height), np.abs(height - self.length))
        on_side = side_gap < cap_gap
        cap = np.where((np.abs(height) < np.abs(height - self.length))[:, None], -self.axis, self.axis)
        return np.where(on_side[:, None], n, cap)

    def crossings(self, o, d, steps=4000, refine=60):
        """The crossings (ray parameters, sorted; one list per ray) of rays o + t d, world space."""
        o, d = np.asarray(o, float), np.asarray(d, float)
        centre = self.base + 0.5 * self.length * self.axis
        bound = 1.01 * np.hypot(self.widest, 0.5 * self.length)
        dd = np.einsum("ij,ij->i", d, d)
        b = np.einsum("ij,ij->i", o - centre, d) / dd
        c = (np.einsum("ij,ij->i", o - centre, o - centre) - bound * bound) / dd
        disc = b * b - c
        out = [np.zeros(0) for _ in range(len(o))]
        for k in np.nonzero(disc > 0)[0]:
            lo, hi = -b[k] - np.sqrt(disc[k]), -b[k] + np.sqrt(disc[k])
            t = np.linspace(lo, hi, steps)
            held = self.inside(o[k] + t[:, None] * d[k])
            change = np.nonzero(held[1:] != held[:-1])[0]
            a, z = t[change], t[change + 1]
            was = held[change]
            for _ in range(refine):
                m = 0.5 * (a + z)
                now = self.inside(o[k] + m[:, None] * d[k])
                a, z = np.where(now == was, m, a), np.where(now == was, z, m)
            out[k] = 0.5 * (a + z)
        return out
