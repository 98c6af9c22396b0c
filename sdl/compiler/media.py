"""media { ... } in an interior: to a ``tracer.media.Media``, with POV-Ray's checks and messages
(parstxtr.cpp, Parse_Media)."""
from __future__ import annotations

import dataclasses

import numpy as np

from tracer import Solid, Transform
from tracer.media import HENYEY_GREENSTEIN, Media

from ..materials import PigmentEdit
from ..values import to_color
from .objects import _warn


class MediaRules:
    """The rules of media and their densities."""

    def media(self, c):
        media = dataclasses.replace(c[0].data) if c[0] is not None else Media()
        media.origin = self.token()
        for i, item in enumerate(c[1:], 1):
            if isinstance(item, Transform):
                # a transform moves the densities given so far, as in POV-Ray
                media.densities = tuple(p.transformed(item) for p in media.densities)
            elif item[0] == "density":
                # each density multiplies the ones before
                media.densities = media.densities + (item[1],)
            elif item[0] == "samples":
                media.min_samples, media.max_samples = item[1]
            elif item[0] == "scattering":
                kind, colour, extras = item[1]
                media.scattering_type, media.scattering = kind, colour
                for name, value in extras:
                    if name == "eccentricity" and kind != HENYEY_GREENSTEIN:
                        self.fail(i, "Eccentricity cannot be used with this scattering type.")
                    setattr(media, name, value)
            else:
                setattr(media, item[0], item[1])
        return media

    def atmosphere_media(self, c):
        """media { } as a statement: the atmosphere's."""
        return "atmosphere", self.media(c[1:])

    def interior_media(self, c):
        return "media", c[0]

    def media_intervals(self, c):
        n = int(self.num(c, 0, "a float intervals"))
        if n < 1:
            self.fail(0, "At least one interval is needed in media.")
        return "intervals", n

    def media_samples(self, c):
        low = int(self.num(c, 0, "a float samples"))
        high = low if c[1] is None else int(self.num(c, 1, "a float samples"))
        if low < 1:
            self.fail(0, "At least one sample per interval is needed in media.")
        if high < low:
            self.fail(1, "Maximum number of samples per interval smaller than minimum number.")
        return "samples", (low, high)

    def media_method(self, c):
        method = int(self.num(c, 0, "a float method"))
        if method not in (1, 2, 3):
            self.fail(0, "Sample method choices are 1, 2, or 3.")
        return "method", method

    def media_jitter(self, c):
        return "jitter", self.num(c, 0, "a float jitter")

    def media_aa_threshold(self, c):
        value = self.num(c, 0, "a float aa_threshold")
        if value <= 0:
            self.fail(0, "aa_threshold in media must be greater than zero.")
        return "aa_threshold", value

    def media_aa_level(self, c):
        value = int(self.num(c, 0, "a float aa_level"))
        if value < 1:
            self.fail(0, "aa_level in media must be at least one.")
        return "aa_level", value

    def _media_colour(self, c, i=0):
        return np.asarray(self.convert(i, c[i], to_color), dtype=float)[:3]

    def media_absorption(self, c):
        return "absorption", self._media_colour(c)

    def media_emission(self, c):
        return "emission", self._media_colour(c)

    def media_scattering(self, c):
        kind = int(self.num(c, 0, "a float scattering type"))
        if not 1 <= kind <= 5:
            _warn(self.token(0), "Unknown atmospheric scattering type.")
        return "scattering", (kind, self._media_colour(c, 1), list(c[2:]))

    def scattering_eccentricity(self, c):
        return "eccentricity", self.num(c, 0, "a float eccentricity")

    def scattering_extinction(self, c):
        return "extinction", self.num(c, 0, "a float extinction")

    def media_confidence(self, c):
        value = self.num(c, 0, "a float confidence")
        if not 0.0 <= value < 1.0:
            self.fail(0, "Illegal confidence value in media.")
        return "confidence", value

    def media_variance(self, c):
        return "variance", self.num(c, 0, "a float variance")

    def media_ratio(self, c):
        return "ratio", self.num(c, 0, "a float ratio")

    def media_collect(self, c):
        # POV-Ray: collect [BOOL], on alone
        return "collect", True if c[0] is None else self.num(c, 0, "a float collect") > 0.0

    def density(self, c):
        # a density is a pigment whose red, green and blue scale the media (black unless given)
        return PigmentEdit(c[0], [m for m in c[1:] if m is not None]).apply(Solid((0, 0, 0)))

    def media_density(self, c):
        return "density", c[0]

    def density_map(self, c):
        # a map of densities, as a pigment_map is of pigments
        return self.pigment_map(c)


def mark_hollow_media(objects):
    """Mark each interior with media hollow or not as its object is (a CSG's hollow handed down to
    members that set none, as POV-Ray does): rays see media only in hollow objects, and POV-Ray
    says nothing of media in solid ones, so povc warns."""
    def walk(node, inherited, seen):
        own = getattr(node, "hollow", None)
        target = getattr(node, "target", None)          # a copy of a declared object is as hollow as it
        if own is None and target is not None:
            own = getattr(target, "hollow", None)
        hollow = inherited if own is None else bool(own)
        interior = getattr(node.texture, "interior", None) if node.texture is not None else None
        if interior is not None and interior.media:
            interior.hollow = hollow
            if not hollow and interior.media[0].origin is not None:
                _warn(interior.media[0].origin, "media in an object that is not hollow are not seen "
                      "(as in POV-Ray): add 'hollow' to the object")
        if id(node) not in seen:
            seen.add(id(node))
            for child in node.children():
                walk(child, hollow, seen)

    for obj in objects:
        walk(obj, False, set())
