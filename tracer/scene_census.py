"""One walk over a scene's object trees, gathering which features its nodes use.

Preparing a scene runs steps that each matter only where some node uses a
feature: copies of shared subtrees whose textures tilt normals
(``tracer/unshare.py``), blobs' blended textures (``tracer/blob_textures.py``), cut faces'
textures (``tracer/cutaway_textures.py``),
double_illuminate's own textures (``tracer/double_illuminate.py``), light
groups, no_image and no_reflection.  Each step is a walk over every node;
with 100,000 objects each costs about a second.  The census walks the trees
once and says which of the steps have anything to do, so the others are
skipped (when a feature is absent its step changes nothing).
"""
from __future__ import annotations

from dataclasses import dataclass

from .blob_textures import TexturedBlob
from .light_group import LightGroup
from .node import walk


@dataclass
class Census:
    """Which features the nodes of a scene's object trees use (each shared node counted once)."""
    normal_patterns: bool = False       # a texture or interior_texture with a normal pattern
    textured_blobs: bool = False        # a blob whose components carry textures
    double_illuminate: bool = False     # a double_illuminate flag
    cutaway_textures: bool = False      # a cutaway_textures flag
    interior_textures: bool = False     # an interior_texture
    light_groups: bool = False          # a light_group
    hidden: bool = False                # a no_image or no_reflection flag
    nodes: int = 0                      # how many distinct nodes there are

    @classmethod
    def of(cls, objects) -> "Census":
        out, types = cls(), set()
        for node in walk(objects):      # (an instance's target is a node of its own here)
            out.nodes += 1
            types.add(type(node))
            for texture in (getattr(node, "texture", None), getattr(node, "interior_texture", None)):
                if texture is not None and getattr(texture, "normal", None) is not None:
                    out.normal_patterns = True
            if getattr(node, "double_illuminate", False):
                out.double_illuminate = True
            if getattr(node, "cutaway_textures", False):
                out.cutaway_textures = True
            if getattr(node, "interior_texture", None) is not None:
                out.interior_textures = True
            if getattr(node, "no_image", False) or getattr(node, "no_reflection", False):
                out.hidden = True
        out.textured_blobs = any(issubclass(t, TexturedBlob) for t in types)
        out.light_groups = any(issubclass(t, LightGroup) for t in types)
        return out
