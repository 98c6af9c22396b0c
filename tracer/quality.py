"""POV-Ray's render quality flags (+Q0 to +Q11), as the tracer tests them.

POV-Ray turns the +Q level (clipped to 0..9) into a set of flags
(``source/povrayold.h``) and tests each where the feature is computed
(``backend/render/trace.cpp``, ``backend/texture/pigment.cpp``).  Of those,
two change how a hit is shaded and are tested here by ``integrator.shade_entries``:
"full ambient" (levels 0 and 1: a surface shows its pigment's own colour, unlit,
opaque) and refraction (below 6: no light passes through a surface, which still
shows only its opaque part).  Reflection (below 8) is tested there too.  The
others (quick colours, shadows, area lights, normals, fog and media, radiosity
and photons) change the scene model itself, which ``compare/quality.py`` does.
"""
from __future__ import annotations

# POV-Ray's quality flags (povrayold.h's Q_ values): data.
QUALITY_FLAGS = {"full ambient": 0x001, "quick colours": 0x002, "shadows": 0x004,
                 "area lights": 0x008, "refraction": 0x010, "reflection": 0x020,
                 "normals": 0x040, "fog, rainbows and media": 0x080,
                 "radiosity and photons": 0x100, "subsurface light transport": 0x200}
# The set of flags each level 0..9 has (povrayold.h's QUALITY_0 .. QUALITY_9): data.
QUALITY_LEVELS = (0x003, 0x003, 0x002, 0x002, 0x006, 0x00E, 0x01C, 0x01C, 0x07C, 0x3FC)
FULL_QUALITY = 9


def flags(level: int) -> int:
    """POV-Ray's quality flags for a +Q level (clipped to 0..9 as POV-Ray does)."""
    return QUALITY_LEVELS[max(0, min(FULL_QUALITY, int(level)))]


def has(level: int, feature: str) -> bool:
    """Whether POV-Ray computes ``feature`` (a QUALITY_FLAGS name) at +Q``level``."""
    return bool(flags(level) & QUALITY_FLAGS[feature])


def full_ambient(settings) -> bool:
    """Levels 0 and 1: each surface is its pigment's colour, unlit and opaque."""
    return has(settings.quality, "full ambient")


def refracts(settings) -> bool:
    """Whether light passes through transparent surfaces (level 6 and up)."""
    return has(settings.quality, "refraction")


def reflects(settings) -> bool:
    """Whether reflected rays are traced (level 8 and up)."""
    return has(settings.quality, "reflection")
