"""What a hit's texture resolves to: weighted stacks of plain layers (POV-Ray 3.7's rules).

A plain texture is one stack of one layer.  A layered texture is one stack of
several, the top first.  A texture map resolves, at each point, to the one
or two entries around its pattern's value, weighted by the blend; an average
to all its entries, weighted; both hand their entries the point their pattern
saw.  So every hit becomes a few *entries*: (the hit, a weight, the point its
layers are evaluated at, the stack's texture ids), and the hit's colour is the
weighted sum of its entries' colours, each lit completely.

How a stack is lit (``integrator.shade_entries``), top layer first:

    filter = 1, trans = 1
    for each layer while trans > adc_bailout:
        colour  += filter * (the layer lit with its own finish and normal)
        mirrors += the layer's reflection (not filtered), traced with its normal
        filter  *= the layer's pigment rgb * its filter + its transmit
        trans    = min(1, |grey(filter)|)
    colour += filter * (light through the surface, refracted at the top layer's normal)

A shadow ray through a stack keeps the product of every layer's filter.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from .patterns.maps import blend_entries
from .patterns.surface import rows_of
from .pigments import pigment_colors, texture_ids, transmitted_filter
from .scene import Finish, Texture
from .patterns import Solid
from .blob_textures import BlobTextures
from .cutaway_textures import CutawayTextures
from .textures import Average, TextureMap
from .transform import IDENTITY
from .uv_textures import UVMappedComposite
from .vertex_textures import VertexTextures


@dataclass
class Entries:
    """The weighted stacks hits resolve to; one row per entry."""
    row: np.ndarray        # (E,) the hit each entry belongs to
    weight: np.ndarray     # (E,) its share of the hit's colour
    point: np.ndarray      # (E, 3) where its layers are evaluated (their parent's space)
    layers: np.ndarray     # (E, K) texture ids of its layers, the top first; -1 pads
    owner: np.ndarray      # (E,) the hit's own texture id (its object's interior)
    # (E, 3) the normal its intersection holds as its stack begins (``left_normal``'s), or None: the raw one
    normal: np.ndarray | None = None

    @property
    def identity(self) -> bool:
        """Whether each hit is one entry of one layer, in order, that layer its own texture (plain
        textures only: a map resolving to one entry per hit has other layers than the hits' ids)."""
        return self.layers.shape[1] == 1 and len(self.row) == len(self.owner) and bool(
            np.all(self.row == np.arange(len(self.row)))) and bool(np.all(self.layers[:, 0] == self.owner))


class CompositeTable:
    """The composite textures of a prepared scene as trees over the texture ids of their plain layers.

    ``register`` appends each plain layer to the scene's list of textures (its
    own id: its finish and normal are gathered like any texture's) and keeps,
    per layer id, the transform from the space its point is evaluated in to
    the owner's (a map's transforms), which its normal pattern needs.
    """

    def __init__(self):
        self.trees = {}         # texture id of a composite -> its tree
        self.outer = {}         # layer texture id -> transform from its evaluation space to the owner's
        self.owners = {}        # layer texture id -> the composite's texture id
        self.world = set()      # layer texture ids whose outer space stands for world space (uv_textures.py)

    def __bool__(self):
        return bool(self.trees)

    def register(self, composite, textures: list) -> int:
        """Append a stand-in for ``composite`` (its interior) and its layers to ``textures``; its id."""
        tid = len(textures)
        textures.append(Texture(Solid((0, 0, 0)), Finish(), interior=composite.interior))
        self.trees[tid] = self._tree(composite, textures, IDENTITY, tid)
        return tid

    def _tree(self, texture, textures, outer, owner):
        if isinstance(texture, TextureMap):
            inner = texture.pattern.linear_transform().then(outer)
            return ("map", texture, [self._tree(t, textures, inner, owner) for t in texture.textures])
        if isinstance(texture, Average):
            inner = texture.linear_transform().then(outer)
            return ("average", texture, [self._tree(t, textures, inner, owner) for t in texture.textures])
        if isinstance(texture, VertexTextures):
            inner = texture.linear_transform().then(outer)
            return ("vertex", texture, [self._tree(t, textures, inner, owner) for t in texture.textures])
        if isinstance(texture, UVMappedComposite):   # the inner texture from the uv point (its own space)
            space = texture.normal_space()
            first = len(textures)
            tree = ("uv", texture, [self._tree(texture.inner, textures, IDENTITY if space is None
                                               else space.then(outer), owner)])
            if space is None:
                self.world.update(range(first, len(textures)))
            return tree
        if isinstance(texture, BlobTextures):        # entries at the blob's own point: weights vary by point
            return ("weighted", texture, [self._tree(t, textures, outer, owner) for t in texture.textures])
        if isinstance(texture, CutawayTextures):     # entries in the outermost CSG's space, weights by point
            inner = texture.linear_transform().then(outer)
            return ("weighted", texture, [self._tree(t, textures, inner, owner) for t in texture.textures])
        ids = []
        for layer in texture.plain():
            ids.append(len(textures))
            self.outer[len(textures)], self.owners[len(textures)] = outer, owner
            textures.append(layer)
        return ("stack", ids)


def entries(ps, tex, ppoint, surface=None, left_normal=None) -> Entries:
    """The entries (``Entries``) hits with texture ids ``tex`` at texture points ``ppoint`` resolve to
    (``surface``: the hits, for texture maps of the patterns that need them).

    ``left_normal(layer ids, rows, points)``, where given, is the normal a stack of layers leaves
    on the hit as POV-Ray shades it (its last perturbed one, or None): POV-Ray's slope and aoi read
    the intersection's normal as the textures shaded before them left it, so a map's pattern
    met after an entry with a normal sees that entry's normal (``_Walk``)."""
    n = len(tex)
    table = ps.composites
    if not table or not any(int(t) in table.trees for t in texture_ids(tex)):
        return Entries(np.arange(n), np.ones(n), ppoint, tex[:, None], tex)
    walk = _Walk(ps.settings.adc_bailout, surface, left_normal)
    plain = np.ones(n, bool)
    for tid in texture_ids(tex):
        tree = table.trees.get(int(tid))
        if tree is None:
            continue
        rows = np.nonzero(tex == tid)[0]
        plain[rows] = False
        _expand(tree, rows, ppoint[rows], np.ones(len(rows)), walk)
    parts = walk.parts
    rows = np.nonzero(plain)[0]
    walk.stack(rows, np.ones(len(rows)), ppoint[rows], [tex[rows]], settle=False)
    depth = max(len(ids) for *_, ids in parts)
    layers = np.concatenate([_pad(ids, len(r), depth) for r, _, _, ids in parts])
    row = np.concatenate([r for r, *_ in parts])
    held = None if walk.normal is None else np.concatenate(walk.held)
    # in the hits' order, each hit's entries in the order its tree gave them: POV-Ray shades hit after
    # hit, and what a hit's shading leaves behind (radiosity's samples) is seen by the hits after it
    order = np.argsort(row, kind="stable")
    return Entries(row[order], np.concatenate([w for _, w, _, _ in parts])[order],
                   np.concatenate([p for _, _, p, _ in parts])[order], layers[order], tex[row[order]],
                   None if held is None else held[order])


class _Walk:
    """What expanding the hits' trees gathers and carries: the parts found (rows, weights, points,
    layer ids), the adc_bailout below which vertex textures are left out (as POV-Ray leaves out a
    hit's neglectable textures), and with ``left_normal`` the normal each hit's intersection holds
    as POV-Ray's shading order leaves it: a map's pattern first, then its entry at or above the
    value, then the one below."""

    def __init__(self, bailout, surface, left_normal):
        self.parts, self.bailout, self.surface, self.left_normal = [], bailout, surface, left_normal
        self.normal = None if surface is None or left_normal is None else surface.normal.copy()
        self.held = []          # per part: the normal its hits hold as its stack begins

    def surface_of(self, rows):
        """The hits ``rows``' surface, with the normal they hold now."""
        if self.surface is None:
            return None
        here = self.surface.rows(rows)
        return here if self.normal is None else replace(here, normal=self.normal[rows])

    def stack(self, rows, weights, points, ids, settle=True):
        self.parts.append((rows, weights, points, ids))
        if self.normal is None:
            return
        self.held.append(self.normal[rows].copy())
        if settle and len(rows):
            left = self.left_normal(ids, rows, points)
            if left is not None:
                self.normal[rows] = left


def _pad(ids, count, depth) -> np.ndarray:
    out = np.full((count, depth), -1, np.int64)
    for k, i in enumerate(ids):
        out[:, k] = i
    return out


def _expand(tree, rows, points, weights, walk: _Walk):
    """Gather in ``walk`` the stacks ``tree`` resolves to at ``points`` for the hits ``rows``."""
    kind = tree[0]
    if kind == "stack":
        walk.stack(rows, weights, points, tree[1])
        return
    texture, children = tree[1], tree[2]
    value, q = texture.point_for_entries(points, walk.surface_of(rows))
    if kind == "uv":
        _expand(children[0], rows, q, weights, walk)
        return
    if kind == "average":
        for share, child in zip(texture.weights, children):
            _expand(child, rows, q, weights * share, walk)
        return
    if kind == "vertex":
        # the textures at the corners of the face hit, by the hit's corner weights
        shares = texture.shares(walk.surface_of(rows))
        for k, child in enumerate(children):
            keep = shares[:, k] >= walk.bailout if walk.bailout > 0 else shares[:, k] != 0
            sel = np.nonzero(keep)[0]
            if len(sel):
                _expand(child, rows[sel], q[sel], weights[sel] * shares[sel, k], walk)
        return
    if kind == "weighted":
        for k, child in enumerate(children):
            sel = np.nonzero(value[:, k] > 0)[0]
            if len(sel):
                _expand(child, rows[sel], q[sel], weights[sel] * value[sel, k], walk)
        return
    prev, cur, frac = blend_entries(texture.values, value)
    # POV-Ray shades the entry at or above the value ("cur", by frac) first, then the one below (by 1 - frac)
    for k, child in enumerate(children):
        share = np.where((prev == cur) & (cur == k), 1.0, np.where(cur == k, frac, 0.0))
        sel = np.nonzero((cur == k) & (share > 0))[0]
        if len(sel):
            _expand(child, rows[sel], q[sel], weights[sel] * share[sel], walk)
    for k, child in enumerate(children):
        sel = np.nonzero((prev == k) & (prev != cur) & (1.0 - frac > 0))[0]
        if len(sel):
            _expand(child, rows[sel], q[sel], weights[sel] * (1.0 - frac[sel]), walk)


def tree_needs_surface(tree) -> bool:
    """Whether a composite's tree has a texture map of a pattern that needs the hit (slope, aoi), or
    vertex textures (the face hit)."""
    if tree[0] == "stack":
        return False
    if tree[0] in ("vertex", "uv"):
        return True
    texture, children = tree[1], tree[2]
    return (isinstance(texture, TextureMap) and texture.pattern.needs_surface) or any(
        tree_needs_surface(child) for child in children)


def tree_uses_uv(tree) -> bool:
    """Whether a composite's tree is uv-mapped somewhere (``tracer/uv_textures.py``): its hits need their uv."""
    return tree[0] == "uv" or (tree[0] != "stack" and any(tree_uses_uv(child) for child in tree[2]))


def blocker_filters(ps, tex, ppoint, surface=None, layer_factor=None):
    """(the colour (N, 3) light keeps passing through each blocker's surface, whether it stops it
    altogether (N,)) for shadow rays: a stack keeps the product of its layers' filters, a map the
    blend of its entries'.  ``surface``: the blockers' hits as the shadow rays meet them;
    ``layer_factor(layer textures, points, hits)``: a factor per layer besides its filter (caustics)."""
    e = entries(ps, tex, ppoint, surface)
    if e.identity:
        pig = pigment_colors(ps, tex, ppoint, surface)
        opaque = np.abs(pig[:, 3]) + np.abs(pig[:, 4]) < ps.settings.adc_bailout
        kept = transmitted_filter(pig)
        if layer_factor is not None:
            kept = kept * layer_factor(tex, ppoint, np.arange(len(tex)))[:, None]
        return np.where(opaque[:, None], 0.0, kept), opaque
    kept = np.ones((len(e.row), 3))
    for k in range(e.layers.shape[1]):
        a = np.nonzero(e.layers[:, k] >= 0)[0]
        kept[a] *= transmitted_filter(pigment_colors(ps, e.layers[a, k], e.point[a], rows_of(surface, e.row[a])))
        if layer_factor is not None:
            kept[a] *= layer_factor(e.layers[a, k], e.point[a], e.row[a])[:, None]
    out = np.zeros((len(tex), 3))
    np.add.at(out, e.row, kept * e.weight[:, None])
    return out, ~np.any(out != 0.0, axis=1)


def scatter(e: Entries, colors, n) -> np.ndarray:
    """The hits' colours (n, 3): each entry's colour (E, 3) times its weight, summed per hit."""
    if e.identity:
        return colors
    out = np.zeros((n, 3))
    np.add.at(out, e.row, colors * e.weight[:, None])
    return out
