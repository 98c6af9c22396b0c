"""Per-scene expectations: thresholds and POV-Ray options written in a scene's header.

A scene may say how closely povc has to match POV-Ray on it, and how it is
to be rendered, in ``// povc:`` comment lines at the top of the file (the
leading run of comment and blank lines, before the first line of code)::

    // povc: fail-pct=99.0 warn-pct=99.5
    // povc: options="+W320 +H240" reason="isosurface with max_gradient warning"

Keys (values with spaces go in double quotes; several ``// povc:`` lines add up):

``fail-pct=P``
    The scene fails when fewer than P% of its pixels are within 2/255 of
    POV-Ray's in every channel (default 99.5).
``warn-pct=P``
    It passes with a warning when fewer than P% are (default 99.9, raised
    to ``fail-pct`` when only that is given above it).
``max-diff=N``
    It also fails when any channel differs by more than N/255 (default: no limit).
``options="..."``
    POV-Ray switches for this scene (``+W +H +L -A +Q +R +J``); switches
    given on the ``povc suite`` command line win over them.  ``+L`` folders
    are relative to the scene's folder.
``reason="..."``
    Why the scene has its own thresholds; shown in the report.

An unknown key or a malformed value is an :class:`ExpectationError` naming
the file and line, so a typo never silently loosens a check.
"""
from __future__ import annotations

import re
import shlex
from dataclasses import dataclass, field
from pathlib import Path

from . import options as pov_options

DEFAULT_FAIL_PCT = 99.5
DEFAULT_WARN_PCT = 99.9

_MARK = re.compile(r"^//\s*povc:(.*)$")


class ExpectationError(ValueError):
    """A ``// povc:`` header line that cannot be understood."""


@dataclass(frozen=True)
class Expectations:
    """What a scene expects of the comparison."""

    fail_pct: float = DEFAULT_FAIL_PCT
    warn_pct: float = DEFAULT_WARN_PCT
    max_diff: float | None = None
    options: tuple[str, ...] = field(default=())
    reason: str = ""

    def thresholds(self) -> dict:
        """The thresholds as the suite's reports spell them."""
        return {"fail_pct": self.fail_pct, "warn_pct": self.warn_pct, "max_diff": self.max_diff}


def header_lines(text: str) -> list[tuple[int, str]]:
    """The (line number, stripped text) of the leading comment and blank lines."""
    lines = []
    for number, line in enumerate(text.splitlines(), 1):
        stripped = line.strip()
        if stripped and not stripped.startswith("//"):
            break
        lines.append((number, stripped))
    return lines


def _percent(where: str, key: str, value: str, *, top: float = 100.0) -> float:
    """A number in 0..top (a percentage unless told otherwise)."""
    try:
        number = float(value)
    except ValueError:
        raise ExpectationError(f"{where}: {key} needs a number, got {value!r}") from None
    if not 0.0 <= number <= top:
        raise ExpectationError(f"{where}: {key} must be within 0..{top:g}, got {value}")
    return number


def parse_header(text: str, filename: str = "<scene>") -> Expectations:
    """The expectations a scene's text declares (the defaults when it declares none)."""
    found: dict = {}
    for number, line in header_lines(text):
        m = _MARK.match(line)
        if not m:
            continue
        where = f"{filename}:{number}"
        try:
            words = shlex.split(m.group(1))
        except ValueError as e:
            raise ExpectationError(f"{where}: {e}") from None
        for word in words:
            key, eq, value = word.partition("=")
            if not eq:
                raise ExpectationError(f"{where}: expected key=value, got {word!r}")
            if key in ("fail-pct", "warn-pct"):
                found[key] = _percent(where, key, value)
            elif key == "max-diff":
                found[key] = _percent(where, key, value, top=255.0)
            elif key == "options":
                switches = value.split()
                try:
                    pov_options.parse(switches)
                except pov_options.OptionsError as e:
                    raise ExpectationError(f"{where}: {e}") from None
                found[key] = found.get(key, ()) + tuple(switches)
            elif key == "reason":
                found[key] = (found.get(key, "") + " " + value).strip()
            else:
                raise ExpectationError(f"{where}: unknown key {key!r} (known: fail-pct, "
                                       "warn-pct, max-diff, options, reason)")
    fail = found.get("fail-pct", DEFAULT_FAIL_PCT)
    warn = found.get("warn-pct", max(DEFAULT_WARN_PCT, fail))
    if warn < fail:
        raise ExpectationError(f"{filename}: warn-pct ({warn:g}) is below fail-pct ({fail:g})")
    return Expectations(fail, warn, found.get("max-diff"), found.get("options", ()),
                        found.get("reason", ""))


def read_expectations(scene) -> Expectations:
    """The expectations in the header of the scene file ``scene``."""
    path = Path(scene)
    with open(path, encoding="latin-1") as f:
        head = f.read(64 * 1024)
    return parse_header(head, str(path))
