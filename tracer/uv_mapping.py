"""uv_mapping: a pigment or normal evaluated at the surface's own (u, v) instead of at the point.

POV-Ray 3.7 makes ``pigment { uv_mapping BODY }`` (and ``normal``, ``texture``)
a wrapper around the pigment BODY with its modifiers: at a hit it asks the
shape for the uv coordinates of the intersection (``tracer/uv_coords.py``)
and evaluates BODY at <u, v, 0>, through BODY's own transforms only.  The
wrapper's own transforms (the object's, applied after it) never reach that
point.  An object's ``uv_mapping`` flag does the same for the whole of the
texture given after it: its pigment and normal are wrapped here, the
texture's transforms folded into them (``uv_mapped_texture``).

A wrapped normal perturbs the hit's normal as if uv space were world space
(POV-Ray's note in trace.cpp: the uv vector says nothing of the orientation
of u and v on the surface); that of a ``texture { uv_mapping ... }`` as if it
were the texture's space, which the transforms after the texture move
(POV-Ray carries the normal through the uv texture's own transforms, as
through any patterned texture's, around the perturbation).  Where there is no surface (a pigment function,
a sky sphere) POV-Ray refuses uv_mapping, and so does povc.
"""
from __future__ import annotations

import numpy as np

from .normals import Normal
from .patterns.pigments import Pigment
from .textures import Layered, is_composite
from .transform import IDENTITY
from .uv_textures import NO_SURFACE, UVMappedComposite, uv_points


class UVMappedPigment(Pigment):
    """``pigment { uv_mapping BODY }``: ``inner`` (BODY with its modifiers) evaluated at <u, v, 0>."""

    def __init__(self, inner: Pigment):
        super().__init__()
        self.inner = inner

    def transformed(self, t):
        return self             # the object's transforms do not move the uv point (POV-Ray ignores them)

    def warped(self, warp):
        return self

    def colors(self, p, surface=None) -> np.ndarray:
        if surface is None or surface.uv is None:
            raise ValueError(NO_SURFACE)
        return self.inner.colors(uv_points(surface.uv), surface)

    def pattern_colors(self, p, surface=None) -> np.ndarray:
        return self.colors(p, surface)

    def colours(self):
        return self.inner.colours()

    @property
    def needs_surface(self) -> bool:
        return True


class UVMappedNormal(Normal):
    """``normal { uv_mapping BODY }``: the normal ``inner`` perturbing the hit's normal at <u, v, 0>."""

    def __init__(self, inner: Normal, framed: bool = False):
        super().__init__(inner.kind, inner.amount, noise_generator=inner.noise_generator,
                         accuracy=inner.accuracy, no_bump_scale=inner.no_bump_scale)
        self.inner = inner
        self.framed = framed        # uv space is the texture's space (texture { uv_mapping }), else world space

    @property
    def uv_inner(self) -> Normal:
        return self.inner           # (what a normal_map entry perturbs with, tracer/normals.py)

    def transformed(self, t):
        return self

    def with_setting(self, name, value):
        out = self.copy()
        out.inner = self.inner.with_setting(name, value)
        return out

    @property
    def compiled(self) -> bool:
        return False            # the kernels know no uv: numpy perturbs it (shading_normals.perturbed_normals)


def uv_pigment(inner: Pigment) -> Pigment:
    """``inner`` uv-mapped (a plain colour is the same everywhere: it stays as it is)."""
    if inner.is_constant or isinstance(inner, UVMappedPigment):
        return inner
    return UVMappedPigment(inner)


def uv_normal(inner: Normal | None, framed: bool = False) -> Normal | None:
    if inner is None or isinstance(inner, UVMappedNormal):
        return inner
    return UVMappedNormal(inner, framed)


def uv_mapped_texture(texture, framed: bool = False):
    """``texture`` with its pigment and normal evaluated at the uv point (an object's uv_mapping, or
    ``texture { uv_mapping ... }``, ``framed``): its own transforms act on the uv point, later ones do
    not (but they turn the normal's frame of a framed one)."""
    if isinstance(texture, Layered):         # every layer at the uv point, through its own transforms
        return Layered([uv_mapped_texture(layer, framed) for layer in texture.layers], texture.interior)
    if isinstance(texture, UVMappedComposite):
        return texture
    if is_composite(texture):
        return UVMappedComposite(texture, framed)
    out = texture.copy()
    t = texture.transform
    if not isinstance(out.pigment, UVMappedPigment):
        out.pigment = uv_pigment(out.pigment if t is IDENTITY else out.pigment.transformed(t))
    if isinstance(out.normal, UVMappedNormal):
        out.normal = out.normal.copy()
        out.normal.framed = out.normal.framed or framed
    elif out.normal is not None:
        out.normal = uv_normal(out.normal if t is IDENTITY else out.normal.transformed(t), framed)
    out.transform = IDENTITY          # (later transforms change it, and reach neither wrapper)
    return out


def uses_uv(pigment) -> bool:
    """Whether a pigment asks for uv coordinates anywhere in it (its maps and entries included)."""
    if pigment is None:
        return False
    if isinstance(pigment, UVMappedPigment):
        return True
    inner = list(getattr(pigment, "pigments", ()) or ())
    for holder in (getattr(pigment, "color_map", None), getattr(pigment, "pigment_map", None)):
        inner += list(getattr(holder, "pigments", ()) or ())
    inner.append(getattr(pigment, "pigment", None))
    return any(p is not pigment and uses_uv(p) for p in inner if isinstance(p, Pigment))


def normal_uses_uv(normal) -> bool:
    """Whether a normal is uv-mapped, or any entry of its normal_map (or average) is."""
    if normal is None:
        return False
    return isinstance(normal, UVMappedNormal) or any(normal_uses_uv(entry) for _, entry in normal.normal_map or ())


def texture_uses_uv(texture) -> bool:
    """Whether a plain texture's pigment or normal is uv-mapped."""
    return uses_uv(getattr(texture, "pigment", None)) or normal_uses_uv(getattr(texture, "normal", None))


def composite_uses_uv(texture) -> bool:
    """Whether a texture made of textures is uv-mapped as a whole somewhere in it (``UVMappedComposite``)."""
    if isinstance(texture, UVMappedComposite):
        return True
    return any(composite_uses_uv(t) for t in getattr(texture, "textures", ()) or ())
