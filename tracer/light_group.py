"""light_group: lights that light only the objects grouped with them (POV-Ray 3.7's rules).

A ``LightGroup`` is a union of objects holding its own lights, in its own space (they move
with the group's transforms).  Its objects are lit by its lights, and by the scene's global
lights only with ``global_lights on``; the group's lights light nothing else.  Shadows are
POV-Ray's: every object of the scene, in a group or not, casts them from every light.
Inside nested groups an object is lit by its innermost group's lights, as POV-Ray promotes
them (the outer group's reach the inner group, not its members).

Lighting is chosen per texture id: ``light_masks`` gives each id the lights that shine on it.
"""
from __future__ import annotations

import numpy as np

from .csg import Union
from .transform import IDENTITY


class LightGroup(Union):
    def __init__(self, children, lights=(), global_lights=False, **kw):
        super().__init__(children, **kw)
        self.group_lights = list(lights)        # PointLights in the group's own space
        self.global_lights = bool(global_lights)

    @property
    def name(self):
        return "light_group"


def light_masks(objects, global_count: int, texture_count: int):
    """(the groups' lights in world space, in order, and a (textures, all lights) boolean mask:
    whether light k shines on texture id t); the global lights are the first ``global_count``.

    A texture id belongs to the innermost group above the node that carries it; the default
    texture (id 0) and ids outside every group see the global lights only."""
    lights, groups = [], []                 # groups: (first light index, count, global_lights)
    owner = {}                              # texture id -> index in groups
    stack = [(node, IDENTITY, None) for node in reversed(objects)]      # in the scene's order
    seen = set()
    while stack:
        node, outer, group = stack.pop()
        here = node.transform.then(outer)
        if isinstance(node, LightGroup):
            groups.append((global_count + len(lights), len(node.group_lights), node.global_lights))
            lights.extend(light.transformed(here) for light in node.group_lights)
            group = len(groups) - 1
        if node.texture_id >= 0 and group is not None:
            owner[node.texture_id] = group
        key = (id(node), group)
        if key in seen and not isinstance(node, LightGroup):
            continue
        seen.add(key)
        stack.extend((child, here, group) for child in reversed(node.children()))
    mask = np.zeros((texture_count, global_count + len(lights)), dtype=bool)
    mask[:, :global_count] = True
    for tid, g in owner.items():
        first, count, global_on = groups[g]
        mask[tid, :global_count] = global_on
        mask[tid, first:first + count] = True
    return lights, mask


def media_shines(ps, lights, ends):
    """Which of ``lights`` (indices into ``ps.lights``) light the media along each ray, (N, lights),
    or None without light groups.  POV-Ray lights a ray's media by the lights of the object the
    ray ends on (its group's, and the global ones unless the group turns them off), and by the
    global lights alone where the ray ends on nothing: ``ends`` (N,) is the texture id it ends
    on, -1 for nothing."""
    if ps.light_mask is None:
        return None
    lights = np.asarray(lights, dtype=np.int64)
    mask = ps.light_mask[np.maximum(ends, 0)][:, lights]
    mask[ends < 0] = lights < len(ps.scene.lights)
    return mask
