"""#default { radiosity { importance F } }: POV-Ray 3.7's default radiosity importance.

POV-Ray keeps one default, the last value the parse sets, and reads it where nothing set one:
* a top-level object without an importance has the default as it stands when the render starts
  (the last one), and so has a sample ray that meets nothing;
* inside a CSG (and a light_group), a member without one takes its parent's, and where the
  top-level object has none, the default as it stood when that object was placed (POV-Ray's
  Post_Process hands it down as each object is read).
So the loader notes the default at each placement (``note``) and, when the parse is done, writes
the values out as objects' importances (``apply``), which ``tracer/radiosity/importance.py`` reads.
"""
from __future__ import annotations

from tracer.clip import Limited
from tracer.csg import CSG
from tracer.instance import Instance
from tracer.radiosity.importance import DEFAULT_IMPORTANCE

_AT_PLACEMENT = "_radiosity_default_at_placement"


def _set(node) -> bool:
    return getattr(node, "radiosity_importance", None) is not None


def note(node, default: float | None) -> None:
    """Remember on the top-level object ``node`` the default importance as it stands (None: never set)."""
    if default is not None:
        setattr(node, _AT_PLACEMENT, default)


def apply(objects, final: float | None, radiosity) -> None:
    """Write POV-Ray's default importances into the top-level ``objects`` and their members, ``final``
    being the last default set (None: none was, and nothing changes); ``radiosity``: the scene's
    radiosity settings (or None), which keep it for the rays that meet nothing."""
    if final is None:
        return
    if radiosity is not None:
        radiosity.default_importance = final
    for top in objects:
        chain = [top]
        while isinstance(chain[-1], (Instance, Limited)):      # an object { } copy, a clipped or bounded one
            chain.append(chain[-1].target)
        if any(_set(n) for n in chain):
            continue            # members take the value set (their parent's, handed down)
        top.radiosity_importance = final
        body = chain[-1]
        if isinstance(body, CSG):
            at_placement = getattr(top, _AT_PLACEMENT, DEFAULT_IMPORTANCE)
            for member in body.children():
                if not _set(member):
                    member.radiosity_importance = at_placement
