"""Frames of tokens and the raw reads under the evaluated stream.

A frame is a token index range: a file, an included file, a macro body.
Loops don't copy tokens; a #while or #for remembers where it started in its
frame and jumps back.  Raw reads (``_raw``, ``_peek``) see directives and
identifiers as they are written; ``_skip`` passes over a block to its
``#end`` (or to an ``#else`` at its depth) without evaluating it.
"""
from __future__ import annotations

from dataclasses import dataclass, field

from ..errors import SceneError
from ..lexer import PovToken


# Directives that open a block closed by #end.
_OPENERS = {"if", "ifdef", "ifndef", "while", "for", "switch", "macro"}

# How deep include files and macro calls may nest.
MAX_FRAMES = 1000


@dataclass
class Frame:
    """Tokens ``tokens[pos:end]`` still to read, and the blocks open in them."""
    tokens: list
    pos: int
    end: int
    scope: dict | None = None        # a new symbol table (include, macro call)
    controls: list = field(default_factory=list)
    kind: str = "file"
    folder: str = "."


class Reader:
    """Raw tokens of the frame stack: read, peek, hand back, skip to #end."""

    def unread(self, tok):
        self.pushback.append(tok)

    def _raw(self) -> PovToken | None:
        """The next raw token, leaving finished frames (checking their #ends)."""
        while self.frames:
            f = self.frames[-1]
            if f.pos < f.end:
                tok = f.tokens[f.pos]
                f.pos += 1
                return tok
            self._pop_frame()
        return None

    def _pop_frame(self):
        f = self.frames[-1]
        if f.controls:
            c = f.controls[-1]
            raise SceneError.at(c.token, f"#{c.kind} has no matching #end")
        self.frames.pop()

    def _peek(self, k=0) -> PovToken | None:
        """The raw token k places ahead in the current frame (None past its end)."""
        if self.pushback:
            return self.pushback[-1] if k == 0 else None
        for f in reversed(self.frames):
            if f.pos < f.end:
                i = f.pos + k
                return f.tokens[i] if i < f.end else None
        return None

    def _next_frame(self) -> Frame:
        """The frame the next raw token will come from."""
        for f in reversed(self.frames):
            if f.pos < f.end:
                return f
        return self.frames[-1]

    def _current(self) -> Frame:
        """The frame the last raw token came from (the directive being evaluated)."""
        return self.frames[-1]

    def _expect_raw(self, type_, after: PovToken, what: str) -> PovToken:
        tok = self._raw()
        if tok is None or tok.type != type_:
            raise SceneError.at(tok or after, f"expected {what} but found "
                                f"{'end of file' if tok is None else repr(str(tok))}")
        return tok

    @staticmethod
    def _number(tok, value):
        return PovToken("NUMBER", f"{value:g}", tok.line, tok.column, tok.filename, float(value))

    def _skip(self, opener, stop_at=()) -> tuple:
        """Skip raw tokens to the #end closing the current block (or to a #else etc. at depth 0).

        Returns (directive name, its token); the stream is left just after the name.
        """
        f = self._current()
        tokens, i, end = f.tokens, f.pos, f.end
        # raw tokens never change: where a skip from this position lands is found once
        key = (id(tokens), i, end, stop_at)
        try:
            skips = self._skips
        except AttributeError:
            skips = self._skips = {}
        landing = skips.get(key)
        if landing is not None and landing[0] is tokens:
            f.pos = landing[1]
            return landing[2]
        found = self._scan_to_end(tokens, i, end, stop_at)
        if found is None:
            raise SceneError.at(opener, f"#{opener} has no matching #end")
        skips[key] = (tokens, *found)
        f.pos = found[0]
        return found[1]

    @staticmethod
    def _scan_to_end(tokens, i, end, stop_at):
        """(the position after the directive name that ends the block, (name, its token)), or None."""
        depth = 0
        while i < end:
            if tokens[i].type == "HASH" and i + 1 < end:
                name = str(tokens[i + 1])
                if name in _OPENERS:
                    depth += 1
                elif name == "end":
                    if depth == 0:
                        return i + 2, (name, tokens[i + 1])
                    depth -= 1
                elif depth == 0 and name in stop_at:
                    return i + 2, (name, tokens[i + 1])
                i += 2
                continue
            i += 1
        return None
