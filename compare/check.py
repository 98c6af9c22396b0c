"""``povc check SCENE.pov``: numerical trouble spots in a scene, found without rendering.

    povc check SCENE.pov [+W… +H… +Ldir]

The scene is parsed and compiled (nothing is traced) and its object tree is
inspected.  Each finding is a :class:`Warning` at the ``FILE:LINE:COL`` of the
object it concerns (every node carries ``.origin``):

* **coincident faces** -- planar faces of boxes, cylinder/cone caps, discs
  and planes of *different* operands of a ``difference``, ``intersection``
  or ``merge`` that lie in the same plane (within a relative tolerance) and
  overlap.  POV-Ray shows speckles there; povc resolves them but the result
  still depends on rounding.  Both objects are named with their locations.
* **isosurface max_gradient** -- the function's gradient, sampled on a grid
  in the container by finite differences, exceeds ``max_gradient``: parts of
  the surface may be missed (only when the scene has a
  ``tracer.shapes.Isosurface``).
* **beyond POV-Ray's limits** -- objects reaching farther than 1e7 from the
  camera (POV-Ray does not see past 1e7) or smaller than ~1e-4 across (below
  POV-Ray's fixed tolerances): POV-Ray's image will differ from what the
  geometry says.
* **degenerate transforms** -- a node's matrix with a huge condition number
  (near-singular, or extreme non-uniform scaling), or whose stored inverse
  does not invert it accurately.

``check_scene`` returns the warnings sorted by location; ``main_check`` prints
``FILE:LINE:COL: warning: message`` lines and returns 0 (1 for a scene error).
"""
from __future__ import annotations

import re
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

import sdl
from tracer import IDENTITY
from tracer.shapes import Box, Cone, Disc, Isosurface, Plane

from . import options as pov_options
from .options import RenderOptions
from .povc import load

# POV-Ray ignores intersections farther than this from the ray origin.
POVRAY_MAX_DISTANCE = 1e7
# Objects smaller than this are below POV-Ray's fixed intersection tolerances.
POVRAY_SMALL = 1e-4
# Faces whose planes are this close (relative to the faces' size) count as coincident.
COINCIDENT_TOLERANCE = 1e-6
# Condition numbers at least this large make a transform "near-singular".
CONDITION_LIMIT = 1e6
# Grid points per axis when sampling an isosurface's function.
GRADIENT_GRID = 24

CIRCLE_SIDES = 24


@dataclass(frozen=True, order=True)
class Warning:   # noqa: A001 -- the name the ``povc check`` interface asks for
    """One finding: where (``FILE:LINE:COL``) and what."""
    location: str
    message: str

    def __str__(self):
        return f"{self.location}: warning: {self.message}"


CheckWarning = Warning


def location_key(location: str):
    """Sort key for ``FILE:LINE:COL`` (numbers compared as numbers)."""
    m = re.match(r"^(.*):(\d+):(\d+)$", location or "")
    if not m:
        return (location or "", 0, 0)
    return (m.group(1), int(m.group(2)), int(m.group(3)))


# ---------------------------------------------------------------- the tree

@dataclass
class Leaf:
    node: object          # a tracer shape
    world: object         # Transform: the leaf's object space -> world


def _kids(node):
    return list(node.children())


def walk(node, parent_world, visit):
    """Call ``visit(node, world)`` for ``node`` and everything below it (world = node space -> world)."""
    world = node.transform.then(parent_world)
    visit(node, world)
    for child in _kids(node):
        walk(child, world, visit)


def leaves(node, parent_world):
    out = []

    def visit(n, world):
        if not _kids(n):
            out.append(Leaf(n, world))
    walk(node, parent_world, visit)
    return out


def describe(node) -> str:
    name = getattr(node, "name", type(node).__name__.lower())
    origin = getattr(node, "origin", "")
    return f"{name} ({origin})" if origin else name


# ---------------------------------------------------------------- planar faces

@dataclass
class Face:
    leaf: Leaf
    label: str
    normal: np.ndarray              # unit, world
    point: np.ndarray               # a point of the face, world
    polygon: np.ndarray | None      # (K, 3) world vertices of a convex face; None: infinite plane

    @property
    def size(self) -> float:
        if self.polygon is None:
            return 0.0
        return float(np.max(np.ptp(self.polygon, axis=0)))


def _world_face(leaf, label, local_normal, local_polygon=None, local_point=None):
    w = leaf.world
    n = w.normal(np.asarray(local_normal, float)[None, :])[0]
    length = np.linalg.norm(n)
    if not np.isfinite(length) or length == 0:
        return None
    n = n / length
    if local_polygon is not None:
        poly = w.point(np.asarray(local_polygon, float))
        return Face(leaf, label, n, poly.mean(axis=0), poly)
    return Face(leaf, label, n, w.point(np.asarray(local_point, float)[None, :])[0], None)


def _circle(radius, z):
    a = np.linspace(0, 2 * np.pi, CIRCLE_SIDES, endpoint=False)
    return np.stack([radius * np.cos(a), radius * np.sin(a), np.full_like(a, z)], axis=1)


def planar_faces(leaf: Leaf) -> list[Face]:
    """The planar faces of a leaf shape, in world space."""
    node, faces = leaf.node, []
    if isinstance(node, Box):
        lo, hi = node.lo, node.hi
        for axis, name in enumerate("xyz"):
            u, v = [k for k in range(3) if k != axis]
            for side, value, sign in (("-", lo[axis], -1.0), ("+", hi[axis], 1.0)):
                corners = []
                for a, b in ((0, 0), (1, 0), (1, 1), (0, 1)):
                    p = np.zeros(3)
                    p[axis] = value
                    p[u] = (lo[u], hi[u])[a]
                    p[v] = (lo[v], hi[v])[b]
                    corners.append(p)
                n = np.zeros(3)
                n[axis] = sign
                faces.append(_world_face(leaf, f"{side}{name} face", n, corners))
    elif isinstance(node, Cone):            # cylinders too; object space axis is z
        if not node.open:
            for label, radius, z, sign in (("base cap", node.r0, 0.0, -1.0),
                                           ("cap", node.r1, node.length, 1.0)):
                if radius > 0:
                    faces.append(_world_face(leaf, label, (0, 0, sign), _circle(radius, z)))
    elif isinstance(node, Disc):
        faces.append(_world_face(leaf, "disc", (0, 0, 1), _circle(node.radius, 0.0)))
    elif isinstance(node, Plane):
        faces.append(_world_face(leaf, "plane", node.normal, local_point=node.normal * node.distance))
    return [f for f in faces if f is not None]


def _basis(n):
    helper = np.array([1.0, 0, 0]) if abs(n[0]) < 0.9 else np.array([0, 1.0, 0])
    u = np.cross(n, helper)
    u /= np.linalg.norm(u)
    return u, np.cross(n, u)


def _overlap(f: Face, g: Face, eps: float) -> bool:
    """Whether two coplanar faces share an area (more than touching along an edge)."""
    if f.polygon is None or g.polygon is None:
        return True
    u, v = _basis(f.normal)
    a = np.stack([f.polygon @ u, f.polygon @ v], axis=1)
    b = np.stack([g.polygon @ u, g.polygon @ v], axis=1)
    for poly in (a, b):                      # separating axes: the edge normals of both
        edges = np.roll(poly, -1, axis=0) - poly
        for e in edges:
            axis = np.array([-e[1], e[0]])
            length = np.linalg.norm(axis)
            if length == 0:
                continue
            axis /= length
            pa, pb = a @ axis, b @ axis
            if pa.max() <= pb.min() + eps or pb.max() <= pa.min() + eps:
                return False
    return True


def _plane_text(face: Face) -> str:
    n, d = face.normal, float(face.normal @ face.point)
    k = int(np.argmax(np.abs(n)))
    if abs(abs(n[k]) - 1) < 1e-12:
        return f"{'xyz'[k]} = {d * np.sign(n[k]) + 0.0:.6g}"
    return f"the plane <{n[0]:.4g}, {n[1]:.4g}, {n[2]:.4g}> . p = {d:.6g}"


def coincidence(f: Face, g: Face, tolerance: float):
    """None, or (gap, scale) when faces f and g lie in the same plane and overlap."""
    if abs(float(f.normal @ g.normal)) < 1 - 1e-10:
        return None
    scale = max(f.size, g.size, 1e-300)
    if f.polygon is None and g.polygon is None:
        scale = max(abs(float(f.normal @ f.point)), abs(float(g.normal @ g.point)), 1.0)
    # the largest distance of one face's vertices from the other's plane
    if g.polygon is not None:
        gap = float(np.max(np.abs((g.polygon - f.point) @ f.normal)))
    elif f.polygon is not None:
        gap = float(np.max(np.abs((f.polygon - g.point) @ g.normal)))
    else:
        gap = abs(float((g.point - f.point) @ f.normal))
    if gap > tolerance * scale:
        return None
    if not _overlap(f, g, 1e-9 * scale):
        return None
    return gap, scale


CSG_CHECKED = {"difference", "intersection", "merge"}


def _operand_pairs(kind, n):
    if kind == "difference":
        return [(0, j) for j in range(1, n)]
    return [(i, j) for i in range(n) for j in range(i + 1, n)]


def coincident_faces(scene, tolerance=COINCIDENT_TOLERANCE) -> list[Warning]:
    out, seen = [], set()

    def visit(node, world):
        kind = type(node).__name__.lower()
        if kind not in CSG_CHECKED or len(_kids(node)) < 2:
            return
        groups = [[f for leaf in leaves(child, world) for f in planar_faces(leaf)] for child in _kids(node)]
        for i, j in _operand_pairs(kind, len(groups)):
            by_pair = {}
            for f in groups[i]:
                for g in groups[j]:
                    if f.leaf.node is g.leaf.node:
                        continue
                    hit = coincidence(f, g, tolerance)
                    if hit is None:
                        continue
                    by_pair.setdefault((id(f.leaf.node), id(g.leaf.node)), []).append((f, g, *hit))
            for key, found in by_pair.items():
                if key in seen:
                    continue
                seen.add(key)
                a, b = found[0][0].leaf.node, found[0][1].leaf.node
                first, second = sorted([a, b], key=lambda x: location_key(getattr(x, "origin", "")))
                exact = all(gap <= 1e-12 * scale for _, _, gap, scale in found)
                planes = sorted({_plane_text(f) for f, _, _, _ in found})
                faces = ", ".join(sorted({f"{f.label} / {g.label}" for f, g, _, _ in found}))
                worst = max(gap for _, _, gap, _ in found)
                what = "coincident faces" if exact else f"nearly coincident faces (gap {worst:.3g})"
                out.append(Warning(
                    getattr(second, "origin", "") or getattr(node, "origin", ""),
                    f"{what} in {kind} ({getattr(node, 'origin', '')}): {describe(a)} and "
                    f"{describe(b)} share {', '.join(planes)} ({faces}); POV-Ray may show speckles "
                    "there, and which surface wins depends on rounding"))

    for obj in scene.objects:
        walk(obj, IDENTITY, visit)
    return out


# ---------------------------------------------------------------- isosurfaces

def isosurface_gradients(scene, grid=GRADIENT_GRID) -> list[Warning]:
    out = []

    def visit(node, world):
        if not isinstance(node, Isosurface):
            return
        lo, hi = (np.asarray(x, float) for x in node.local_bounds())
        axes = [np.linspace(lo[k], hi[k], grid) for k in range(3)]
        x, y, z = np.meshgrid(*axes, indexing="ij")
        p = np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1)
        with np.errstate(all="ignore"):
            values = np.asarray(node.f(p), float).reshape(x.shape)
            steps = [max(a[1] - a[0], 1e-300) for a in axes]
            grads = np.gradient(values, *steps)
            magnitude = np.sqrt(sum(g * g for g in grads))
        if node.container == "sphere":
            inside = np.linalg.norm(p - node.center, axis=1).reshape(x.shape) <= node.radius
            magnitude = np.where(inside, magnitude, 0.0)
        finite = magnitude[np.isfinite(magnitude)]
        if not finite.size:
            out.append(Warning(node.origin, "isosurface: the function is not finite anywhere in its container"))
            return
        peak = float(finite.max())
        if peak > node.max_gradient:
            out.append(Warning(node.origin,
                               f"isosurface: the function's gradient reaches {peak:.4g} (sampled on a "
                               f"{grid}^3 grid in its container) but max_gradient is {node.max_gradient:.4g}; "
                               f"parts of the surface may be missed (try max_gradient {peak * 1.1:.3g})"))

    for obj in scene.objects:
        walk(obj, IDENTITY, visit)
    return out


# ---------------------------------------------------------------- POV-Ray's limits

def _world_corners(leaf: Leaf):
    b = leaf.node.local_bounds()
    if b is None:
        return None
    lo, hi = (np.asarray(x, float) for x in b)
    corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
    return leaf.world.point(corners)


def povray_limits(scene) -> list[Warning]:
    camera = np.asarray(scene.camera.location, float)
    out = []
    for obj in scene.objects:
        for leaf in leaves(obj, IDENTITY):
            node = leaf.node
            if isinstance(node, Plane):
                n = leaf.world.normal(node.normal[None, :])[0]
                n /= np.linalg.norm(n)
                point = leaf.world.point((node.normal * node.distance)[None, :])[0]
                gap = abs(float((camera - point) @ n))
                if gap > POVRAY_MAX_DISTANCE:
                    out.append(Warning(node.origin, f"{node.name} is {gap:.3g} from the camera, beyond "
                                       f"POV-Ray's {POVRAY_MAX_DISTANCE:g} limit: neither renderer will show it"))
                continue
            corners = _world_corners(leaf)
            if corners is None or not np.all(np.isfinite(corners)):
                continue
            far = float(np.max(np.linalg.norm(corners - camera, axis=1)))
            size = float(np.max(np.ptp(corners, axis=0)))
            if far > POVRAY_MAX_DISTANCE:
                near = float(np.min(np.linalg.norm(corners - camera, axis=1)))
                whole = "all of it" if near > POVRAY_MAX_DISTANCE else "the part beyond it"
                out.append(Warning(node.origin, f"{node.name} reaches {far:.3g} from the camera, beyond "
                                   f"POV-Ray's {POVRAY_MAX_DISTANCE:g} limit: POV-Ray does not show {whole}"))
            if size < POVRAY_SMALL:
                out.append(Warning(node.origin, f"{node.name} is only {size:.3g} across, below POV-Ray's "
                                   f"intersection and shadow tolerances (~{POVRAY_SMALL:g}): POV-Ray's image "
                                   "will differ from povc's"))
    return out


# ---------------------------------------------------------------- transforms

def degenerate_transforms(scene, limit=CONDITION_LIMIT) -> list[Warning]:
    out = []

    def visit(node, world):
        t = node.transform
        if t is IDENTITY:
            return
        m = t.matrix[:3, :3]
        with np.errstate(all="ignore"):
            cond = float(np.linalg.cond(m))
            residual = float(np.max(np.abs(t.matrix @ t.inverse - np.eye(4))))
        if not np.isfinite(cond) or cond >= limit:
            digits = np.log10(cond) if np.isfinite(cond) else 16
            out.append(Warning(node.origin, f"{node.name}'s transform is nearly singular (condition number "
                               f"{cond:.3g}): about {digits:.0f} of 16 digits are lost in its hits and normals"))
        elif residual > 1e-8:
            out.append(Warning(node.origin, f"{node.name}'s transform and its inverse disagree by {residual:.3g} "
                               "(built through a near-singular step)"))

    for obj in scene.objects:
        walk(obj, IDENTITY, visit)
    return out


# ---------------------------------------------------------------- the command

def check_model(scene, *, tolerance=COINCIDENT_TOLERANCE) -> list[Warning]:
    """Every warning about a compiled ``tracer.Scene``, sorted by location."""
    found = (coincident_faces(scene, tolerance) + isosurface_gradients(scene)
             + povray_limits(scene) + degenerate_transforms(scene))
    unique = list(dict.fromkeys(found))
    return sorted(unique, key=lambda w: (location_key(w.location), w.message))


def check_scene(path, options=None, *, tolerance=COINCIDENT_TOLERANCE) -> list[Warning]:
    """Parse and compile ``path`` (no rendering) and return its warnings; raises sdl.SceneError."""
    options = options or RenderOptions()
    return check_model(load(Path(path), options), tolerance=tolerance)


def main_check(argv=None) -> int:
    """``povc check SCENE.pov [+W… +H… +L…]``: print warnings; 0 (even with warnings), 1 for a scene error."""
    argv = list(sys.argv[1:] if argv is None else argv)
    if any(a in ("-h", "--help") for a in argv):
        print("usage: povc check SCENE.pov [+W<n> +H<n> +L<dir>]\n\n"
              "Parse and compile the scene without rendering, and warn about what may render\n"
              "badly or differ from POV-Ray: coincident CSG faces, isosurfaces whose sampled\n"
              "gradient exceeds max_gradient, geometry beyond POV-Ray's 1e7 limit or under its\n"
              "tolerances, near-singular transforms.  Exit 0 (even with warnings), 1 for an error.")
        return 0
    try:
        pov_args, rest = pov_options.split_args(argv)
        opts = pov_options.parse(pov_args)
    except ValueError as e:
        print(f"povc check: {e}", file=sys.stderr)
        return 1
    scenes = [a for a in rest if not a.startswith("-")] or ([opts.input] if opts.input else [])
    unknown = [a for a in rest if a.startswith("-")]
    if unknown or len(scenes) != 1:
        print("usage: povc check SCENE.pov [+W<n> +H<n> +L<dir>]"
              + (f" (unknown: {' '.join(unknown)})" if unknown else ""), file=sys.stderr)
        return 1
    try:
        warnings = check_scene(scenes[0], opts)
    except sdl.SceneError as e:
        print(str(e), file=sys.stderr)
        return 1
    except (OSError, RecursionError) as e:
        print(f"povc check: {e}", file=sys.stderr)
        return 1
    for w in warnings:
        print(w)
    return 0


if __name__ == "__main__":
    sys.exit(main_check())
