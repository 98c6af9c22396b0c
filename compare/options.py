"""POV-Ray's command-line option spelling: ``+W320 +H240 +Oout.png +Ldir -A``.

Only the switches povc understands are accepted; anything else is an error
that names the offending options, so a typo never silently changes a render.
Switch letters are case-insensitive, as in POV-Ray.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field

# POV-Ray's antialiasing threshold when +A is given without a number.
DEFAULT_AA_THRESHOLD = 0.3

# A POV-Ray switch: '+' or '-', one letter, an optional value glued on.
_SWITCH = re.compile(r"^([+-])([A-Za-z])(.*)$", re.DOTALL)

# Switches passed to POV-Ray verbatim; povc's tracer ignores them.
PASS_THROUGH = {"Q", "R", "J"}


class OptionsError(ValueError):
    """A command line POV-Ray would not take, or povc cannot honour."""


@dataclass(frozen=True)
class RenderOptions:
    """The render settings a POV-Ray command line asks for."""

    width: int = 320
    height: int = 240
    output: str | None = None
    input: str | None = None
    library_paths: tuple[str, ...] = ()
    antialias: float | None = None  # threshold, or None when off
    display: bool = False
    extra: tuple[str, ...] = field(default=())  # PASS_THROUGH switches, verbatim

    def antialias_settings(self):
        """The tracer's antialiasing settings (+A threshold, +R depth, +J/-J jitter), or None."""
        if self.antialias is None:
            return None
        from tracer.antialias import Antialias

        depth, jitter = 3, 1.0
        for token in self.extra:
            letter, value = token[1].upper(), token[2:]
            if letter == "R" and token[0] == "+" and value:
                depth = max(1, min(9, int(float(value))))
            elif letter == "J":
                jitter = 0.0 if token[0] == "-" else (float(value) if value else 1.0)
        return Antialias(self.antialias, depth, jitter)

    def povray_args(self) -> list[str]:
        """The switches that reproduce these options (without +I, +O and display)."""
        args = [f"+W{self.width}", f"+H{self.height}"]
        args += [f"+L{p}" for p in self.library_paths]
        args.append("-A" if self.antialias is None else f"+A{self.antialias:g}")
        return args + list(self.extra)


# POV-Ray's INI-style spellings on the command line, as the switch they mean.
_INI_OPTIONS = {"width": "W", "height": "H", "library_path": "L", "output_file_name": "O",
                "input_file_name": "I", "antialias_threshold": "A", "antialias_depth": "R"}
_INI = re.compile(r"^([A-Za-z_]+)=(.*)$", re.DOTALL)
_ON = {"on", "true", "yes", "1"}
_OFF = {"off", "false", "no", "0"}


def ini_to_switch(token: str):
    """``Width=640`` -> ``+W640``, ``Antialias=off`` -> ``-A``; None for anything else."""
    m = _INI.match(token)
    if not m:
        return None
    key, value = m.group(1).lower(), m.group(2)
    if key in _INI_OPTIONS:
        return f"+{_INI_OPTIONS[key]}{value}"
    if key in ("antialias", "jitter", "display"):
        letter = {"antialias": "A", "jitter": "J", "display": "D"}[key]
        if value.lower() in _ON:
            return f"+{letter}"
        if value.lower() in _OFF:
            return f"-{letter}"
    return None


def is_povray_switch(token: str) -> bool:
    """Whether a command-line token is spelled like a POV-Ray switch (``+X...``/``-X...``)
    or one of POV-Ray's INI-style options (``Width=640``, ``Library_Path=dir``)."""
    if ini_to_switch(token) is not None:
        return True
    m = _SWITCH.match(token)
    return bool(m) and (m.group(1) == "+" or m.group(2).isupper())


def split_args(argv) -> tuple[list[str], list[str]]:
    """Split argv into POV-Ray switches and everything else (order kept).

    ``-o`` or ``--out`` stay with the rest; a dash switch belongs to POV-Ray
    only when its letter is upper case, as POV-Ray spells them.
    """
    pov, rest = [], []
    for token in argv:
        (pov if is_povray_switch(token) else rest).append(token)
    return pov, rest


def _positive_int(switch: str, value: str) -> int:
    if not value.isdigit() or int(value) <= 0:
        raise OptionsError(f"{switch} needs a positive whole number, got {value!r}")
    return int(value)


def parse(argv, *, defaults: RenderOptions | None = None) -> RenderOptions:
    """Parse POV-Ray switches into :class:`RenderOptions`.

    Parameters
    ----------
    argv : iterable of str
        Tokens such as ``"+W640"``, ``"+Lincludes"``, ``"-A"``.
    defaults : RenderOptions, optional
        Values for switches not given (POV-Ray's 320x240 otherwise).

    Raises
    ------
    OptionsError
        For malformed values, or unknown switches (all of them named).
    """
    o = defaults or RenderOptions()
    width, height, output, inp = o.width, o.height, o.output, o.input
    libs, aa, display, extra = list(o.library_paths), o.antialias, o.display, list(o.extra)
    unknown = []
    for token in argv:
        token = ini_to_switch(token) or token
        m = _SWITCH.match(token)
        if not m:
            unknown.append(token)
            continue
        sign, letter, value = m.group(1), m.group(2).upper(), m.group(3)
        on = sign == "+"
        if letter == "W" and on:
            width = _positive_int(token[:2], value)
        elif letter == "H" and on:
            height = _positive_int(token[:2], value)
        elif letter in "OIL" and on:
            if not value:
                raise OptionsError(f"{token[:2]} needs a file or folder name")
            if letter == "O":
                output = value
            elif letter == "I":
                inp = value
            else:
                libs.append(value)
        elif letter == "A":
            if value:
                try:
                    threshold = float(value)
                except ValueError:
                    raise OptionsError(f"{token[:2]} needs a number, got {value!r}") from None
            else:
                threshold = DEFAULT_AA_THRESHOLD
            aa = threshold if on else None
        elif letter == "D":
            display = on
        elif letter in PASS_THROUGH:
            extra.append(token)
        else:
            unknown.append(token)
    if unknown:
        raise OptionsError("unknown POV-Ray option(s): " + " ".join(unknown))
    return RenderOptions(width, height, output, inp, tuple(libs), aa, display, tuple(extra))
