"""Normal perturbation: ``normal { PATTERN [bump_size] ... }`` as POV-Ray 3.7 does it (Perturb_Normal).

A normal pattern tilts the surface normal used for lighting and reflection
without moving the surface.  The work happens in pattern space: the hit
point goes there by the inverse of the pattern's chain of transforms (as a
pigment's point does), then through the turbulence warp; the normal goes by
the transpose of the chain's linear part (the inverse of the inverse
transpose that carries normals forward), made unit length before and after
unless ``no_bump_scale``.  There the pattern changes it
(``tracer/normal_patterns.py``), and it comes back by the inverse transpose,
made unit length again.

Three ways to change it, chosen as POV-Ray chooses them:

* a ``normal_map { [v normal { ... }] ... }`` (not on ``average``): the
  pattern's value (through frequency, phase and wave) picks the two entries
  around it; each perturbs the normal, at the same point, and the two are
  blended linearly;
* a pattern with a normal function of its own (bumps, dents, wrinkles,
  ripples, waves, quilted, facets, bump_map, and ``average``, which weights
  its entries' normals);
* any other pattern (checker too): its value (through its ``slope_map`` when
  given) at four points around the hit, ``accuracy`` apart, tilts the normal
  down its slope.

A block pattern with a normal per block (``checker normal { A } normal { B }``,
``hexagon N1 N2 N3``) is a normal_map at the block values 0, 1, 2, ...
A ``warp { }`` in a normal moves the point as in a pigment
(``patterns/warps.py``: the transforms written after the last warp first,
then the warps and the transforms between them in order, the pattern's own
turbulence last); the normal is turned by the transforms alone, the warps
skipped, as POV-Ray's Warp_Normal and UnWarp_Normal do.

The normal perturbed is the raw one after it has been turned to face the
ray; the result is unit length and is not turned again.
"""
from __future__ import annotations

import copy
from dataclasses import dataclass

import numpy as np

from .patterns import PATTERNS, Checker, PatternPigment
from .patterns.maps import blend_entries
from .patterns.warps import WarpedSpace, warp_points
from .transform import IDENTITY, Transform
from . import normal_patterns

# the patterns with a normal function of their own (POV-Ray's norm-only patterns), and the
# kinds only a normal has
OWN_FUNCTIONS = tuple(normal_patterns.OWN)
NORMAL_ONLY = ("facets", "average", "checker", "bump_map")
# a normal without a pattern: only the settings a #default normal { bump_size b } gives later ones
NO_PATTERN = "none"
# the kinds the compiled kernel perturbs itself (tracer/paths.py)
COMPILED_KINDS = ("bumps", "dents", "wrinkles")
KINDS = tuple(dict.fromkeys(COMPILED_KINDS + OWN_FUNCTIONS + NORMAL_ONLY + tuple(PATTERNS) + (NO_PATTERN,)))


@dataclass
class Normal(WarpedSpace):
    """A normal pattern: ``kind`` with strength ``amount`` (bump_size), its own ``transform`` and ``warps``.

    ``transform`` maps the space of the pattern's warps (pattern space when
    it has none) to the texture's space (the texture's own transform and the
    frame of the owner come after it); ``warps`` (``WarpedSpace``) follow it.
    ``noise_generator`` None means the scene's global one.  ``source`` is the
    registered pattern's pigment (no transform, no map) that holds its
    wave, frequency, phase, turbulence and own modifiers and gives its
    values; facets and average have none.  ``slope_map`` is ((value, height,
    slope), ...), ``normal_map`` (and an average's entries) ((value, Normal), ...).
    """
    kind: str
    amount: float = 0.5
    transform: Transform = IDENTITY
    noise_generator: int | None = None
    accuracy: float = 0.02
    no_bump_scale: bool = False
    source: PatternPigment | None = None
    slope_map: tuple | None = None
    normal_map: tuple | None = None
    size: float = 0.1          # facets: the size of its facets
    coords: float = 0.0        # facets: 0 facets by the normal's direction, else by the point (and its weight)
    metric: float = 2.0        # facets: the distance's exponent
    image: object = None       # bump_map: the image (tracer.patterns.image_map.ImageMap)
    bump_indices: object = None  # bump_map with use_index on a palette image: its indices as an ImageMap
    warps: tuple = ()          # warps and the transforms written before them, in the order a point meets them

    def __post_init__(self):
        if self.kind not in KINDS:
            raise ValueError(f"the '{self.kind}' normal pattern is not supported yet")
        self.amount = float(self.amount)
        if self.source is None and self.kind in PATTERNS:
            self.source = PatternPigment(self.kind)
        if self.source is not None and self.noise_generator is not None:
            self.source = self.source.copy()
            self.source.noise_generator = self.noise_generator

    # the normal a uv_mapping wraps (tracer/uv_mapping.py's UVMappedNormal), None for the others
    uv_inner = None

    def copy(self) -> "Normal":
        return copy.copy(self)

    def transformed(self, t: Transform) -> "Normal":
        out = self.copy()
        out.transform = self.transform.then(t)
        return out

    def with_setting(self, name: str, value) -> "Normal":
        """A copy with one setting changed (``noise_generator`` reaches the pattern's pigment too)."""
        out = self.copy()
        setattr(out, name, value)
        if name == "noise_generator" and out.source is not None:
            out.source = out.source.copy()
            out.source.noise_generator = value
        return out

    @property
    def compiled(self) -> bool:
        """Whether the compiled kernel perturbs with this normal itself (bumps, dents, wrinkles, plain)."""
        turbulent = self.source is not None and self.source.turbulence is not None and np.any(self.source.turbulence)
        return (self.kind in COMPILED_KINDS and self.normal_map is None and not self.no_bump_scale
                and not turbulent and not self.warps)

    def values(self, q) -> np.ndarray:
        """The pattern's values (N,) at warped pattern-space points (frequency, phase, wave applied)."""
        if self.kind == "checker":
            return Checker.cells(q).astype(np.float64)
        return self.source.shaped_values(q)

    def turbulent_points(self, q) -> np.ndarray:
        """Pattern-space points after the pattern's turbulence warp."""
        return q if self.source is None else self.source.turbulent_points(q)


def _unit(v):
    length = np.sqrt(np.einsum("ij,ij->i", v, v))
    return v / np.where(length > 0, length, 1.0)[:, None]


def _into(n, linear, scale: bool):
    """Normals into pattern space (POV-Ray's Warp_Normal): by the transpose of ``linear``."""
    m = _unit(n) if scale else n
    m = m @ linear
    return _unit(m) if scale else m


def _back(n, inverse, scale: bool):
    """Normals out of pattern space (UnWarp_Normal): by the inverse transpose."""
    m = _unit(n) if scale else n
    m = m @ inverse
    return _unit(m) if scale else m


def perturb(pattern: Normal, chain: Transform, n, q, generator: int = 2, uv=None) -> np.ndarray:
    """Perturbed unit normals (N, 3), in the frame of ``n``.

    ``chain`` maps the space of the pattern's warps (``pattern.transform``
    undone) to the frame of the normals ``n`` (N, 3); ``q`` are the hit
    points already in that space (pattern space when it has no warps);
    ``uv`` (N, 2) the shapes' uv there, for the uv-mapped entries of a normal_map.
    """
    out = _perturb(pattern, chain.matrix[:3, :3], chain.inverse[:3, :3], np.asarray(n, float),
                   np.asarray(q, float), generator, pattern.no_bump_scale, uv)
    return _unit(out)


def _perturb(pattern: Normal, linear, inverse, n, q, generator, no_bump_scale, uv=None):
    """``n`` perturbed by ``pattern`` whose transform's linear part (and inverse) are given; ``q`` in its space."""
    if pattern.kind == NO_PATTERN:
        raise ValueError("No normal type given.")
    scale = not no_bump_scale
    if pattern.warps:
        linear, inverse = _through_warps(pattern.warps, linear, inverse)
        q = warp_points(pattern.warps, q)
    m = _into(n, linear, scale)
    q = pattern.turbulent_points(q)
    if pattern.normal_map is not None and pattern.kind != "average":
        m = _mapped(pattern, m, q, generator, no_bump_scale, uv)
    elif pattern.kind == "average":
        m = _average(pattern, m, q, generator, no_bump_scale, uv)
    elif pattern.kind in normal_patterns.OWN:
        m = normal_patterns.OWN[pattern.kind](pattern, m, q, generator)
    else:
        m = normal_patterns.sloped(pattern, m, q)
    return _back(m, inverse, scale)


def _through_warps(warps, linear, inverse):
    """The linear part (and its inverse) of the chain into the space after ``warps``: their
    transforms composed in, the warps themselves skipped (POV-Ray turns normals by transforms only)."""
    for step in warps:
        if isinstance(step, Transform):
            linear = linear @ step.matrix[:3, :3]
            inverse = step.inverse[:3, :3] @ inverse
    return linear, inverse


def _entry(entry: Normal, m, q, generator, no_bump_scale, uv=None):
    """An entry's normal (of a normal_map or average) perturbing ``m`` at ``q``, both in the outer pattern's space.
    A uv-mapped entry perturbs ``m`` at <u, v, 0> instead, and is made unit there (POV-Ray's)."""
    if entry.uv_inner is not None:
        if uv is None:
            raise ValueError("a uv_mapping normal_map entry needs a surface with uv coordinates")
        at_uv = np.column_stack([uv, np.zeros(len(uv))])
        return _unit(_entry(entry.uv_inner, m, at_uv, generator, no_bump_scale or entry.no_bump_scale, uv))
    t = entry.transform
    inner = q if t is IDENTITY else t.inverse_point(q)
    return _perturb(entry, t.matrix[:3, :3], t.inverse[:3, :3], m, inner, generator,
                    no_bump_scale or entry.no_bump_scale, uv)


def _mapped(pattern: Normal, m, q, generator, no_bump_scale, uv=None):
    """normal_map: the entries around the pattern's value, each perturbing ``m``, blended linearly."""
    keys = np.float32([v for v, _ in pattern.normal_map]).astype(np.float64)
    prev, cur, frac = blend_entries(keys, pattern.values(q))
    out = np.zeros_like(m)
    for k, (_, entry) in enumerate(pattern.normal_map):
        share = np.where(cur == k, np.where(prev == cur, 1.0, frac), 0.0) + np.where(
            (prev == k) & (prev != cur), 1.0 - frac, 0.0)
        rows = np.nonzero(share)[0]
        if len(rows):
            out[rows] += share[rows, None] * _entry(entry, m[rows], q[rows], generator, no_bump_scale,
                                                    None if uv is None else uv[rows])
    return out


def _average(pattern: Normal, m, q, generator, no_bump_scale, uv=None):
    """average normal_map: the entries' normals weighted by their values (single precision, as POV-Ray keeps them)."""
    weights = np.float32([v for v, _ in pattern.normal_map])
    total = np.float32(weights.sum(dtype=np.float32))
    out = np.zeros_like(m)
    for w, (_, entry) in zip(weights.astype(np.float64), pattern.normal_map):
        out += w * _entry(entry, m, q, generator, no_bump_scale, uv)
    return out / float(total)


def normal_frames(objects) -> dict:
    """For each node whose own texture (or interior_texture) has a normal pattern: the transform (id(node) -> Transform)
    from the frame its texture's points are resolved in (its parent's space) to world space.

    povc resolves a texture's point in the space of the node's parent, while
    hit normals are in world space; the perturbation needs the transforms of
    every ancestor.  A node shared by placements with different transforms
    (an object instanced twice) has no single frame: ValueError.
    """
    frames = {}
    seen = set()

    def walk(node, frame):
        key = (id(node), frame.matrix.tobytes())
        if key in seen:
            return
        seen.add(key)
        texture, inside = getattr(node, "texture", None), getattr(node, "interior_texture", None)
        if any(t is not None and getattr(t, "normal", None) is not None for t in (texture, inside)):
            prev = frames.get(id(node))
            if prev is None:
                frames[id(node)] = frame
            elif not np.allclose(prev.matrix, frame.matrix):
                raise ValueError("normal{} inside a transformed instance is not supported yet "
                                 "(the object is placed more than once with different transforms)")
        inner = frame if node.transform is IDENTITY else node.transform.then(frame)
        for child in node.children():
            walk(child, inner)

    for obj in objects:
        walk(obj, IDENTITY)
    return frames
