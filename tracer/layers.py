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

from dataclasses import dataclass

import numpy as np

from .patterns.maps import blend_entries
from .patterns.surface import rows_of
from .pigments import pigment_colors, texture_ids, transmitted_filter
from .scene import Finish, Texture
from .patterns import Solid
from .blob_textures import BlobTextures
from .textures import Average, TextureMap
from .transform import IDENTITY


@dataclass
class Entries:
    """The weighted stacks hits resolve to; one row per entry."""
    row: np.ndarray        # (E,) the hit each entry belongs to
    weight: np.ndarray     # (E,) its share of the hit's colour
    point: np.ndarray      # (E, 3) where its layers are evaluated (their parent's space)
    layers: np.ndarray     # (E, K) texture ids of its layers, the top first; -1 pads
    owner: np.ndarray      # (E,) the hit's own texture id (its object's interior)

    @property
    def identity(self) -> bool:
        """Whether each hit is one entry of one layer, in order (plain textures only)."""
        return self.layers.shape[1] == 1 and len(self.row) == len(self.owner) and bool(
            np.all(self.row == np.arange(len(self.row))))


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
        if isinstance(texture, BlobTextures):        # entries at the blob's own point: weights vary by point
            return ("blob", texture, [self._tree(t, textures, outer, owner) for t in texture.textures])
        ids = []
        for layer in texture.plain():
            ids.append(len(textures))
            self.outer[len(textures)], self.owners[len(textures)] = outer, owner
            textures.append(layer)
        return ("stack", ids)


def entries(ps, tex, ppoint, surface=None) -> Entries:
    """The entries (``Entries``) hits with texture ids ``tex`` at texture points ``ppoint`` resolve to
    (``surface``: the hits, for texture maps of the patterns that need them)."""
    n = len(tex)
    table = ps.composites
    if not table or not any(int(t) in table.trees for t in texture_ids(tex)):
        return Entries(np.arange(n), np.ones(n), ppoint, tex[:, None], tex)
    parts = []
    plain = np.ones(n, bool)
    for tid in texture_ids(tex):
        tree = table.trees.get(int(tid))
        if tree is None:
            continue
        rows = np.nonzero(tex == tid)[0]
        plain[rows] = False
        _expand(tree, rows, ppoint[rows], np.ones(len(rows)), parts, rows_of(surface, rows))
    rows = np.nonzero(plain)[0]
    parts.append((rows, np.ones(len(rows)), ppoint[rows], [tex[rows]]))
    depth = max(len(ids) for *_, ids in parts)
    layers = np.concatenate([_pad(ids, len(r), depth) for r, _, _, ids in parts])
    row = np.concatenate([r for r, *_ in parts])
    return Entries(row, np.concatenate([w for _, w, _, _ in parts]),
                   np.concatenate([p for _, _, p, _ in parts]), layers, tex[row])


def _pad(ids, count, depth) -> np.ndarray:
    out = np.full((count, depth), -1, np.int64)
    for k, i in enumerate(ids):
        out[:, k] = i
    return out


def _expand(tree, rows, points, weights, parts, surface=None):
    """Append (rows, weights, points, layer ids) for the stacks ``tree`` resolves to at ``points``
    (``surface`` the hits of those rows, or None)."""
    kind = tree[0]
    if kind == "stack":
        parts.append((rows, weights, points, tree[1]))
        return
    texture, children = tree[1], tree[2]
    value, q = texture.point_for_entries(points, surface)
    if kind == "average":
        for share, child in zip(texture.weights, children):
            _expand(child, rows, q, weights * share, parts, surface)
        return
    if kind == "blob":
        for k, child in enumerate(children):
            sel = np.nonzero(value[:, k] > 0)[0]
            if len(sel):
                _expand(child, rows[sel], q[sel], weights[sel] * value[sel, k], parts, rows_of(surface, sel))
        return
    prev, cur, frac = blend_entries(texture.values, value)
    for k, child in enumerate(children):
        # POV-Ray blends the entry at or above the value ("cur") by frac and the one below by 1 - frac
        share = np.where(cur == k, frac, 0.0) + np.where((prev == k) & (prev != cur), 1.0 - frac, 0.0)
        share = np.where((prev == cur) & (cur == k), 1.0, share)
        sel = np.nonzero(share > 0)[0]
        if len(sel):
            _expand(child, rows[sel], q[sel], weights[sel] * share[sel], parts, rows_of(surface, sel))


def tree_needs_surface(tree) -> bool:
    """Whether a composite's tree has a texture map of a pattern that needs the hit (slope, aoi)."""
    if tree[0] == "stack":
        return False
    texture, children = tree[1], tree[2]
    return (isinstance(texture, TextureMap) and texture.pattern.needs_surface) or any(
        tree_needs_surface(child) for child in children)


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
