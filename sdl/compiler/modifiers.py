"""Object modifiers, applied in the order written: transforms, flags, textures,
pigments, finishes, normals, interiors, clipped_by.
"""
from __future__ import annotations

import copy

from lark import Token

from tracer import Node, Texture, Transform
from tracer.clip import Bounded, Clipped, clipped, inverted
from tracer.point_csg import with_point_clips
from tracer.instance import Instance
from tracer.node import walk
from tracer.scene import Interior
from tracer.textures import Layered, is_composite
from tracer.csg import CSG, Difference, Intersection, Union
from tracer.shapes import Blob, Cone, Lathe, Ovus, Poly, Prism, Quadric, Sor, Torus
from tracer.shapes.lemon import Lemon
from tracer.shapes.isosurface import Isosurface

from .. import values
from ..light import Light, LightUnion
from ..materials import (FinishEdit, InteriorTextureEdit, Material, MaterialTransform, NormalEdit, PigmentEdit, TextureEdit,
                         flatten, layered)
from .julia_inversion import forget_julia_inversions
from .negative_radius import MIXED, note_transform, place as place_negative_spheres
from .photons import ObjectPhotons, object_flags
from .radiosity import RadiosityImportance
from ..legacy_finish import promoted
from .uv_mapping import UVMappingFlag


class Flag(str):
    """An object modifier without a value: no_shadow, inverse, open, hollow, sturm."""


class ClipBy:
    """The objects of a clipped_by { ... } modifier."""

    def __init__(self, objects):
        self.objects = objects


class BoundBy:
    """The objects of a bounded_by { ... } modifier."""

    def __init__(self, objects):
        self.objects = objects


class Linked:
    """``bounded_by { clipped_by }`` or ``clipped_by { bounded_by }``: the one's objects for the other."""

    def __init__(self, make):
        self.make = make        # BoundBy or ClipBy


def at_top_level(node: Node) -> Node:
    """A scene's top-level object as POV-Ray links it into the scene: the bounding solids of
    one that is cheap to intersect (not CSG, a polynomial or a quadric) are dropped, its box
    kept ("unnecessary bounding object removed"); a union whose members all cast no shadow
    casts none (POV-Ray's union tests its members' no_shadow for photons only)."""
    bounded = node.target if isinstance(node, Clipped) else node
    if isinstance(bounded, Bounded) and not isinstance(bounded.target, (CSG, Poly, Quadric)):
        bounded.box_only()
    if type(node) is Union and node.items and all(_no_shadow(m) for m in node.items):
        node.no_shadow = True
    return node


def _no_shadow(node: Node) -> bool:
    """Whether the object was made no_shadow (an object { } copy keeps its target's flag)."""
    return node.no_shadow or (isinstance(node, Instance) and _no_shadow(node.target))


# the shapes whose own root solving sturm switches to Sturm sequences (a torus is robust already)
STURM_SHAPES = (Poly, Blob, Prism, Lathe, Sor, Ovus, Lemon)
# the shapes with an own open (their caps left out)
OPEN_SHAPES = (Cone, Isosurface, Prism, Sor, Lemon)


def _expanded(indexed):
    """The (index, modifier) pairs in order, a material's items in its place (at its index)."""
    for i, mod in indexed:
        if isinstance(mod, Material):
            for item in mod.items:
                yield i, item
        else:
            yield i, mod


def _fresh_copy(node: Node) -> Node:
    """A shallow copy of a node that counts as a separate leaf."""
    return node.clone()


# what POV-Ray keeps as attributes of an object, povc as nodes around it: object { }, clipped_by, bounded_by
_WRAPPERS = (Instance, Clipped, Bounded)


def _wrapped_shape(node: Node) -> Node:
    """The object under ``object { }``, clipped_by and bounded_by: the one whose type POV-Ray checks."""
    while isinstance(node, _WRAPPERS):
        node = node.target
    return node


def _own_wrapped_shape(node: Node) -> Node:
    """``_wrapped_shape``, copied (with the wrappers down to it) where a declared object is shared."""
    shared = False
    while isinstance(node, _WRAPPERS):
        shared = shared or isinstance(node, Instance)
        if shared:
            node.target = _fresh_copy(node.target)
        node = node.target
    return node


class ModifierRules:
    """The object modifiers' rules and ``apply_mods``."""

    def clipped_by(self, c):
        return ClipBy([self._instance(o.data, o) if isinstance(o, Token) else o for o in c])

    def bounded_by(self, c):
        return BoundBy([self._instance(o.data, o) if isinstance(o, Token) else o for o in c])

    def clipped_by_bounds(self, c):
        return Linked(ClipBy)

    def bounded_by_clips(self, c):
        return Linked(BoundBy)

    def flag(self, c):
        flag = Flag(c[0])
        if str(c[0]) in ("hollow", "sturm"):
            # hollow [on|off], sturm [on|off]: the value travels with the flag
            flag.on = True if len(c) < 2 or c[1] is None else values.truth(c[1])
        elif str(c[0]) in ("no_image", "no_reflection", "no_radiosity", "double_illuminate"):
            # POV-Ray: set when the optional value is above 0
            flag.on = True if len(c) < 2 or c[1] is None else self.num(c, 1, f"a float after {c[0]}") > 0.0
        return flag

    # modifiers, in order
    def apply_mods(self, node, mods, first_index):
        """``node`` with the modifiers ``mods`` applied in order, the first at child index ``first_index``."""
        return self.apply_mods_at(node, list(enumerate(mods, first_index)))

    def apply_mods_at(self, node, indexed):
        """``node`` with the (child index, modifier) pairs ``indexed`` applied in order, as one object's
        modifiers: an interior stays the object's whatever texture follows it, a second texture goes on
        top of the first, a later transform moves an interior's media.  For shapes whose own items
        (a julia fractal's max_iteration, an isosurface's function) sit among their modifiers, which
        must not be applied one call at a time (each call starts the object afresh)."""
        if isinstance(node, Light):
            for i, mod in indexed:
                if not isinstance(mod, Transform):
                    self.fail(i, "only transforms may modify a light_source here")
                node = node.transformed(mod)
            return node
        if isinstance(node, LightUnion):
            # a union of lights only: its transforms move them; POV-Ray ignores its textures
            for _, mod in indexed:
                if isinstance(mod, Transform):
                    node = node.transformed(mod)
            return node
        textures = 0
        painted = False             # whether a pigment, finish or normal made the object's texture here
        interior = None
        media_interior = None       # this object's interior with media, which later transforms move
        inside_at = []              # (index, node) of each interior_texture given
        uv_mapped = False           # after uv_mapping: the textures given are uv-mapped (sdl/compiler/uv_mapping.py)
        for i, mod in _expanded(indexed):
            if uv_mapped and isinstance(mod, (TextureEdit, PigmentEdit, NormalEdit, InteriorTextureEdit)):
                if isinstance(mod, TextureEdit) and node.texture is not None:
                    # a second texture: uv-mapped on its own, layered on top of the first
                    below, node.texture = node.texture, None
                    node = self.apply_mods(node, [mod], i)
                    self.uv_mapped_textures(node, i)
                    node.texture = self.convert(i, [below, node.texture], layered, float(self.version()) <= 3.1)
                    if interior is not None:
                        self._set_interior(node, interior)
                    continue
                node = self.apply_mods(node, [mod], i)
                self.uv_mapped_textures(node, i)
                continue
            if isinstance(mod, Transform):
                node.transformed(mod)
                note_transform(node, mod)
                forget_julia_inversions(node)       # POV-Ray's fractal loses its inversion here
                if media_interior is not None:
                    media_interior.media = tuple(m.transformed(mod) for m in media_interior.media)
                elif isinstance(node, Instance):
                    media_interior = self._instance_media(node, i)
            elif isinstance(mod, MaterialTransform):
                if node.texture is not None:
                    node.texture = node.texture.transformed(mod.transform)
            elif isinstance(mod, Flag):
                node = self._flag(node, mod, i)
            elif isinstance(mod, UVMappingFlag):
                self.uv_mapping_allowed(node, i)
                uv_mapped = True
            elif isinstance(mod, TextureEdit):
                texture = self.convert(i, mod, lambda m: m.build(self.default_texture))
                textures += 1
                # a second texture { } of the same object goes on top of the first (layers), and so does
                # a texture { } on top of the one a pigment, finish or normal made (POV-Ray links them)
                if textures > 1 or (painted and node.texture is not None):
                    texture = self.convert(i, [node.texture, texture], layered, float(self.version()) <= 3.1)
                node.texture = texture
                if interior is not None:        # the interior is the object's, whatever comes after it
                    self._set_interior(node, interior)
            elif isinstance(mod, PigmentEdit):
                painted = True
                texture = self.convert(i, node, self._own_texture)
                texture.interior_only = False
                texture.pigment = mod.apply(texture.pigment)
            elif isinstance(mod, FinishEdit):
                painted = True
                texture = self.convert(i, node, self._own_texture)
                texture.interior_only = False
                texture.finish = mod.apply(texture.finish)
            elif isinstance(mod, NormalEdit):
                painted = True
                texture = self.convert(i, node, self._own_texture)
                texture.interior_only = False
                texture.normal = mod.apply(texture.normal)
            elif isinstance(mod, InteriorTextureEdit):
                inner = self.convert(i, mod.edit, lambda m: m.build(self.default_texture))
                # a second interior_texture { } goes on top of the first, as a second texture { } does
                if inside_at and inside_at[-1][1] is node and node.interior_texture is not None:
                    inner = self.convert(i, [node.interior_texture, inner], layered, float(self.version()) <= 3.1)
                node.interior_texture = inner
                inside_at.append((i, node))
            elif isinstance(mod, Interior):
                if mod.media:
                    mod = media_interior = copy.copy(mod)
                interior = mod
                self._set_interior(node, mod)
            elif isinstance(mod, ObjectPhotons):
                node.photons = object_flags(mod, getattr(node, "photons", None))
            elif isinstance(mod, RadiosityImportance):
                if mod.value is not None:
                    node.radiosity_importance = mod.value       # tracer/radiosity/importance.py
            elif isinstance(mod, Linked):
                node = self._linked(node, mod, i)
            elif isinstance(mod, ClipBy):
                self._refuse_open_solids(node, i, "clipped by another object")
                for obj in mod.objects:
                    self._refuse_open_solids(obj, i, "used in clipped_by")
                if self.negative_spheres and type(node) is Union:
                    place_negative_spheres(node, MIXED)     # POV-Ray keeps a clipped union whole
                # later modifiers (transforms, textures) act on the clipped whole
                node = with_point_clips(clipped(node, mod.objects, origin=node.origin))
            elif isinstance(mod, BoundBy):
                for obj in mod.objects:
                    self._refuse_open_solids(obj, i, "used in bounded_by")
                node = Bounded(node, mod.objects, origin=node.origin)
            else:
                self.fail(i, f"unexpected {values.type_name(mod)} among object modifiers")
        for i, inner in inside_at:
            if inner.texture is None:
                self.fail(i, "Interior texture requires an exterior texture.")      # (POV-Ray's error)
        if node.texture is not None:
            node.texture = promoted(node.texture)       # a finish's old ior (sdl/legacy_finish.py)
            self.texture_over_light_groups(node)        # (sdl/compiler/light_groups.py)
        return node

    def _linked(self, node, link, i):
        """The bounds made the clips, or the clips the bounds, as POV-Ray links them."""
        have = Clipped if link.make is BoundBy else Bounded
        word, other = ("bounded_by", "clipped_by") if link.make is BoundBy else ("clipped_by", "bounded_by")
        if not isinstance(node, have):
            self.fail(i, f"'{word} {{ {other} }}' needs a {other} before it")
        solids = node.clips if have is Clipped else node.solids
        if link.make is BoundBy:
            # a clipped object is seen only where it meets its clips: bounding by them changes no pixel
            return node
        self._refuse_open_solids(node.target, i, "clipped by another object")
        return clipped(node, solids, origin=node.origin)

    def _flag(self, node, flag, i):
        """``node`` with the flag set (a new node where ``inverse`` re-clips a union)."""
        if flag == "no_shadow":
            node.no_shadow = True
        elif flag in ("no_image", "no_reflection"):
            setattr(node, flag, getattr(flag, "on", True))
        elif flag == "no_radiosity":
            # hides the object from radiosity's sample rays (tracer/no_radiosity.py)
            node.no_radiosity = bool(getattr(flag, "on", True))
        elif flag == "inverse":
            node = with_point_clips(inverted(node))
        elif flag == "open":
            if not isinstance(node, OPEN_SHAPES):          # Cylinder is a Cone
                # (the message predates isosurface, prism and sor; tests pin its wording)
                self.fail(i, "'open' applies only to cylinder and cone")
            node.open = True
        elif flag == "cutaway_textures":
            # untextured members show the textures around their cut faces (tracer/cutaway_textures.py)
            if not isinstance(_wrapped_shape(node), (Intersection, Difference)):
                self.fail(i, "cutaway_textures can only be used with intersection and difference.")
            node.cutaway_textures = True
        elif flag == "double_illuminate":
            # lit from both sides, the whole CSG tree below (tracer/double_illuminate.py)
            node.double_illuminate = getattr(flag, "on", True)
        elif flag == "hollow":
            # fog reaches inside hollow objects only (and tracer/solids.py hands the
            # flag down to CSG members that do not set their own, as POV-Ray does)
            node.hollow = getattr(flag, "on", True)
        elif flag == "sturm":
            # povc's torus solver is robust already (the origin moved to the bounding
            # sphere, the roots polished): Sturm's method would find the same roots
            shape = _wrapped_shape(node)
            if not isinstance(shape, STURM_SHAPES + (Torus,)):
                self.fail(i, "'sturm' applies only to poly, cubic, quartic, polynomial, blob, torus, ovus, lemon, prism, lathe and sor")
            if isinstance(shape, STURM_SHAPES):
                # object { Declared sturm }: this copy only
                _own_wrapped_shape(node).sturm = getattr(flag, "on", True)
        return node

    def _set_interior(self, node, interior):
        """Give the object (and the textured parts of a CSG) this interior.

        The tracer keeps interiors with textures, so textures are copied
        (declared ones stay as they were); instances' shared targets are
        not touched, nor members with an interior of their own (POV-Ray hands a CSG's interior
        only to the members without one).
        """
        previous = getattr(node.texture, "interior", None)
        # a texture made only to carry the interior is none to POV-Ray (cutaway_textures asks)
        bare = node.texture is None and not (isinstance(node, Instance) and node.target.texture is not None)
        if is_composite(node.texture):
            node.texture = node.texture.copy()
            node.texture.interior = interior
        else:
            self._own_texture(node).interior = interior
            if bare:
                node.texture.interior_only = True
        stack = list(node.children()) if not isinstance(node, Instance) else []
        while stack:
            child = stack.pop()
            if child.texture is not None:
                own = child.texture.interior
                if own is not None and own is not previous:
                    continue            # the member's own interior, and its members'
                child.texture = child.texture.copy()
                child.texture.interior = interior
            if not isinstance(child, Instance):
                stack.extend(child.children())

    def _instance_media(self, node, i):
        """For a moved copy of a declared object whose media have density patterns: its own copy of
        the interior, the densities carried by the copy's transform (None when there is none)."""
        target = node.target
        def patterned(texture):
            interior = getattr(texture, "interior", None)
            return interior is not None and any(m.densities for m in interior.media)
        inner = [n for n in walk([target]) if n is not target and n.texture is not None and patterned(n.texture)]
        if inner:
            self.fail(i, "media with density patterns inside a moved copy of a declared CSG object "
                      "(object { Declared transform }) are not supported yet")
        if node.texture is not None or target.texture is None or not patterned(target.texture):
            return None
        interior = copy.copy(target.texture.interior)
        texture = self._own_texture(node)
        interior.media = tuple(m.transformed(node.transform) for m in interior.media)
        texture.interior = interior
        return interior

    def _own_texture(self, node) -> Texture:
        """The node's texture, ready to be modified in place (made from the default if none).

        An instance of a textured object gets a copy of that texture, moved
        up onto the instance, and the target's root is copied without it
        (the root's own texture would otherwise win at render time).
        """
        if node.texture is None:
            target = node.target if isinstance(node, Instance) else None
            if target is not None and target.texture is not None:
                node.texture = target.texture.transformed(node.transform)
                node.target = _fresh_copy(target)
                node.target.texture = None
            else:
                node.texture = self.default_texture.copy()
        if is_composite(node.texture) and not isinstance(node.texture, Layered):
            raise ValueError("cannot layer over a patterned texture (texture_map, average): "
                             "a pigment, normal or finish after it")
        node.texture = flatten(node.texture.copy())
        if isinstance(node.texture, Layered):
            # a pigment, normal or finish after layers changes the top one
            node.texture.layers[0] = flatten(node.texture.layers[0])
            return node.texture.layers[0]
        return node.texture
