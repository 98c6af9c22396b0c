"""Collecting evaluated tokens: bracketed groups, a #declare's value, a string argument.

A block value (``sphere {...}``, ``pigment {...}``) ends at its closing
brace; an expression ends at ';', at a directive after a complete operand,
or at a '}' or block keyword that cannot continue it.
"""
from __future__ import annotations

from ..errors import SceneError
from ..keywords import block_starts
from ..statement_reader import CSG_KEYWORDS


# Tokens that can end an expression: a directive after one of these ends a
# #declare that has no semicolon.
OPERAND_END = {
    "NUMBER", "STRING", "FLOAT_ID", "VECTOR_ID", "COLOR_ID", "STRING_ID", "OBJECT_ID",
    "PIGMENT_ID", "FINISH_ID", "NORMAL_ID", "TEXTURE_ID", "TRANSFORM_ID", "CAMERA_ID", "RPAR", "MORETHAN",
    "RBRACE", "X", "Y", "Z", "T", "U", "V", "PI", "TRUE", "FALSE", "YES", "NO", "ON", "OFF",
    "CLOCK", "CLOCK_DELTA", "CLOCK_ON", "IMAGE_WIDTH", "IMAGE_HEIGHT", "VERSION", "FRAME_NUMBER", "NOW",
    "INITIAL_FRAME", "FINAL_FRAME", "INITIAL_CLOCK", "FINAL_CLOCK",
    "RED", "GREEN", "BLUE", "FILTER", "TRANSMIT", "GRAY", "GREY", "FUNCTION_LIT", "FUNCTION_ID",
    "COLOR_MAP_ID", "ARRAY_ID", "INTERIOR_ID", "SKY_SPHERE_ID", "FOG_ID", "RAINBOW_ID", "MATERIAL_ID", "MEDIA_ID",
    "SPLINE_ID",
}

# Colour keywords that take a value (color red 1), unless they follow a '.' (V.red)
TAKES_VALUE = {"RED", "GREEN", "BLUE", "FILTER", "TRANSMIT", "GRAY", "GREY"}


def _ends_operand(out) -> bool:
    """Whether the tokens so far end with a complete operand."""
    last = out[-1].type
    if last in TAKES_VALUE:
        return len(out) > 1 and out[-2].type == "DOT"
    return last in OPERAND_END


class Collector:
    """Reads groups of evaluated tokens (through ``next``): brackets, values, strings."""

    # reads a CSG value with its members built as they close (sdl.statement_reader); set by the loader
    object_reader = None

    def _collect_balanced(self, opener, open_type, close_type) -> list:
        """Tokens from ``opener`` through its matching closer, read through the stream."""
        out, depth = [opener], 1
        while depth:
            tok = self.next()
            if tok is None:
                raise SceneError.at(opener, f"'{opener}' is never closed")
            out.append(tok)
            if tok.type == open_type:
                depth += 1
                self.check_nesting(tok, depth)
            elif tok.type == close_type:
                depth -= 1
        return out

    def _collect_parens(self, after, what) -> list:
        """A parenthesised group's evaluated tokens, '(' to ')' (replayed where it can be:
        sdl.directives.value_spans)."""
        replayed = self.replay_parens()
        if replayed is not None:
            return replayed
        tok = self.next()
        if tok is None or tok.type != "LPAR":
            raise SceneError.at(tok or after, f"expected '(' after {what}")
        return self._collect_balanced(tok, "LPAR", "RPAR")

    def collect_value(self, after) -> list:
        """The tokens of a #declare's right-hand side (the ';' is consumed, not returned).

        A block (sphere {...}, pigment {...}) ends at its closing brace; an
        expression ends at ';', at a directive or a name after a complete operand, or
        at a '}' or statement keyword that cannot continue it.
        """
        starts = block_starts()
        start_frame = self._next_frame()
        start_depth = len(start_frame.controls)
        out, depth = [], 0
        while True:
            peek = self._peek()
            if peek is None:
                break
            if peek.type == "HASH" and depth == 0 and out and self._next_frame() is start_frame:
                following = self._peek(1)
                name = str(following) if following is not None else ""
                inner = name in ("else", "elseif", "end", "break") and len(start_frame.controls) > start_depth
                if out[-1].type in OPERAND_END and not inner:
                    break
            if (peek.type == "IDENTIFIER" and depth == 0 and out and _ends_operand(out)
                    and self._next_frame() is start_frame):
                break           # a name cannot continue a complete operand: a new statement (a macro call)
            tok = self.next()
            if tok is None:
                break
            if not out and self.object_reader is not None and tok.type in CSG_KEYWORDS:
                nxt = self._peek()
                if nxt is not None and nxt.type == "LBRACE" and not self.pushback:
                    out = self.object_reader.block(tok, 0)       # its members built as they close
                    nxt = self._peek()
                    if nxt is not None and nxt.type == "SEMICOLON" and not self.pushback:
                        self._raw()
                    return out
            if depth == 0 and tok.type == "SEMICOLON":
                if not out:
                    raise SceneError.at(tok, "expected a value before ';'")
                return out
            if depth == 0 and out and (tok.type == "RBRACE" or
                                       (tok.type in starts and out[-1].type in OPERAND_END)):
                self.unread(tok)
                break
            out.append(tok)
            if tok.type in ("FUNCTION_LIT", "ARRAY_ID", "SPLINE_ID") and len(out) == 1:
                # a function ends at its '}' (what follows is not read: it may use the name)
                nxt = self._peek()
                if nxt is not None and nxt.type == "SEMICOLON" and not self.pushback:
                    self._raw()
                return out
            if tok.type in ("LBRACE", "LPAR"):
                depth += 1
                self.check_nesting(tok, depth)
                self.read_mesh_list(out)         # sdl.directives.mesh_lists
            elif tok.type in ("RBRACE", "RPAR"):
                depth -= 1
                if depth == 0 and tok.type == "RBRACE" and out[0].type in starts:
                    nxt = self._peek()
                    while out[0].type == "TEXTURE" and nxt is not None and nxt.type == "TEXTURE":
                        # a layered texture: texture { ... } texture { ... } ..., each one on top
                        out += self._texture_layer()
                        nxt = self._peek()
                    if nxt is not None and nxt.type == "SEMICOLON" and not self.pushback:
                        self._raw()
                    return out
        if not out:
            raise SceneError.at(after, "expected a value after '='")
        return out

    def _texture_layer(self) -> list:
        """The tokens of the next texture { ... } block (a further layer of a declared texture)."""
        word = self.next()
        brace = self.next()
        if brace is None or brace.type != "LBRACE":
            raise SceneError.at(brace or word, "expected '{' after 'texture'")
        return [word] + self._collect_balanced(brace, "LBRACE", "RBRACE")

    def collect_string(self, after, what) -> str:
        tok = self.next()
        if tok is None:
            raise SceneError.at(after, f"expected a string after {what}")
        tokens = [tok]
        if tok.type not in ("STRING", "STRING_ID"):
            nxt = self.next()
            if nxt is None or nxt.type != "LPAR":
                raise SceneError.at(tok, f"expected a string after {what} but found '{tok}'")
            tokens += self._collect_balanced(nxt, "LPAR", "RPAR")
        return self.evaluate(tokens, "string")
