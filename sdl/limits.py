"""The resource limits of one parse and render, and the INI keys that raise them.

POV-Ray runs a scene until it is killed; povc stops a scene that would loop,
recurse, allocate or print without end, with a message naming the limit and
the option that raises it (``Max_Macro_Calls=50000000``; one loop's passes are
bounded by ``Max_Loop_Iterations``, sdl.directives.conditionals).  The defaults
are far above what POV-Ray's distribution scenes and the project's scenes
need; every limit is an INI key (``povc scene.pov Max_Parse_Seconds=3600``).
"""
from __future__ import annotations

from dataclasses import dataclass, fields, replace


@dataclass(frozen=True)
class Limits:
    """What one scene may use; each field is raised by the INI key in :data:`KEYS`."""

    nesting: int = 256                 # braces open at once (POV-Ray warns past 200)
    macro_calls: int = 20_000_000      # macro calls of a parse
    array_elements: int = 50_000_000   # elements of one array or height field grid
    string_length: int = 16_000_000    # characters of one string
    debug_bytes: int = 16_000_000      # #debug and #warning output of a parse
    parse_seconds: float = 600.0       # wall-clock time of a parse
    image_memory_mb: int = 8192        # the render's image buffers, estimated before it starts

    def with_value(self, key: str, text: str) -> "Limits":
        """These limits with the INI key ``key`` set from ``text``; ValueError when malformed."""
        name = KEYS[key.lower()]
        kind = type(getattr(Limits(), name))
        try:
            value = kind(float(text)) if kind is float else int(text.strip(), 10)
        except ValueError:
            raise ValueError(f"{key_name(name)} needs a positive "
                             f"{'number' if kind is float else 'whole number'}, got {text!r}") from None
        if not value > 0 or value != value or value == float("inf"):
            raise ValueError(f"{key_name(name)} needs a positive finite value, got {text!r}")
        return replace(self, **{name: value})


# INI key (lower case) -> the Limits field it sets.
_KEY_SPELLING = {
    "nesting": "Max_Nesting",
    "macro_calls": "Max_Macro_Calls", "array_elements": "Max_Array_Elements",
    "string_length": "Max_String_Length", "debug_bytes": "Max_Debug_Output",
    "parse_seconds": "Max_Parse_Seconds", "image_memory_mb": "Max_Image_Memory",
}
KEYS = {spelling.lower(): name for name, spelling in _KEY_SPELLING.items()}
assert set(_KEY_SPELLING) == {f.name for f in fields(Limits)}

DEFAULT = Limits()


def key_name(field_name: str) -> str:
    """The INI key of a Limits field, as POV-Ray spells keys (``Max_Macro_Calls``)."""
    return _KEY_SPELLING[field_name]


def exceeded(what: str, field_name: str, value) -> str:
    """The message for a limit reached: what, the limit, and how to raise it."""
    shown = f"{value:g}" if isinstance(value, float) else f"{value}"
    return (f"{what} (povc's limit is {shown}; raise it with {key_name(field_name)}=N "
            "on the command line or in an INI file)")
