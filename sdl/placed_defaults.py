"""The default texture each top-level object takes: the one in effect where it was placed.

POV-Ray gives an object that has no texture of its own a copy of the default texture as soon
as the object is placed in the scene (its Post_Process), so a ``#default`` in the middle of a
scene changes only the objects after it.  povc's renderer lends the scene's one default
texture to every untextured object; here the objects placed under an earlier default are
given that one as their own texture (in world space, a top-level object's parent space).
"""
from __future__ import annotations

from tracer.instance import Instance


class PlacedDefaults:
    """Which default texture was in effect from which top-level object on."""

    def __init__(self):
        self.spans: list = []           # (index of the first object placed under it, the texture)

    def note(self, objects_so_far: int, default_texture) -> None:
        """The default texture in effect for the objects placed from ``objects_so_far`` on."""
        if not self.spans or self.spans[-1][1] is not default_texture:
            self.spans.append((objects_so_far, default_texture))

    def apply(self, objects: list, final_texture) -> None:
        """Give each untextured object placed under a default other than the final one its copy."""
        ends = [start for start, _ in self.spans[1:]] + [len(objects)]
        for (start, texture), end in zip(self.spans, ends):
            if texture is final_texture:
                continue
            for node in objects[start:end]:
                if _untextured(node):
                    node.texture = texture.copy()


def _untextured(node) -> bool:
    """Whether nothing of the object's own gives it a texture (an instance's target may)."""
    return node.texture is None and not (isinstance(node, Instance) and node.target.texture is not None)
