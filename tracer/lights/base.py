"""What every light type shares: its row of the light table, and the interface of a type's module.

A light type is one module of this package: its math written once as kernel code on scalars
(plain Python that numba compiles, marked ``@kernel(inline=True)``), beside a :class:`LightType`
subclass that names it and fills its own fields of the light's row:

* ``toward(position, spec, k, px, py, pz) -> (lx, ly, lz, depth)``: the unit direction from the
  point p towards light ``k`` and the distance along it (before ``parallel`` redirects it);
* ``attenuation(position, spec, k, px, py, pz, lx, ly, lz, depth) -> att``: the fraction of the
  light's colour that reaches p along that direction, before fading and shadows.

``position[k]`` is the light's location, ``spec[k]`` its row of :data:`LIGHT`.  The modifiers every
type takes (``parallel.py``, ``fading.py``, ``area.py``) are modules of this package too, each with
its math and its fields' values; their fields are the row's common part, declared here.
``shadowless`` is no field: it is the light's ``light_casts`` (no shadow rays) and no highlights.
"""
import sys

import numpy as np

from ..compiled.fields import fields
from ..compiled.jit import kernel

EPSILON = 1e-10         # POV-Ray's EPSILON, in the media spans' tests

OWN_FIELDS = 8          # the most fields of a type's own (a light is one type: their blocks overlap)

# A light's row of ``light_spec``: its type's kind code; whether its light varies from point to
# point (a type that attenuates, a parallel or a fading light: the points it leaves dark are
# skipped); the unit direction from location to point_at; the parallel switch (parallel.py);
# the fading (fading.py); the area light's grid (area.py: its two axes, the samples along each,
# POV-Ray's adaptive level, its jitter, circular and orient switches; AREA 0: a point); then the
# type's own fields (``own_fields``).
LIGHT = fields("LightRow", "KIND", "ATTENUATES", "DIRECTION:3", "PARALLEL", "FADE_DISTANCE", "FADE_POWER", "FADES",
               "AREA", "AXIS1:3", "AXIS2:3", "SIZE1", "SIZE2", "ADAPTIVE", "JITTER", "CIRCULAR", "ORIENT",
               f"OWN:{OWN_FIELDS}")
LIGHT_FIELDS = LIGHT.WIDTH


def own_fields(table: str, *names):
    """A type's own fields, by name: columns of the row's ``OWN`` block (``WIDTH``: the block's end)."""
    block = fields(table, *names, start=LIGHT.OWN)
    if block.WIDTH > LIGHT.OWN + OWN_FIELDS:
        raise ValueError(f"{table}: {block.WIDTH - LIGHT.OWN} fields, more than a type's {OWN_FIELDS}")
    return block


class LightType:
    """One type of light source: how the scene model names it, how SDL makes it, and its own fields.

    ``name``: ``PointLight.kind``; ``keyword``: the SDL keyword that turns a light into this type
    (None: the default type, which ``shadowless`` also restores); ``defaults``: its radius and falloff
    when not given; ``parallel``: its keyword makes the light parallel too (a cylinder light's rays
    are); ``attenuates``: its light varies from point to point; ``beam_at_centre``: a grid point of
    its area light takes the centre's attenuation at the lit point, not its own
    (``tracer/area_illumination.py``); ``kernels``: its module (found by its ``toward`` and ``attenuation``); ``kind``: its code in the light
    table, the registry's order (``tracer/lights/__init__.py``).
    """
    name = ""
    keyword: str | None = None
    defaults = (0.0, 0.0)
    parallel = False
    attenuates = True
    beam_at_centre = False
    kernels = None
    kind = -1

    def __init_subclass__(cls, **kw):
        super().__init_subclass__(**kw)
        module = sys.modules[cls.__module__]
        if all(callable(getattr(module, f, None)) for f in ("toward", "attenuation")):
            cls.kernels = module

    @classmethod
    def own(cls, light) -> dict:
        """Its own fields of ``light``'s row (``own_fields``), by column: {column: value or vector}."""
        return {}

    @classmethod
    def media_span(cls, light, o, d):
        """Where along rays (origins ``o``, unit directions ``d``, (N, 3)) it lights media, as POV-Ray
        bounds it: (whether it does, from, to), before the ray's own length clips them; None: all
        along every ray (numpy: media are integrated in numpy alone, ``tracer/media.py``)."""
        return None


def beam_terms(light, o, d):
    """The terms of rays against a light's axis (location to point_at) that its media span solves
    with: (d.axis, v.axis, v.d, v.v with v = o - location; the rays not pointing away behind it)."""
    axis = light.point_at - light.location
    axis = axis / np.linalg.norm(axis)
    v = o - light.location
    k1, k2 = d @ axis, v @ axis
    k3, k4 = np.einsum("ij,ij->i", v, d), np.einsum("ij,ij->i", v, v)
    return k1, k2, k3, k4, ~((k1 <= 0.0) & (k2 < 0.0))


@kernel(inline=True)
def smooth_step(low, high, x):
    """0 below ``low``, 1 from ``high`` on, the cubic 3t^2 - 2t^3 between (a cone's or beam's edge)."""
    if x < low:
        return 0.0
    if x >= high:
        return 1.0
    t = (x - low) / (high - low)
    return (3.0 - 2.0 * t) * t * t
