"""What a parse has spent against its limits (``sdl.limits``): macro calls,
array elements, ``#debug`` output and wall-clock time.

A scene that loops without end (``#while (true)``, a ``#for`` whose step no
longer moves its variable), calls macros without end or asks for an array of
10⁹ elements stops at the directive that crossed the limit, with the limit
and the option that raises it named.
"""
from __future__ import annotations

import sys
import time

from ..errors import SceneError
from ..limits import DEFAULT, Limits, exceeded

# The clock is read every this many loop passes and macro calls.
_CLOCK_EVERY = 1024


class Budget:
    """The limits of this parse, and what it has spent of them."""

    limits: Limits = DEFAULT
    _calls = _debug_bytes = _ticks = 0
    _deadline: float | None = None
    _debug_cut = False

    def set_limits(self, limits: Limits) -> None:
        """Start counting against ``limits`` (the wall clock from now)."""
        self.limits = limits
        self._deadline = time.monotonic() + limits.parse_seconds

    def count_pass(self, tok) -> None:
        """One more pass of a #while or #for loop (each loop's own count is Max_Loop_Iterations')."""
        self._tick(tok)

    def count_call(self, tok, name: str) -> None:
        """One more macro call."""
        self._calls += 1
        if self._calls > self.limits.macro_calls:
            raise SceneError.at(tok, exceeded(
                f"more than {self.limits.macro_calls} macro calls (macro '{name}' calls itself "
                "without end?)", "macro_calls", self.limits.macro_calls))
        self._tick(tok)

    def check_clock(self, tok) -> None:
        """Stop a parse that has run past Max_Parse_Seconds."""
        if self._deadline is not None and time.monotonic() > self._deadline:
            raise SceneError.at(tok, exceeded(
                f"the parse ran longer than {self.limits.parse_seconds:g} seconds",
                "parse_seconds", self.limits.parse_seconds))

    def _tick(self, tok) -> None:
        self._ticks += 1
        if self._ticks % _CLOCK_EVERY == 0:
            self.check_clock(tok)

    def check_nesting(self, tok, depth: int) -> None:
        """Refuse braces (or parentheses) open more than Max_Nesting deep."""
        if depth > self.limits.nesting:
            raise SceneError.at(tok, exceeded(f"'{tok}' nests more than {self.limits.nesting} deep",
                                              "nesting", self.limits.nesting))

    def check_elements(self, tok, count: int, what: str) -> None:
        """Refuse an array (or grid) of more elements than Max_Array_Elements."""
        if count > self.limits.array_elements:
            raise SceneError.at(tok, exceeded(f"{what} of {_count_text(count)} elements is too large",
                                              "array_elements", self.limits.array_elements))

    def write_message(self, text: str) -> None:
        """#debug and #warning output, cut after Max_Debug_Output bytes (the parse goes on)."""
        if self._debug_cut:
            return
        room = self.limits.debug_bytes - self._debug_bytes
        self._debug_bytes += len(text)
        if len(text) <= room:
            sys.stderr.write(text)
            return
        sys.stderr.write(text[:max(room, 0)] + "\npovc: " + exceeded(
            "further #debug and #warning output is left out", "debug_bytes",
            self.limits.debug_bytes) + "\n")
        self._debug_cut = True


def _count_text(count) -> str:
    """A count for a message, in %g's form (an exact product of sizes may be beyond a float's range)."""
    if isinstance(count, int) and count >= 10 ** 300:
        digits = str(count)
        return f"{digits[0]}e+{len(digits) - 1}"
    return f"{count:g}"
