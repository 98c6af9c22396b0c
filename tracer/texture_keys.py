"""Which textures are the same in value, so that the objects wearing them share one texture id.

The compiler gives every object its own copy of a texture (``texture { T }``
copies ``T``, and an object's transform copies it again), so 100,000 spheres
wearing one declared texture arrive as 100,000 textures, each a row of every
per-texture table and a pass of every per-texture walk.  ``plain_key`` gives
a texture whose look is the same wherever it is worn a key of its values:
textures with equal keys shade alike, and the prepared scene gives them one id.

Only the simplest textures get a key: a plain opaque colour (``Solid`` with no
filter or transmit, whose colour does not depend on the point, so the
texture's and the pigment's transforms do not matter), no normal pattern, no
interior (interiors belong to their objects: POV-Ray's lists of interiors and
media follow objects), and a finish of plain values.  Every other texture
keeps an id of its own, as before.  Which scenes may share ids at all is the
prepared scene's decision (``PreparedScene``): where a per-id table also
records the object the id belongs to (light groups, photons, fog's solid
objects, interior lists), it does not share them.
"""
from __future__ import annotations

import dataclasses
import operator

import numpy as np

from .patterns.pigments import Solid
from .scene import Finish, Texture

# a finish's fields, read all at once, and which of them may hold arrays
_FINISH_FIELDS = tuple(f.name for f in dataclasses.fields(Finish))
_finish_values = operator.attrgetter(*_FINISH_FIELDS)
_FINISH_ARRAYS = tuple(k for k, f in enumerate(dataclasses.fields(Finish)) if "ndarray" in str(f.type))
_TEXTURE_FIELDS = len(dataclasses.fields(Texture))
_SOLID_FIELDS = 2                       # its colour and its (unused) transform


def _finish_key(finish) -> tuple:
    """The finish's values, its arrays by shape and bytes (the others as themselves: hashing decides)."""
    values = list(_finish_values(finish))
    for k in _FINISH_ARRAYS:
        v = values[k]
        if type(v) is np.ndarray:
            values[k] = (v.shape, v.tobytes())
    return tuple(values)


def _is_plain(texture) -> bool:
    """Whether the texture is one of those that may share an id (see the module's text)."""
    if type(texture) is not Texture or texture.normal is not None or texture.interior is not None:
        return False
    pigment, finish = texture.pigment, texture.finish
    if type(pigment) is not Solid or type(finish) is not Finish:
        return False
    color = pigment.color
    if color.shape != (5,) or color[3] != 0.0 or color[4] != 0.0:
        return False
    # an attribute this key does not know of: no sharing
    return (len(vars(texture)) == _TEXTURE_FIELDS and len(vars(pigment)) == _SOLID_FIELDS
            and len(vars(finish)) == len(_FINISH_FIELDS))


def plain_key(texture):
    """A key of the texture's values, equal for textures that shade alike anywhere; None for the
    textures that keep an id of their own (see the module's text)."""
    if not _is_plain(texture):
        return None
    key = _key(texture)
    try:
        hash(key)
    except TypeError:                   # a value of the finish that cannot be told by its value
        return None
    return key


def _key(texture) -> tuple:
    """A plain texture's key (perhaps unhashable: a finish's value that is not told by value)."""
    return texture.pigment.color.tobytes(), _finish_key(texture.finish)


class SharedIds:
    """Texture ids given by value: a plain texture equal to one met before gets that one's id.

    Keys are made only for colours met twice (a texture of a colour of its own cannot equal any
    other), so a scene of textures all different costs a look at each colour only."""

    def __init__(self, register):
        self.register = register        # texture -> a new id
        self.merged = False             # whether some texture got an earlier one's id
        self._first = {}                # colour bytes -> [the first texture of that colour (None once keyed), its id]
        self._ids = {}                  # plain key -> id

    def id_of(self, texture) -> int:
        if not _is_plain(texture):
            return self.register(texture)
        color = texture.pigment.color.tobytes()
        first = self._first.get(color)
        if first is None:
            tid = self.register(texture)
            self._first[color] = [texture, tid]
            return tid
        try:
            if first[0] is not None:    # the colour's second texture: the first one's key now
                earlier, first[0] = first[0], None
                self._ids.setdefault(_key(earlier), first[1])
            key = _key(texture)
            if key in self._ids:
                self.merged = True
                return self._ids[key]
            self._ids[key] = tid = self.register(texture)
        except TypeError:               # (unhashable: as plain_key's None)
            tid = self.register(texture)
        return tid
