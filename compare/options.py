"""POV-Ray's options, as switches (``+W320 -A``), INI keys (``Width=320``) and files, into
:class:`RenderOptions`.

Everything is read in order and a later setting wins, as POV-Ray resolves
them: ``povc a.ini +W64 b.ini[Fast]``.  A name ending in ``.pov`` is the
scene, one ending in ``/`` a library folder, any other name an INI file
(read where it stands, :mod:`compare.ini`).  Every switch and INI key of
POV-Ray 3.7 is either honoured or refused by name with the reason (see
:data:`REFUSED_SWITCHES`, :data:`REFUSED_KEYS`); nothing is accepted and
ignored, so an option never silently changes a picture.  Switch letters
and keys are case-insensitive, as in POV-Ray.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field, replace
from pathlib import Path

from sdl import limits as scene_limits
from tracer.antialias import Antialias

from .animation import AnimationOptions
from .ini import IniEntry, IniError, read_ini, split_spec
from .quality import FULL_QUALITY
from .render_area import RenderAreaError, render_area

# POV-Ray's antialiasing threshold when +A is given without a number.
DEFAULT_AA_THRESHOLD = 0.3

# A POV-Ray switch: '+' or '-', one letter, an optional value glued on.
_SWITCH = re.compile(r"^([+-])([A-Za-z])(.*)$", re.DOTALL)

# Output file types (+F letter): POV-Ray's letters, as data (see compare.outputs).
FILE_TYPES = frozenset("NEHTCPBJ")

# Switches passed to POV-Ray verbatim (canonical spelling); povc reads them too.
PASS_THROUGH = {"Q", "R", "J", "AM", "AG", *"SC EC SR ER".split()}
# The partial render switches (compare.render_area) and the INI keys of the same values.
AREA_SWITCHES = {"SC": "start_column", "EC": "end_column", "SR": "start_row", "ER": "end_row"}

_TRUE = {"on", "true", "yes", "1"}
_FALSE = {"off", "false", "no", "0"}

# Switches POV-Ray has that povc does not do: the prefix (longest first wins) and why.
_CLOCKLESS = "clockless animation (POV-Ray's experimental camera loop) is not implemented"
_BOUNDING = "POV-Ray's bounding and render-order controls are not implemented in povc"
REFUSED_SWITCHES = {
    "AM": None,  # AM: see _Resolver.sampling_method
    "BM": _BOUNDING, "BS": _BOUNDING, "B": _BOUNDING, "MB": _BOUNDING, "RS": _BOUNDING,
    "RP": _BOUNDING, "SU": _BOUNDING, "UR": _BOUNDING, "UL": _BOUNDING, "UV": _BOUNDING,
    "UD": _BOUNDING, "HR": "high reproducibility mode is not implemented",
    "C": "continuing an interrupted render is not implemented",
    "KLA": _CLOCKLESS,
    "SP": "the preview mosaic is not implemented", "EP": "the preview mosaic is not implemented",
    "GI": "writing an INI file of the options is not implemented",
    "GP": "console files are not implemented",
    "HI": "a header include file is not implemented",
    "MI": "POV-Ray's image buffer size does not apply to povc",
    "MV": "language version emulation by switch is not implemented (use #version)",
    "RFI": "radiosity is not implemented", "RFO": "radiosity is not implemented",
    "RF": "radiosity is not implemented", "RVP": "radiosity is not implemented",
    "RTR": "real-time ray tracing is not implemented",
    "TH": "dithering is not implemented", "UF": "field rendering is not implemented",
    "UO": "field rendering is not implemented",
    "X": "test-abort is not implemented", "WL": "warning levels are not implemented",
}
# Switches povc takes: their letters, longest first when matching.
_KNOWN = ("WT", "UA", "V", "W", "H", "I", "O", "L", "AG", "A", "R", "J", "Q", "D", "F", "P", "G",
          *AREA_SWITCHES)
# Animation switches (compare.animation): the option each sets, and how its value reads.
_ANIMATION_SWITCHES = {"KFI": ("initial_frame", int), "KFF": ("final_frame", int),
                       "KI": ("initial_clock", float), "KF": ("final_clock", float),
                       "K": ("clock", float), "SF": ("subset_start", float),
                       "EF": ("subset_end", float), "STP": ("frame_step", int)}
_PREFIXES = sorted(set(REFUSED_SWITCHES) | set(_KNOWN) | set(_ANIMATION_SWITCHES) | {"KC"},
                   key=len, reverse=True)
# Refused switches whose minus form (turning the feature off) is what povc does anyway.
_OFF_IS_POVC = {"C", "X", "HR", "TH", "UF", "UO", "RTR", "RFI", "RFO", "RVP",
                "KLA", "UV", "UL", "UD"}
# Switches that only carry a value: POV-Ray reads the minus form the same (-w320 is +w320).
_VALUE_ONLY = {"W", "H", "I", "O", "L", "R", "Q", "WT", "AG", *AREA_SWITCHES,
               *_ANIMATION_SWITCHES}

# INI keys povc takes, as the handler that reads their value (see _Resolver).
_KEYS = {
    "width": "width", "height": "height", "input_file_name": "input",
    "output_file_name": "output", "library_path": "library_path", "antialias": "antialias",
    "antialias_threshold": "aa_threshold", "antialias_depth": "aa_depth", "jitter": "jitter",
    "jitter_amount": "jitter_amount", "quality": "quality", "declare": "declare",
    "output_to_file": "output_to_file", "output_file_type": "output_file_type",
    "bits_per_color": "bits_per_color", "bits_per_colour": "bits_per_color",
    "output_alpha": "output_alpha", "display": "display", "include_ini": "include_ini",
    "pause_when_done": "pause_when_done", "sampling_method": "sampling_method",
    "work_threads": "work_threads", "verbose": "verbose", "file_gamma": "file_gamma",
    "statistic_console": "statistic_console",
    "display_gamma": "display_gamma", "antialias_gamma": "aa_gamma",
    **{key: "area" for key in AREA_SWITCHES.values()},
    # povc's: folders a scene's #fopen may also read (Read_Path) or read and write (Write_Path),
    # as povray.conf's [Permitted Paths] read* and read+write* entries (sdl/file_access.py)
    "read_path": "read_path", "write_path": "write_path",
    # povc's: how many times one #while or #for may go round before it is stopped as endless
    "max_loop_iterations": "max_loop_iterations",
}
# Refused INI keys whose off value is what povc does anyway (Field_Render=off).
_OFF_KEYS = {"field_render", "odd_field", "clockless_animation", "test_abort"}
# INI keys of the animation (compare.animation): the option each sets, and how its value reads.
_ANIMATION_KEYS = {"initial_frame": ("initial_frame", int), "final_frame": ("final_frame", int),
                   "initial_clock": ("initial_clock", float),
                   "final_clock": ("final_clock", float), "clock": ("clock", float),
                   "subset_start_frame": ("subset_start", float),
                   "subset_end_frame": ("subset_end", float), "frame_step": ("frame_step", int),
                   "cyclic_animation": ("cyclic", bool)}
# POV-Ray 3.7's other INI keys (processrenderoptions.cpp), refused with a reason.
REFUSED_KEYS = {k.lower(): why for why, keys in {
    "console and message files are not implemented": (
        "All_Console All_File Append_File Debug_Console Debug_File Fatal_Console Fatal_File "
        "Render_Console Render_File Statistic_Console Statistic_File Warning_Console "
        "Warning_File Warning_Level Create_Ini Create_Histogram Histogram_Name "
        "Histogram_Grid_Size Histogram_Type"),
    _BOUNDING: ("Bounding Bounding_Method Bounding_Threshold BSP_BaseAccessCost "
                "BSP_ChildAccessCost BSP_ISectCost BSP_MaxDepth BSP_MissChance Light_Buffer "
                "Remove_Bounds Render_Block_Size Render_Block_Step Render_Pattern Split_Unions "
                "Vista_Buffer Draw_Vistas High_Reproducibility Max_Image_Buffer_Memory "
                "Buffer_Output Buffer_Size"),
    _CLOCKLESS: "Clockless_Animation",
    "continuing an interrupted render is not implemented": "Continue_Trace",
    "output compression settings are not implemented": "Compression",
    "dithering is not implemented": "Dither Dither_Method",
    "field rendering is not implemented": "Field_Render Odd_Field",
    "greyscale output is not implemented": "Grayscale_Output",
    "a header include file is not implemented": "Include_Header",
    "shell-out commands are not implemented": (
        "Fatal_Error_Command Fatal_Error_Return Post_Frame_Command Post_Frame_Return "
        "Post_Scene_Command Post_Scene_Return Pre_Frame_Command Pre_Frame_Return "
        "Pre_Scene_Command Pre_Scene_Return User_Abort_Command User_Abort_Return"),
    "the preview mosaic is not implemented": "Preview_Start_Size Preview_End_Size",
    "radiosity is not implemented": ("Radiosity_File_Name Radiosity_From_File "
                                     "Radiosity_To_File Radiosity_Vain_Pretrace"),
    "real-time ray tracing is not implemented": "Real_Time_Raytracing",
    "test-abort is not implemented": "Test_Abort",
    "language version emulation by option is not implemented (use #version)": "Version",
    "display palettes and video modes do not apply (no display)": "Palette Video_Mode",
}.items() for k in keys.split()}


class OptionsError(ValueError):
    """A command line POV-Ray would not take, or povc cannot honour."""


@dataclass(frozen=True)
class RenderOptions:
    """The render settings a POV-Ray command line and its INI files ask for."""

    width: int = 320
    height: int = 240
    output: str | None = None
    input: str | None = None
    library_paths: tuple[str, ...] = ()
    antialias: float | None = None  # threshold, or None when off
    display: bool = False
    extra: tuple[str, ...] = field(default=())  # PASS_THROUGH switches, canonical spelling
    output_type: str = "N"               # POV-Ray's +F letter
    bits_per_color: int | None = None     # None: the format's own (8)
    output_to_file: bool = True
    declares: tuple[tuple[str, float | str], ...] = ()  # Declare=NAME=VALUE, in order
    notes: tuple[str, ...] = ()           # options taken that change nothing povc draws
    read_paths: tuple[str, ...] = ()      # Read_Path=DIR: more folders #fopen may read
    write_paths: tuple[str, ...] = ()     # Write_Path=DIR: more folders #fopen may read and write
    max_loop_iterations: int | None = None  # Max_Loop_Iterations=N (sdl's default otherwise)
    animation: AnimationOptions = AnimationOptions()   # the frames (compare.animation)
    limits: scene_limits.Limits = scene_limits.DEFAULT   # Max_Parse_Seconds=... (sdl.limits)

    def antialias_settings(self):
        """The tracer's antialiasing settings (+A threshold, +R depth, +J/-J jitter), or None."""
        if self.antialias is None:
            return None

        depth, jitter, method, gamma = 3, 1.0, 1, 2.5
        for token in self.extra:
            letter, value = token[1].upper(), token[2:]
            if token[1:3].upper() == "AM":
                method = max(0, min(2, int(token[3:])))      # POV-Ray clips it to 0-2
            elif token[1:3].upper() == "AG":
                gamma = float(token[3:])
            elif letter == "R" and token[0] == "+" and value:
                depth = max(1, min(9, int(float(value))))
            elif letter == "J":
                jitter = 0.0 if token[0] == "-" else (float(value) if value else 1.0)
        if method == 0:                                      # +AM0: no antialiasing
            return None
        return Antialias(self.antialias, depth, jitter, method, gamma)

    def render_area(self):
        """The pixels +SC +EC +SR +ER ask for (``compare.render_area.RenderArea``), None for
        the whole image; raises OptionsError with POV-Ray's message where POV-Ray stops."""
        values = {AREA_SWITCHES[t[1:3].upper()]: float(t[3:]) for t in self.extra
                  if t[1:3].upper() in AREA_SWITCHES}
        if not values:
            return None
        try:
            return render_area(self.width, self.height, **values)
        except RenderAreaError as e:
            given = " ".join(t for t in self.extra if t[1:3].upper() in AREA_SWITCHES)
            raise OptionsError(f"{given}: {e} (a {self.width}x{self.height} image)") from None

    @property
    def quality(self) -> int:
        """The +Q level asked for (the last one), POV-Ray's 9 by default."""
        levels = [int(t[2:]) for t in self.extra if t[:2].upper() == "+Q"]
        return levels[-1] if levels else FULL_QUALITY

    @property
    def output_alpha(self) -> bool:
        """Whether +UA (Output_Alpha) is on (the last one said), off by default as in POV-Ray."""
        said = [t for t in self.extra if t[1:].upper() == "UA"]
        return bool(said) and said[-1][0] == "+"

    @property
    def verbose(self) -> bool:
        """Whether the progress display may show (+V, POV-Ray's Verbose=On: the default here)."""
        said = [t for t in self.extra if t[1:].upper() == "V"]
        return not said or said[-1][0] == "+"

    @property
    def statistics(self) -> bool | None:
        """+GS / -GS (Statistic_Console): the render statistics asked for, refused, or None."""
        said = [t for t in self.extra if t[1:].upper() == "GS"]
        return None if not said else said[-1][0] == "+"

    def povray_args(self) -> list[str]:
        """The switches that reproduce these options' picture (without +I, +O, +F, display and
        declares: see :meth:`declare_lines`)."""
        args = [f"+W{self.width}", f"+H{self.height}"]
        args += [f"+L{p}" for p in self.library_paths]
        args.append("-A" if self.antialias is None else f"+A{self.antialias:g}")
        return args + list(self.extra)

    def declare_lines(self) -> list[str]:
        """The ``Declare=NAME=VALUE`` INI lines of these options (POV-Ray's command line
        does not take a quoted string value, an INI file does)."""
        return [f'Declare={name}="{value}"' if isinstance(value, str)
                else f"Declare={name}={value:.17g}" for name, value in self.declares]


def _is_ini_option(token: str) -> bool:
    return bool(re.match(r"^[A-Za-z_][A-Za-z0-9_]*=", token))


def is_ini_name(token: str) -> bool:
    """Whether a command-line word names an INI file (``x.ini``, ``x.ini[Section]``)."""
    return bool(re.match(r"^.*\.ini(\[[^\]]*\])?$", token, re.IGNORECASE))


def is_povray_switch(token: str) -> bool:
    """Whether a command-line token is POV-Ray's: a switch (``+X...``, ``-X...`` but for
    povc's ``-o`` and ``-h``), an INI-style option (``Width=640``) or an INI file name."""
    if _is_ini_option(token) or is_ini_name(token):
        return True
    m = _SWITCH.match(token)
    return bool(m) and (m.group(1) == "+" or m.group(2).isupper()
                        or m.group(2) not in _POVC_SHORT_OPTIONS)


# povc's own one-letter options (``-o out.png``, ``-h``): not POV-Ray's minus switches.
_POVC_SHORT_OPTIONS = {"o", "h"}


def split_args(argv) -> tuple[list[str], list[str]]:
    """Split argv into POV-Ray's tokens and everything else (order kept).

    ``-o``, ``-h`` and ``--long`` options stay with the rest; any other dash
    switch is POV-Ray's (``-d``, ``-A``).
    """
    pov, rest = [], []
    for token in argv:
        (pov if is_povray_switch(token) else rest).append(token)
    return pov, rest


def parse(argv, *, defaults: RenderOptions | None = None) -> RenderOptions:
    """Resolve POV-Ray tokens (switches, ``Key=Value``, scene, folder and INI names) in order.

    Parameters
    ----------
    argv : iterable of str
        Tokens such as ``"+W640"``, ``"Width=640"``, ``"fast.ini[Draft]"``, ``"scene.pov"``.
    defaults : RenderOptions, optional
        Values for what is not given (POV-Ray's 320x240 otherwise).

    Raises
    ------
    OptionsError
        For malformed values, unknown or refused switches (all of them named),
        and INI files that cannot be read (``FILE:LINE: message``).
    """
    resolver = _Resolver(defaults or RenderOptions())
    for token in argv:
        resolver.token(token, None)
    if resolver.unknown:
        raise OptionsError("unknown POV-Ray option(s): " + " ".join(resolver.unknown))
    options = resolver.result()
    options.render_area()                    # POV-Ray's checks of a partial render, up front
    return options


class _Resolver:
    """The options as read so far; each token or INI entry updates them."""

    def __init__(self, o: RenderOptions):
        self.width, self.height, self.output, self.input = o.width, o.height, o.output, o.input
        self.libs, self.display, self.extra = list(o.library_paths), o.display, list(o.extra)
        self.aa_on = o.antialias is not None
        self.aa_threshold = o.antialias if o.antialias is not None else DEFAULT_AA_THRESHOLD
        self.jitter_on = not any(t[:2].upper() == "-J" for t in o.extra)
        self.output_type, self.bits = o.output_type, o.bits_per_color
        self.output_to_file, self.declares = o.output_to_file, list(o.declares)
        self.notes, self.unknown, self.ini_stack = list(o.notes), [], []
        self.read_paths, self.write_paths = list(o.read_paths), list(o.write_paths)
        self.max_loops = o.max_loop_iterations
        self.animation = o.animation
        self.limits = o.limits

    def result(self) -> RenderOptions:
        return RenderOptions(self.width, self.height, self.output, self.input, tuple(self.libs),
                             self.aa_threshold if self.aa_on else None, self.display,
                             tuple(self.extra), self.output_type, self.bits,
                             self.output_to_file, tuple(self.declares), tuple(self.notes),
                             tuple(self.read_paths), tuple(self.write_paths), self.max_loops,
                             self.animation, self.limits)

    # ---- tokens -------------------------------------------------------------

    def token(self, token: str, where: str | None) -> None:
        if token[:1] in "+-" and len(token) > 1:
            self.switch(token, where)
        elif _is_ini_option(token):
            key, value = token.split("=", 1)
            self.option(key, value, where)
        else:
            self.name(token, where)

    def name(self, name: str, where: str | None) -> None:
        if name.lower().endswith(".pov"):
            self.input = name
        elif name.endswith("/"):
            self.libs.append(name)
        else:
            self.include_ini(name, where)

    def include_ini(self, spec: str, where: str | None) -> None:
        if spec in self.ini_stack:
            raise OptionsError(f"{_at(where)}INI file '{spec}' includes itself")
        try:
            _, entries = read_ini(self.find_ini(spec))
        except IniError as e:
            raise OptionsError(f"{_at(where)}{e}") from None
        self.ini_stack.append(spec)
        for entry in entries:
            self.entry(entry)
        self.ini_stack.pop()

    def find_ini(self, spec: str) -> str:
        """``spec``, or the first library folder holding it (POV-Ray looks there too)."""
        name, section = split_spec(spec)
        if Path(name).is_file() or Path(name).is_absolute():
            return spec
        for folder in self.libs:
            if (Path(folder) / name).is_file():
                return str(Path(folder) / name) + (f"[{section}]" if section is not None else "")
        return spec

    def entry(self, entry: IniEntry) -> None:
        if entry.kind == "option":
            self.option(entry.key, entry.value, entry.where)
        elif entry.kind == "switch":
            known = len(self.unknown)
            self.switch(entry.key, entry.where)
            if len(self.unknown) > known:
                raise OptionsError(f"{entry.where}: unknown POV-Ray switch {self.unknown[-1]}")
        else:
            self.name(entry.key, entry.where)

    # ---- switches -----------------------------------------------------------

    def switch(self, token: str, where: str | None) -> None:
        on, body = token[0] == "+", token[1:]
        prefix = next((p for p in _PREFIXES if body.upper().startswith(p)), None)
        if prefix is None:
            self.unknown.append(token)
            return
        value = body[len(prefix):]
        at = f"{_at(where)}{token[:1 + len(prefix)]}"
        if prefix == "AM":
            self.sampling_method(value, at)
            return
        if prefix in _OFF_IS_POVC and not on and not value:
            return
        if prefix in _ANIMATION_SWITCHES or prefix == "KC":
            self.animate(prefix, on, value, at)
            return
        if prefix in REFUSED_SWITCHES:
            raise OptionsError(f"{_at(where)}{token}: {REFUSED_SWITCHES[prefix]}")
        if prefix in _VALUE_ONLY:
            on = True                             # -W320 is +W320 (only a value, no on/off)
        if prefix in ("W", "H") and on:
            setattr(self, "width" if prefix == "W" else "height", _positive_int(at, value))
        elif prefix in ("I", "O", "L") and on:
            if not value:
                raise OptionsError(f"{at} needs a file or folder name")
            {"I": self.set_input, "O": self.set_output, "L": self.libs.append}[prefix](value)
        elif prefix == "AG":
            self.aa_gamma(value, at)
        elif prefix in AREA_SWITCHES:
            self.area(prefix, value, at)
        elif prefix == "A":
            if value:
                self.aa_threshold = self.clipped(at, value)
            self.aa_on = on
        elif prefix == "R" and on:
            self.aa_depth(value, at)
        elif prefix == "J":
            if value:
                value = f"{self.clipped(at, value):g}"
            self.jitter_on = on
            self.extra.append(token[:2].upper() + value)
        elif prefix == "Q" and on:
            self.quality(value, at)
        elif prefix == "UA":
            self.extra.append("+UA" if on else "-UA")      # alpha output (tracer/alpha.py)
        elif prefix == "V":
            self.extra.append("+V" if on else "-V")        # -V: no progress display
        elif prefix == "D":
            self.set_display(on, value, at)
        elif prefix == "F":
            self.output_to_file = on
            if value:
                self.file_type(value, at)
        elif prefix == "P" and not on:
            pass                                  # -P: don't pause, what povc always does
        elif prefix == "P":
            raise OptionsError(f"{at}: pausing when done is not implemented")
        elif prefix == "G":
            self.stream(on, value, at)
        elif prefix == "WT" and on:
            self.work_threads(_positive_int(at, value), f"{at}{value}")
        else:
            self.unknown.append(token)

    def work_threads(self, count: int, said: str):
        """+WTn: povc chooses its own threads (its image is the same with any), but POV-Ray's photon
        maps and radiosity samples depend on the order its threads run, so a reference it renders
        for comparison is given the count (+WT1 is repeatable)."""
        self.extra = [t for t in self.extra if t[1:3].upper() != "WT"] + [f"+WT{count}"]
        self.notes.append(f"{said}: povc chooses its own threads; POV-Ray, when it renders the "
                          f"reference, uses {count}")

    def clipped(self, at: str, value: str) -> float:
        """An antialias threshold or jitter amount: finite, clipped to [0, 1] as POV-Ray does."""
        number = _number(at, value)
        if not 0.0 <= number <= 1.0:
            clip = min(1.0, max(0.0, number))
            self.notes.append(f"{at}{value}: clipped to {clip:g}, as POV-Ray does")
            number = clip
        return number

    def animate(self, prefix: str, on: bool, value: str, at: str) -> None:
        """An animation switch: ``+KC``/``-KC`` turn cycling on or off, the others set a value
        whatever their sign, as POV-Ray reads them."""
        if prefix == "KC":
            if value:
                raise OptionsError(f"{at}{value}: +KC takes no value")
            self.animation = replace(self.animation, cyclic=on)
            return
        name, kind = _ANIMATION_SWITCHES[prefix]
        self.animation = replace(self.animation, **{name: _scanned(at, value, kind)})

    def set_input(self, value: str) -> None:
        if value in ("-", "stdin"):
            raise OptionsError("+I-: reading the scene from standard input is not implemented")
        self.input = value

    def set_output(self, value: str) -> None:
        if value in ("-", "stdout", "stderr"):
            raise OptionsError(f"+O{value}: writing the image to {value} is not implemented")
        self.output = value

    def aa_depth(self, value: str, at: str) -> None:
        depth = _int(at, value)
        self.extra.append(f"+R{depth}")

    def quality(self, value: str, at: str) -> None:
        level = _int(at, value)
        self.extra.append(f"+Q{level}")             # every level is drawn (compare/quality.py)

    def sampling_method(self, value: str, at: str) -> None:
        """+AM0 (no antialiasing), +AM1 or +AM2; POV-Ray clips other numbers into 0 to 2."""
        self.extra.append(f"+AM{_int(at, value)}")

    def aa_gamma(self, value: str, at: str) -> None:
        """The gamma antialiasing compares colours at: a number, one of 0 or less comparing
        them as light, as in POV-Ray (whose command line takes no named gamma here)."""
        self.extra.append(f"+AG{_number(at, value):.17g}")

    def area(self, prefix: str, value: str, at: str) -> None:
        """A partial render's start or end column or row (compare.render_area)."""
        self.extra.append(f"+{prefix}{_number(at, value):.17g}")

    def set_display(self, on: bool, value: str, at: str) -> None:
        if "=" in value:
            raise OptionsError(f"{at}{value}: +D is the display in POV-Ray 3.7; "
                               "declare a value with Declare=NAME=VALUE")
        self.display = on
        if on:
            self.notes.append(f"{at}{value}: no display here; rendering to the file only")

    def stream(self, on: bool, value: str, at: str) -> None:
        kind = value[:1].upper()
        if kind not in "ADFRSW" or not kind:
            self.unknown.append(f"{at}{value}")
            return
        if kind in "SA" and not value[1:] and (not on or kind == "S"):
            self.extra.append("+GS" if on else "-GS")      # the render statistics (compare/render_stats.py)
        elif on or value[1:]:
            raise OptionsError(f"{at}{value}: POV-Ray's message streams are not implemented "
                               "(only -G to turn one off, and +GS)")

    def file_type(self, value: str, at: str) -> None:
        letter, rest = value[0].upper(), value[1:]
        if letter not in FILE_TYPES:
            raise OptionsError(f"{at}{value}: unrecognised output file format {value[0]!r}")
        self.output_type = letter
        if rest[:1].upper() == "G":
            raise OptionsError(f"{at}{value}: greyscale output is not implemented")
        if rest:
            self.set_bits(_int(f"{at}{letter}", rest), f"{at}{value}")

    def set_bits(self, bits: int, at: str) -> None:
        if bits not in (8, 16):
            raise OptionsError(f"{at}: {bits} bits per colour is not implemented (8 or 16)")
        self.bits = bits

    # ---- INI keys ------------------------------------------------------------

    def option(self, key: str, value: str, where: str | None) -> None:
        at = f"{_at(where)}{key}"
        if key.lower() in _ANIMATION_KEYS:
            name, kind = _ANIMATION_KEYS[key.lower()]
            parsed = _bool(at, value) if kind is bool else _scanned(at, value, kind)
            self.animation = replace(self.animation, **{name: parsed})
            return
        handler = _KEYS.get(key.lower())
        if handler is None and key.lower() in scene_limits.KEYS:
            try:
                self.limits = self.limits.with_value(key, value)
            except ValueError as e:
                raise OptionsError(f"{_at(where)}{e}") from None
            return
        if handler is None:
            if key.lower() in _OFF_KEYS and not _bool(at, value):
                return
            if key.lower() == "test_abort_count":   # only counts for Test_Abort=on (refused)
                _int(at, value)
                self.notes.append(f"{at}={value}: povc stops on Ctrl-C at any time; "
                                  "the image is the same")
                return
            if key.lower() in REFUSED_KEYS:
                raise OptionsError(f"{at}: {REFUSED_KEYS[key.lower()]}")
            raise OptionsError(f"{at}: unknown POV-Ray INI option" if where
                               else f"unknown POV-Ray option(s): {key}={value}")
        if handler in ("width", "height"):
            setattr(self, handler, _positive_int(at, value))
        elif handler == "input":
            self.set_input(value)
        elif handler == "output":
            self.set_output(value)
        elif handler == "library_path":
            self.libs.append(value)
        elif handler == "max_loop_iterations":
            self.max_loops = _positive_int(at, value)
        elif handler in ("read_path", "write_path"):
            (self.read_paths if handler == "read_path" else self.write_paths).append(value.strip('"'))
        elif handler == "antialias":
            self.aa_on = _bool(at, value)
        elif handler == "aa_threshold":
            self.aa_threshold = self.clipped(at, value)
        elif handler == "aa_depth":
            self.aa_depth(value, at)
        elif handler == "jitter":
            self.jitter_on = _bool(at, value)
            self.extra.append("+J" if self.jitter_on else "-J")
        elif handler == "jitter_amount":
            amount = self.clipped(at, value)
            self.extra.append(("+J" if self.jitter_on else "-J") + f"{amount:g}")
        elif handler == "quality":
            self.quality(value, at + "=")
        elif handler == "declare":
            self.declare(value, at)
        elif handler == "output_to_file":
            self.output_to_file = _bool(at, value)
        elif handler == "output_file_type":
            self.file_type(value, at + "=")
        elif handler == "bits_per_color":
            self.set_bits(_int(at, value), f"{at}={value}")
        elif handler == "include_ini":
            self.include_ini(value, where)
        elif handler == "display":
            self.set_display(_bool(at, value), "", at)
        elif handler == "work_threads":
            self.work_threads(_positive_int(at, value), f"{at}={value}")
        elif handler == "file_gamma":
            if value.lower() != "srgb":
                raise OptionsError(f"{at}={value}: only File_Gamma=sRGB (POV-Ray's default) is "
                                   "implemented")
        elif handler == "display_gamma":
            self.notes.append(f"{at}={value}: no display here; the file is the same")
        elif handler == "sampling_method":
            self.sampling_method(value, f"{at}=")
        elif handler == "aa_gamma":
            self.aa_gamma(value, f"{at}=")
        elif handler == "area":
            self.area(next(p for p, k in AREA_SWITCHES.items() if k == key.lower()), value,
                      f"{at}=")
        elif handler in ("output_alpha", "verbose", "statistic_console"):
            switch = {"output_alpha": "UA", "verbose": "V", "statistic_console": "GS"}[handler]
            self.extra.append(("+" if _bool(at, value) else "-") + switch)
        elif _bool(at, value):   # pause_when_done: off is povc's way
            why = {"pause_when_done": "pausing when done"}[handler]
            raise OptionsError(f"{at}={value}: {why} is not implemented")

    def declare(self, text: str, at: str) -> None:
        name, eq, value = text.partition("=")
        if not eq or not re.match(r"^[A-Za-z_][A-Za-z0-9_]*$", name):
            raise OptionsError(f"{at}: expected Declare=NAME=VALUE, got {text!r}")
        if '"' in value:
            parsed = value.split('"')[1]
        else:
            parsed = _atof(value)
        self.declares = [d for d in self.declares if d[0] != name] + [(name, parsed)]


def _at(where: str | None) -> str:
    return f"{where}: " if where else ""


def _int(at: str, value: str) -> int:
    if not re.fullmatch(r"[+-]?[0-9]+", value.strip()):
        raise OptionsError(f"{at} needs a whole number, got {value!r}")
    return int(value)


# The largest image side POV-Ray 3.7 takes (its options are 32-bit; povc's memory limit
# usually refuses far smaller images first, see compare.povc.check_image_memory).
MAX_IMAGE_SIDE = 2 ** 31 - 1


def _scanned(at: str, value: str, kind) -> int | float:
    """A number read as POV-Ray reads an animation option (C's ``sscanf``): the leading
    number counts, what follows it is ignored (``+KFF2.5`` is frame 2)."""
    pattern = r"\s*[+-]?\d+" if kind is int else r"\s*[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?"
    m = re.match(pattern, value)
    if not m:
        what = "a whole number" if kind is int else "a number"
        raise OptionsError(f"{at} needs {what}, got {value!r}")
    return kind(m.group(0))


def _positive_int(at: str, value: str) -> int:
    if not re.fullmatch(r"[0-9]+", value) or int(value) <= 0:
        raise OptionsError(f"{at} needs a positive whole number, got {_shown(value)}")
    if int(value) > MAX_IMAGE_SIDE:
        raise OptionsError(f"{at} is too large ({_shown(value)}; at most {MAX_IMAGE_SIDE})")
    return int(value)


def _number(at: str, value: str, *, low: float = -float("inf"), high: float = float("inf")) -> float:
    """A finite number in [low, high]: ``+Anan``, ``+J1e308`` and ``+A-1`` are refused."""
    try:
        number = float(value)
    except ValueError:
        raise OptionsError(f"{at} needs a number, got {_shown(value)}") from None
    if not (number == number and abs(number) != float("inf")):
        raise OptionsError(f"{at} needs a finite number, got {_shown(value)}")
    if not low <= number <= high:
        raise OptionsError(f"{at} needs a number from {low:g} to {high:g}, got {_shown(value)}")
    return number


def _shown(value: str, limit: int = 40) -> str:
    """A value as a message shows it: quoted, and cut when long."""
    return repr(value if len(value) <= limit else value[:limit] + "...")


def _atof(text: str) -> float:
    """C's atof, as POV-Ray reads a declared value: the leading number, else 0
    (``Declare=Stripes=off`` declares 0)."""
    m = re.match(r"\s*[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?", text)
    return float(m.group(0)) if m else 0.0


def _bool(at: str, value: str) -> bool:
    if value.lower() in _TRUE:
        return True
    if value.lower() in _FALSE:
        return False
    raise OptionsError(f"{at} needs on or off, got {value!r}")
