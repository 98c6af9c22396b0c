"""POV-Ray's render quality levels (+Q0 to +Q11), drawn as POV-Ray draws them.

POV-Ray clips the level to 0..9 and turns it into a set of flags
(``tracer/quality.py`` has the table); level 9 (and 10, 11) is everything.
What each flag leaves out is left out of the compiled scene here, where the
model can say it exactly; the shading itself leaves out the rest
(``tracer/quality.py``: plain colours at 0-1, no light through surfaces below 6,
no reflected rays below 8):

- below 9: fog, rainbows and media; radiosity and photons (of the others,
  subsurface light transport);
- below 8: normal patterns;
- below 6: quick colours: a pigment with a ``quick_color`` is that colour
  (``backend/texture/pigment.cpp``), pigment maps' entries and the sky sphere's included;
- below 5: area lights: each is a point light at its centre;
- below 4: shadows: no object blocks any light.
"""
from __future__ import annotations

import copy

import numpy as np

from tracer import Solid
from tracer.node import walk
from tracer.quality import FULL_QUALITY, QUALITY_FLAGS, flags, has

__all__ = ["FULL_QUALITY", "QUALITY_FLAGS", "at_quality", "flags"]


def at_quality(scene, level: int):
    """The compiled scene as POV-Ray draws it at +Q``level`` (see the module text)."""
    scene.settings.quality = max(0, min(FULL_QUALITY, int(level)))
    if not has(level, "fog, rainbows and media"):
        scene.fogs = []
        scene.rainbows = []
        scene.atmosphere = []
        for interior in _interiors(scene):
            interior.media = ()
    if not has(level, "radiosity and photons"):
        scene.settings.radiosity = None
        scene.settings.photons = None           # POV-Ray shoots no photons there
    if not has(level, "subsurface light transport"):
        scene.settings.subsurface = None        # (and subsurface finishes diffuse light as any other)
    if not has(level, "normals"):
        for texture in _plain_textures(scene):
            texture.normal = None
    if has(level, "quick colours"):
        for texture in _plain_textures(scene):
            texture.pigment = quick_pigment(texture.pigment)
        if scene.sky_sphere is not None:
            scene.sky_sphere.pigments = [quick_pigment(p) for p in scene.sky_sphere.pigments]
    if not has(level, "area lights"):
        for light in scene.lights:
            light.area = None
    if not has(level, "shadows"):
        for obj in scene.objects:
            obj.no_shadow = True
    return scene


def quick_pigment(pigment):
    """``pigment`` as POV-Ray shows it with quick colours: its quick_color when it has one, else
    itself with the pigments it is made of (a checker's, a pigment map's) so shown."""
    quick = getattr(pigment, "quick_color", None)
    # POV-Ray's unset quick colour is red, green and blue -1: one of them -1 counts as unset
    if quick is not None and not np.any(np.asarray(quick)[:3] == -1.0):
        return Solid(np.asarray(quick, dtype=np.float64))
    out = copy.copy(pigment)
    if getattr(pigment, "pigments", None) is not None:          # a checker of pigments
        out.pigments = type(pigment.pigments)(quick_pigment(p) for p in pigment.pigments)
    for name in ("color_map", "pigment_map"):
        held = getattr(pigment, name, None)
        if getattr(held, "pigments", None) is not None:         # a pigment map
            shown = copy.copy(held)
            shown.pigments = [quick_pigment(p) for p in held.pigments]
            setattr(out, name, shown)
    return out


def _textures(scene):
    """Every texture of the scene's objects, composites and their parts included (the scene is
    compiled for this render alone)."""
    found, todo = {}, [node.texture for node in walk(scene.objects)]
    todo += [node.interior_texture for node in walk(scene.objects)] + [scene.default_texture]
    while todo:
        texture = todo.pop()
        if texture is None or id(texture) in found:
            continue
        found[id(texture)] = texture
        todo.extend(getattr(texture, "layers", ()))
        todo.extend(t for _, t in getattr(texture, "entries", ()))
    return list(found.values())


def _plain_textures(scene):
    """The plain textures (pigment, finish, normal) among ``_textures``."""
    return [t for t in _textures(scene) if hasattr(t, "pigment")]


def _interiors(scene):
    """Every interior of the scene's textures: the tracer keeps an object's interior with its
    texture (a composite's own, or a layer's)."""
    found = {id(t.interior): t.interior for t in _textures(scene) if getattr(t, "interior", None) is not None}
    return list(found.values())
