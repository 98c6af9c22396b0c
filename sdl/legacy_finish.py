"""The finish's old interior keywords: ``finish { ior I caustics C refraction R }``.

Before 3.1 a finish held the index of refraction, the faked caustics and how much light
passes through the surface.  POV-Ray 3.7 still reads them there, whatever the #version,
with a warning that they belong in ``interior { }`` (parstxtr.cpp), and once the object is
read it moves them to the object's interior where the object's texture is plain or layered
(the top layer's finish: parse.cpp's Post_Process): the ior replaces the interior's (its
dispersion dropped), the caustics are taken as written (an interior's own are kept 45 times
what it says), and the refraction amount, 1 unless given, dims the light through the surface.
"""
from __future__ import annotations

import copy

from tracer.scene import Interior
from tracer.textures import is_composite, Layered

# POV-Ray's warnings (its Warn_Compat: each followed by the same two lines)
_COMPAT = ("\n  Use of this syntax may not be backwards compatable with earlier versions of POV-Ray.\n"
           "  The #version directive or +MV switch will not help.")
WARNINGS = {
    "ior": "Index of refraction value should be specified in 'interior{...}' statement." + _COMPAT,
    "caustics": "Caustics value should be specified in 'interior{...}' statement." + _COMPAT,
    "refraction": "Refraction value unnecessary to turn on refraction.\nTo attenuate, the fade_power and "
                  "fade_distance keywords should be specified in 'interior{...}' statement." + _COMPAT,
}


def _top_finish(texture):
    """The finish POV-Ray reads the old keywords from: a plain texture's, a layered one's top layer's."""
    if texture is None or (is_composite(texture) and not isinstance(texture, Layered)):
        return None
    return texture.plain()[0].finish


def promoted(texture):
    """``texture`` with its interior given the top finish's old ior, caustics and refraction (a copy),
    or ``texture`` itself where its finish sets none of them."""
    finish = _top_finish(texture)
    if finish is None or (finish.legacy_ior is None and finish.legacy_caustics is None
                          and finish.legacy_refraction == 1.0 and getattr(texture.interior, "refraction", 1.0) == 1.0):
        return texture
    interior = copy.copy(texture.interior) if texture.interior is not None else Interior(ior_given=False)
    if finish.legacy_ior is not None:
        interior.ior, interior.ior_given, interior.dispersion = finish.legacy_ior, True, 1.0
    if finish.legacy_caustics is not None:
        interior.caustics = finish.legacy_caustics
    interior.refraction = finish.legacy_refraction
    out = texture.copy()
    out.interior = interior
    return out
