"""#macro definitions and macro calls.

A macro is a token range of the frame it was defined in.  A call pushes a
frame over that range with the arguments as its symbol table, instead of
recursing per token, so deep macro recursion costs a few Python calls per
level.  A bare identifier or array element argument is passed by reference.
"""
from __future__ import annotations

from dataclasses import dataclass

from ..arrays import NameRef, Ref
from ..errors import SceneError
from ..lexer import PovToken, parse_tokens
from ..values import stored
from .reader import MAX_FRAMES, Frame
from .rvalues import as_colour_values, refuse_colour_keywords_in_arguments


@dataclass
class Macro:
    name: str
    params: list
    tokens: list
    start: int
    end: int
    token: PovToken
    kind = "macro"


class Macros:
    """#macro, and the expansion of a macro's name where it is called."""

    def _call_macro(self, macro: Macro, tok):
        tokens = self.replay_parens()          # the arguments, replayed where they can be
        if tokens is None:
            opener = self.next()
            if opener is None or opener.type != "LPAR":
                raise SceneError.at(opener or tok, f"expected '(' after macro name '{macro.name}'")
            tokens = self._collect_balanced(opener, "LPAR", "RPAR")
        self.check_macro_version(tok)
        refuse_colour_keywords_in_arguments(tokens, self.version)
        tokens = [tokens[0], *as_colour_values(tokens[1:-1], self.version), tokens[-1]]
        args = self.evaluate(tokens, "arguments")
        if len(args) != len(macro.params):
            raise SceneError.at(tok, f"macro '{macro.name}' takes {len(macro.params)} "
                                f"argument{'s' if len(macro.params) != 1 else ''} but was given {len(args)}")
        self.count_call(tok, macro.name)
        if len(self.frames) >= MAX_FRAMES:
            raise SceneError.at(tok, f"macro '{macro.name}' nests too deeply (more than {MAX_FRAMES} calls)")
        scope = dict(zip(macro.params, (stored(a) for a in args)))
        for i, ref in self._references(tokens, len(args)):
            scope[macro.params[i]] = ref
        self.frames.append(Frame(macro.tokens, macro.start, macro.end, scope, kind="macro",
                                 folder=self._current().folder))

    @staticmethod
    def _references(tokens, count):
        """(argument number, Ref) for each argument that is a bare identifier or array element.

        As in POV-Ray, such an argument is passed by reference; anything
        else (``A + 0``, ``(A)``) is a value.  ``tokens`` are the call's
        parenthesised arguments, already read through the stream.
        """
        out, depth, arg = [], 0, 0
        candidates = []
        for i, t in enumerate(tokens):
            kind = t.type
            if kind in ("LPAR", "LBRACE", "LSQB"):
                depth += 1
            elif kind in ("RPAR", "RBRACE", "RSQB"):
                depth -= 1
            elif depth == 1 and kind == "COMMA":
                arg += 1
            elif depth == 1 and getattr(t, "binding", None) is not None \
                    and tokens[i - 1].type in ("LPAR", "COMMA") and tokens[i + 1].type in ("RPAR", "COMMA") \
                    and (tokens[i - 1].type == "COMMA" or i == 1) \
                    and (tokens[i + 1].type == "COMMA" or i == len(tokens) - 2):
                candidates.append((arg, t))
        if not candidates:
            return out
        if arg + 1 != count:
            # commas inside vectors: find the arguments in the parse tree instead
            tree = parse_tokens(tokens, "arguments")
            place = {id(c.children[0]): n for n, c in enumerate(tree.children)
                     if getattr(c, "children", None) and len(c.children) == 1}
            candidates = [(place[id(t)], t) for _, t in candidates if id(t) in place]
        for n, t in candidates:
            b = t.binding
            out.append((n, b if isinstance(b, Ref) else NameRef(b, str(t))))
        return out

    # macros
    def _d_macro(self, tok, hash_tok):
        self.check_macro_version(tok)
        name = self._expect_raw("IDENTIFIER", tok, "a macro name")
        opener = self._expect_raw("LPAR", name, "'(' after the macro name")
        params, depth = [opener], 1
        while depth:
            t = self._raw()
            if t is None:
                raise SceneError.at(opener, "macro parameter list is never closed")
            params.append(t)
            depth += {"LPAR": 1, "RPAR": -1}.get(t.type, 0)
        names = self.evaluate(params, "macro_params")
        f = self._current()
        start = f.pos
        self._skip(tok)
        end = f.pos - 2                     # the '#' of the closing #end
        self.globals[str(name)] = Macro(str(name), names, f.tokens, start, end, name)
