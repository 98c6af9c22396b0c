"""What a prepared scene's subsurface light transport needs per texture: which textures scatter
below their surface, their translucency and diffuse as written, which object each belongs to
(POV-Ray's IsSameSSLTObject compares interiors), and the numbers drawn so far; the combinations
povc refuses with it.

As in POV-Ray, a finish's ``subsurface { }`` counts only where ``global_settings`` has a
``subsurface { }`` block (and at +Q9 or more: ``compare/quality.py`` drops the block below).
"""
from __future__ import annotations

import numpy as np

from ..refusals import Unsupported
from .plan import ShadingPlan
from .samples import TABLE_SIZE, Draws


class SubsurfaceTable:
    """Subsurface light transport for a prepared scene (``ps.subsurface``), per texture id."""

    def __init__(self, ps, settings, mm_per_unit: float):
        tb = ps.table
        self.settings, self.mm = settings, float(mm_per_unit)
        self.textures = np.array([t.finish.subsurface_translucency is not None for t in tb.textures], bool)
        self.translucency = np.array([np.zeros(3) if t.finish.subsurface_translucency is None
                                      else t.finish.subsurface_translucency for t in tb.textures], np.float64)
        self.raw_diffuse = np.array([t.finish.diffuse if t.finish.raw_diffuse is None else t.finish.raw_diffuse
                                     for t in tb.textures], np.float64)
        # the texture id holding each layer's object's interior (a layered texture's or map's stand-in)
        self.owner = np.arange(len(tb.textures))
        for layer, top in ps.composites.owners.items():
            self.owner[layer] = top
        self.interior = tb.interior[self.owner]
        # an object without an interior has one of its own in POV-Ray: its owner texture's id stands for it
        self.object_key = np.where(self.interior >= 0, self.interior, -2 - self.owner)
        self.depth = 0                   # the recursion depth of subsurface computations (POV-Ray's ticket's)
        self.draws = Draws()
        self.plan = None                 # the tile's shadings in POV-Ray's order, while a tile is traced twice

    def plans_tiles(self, ps) -> bool:
        """Whether tiles are traced twice to draw the numbers in POV-Ray's order (``plan.py``): not where
        tracing learns as it goes (radiosity's cache) or camera rays are sampled in numpy (focal blur)."""
        return ps.radiosity is None and not ps.scene.camera.samples_in_numpy

    def count_tile(self) -> None:
        self.plan = ShadingPlan()

    def replay_tile(self) -> None:
        s = self.settings
        taken = self.plan.settle(self.draws.peek("direction", 0), self.draws.peek("double", 0),
                                 s.samples_diffuse, 3 * s.samples_single, TABLE_SIZE)
        self.draws.advance("direction", 0, taken[0])
        self.draws.advance("double", 0, taken[1])

    def end_tile(self) -> None:
        self.plan = None

    def same_object(self, tex_a, tex_b, found) -> np.ndarray:
        """Whether hits of textures ``tex_b`` (where ``found``) are on the object of textures ``tex_a``."""
        return found & (self.object_key[np.maximum(tex_b, 0)] == self.object_key[tex_a])


def subsurface_table(ps, settings):
    """The scene's ``SubsurfaceTable``, or None where it traces no subsurface light."""
    if settings.subsurface is None:
        return None
    table = SubsurfaceTable(ps, settings.subsurface, settings.mm_per_unit)
    if not table.textures.any():
        return None
    if settings.subsurface.radiosity and settings.radiosity is not None:
        raise Unsupported("global_settings { subsurface { radiosity on } } with radiosity (radiosity's light "
                          "gathered at subsurface samples) is not supported yet")
    if settings.radiosity is not None and settings.radiosity.subsurface:
        raise Unsupported("radiosity { subsurface on } (radiosity's rays seeing subsurface light) is not supported yet")
    if settings.photons is not None:
        raise Unsupported("photons together with subsurface light transport are not supported yet")
    if any(light.area is not None for light in ps.lights):
        raise Unsupported("area lights together with subsurface light transport are not supported yet")
    return table
