"""light_group { OBJECTS LIGHTS [transforms] [global_lights BOOL] [photons { }] }: the compiler's rule.

As POV-Ray 3.7 reads it (``Parse_Light_Group``): a union of its objects whose light sources
(the ones written directly in it) light only its objects, and are not lights of the scene;
``global_lights`` (off unless given; alone it means on) lets the scene's lights light them
too.  Only transforms and a photons { } block follow the members (POV-Ray allows no texture on
the group itself).
A union of light sources inside the group is not the group's: POV-Ray makes those lights
global.  The lighting itself is ``tracer.light_group``'s.
"""
from __future__ import annotations

import copy

from tracer import Transform
from tracer.instance import Instance
from tracer.light_group import LightGroup
from tracer.node import Node, walk

from ..light import Light, LightUnion
from ..values import to_float
from .photons import ObjectPhotons, object_flags


class LightGroupRules:
    """The light_group rule, and the placements of a declared group (each later one a copy)."""

    def global_lights(self, c):
        return ("global_lights", True if c[0] is None else self.convert(0, c[0], to_float, "a float global_lights") > 0.5)

    def light_group(self, c):
        token = c[0]
        members, lights, loose = [], [], []
        for i, item in enumerate(c[1:], 1):
            if isinstance(item, Node):
                members.append((i, item))
            elif isinstance(item, Light):
                if item.looks_like is not None:
                    self.fail(i, "a light_source with looks_like inside light_group is not supported yet")
                lights.append(item.light)
            elif isinstance(item, LightUnion):
                loose.extend(light.light for light in item.lights)     # global lights, as in POV-Ray
        members = [(i, self._own_member(member)) for i, member in members]
        for i, member in members:
            self._give_default_texture(member, i)
        group = LightGroup([m for _, m in members], lights, origin=self.origin(token))
        group.carried_lights = tuple(loose)
        for i, item in enumerate(c[1:], 1):
            if isinstance(item, Transform):
                group.transformed(item)
            elif isinstance(item, tuple) and item[0] == "global_lights":
                group.global_lights = item[1]
            elif isinstance(item, ObjectPhotons):
                # (POV-Ray sets them on the group, whose members take them as a union's do)
                group.photons = object_flags(item, getattr(group, "photons", None))
        return group

    def _give_default_texture(self, member, i):
        """POV-Ray gives each object of the group without a texture its own copy of the default
        texture; here the member carries it, so that its texture id is the group's alone."""
        if _textured_throughout(member):
            return
        default = self.default_texture
        if not (default.pigment.is_constant and default.normal is None):
            self.fail(i, "an object without a texture in a light_group, under a patterned #default "
                         "texture, is not supported yet")
        member.texture = default
        self.__dict__.setdefault("_default_textured", set()).add(id(member))

    def texture_over_light_groups(self, node):
        """``node``'s texture given to the objects of the light groups under it that had none of their
        own: POV-Ray's Post_Process copies a parent's texture into each child without one, and povc
        gave those objects the default texture when their group was read (``_give_default_texture``),
        so it is replaced, carried into each object's parent space.  A declared object placed here is
        copied first, so that its other placements keep the default."""
        filled = self.__dict__.get("_default_textured")
        if not filled or node.texture is None:
            return

        def holds_filled(n) -> bool:
            return any(id(m) in filled for m in walk([n]))

        def visit(n, up):
            """``up``: ``n``'s own space -> ``node``'s parent space."""
            if isinstance(n, Instance) and holds_filled(n.target):
                memo = {}
                n.target = copy.deepcopy(n.target, memo)
                filled.update(id(memo[key]) for key in list(filled) if key in memo)
            for child in n.children():
                if id(child) in filled:
                    child.texture = node.texture.transformed(up.inverted())
                    filled.discard(id(child))
                elif child.texture is None:
                    visit(child, child.transform.then(up))

        if holds_filled(node):
            visit(node, node.transform)

    def placed_light_groups(self, target, token):
        """The node a placement of the declared object ``target`` stands for: ``target`` itself, or,
        where it holds a light_group placed already, a copy of it (POV-Ray copies a declared
        object at every use): each placement's objects get texture ids of their own, so that each
        is lit by its own placement's lights.  The copies' members that got the default texture
        are noted as the originals' are (``texture_over_light_groups``)."""
        placed = self.__dict__.setdefault("_placed_light_groups", set())
        found = self.__dict__.setdefault("_light_groups_found", {})     # id of a declared object -> its groups
        if id(target) not in found:
            found[id(target)] = (target, [n for n in walk([target]) if isinstance(n, LightGroup)])
        groups = found[id(target)][1]
        if not any(id(group) in placed for group in groups):
            placed.update(id(group) for group in groups)
            return target
        return self._copied(target)

    def _own_member(self, member):
        """A member of a group as the group's own: one holding a declared object (an instance's
        shared target) is a copy, as POV-Ray copies a declared object at every use.  Lighting is
        chosen per texture id, so the same declared object in two groups, or in a group and
        outside, would otherwise be lit everywhere by the last group's lights (advanced/abyss)."""
        if not any(isinstance(n, Instance) for n in walk([member])):
            return member
        return self._copied(member)

    def _copied(self, node):
        """A deep copy of ``node``; its members that got the default texture are noted as the
        originals' are (``texture_over_light_groups``)."""
        memo = {}
        copied = copy.deepcopy(node, memo)
        filled = self.__dict__.get("_default_textured")
        if filled:
            filled.update(id(memo[key]) for key in list(filled) if key in memo)
        return copied


def _textured_throughout(node) -> bool:
    """Whether every leaf under ``node`` has a texture on its way up to ``node``."""
    if node.texture is not None:
        return True
    children = node.children()
    return bool(children) and all(_textured_throughout(child) for child in children)

