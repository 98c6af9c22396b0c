"""POV-Ray's render quality levels (+Q0 to +Q11), as far as povc reproduces them exactly.

POV-Ray clips the level to 0..9 and turns it into a set of flags
(``source/povrayold.h``, ``backend/scene/view.cpp``); the tracer tests each
flag where the feature is computed (``backend/render/trace.cpp``).  Level 9
(and 10, 11) is everything.  Level 8 drops the "volume" features (fog,
rainbows, media), radiosity, photons and subsurface light: of those, povc
draws fog, media and radiosity, so level 8 is the scene without its fogs, media
and radiosity (the others are refused when a scene uses them;
``tests/test_cli_povray_style.py`` checks that they still are).  Levels 0-7 drop reflection, normals, refraction,
area lights or shadows, or use quick colours, in ways spread through the
shading; povc refuses them by name rather than draw something else.
"""
from __future__ import annotations

from tracer.node import walk

# POV-Ray's quality flags and the set of them each level 0-9 has: data.
QUALITY_FLAGS = {"full ambient": 0x001, "quick colours": 0x002, "shadows": 0x004,
                 "area lights": 0x008, "refraction": 0x010, "reflection": 0x020,
                 "normals": 0x040, "fog, rainbows and media": 0x080,
                 "radiosity and photons": 0x100, "subsurface light transport": 0x200}
QUALITY_LEVELS = (0x003, 0x003, 0x002, 0x002, 0x006, 0x00E, 0x01C, 0x01C, 0x07C, 0x3FC)
FULL_QUALITY = 9
# The lowest level povc draws exactly.
LOWEST_DRAWN = 8


def flags(level: int) -> int:
    """POV-Ray's quality flags for a +Q level (clipped to 0..9 as POV-Ray does)."""
    return QUALITY_LEVELS[max(0, min(FULL_QUALITY, level))]


def refusal(level: int) -> str | None:
    """Why +Q``level`` is refused (what POV-Ray changes at that level), or None when drawn."""
    if level >= LOWEST_DRAWN:
        return None
    full, have = flags(FULL_QUALITY), flags(level)
    dropped = [name for name, bit in QUALITY_FLAGS.items() if full & bit and not have & bit]
    added = [name for name, bit in QUALITY_FLAGS.items() if have & bit and not full & bit]
    what = "without " + ", ".join(dropped) + ("; with " + ", ".join(added) if added else "")
    return (f"quality {level} is not implemented (POV-Ray renders it {what}); "
            f"povc renders quality {LOWEST_DRAWN}-11 only")


def at_quality(scene, level: int):
    """The compiled scene as POV-Ray draws it at ``level`` (8 and up; see the module text)."""
    if refusal(level):
        raise ValueError(refusal(level))
    if not flags(level) & QUALITY_FLAGS["fog, rainbows and media"]:
        scene.fogs = []
        scene.atmosphere = []
        for interior in _interiors(scene):
            interior.media = ()
    if not flags(level) & QUALITY_FLAGS["radiosity and photons"]:
        scene.settings.radiosity = None
    return scene


def _interiors(scene):
    """Every interior of the scene's objects (the scene is compiled for this render alone): the
    tracer keeps an object's interior with its texture (a composite's own, or a layer's)."""
    found = {}
    for node in walk(scene.objects):
        todo = [node.texture]
        while todo:
            texture = todo.pop()
            if texture is None:
                continue
            if getattr(texture, "interior", None) is not None:
                found[id(texture.interior)] = texture.interior
            todo.extend(getattr(texture, "layers", ()))
            todo.extend(t for _, t in getattr(texture, "entries", ()))
    return list(found.values())
