"""Object modifiers, applied in the order written: transforms, flags, textures,
pigments, finishes, normals, interiors, clipped_by.
"""
from __future__ import annotations

from lark import Token

from tracer import Node, Texture, Transform
from tracer.clip import Clipped
from tracer.instance import Instance
from tracer.scene import Interior
from tracer.shapes import Cone
from tracer.shapes.isosurface import Isosurface

from .. import values
from ..light import Light
from ..materials import FinishEdit, NormalEdit, PigmentEdit, TextureEdit, flatten


class Flag(str):
    """An object modifier without a value: no_shadow, inverse, open, hollow."""


class ClipBy:
    """The objects of a clipped_by { ... } modifier."""

    def __init__(self, objects):
        self.objects = objects


def _fresh_copy(node: Node) -> Node:
    """A shallow copy of a node that counts as a separate leaf."""
    return node.clone()


class ModifierRules:
    """The object modifiers' rules and ``apply_mods``."""

    def clipped_by(self, c):
        return ClipBy([self._instance(o.data, o) if isinstance(o, Token) else o for o in c])

    def flag(self, c):
        flag = Flag(c[0])
        if str(c[0]) == "hollow":
            # hollow [on|off]: the value travels with the flag
            flag.on = True if len(c) < 2 or c[1] is None else values.truth(c[1])
        return flag

    # modifiers, in order
    def apply_mods(self, node, mods, first_index):
        if isinstance(node, Light):
            for i, mod in enumerate(mods, first_index):
                if not isinstance(mod, Transform):
                    self.fail(i, "only transforms may modify a light_source here")
                node = node.transformed(mod)
            return node
        textures = 0
        for i, mod in enumerate(mods, first_index):
            if isinstance(mod, TextureEdit):
                textures += 1
                if textures == 2:
                    self.fail(i, "layered textures (texture { ... } texture { ... }) are not supported yet")
            if isinstance(mod, Transform):
                node.transformed(mod)
            elif isinstance(mod, Flag):
                self._flag(node, mod, i)
            elif isinstance(mod, TextureEdit):
                node.texture = mod.build(self.default_texture)
            elif isinstance(mod, PigmentEdit):
                texture = self._own_texture(node)
                texture.pigment = mod.apply(texture.pigment)
            elif isinstance(mod, FinishEdit):
                texture = self._own_texture(node)
                texture.finish = mod.apply(texture.finish)
            elif isinstance(mod, NormalEdit):
                texture = self._own_texture(node)
                texture.normal = mod.apply(texture.normal)
            elif isinstance(mod, Interior):
                self._set_interior(node, mod)
            elif isinstance(mod, ClipBy):
                self._refuse_open_solids(node, i, "clipped by another object")
                for obj in mod.objects:
                    self._refuse_open_solids(obj, i, "used in clipped_by")
                # later modifiers (transforms, textures) act on the clipped whole
                node = Clipped(node, mod.objects, origin=node.origin)
            else:
                self.fail(i, f"unexpected {values.type_name(mod)} among object modifiers")
        return node

    def _flag(self, node, flag, i):
        if flag == "no_shadow":
            node.no_shadow = True
        elif flag == "inverse":
            node.inverse = not node.inverse
        elif flag == "open":
            if not isinstance(node, (Cone, Isosurface)):          # Cylinder is a Cone
                # (the message predates isosurface; tests pin its wording)
                self.fail(i, "'open' applies only to cylinder and cone")
            node.open = True
        elif flag == "hollow":
            # fog reaches inside hollow objects only (and tracer/solids.py hands the
            # flag down to CSG members that do not set their own, as POV-Ray does)
            node.hollow = getattr(flag, "on", True)

    def _set_interior(self, node, interior):
        """Give the object (and the textured parts of a CSG) this interior.

        The tracer keeps interiors with textures, so textures are copied
        (declared ones stay as they were); instances' shared targets are
        not touched.
        """
        self._own_texture(node).interior = interior
        stack = list(node.children()) if not isinstance(node, Instance) else []
        while stack:
            child = stack.pop()
            if child.texture is not None:
                child.texture = child.texture.copy()
                child.texture.interior = interior
            if not isinstance(child, Instance):
                stack.extend(child.children())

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
        node.texture = flatten(node.texture.copy())
        return node.texture
