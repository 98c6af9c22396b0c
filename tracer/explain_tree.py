"""One pixel's ray tree, recorded while the integrator traces it.

``record_pixel`` traces one pixel through ``tracer/integrator.py`` (the numpy
path, which every scene can take) with a recorder listening at the integrator's
own stage functions: every ``trace`` call is a level of rays (primary, reflected,
refracted), every ``closest_hit`` their hits, every ``shadow_filter`` /
``shadow_blocked`` the shadow rays and their verdicts.  Nothing is traced twice
for the picture except the blocker's name: a blocked shadow ray is asked again,
by the integrator's own ``shadow_hit``, which object blocked it.  Each stage is replaced in
every module whose code calls it (``_WRAPPED``).

The recorder replaces those module functions only inside ``recording`` and puts
them back afterwards; it keeps no state of its own outside the record.
"""
from __future__ import annotations

from contextlib import contextmanager
from dataclasses import dataclass, field

import numpy as np

from . import integrator, light_reaching, shadow_rays
from . import lighting as L
from .prepared_scene import PreparedScene

PRIMARY, REFLECTED, REFRACTED, TOTAL_INTERNAL = "primary", "reflected", "refracted", "total internal reflection"


@dataclass
class ShadowRay:
    light: int                 # index into the scene's lights
    origin: np.ndarray         # world space, the shaded point
    direction: np.ndarray      # unit, towards the light
    distance: float            # to the light along ``direction``
    passed: np.ndarray         # (3,) the fraction of the light's colour that arrived
    blocker_leaf: int = -1     # leaf id of the first shadow caster on the way (-1: none)
    blocker_t: float = np.inf
    at_hit: bool = True        # from the ray's hit point (False: from a point along the ray, for its media)

    @property
    def blocked(self) -> bool:
        return not bool(np.any(self.passed))


@dataclass
class TreeRay:
    index: int
    parent: int                # index of the ray whose hit spawned it (-1 for the primary)
    kind: str                  # PRIMARY, REFLECTED, REFRACTED or TOTAL_INTERNAL
    level: int                 # POV-Ray's trace level (1 for the primary ray)
    weight: float              # the ray's weight, against adc_bailout
    origin: np.ndarray         # world space
    direction: np.ndarray      # unit, world space
    t: float = np.inf          # the closest hit (inf: the ray escaped)
    normal: np.ndarray | None = None   # world space, not normalised, as the hit stage gives it
    leaf: int = -1             # leaf id of the shape hit
    color: np.ndarray | None = None    # (3,) linear colour the ray brought back
    shadows: list = field(default_factory=list)

    @property
    def point(self) -> np.ndarray:
        return self.origin + self.t * self.direction


@dataclass
class PixelTrace:
    x: int
    y: int
    rays: list                 # TreeRay, in the order the integrator traced them
    color: np.ndarray          # (4,) colour and transmittance, as ``trace_pixels`` returns it
    light_positions: np.ndarray


class _Recorder:
    """Listens at the integrator's stage functions (the originals are kept to call on)."""

    def __init__(self, ps: PreparedScene, original: dict):
        self.ps, self.original = ps, original
        self.rays: list[TreeRay] = []
        self.frames: list[dict] = []          # the trace calls under way: their rays, flags
        self.in_shadow_filter = 0

    # -- the stage functions, wrapped ---------------------------------------------------------
    def trace(self, ps, o, d, level, weight, *args, **kw):
        parent = self.frames[-1] if self.frames else None
        reflected = bool(kw.get("reflected", False))
        if parent is None:
            kind = PRIMARY
        elif parent["transmitting"]:
            kind = TOTAL_INTERNAL if reflected and not parent["reflected"] else REFRACTED
        else:
            kind = REFLECTED
        weight = np.broadcast_to(np.asarray(weight, float), (len(o),))
        rows = []
        for i in range(len(o)):
            ray = TreeRay(len(self.rays), self._parent_of(parent, o[i]), kind, int(level), float(weight[i]),
                          np.array(o[i], float), np.array(d[i], float))
            self.rays.append(ray)
            rows.append(ray)
        frame = {"rays": rows, "transmitting": False, "reflected": reflected, "hit": False}
        self.frames.append(frame)
        try:
            color = self.original["trace"](ps, o, d, level, weight, *args, **kw)
        finally:
            self.frames.pop()
        for ray, c in zip(rows, color):
            ray.color = np.array(c, float)
        return color

    def transmitted(self, *args, **kw):
        frame = self.frames[-1]
        was, frame["transmitting"] = frame["transmitting"], True
        try:
            return self.original["transmitted"](*args, **kw)
        finally:
            frame["transmitting"] = was

    def closest_hit(self, ps, o, d, tmin, tmax, *args, **kw):
        hit = self.original["closest_hit"](ps, o, d, tmin, tmax, *args, **kw)
        frame = self.frames[-1] if self.frames else None
        if frame is not None and not frame["hit"] and len(o) == len(frame["rays"]):
            frame["hit"] = True        # the frame's own rays (trace asks first, for all of them)
            for ray, t, n, leaf in zip(frame["rays"], hit.t, hit.normal, hit.leaf):
                ray.t, ray.normal, ray.leaf = float(t), np.array(n, float), int(leaf)
        return hit

    def shadow_filter(self, ps, p, l, dist, *args, **kw):
        self.in_shadow_filter += 1
        try:
            passed = self.original["shadow_filter"](ps, p, l, dist, *args, **kw)
        finally:
            self.in_shadow_filter -= 1
        if not self.in_shadow_filter:
            tol = ps.shadow_tolerance
            self._shadows(ps, p, l, dist, passed, tol)
        return passed

    def shadow_blocked(self, ps, o, d, tmin, tmax):
        blocked = self.original["shadow_blocked"](ps, o, d, tmin, tmax)
        if not self.in_shadow_filter:
            dist = np.broadcast_to(np.asarray(tmax, float), (len(o),)) + tmin
            passed = np.where(blocked[:, None], 0.0, 1.0) * np.ones((len(o), 3))
            self._shadows(ps, o, d, dist, passed, tmin)
        return blocked

    # -- bookkeeping ---------------------------------------------------------------------------
    def _parent_of(self, frame, origin) -> int:
        """The ray of the enclosing trace call whose hit point the new ray starts from."""
        if frame is None:
            return -1
        hits = [r for r in frame["rays"] if np.isfinite(r.t)]
        if not hits:
            return frame["rays"][0].index
        gap = [np.linalg.norm(r.point - origin) for r in hits]
        return hits[int(np.argmin(gap))].index

    def _shadows(self, ps, p, l, dist, passed, tol):
        if not self.frames or not len(p):
            return
        frame = self.frames[-1]
        towards, _, _ = L.lights_toward(ps.light_positions, ps.light_spec, p)
        light = np.argmax(np.einsum("lij,ij->li", towards, l), axis=0)     # the light each ray aims at
        blocked = ~np.any(passed, axis=1)
        blocker = None
        if blocked.any():
            b = np.nonzero(blocked)[0]
            blocker = self.original["shadow_hit"](ps, p[b], l[b], tol, np.asarray(dist, float)[b] - tol)
        k = 0
        for i in range(len(p)):
            owner = self.rays[self._parent_of(frame, p[i])]
            shadow = ShadowRay(int(light[i]), np.array(p[i], float), np.array(l[i], float), float(dist[i]),
                               np.array(passed[i], float))
            if blocked[i]:
                shadow.blocker_leaf, shadow.blocker_t = int(blocker.leaf[k]), float(blocker.t[k])
                k += 1
            if np.isfinite(owner.t):
                shadow.at_hit = bool(np.linalg.norm(p[i] - owner.point) <= 1e-6 * max(1.0, owner.t))
            else:
                shadow.at_hit = False
            owner.shadows.append(shadow)


# each stage listened at, and the modules whose code calls it by that name (the first holds it)
_WRAPPED = {"trace": (integrator,), "transmitted": (integrator,), "closest_hit": (integrator,),
            "shadow_filter": (shadow_rays, light_reaching), "shadow_blocked": (shadow_rays, light_reaching)}


@contextmanager
def recording(ps: PreparedScene):
    """Inside the block, the integrator's stages report to the recorder this yields."""
    original = {name: getattr(modules[0], name) for name, modules in _WRAPPED.items()}
    original["shadow_hit"] = shadow_rays.shadow_hit
    recorder = _Recorder(ps, original)
    try:
        for name, modules in _WRAPPED.items():
            for module in modules:
                setattr(module, name, getattr(recorder, name))
        yield recorder
    finally:
        for name, modules in _WRAPPED.items():
            for module in modules:
                setattr(module, name, original[name])


def record_pixel(scene, width: int, height: int, x: int, y: int, ps: PreparedScene | None = None) -> PixelTrace:
    """The ray tree of pixel (x, y) of a width x height render, as the numpy integrator traces it."""
    ps = PreparedScene(scene) if ps is None else ps
    ps.path_tables = None          # this ray through the numpy path: its stages are the ones recorded
    with recording(ps) as recorder:
        color = integrator.trace_pixels(ps, width, height, np.array([float(x)]), np.array([float(y)]))
    return PixelTrace(x, y, recorder.rays, np.array(color[0], float), ps.light_positions.copy())
