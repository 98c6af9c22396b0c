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

import numpy as np

from .patterns.pigments import Solid
from .scene import Finish, Texture


def _attributes(obj) -> tuple:
    """The object's attributes as a hashable key: their names, then their values (an array by its
    shape, type and bytes; any other value as itself, so that hashing it decides)."""
    values = vars(obj)
    return tuple(values), tuple((v.shape, v.dtype.char, v.tobytes()) if type(v) is np.ndarray else v
                                for v in values.values())


def plain_key(texture):
    """A key of the texture's values, equal for textures that shade alike anywhere; None for the
    textures that keep an id of their own (see the module's text)."""
    if type(texture) is not Texture or texture.normal is not None or texture.interior is not None:
        return None
    pigment, finish = texture.pigment, texture.finish
    if type(pigment) is not Solid or type(finish) is not Finish:
        return None
    color = pigment.color
    if color.shape != (5,) or color[3] != 0.0 or color[4] != 0.0:
        return None
    if set(vars(texture)) != _TEXTURE_FIELDS or set(vars(pigment)) != _SOLID_FIELDS:
        return None                     # an attribute this key does not know of: no sharing
    key = (color.tobytes(), _attributes(finish))
    try:
        hash(key)
    except TypeError:                   # a value of the finish that cannot be told by its value
        return None
    return key


_TEXTURE_FIELDS = {"pigment", "finish", "transform", "interior", "normal"}
_SOLID_FIELDS = {"color", "transform"}
