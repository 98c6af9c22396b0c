"""What every texture made of other textures shares: its entries' normal and plain textures.

Layers, texture maps, averages, a mesh's vertex textures, a blob's component textures and a
cutaway's member textures each list the textures they are made of (``textures``); how they
weight them differs, what follows from the list does not, and is written here once.
"""
from __future__ import annotations

import copy


class MadeOfTextures:
    """A composite texture: ``textures`` lists its entries (plain textures or composites).

    The default ``copy`` is for composites that keep their entries as a plain list in
    ``entries``; those that pair them with values or weights copy themselves.
    """
    entries: list

    @property
    def textures(self) -> list:
        return list(self.entries)

    def copy(self):
        out = copy.copy(self)
        out.entries = [t.copy() for t in self.entries]
        return out

    @property
    def normal(self):
        """The first entry's normal pattern, or None when no entry tilts the normal."""
        return next((t.normal for t in self.textures if t.normal is not None), None)

    def plain(self) -> list:
        """The plain textures it is made of, in the order of its entries."""
        return [p for t in self.textures for p in t.plain()]
