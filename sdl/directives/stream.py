"""TokenStream: the scene's tokens with every directive evaluated as it is read.

POV-Ray's language is a macro language evaluated as it is read.  The
stream hands out *scene* tokens only: directives (#declare, #if, #while,
#macro, #include, ...) are carried out as they are met, identifiers are
replaced by typed value tokens (FLOAT_ID, OBJECT_ID, ...) and macro calls
are expanded in place.  Each concern is a mixin of its own module; this one
holds the reading loop, what an identifier becomes, and directive dispatch.
"""
from __future__ import annotations

import math
import os

from ..arrays import PovArray
from ..charset import Charset, literal, starts_as_utf8
from ..errors import SceneError, cut
from ..keywords import DIRECTIVES, POVRAY_KEYWORDS
from ..lexer import PovToken, lex_file
from ..splines import Spline
from ..values import Color, Vector
from .arrays import Arrays
from .budget import Budget
from .collect import Collector
from .conditionals import Conditionals
from .file_io import DataFile, FileIO
from .files import Files
from .function_literals import FunctionLiterals
from .intrinsics import Intrinsics
from .macros import Macro, Macros
from .mesh_lists import MeshLists
from .reader import Frame, Reader
from .splines import Splines
from .value_spans import ValueSpans
from .symbols import MISSING, Symbols, Unread, Unsupported, value_token_type


# POV-Ray keeps #version in hundredths (3.654 is 3.65); this POV-Ray reads scenes up to 3.7
# and macros from 3.1
NEWEST_LANGUAGE_VERSION = 3.7
MACRO_LANGUAGE_VERSION = 3.1


def language_version(value: float) -> float:
    """The version POV-Ray keeps for ``#version value``: whole hundredths, as C rounds them."""
    return math.trunc(value * 100 + 0.5) / 100


# The identifier every povc stream predefines (povc's version), so that
# scenes can write povc-only things under #ifdef (povc).
POVC_VERSION = 0.1

# povc's extension words (inside isosurface): handed to the parser as
# POVC_WORD where no identifier of that name is declared.
POVC_WORDS = {"robust", "normal_method"}

# Words the evaluator reads itself (method _<word>): arrays, random streams, extents, splines, files.
_ARRAY_WORDS = {"array", "dimensions", "dimension_size", "seed", "rand", "min_extent", "max_extent",
                "spline", "file_exists"}


# The token types of plain values, by their exact class (what value_token_type gives them).
_PLAIN_VALUE_TYPES = {float: "FLOAT_ID", Vector: "VECTOR_ID", Color: "COLOR_ID", str: "STRING_ID"}

# Raw token types the stream does more with than hand them on.
_EVALUATED = frozenset({"HASH", "IDENTIFIER", "STRING", "BAD_CHARACTER", "FUNCTION"})


class TokenStream(Symbols, Conditionals, Macros, Files, FileIO, Arrays, Intrinsics, FunctionLiterals,
                  Splines, ValueSpans, MeshLists, Collector, Budget, Reader):
    """Scene tokens of a file with all directives evaluated.

    ``evaluate(tokens, start)`` parses and evaluates a token list from a
    grammar start symbol; the stream uses it for directive expressions.
    """

    def __init__(self, path: str, evaluate, *, library_paths=(), include_dirs=(),
                 declares=None, display_name=None):
        self.evaluate = evaluate
        self.library_paths = list(library_paths)
        self.include_dirs = list(include_dirs)
        self.globals: dict = {"povc": POVC_VERSION, **(declares or {})}
        self.version = 3.7
        self.pushback: list = []
        self.last: PovToken | None = None
        self.fn_params: dict | None = None     # inside a function body: parameter names
        self.random_streams: list = []         # seed(): the state of each random stream
        self.declaring: str | None = None      # the name a #declare/#local is reading a value for
        self.string_charset = Charset("utf8" if starts_as_utf8(path) else "ascii")
        tokens = lex_file(path, display_name)
        self.frames = [Frame(tokens, 0, len(tokens), folder=os.path.dirname(os.path.abspath(path)))]
        self.main_name = display_name or path

    @classmethod
    def from_tokens(cls, tokens, folder, evaluate, **kw):
        self = cls.__new__(cls)
        self.evaluate = evaluate
        self.library_paths = list(kw.get("library_paths", ()))
        self.include_dirs = list(kw.get("include_dirs", ()))
        self.globals = {"povc": POVC_VERSION, **(kw.get("declares") or {})}
        self.version = 3.7
        self.pushback = []
        self.last = None
        self.fn_params = None
        self.declaring = None
        self.random_streams = []
        self.string_charset = Charset()
        self.frames = [Frame(tokens, 0, len(tokens), folder=folder)]
        return self

    def next(self) -> PovToken | None:
        """The next scene token, or None at the end of the scene."""
        frames = self.frames
        while True:
            if self.pushback:                   # also a token a directive handed back
                return self.pushback.pop()
            f = frames[-1] if frames else None
            if f is not None and f.pos < f.end:          # _raw's common case, read in place
                tok = f.tokens[f.pos]
                f.pos += 1
            else:
                tok = self._raw()
                if tok is None:
                    return None
            self.last = tok
            if tok.type not in _EVALUATED:
                return tok
            if tok.type == "HASH":
                out = self._directive(tok)
                if out is not None:
                    return out
            elif tok.type == "IDENTIFIER":
                out = self._identifier(tok)
                if out is not None:
                    return out
            elif tok.type == "STRING":
                return self.string_literal(tok)
            elif tok.type == "BAD_CHARACTER":
                if str(tok) == "^" and self.fn_params is not None:
                    raise SceneError.at(tok, "POV-Ray functions have no '^' operator: use pow(a, b)")
                raise SceneError.at(tok, f"unexpected character {str(tok)!r}")
            elif tok.type == "FUNCTION":
                return self.read_function(tok)
            else:
                return tok

    def string_literal(self, tok):
        """A string literal's token, its characters read by the charset so far (sdl.charset)."""
        text = literal(tok, self.string_charset.name, self.version)
        return tok if text is tok.data else tok.retyped("STRING", text)

    def _identifier(self, tok):
        name = str(tok)
        if self.fn_params is not None and name in self.fn_params:
            return tok.retyped("FN_PARAM", self.fn_params[name])
        if name == "defined":
            return self._defined(tok)
        binding, value = self._find(name)
        plain = _PLAIN_VALUE_TYPES.get(type(value))
        if plain is not None:               # a float, vector, colour or string: the common case
            out = tok.retyped(plain, value)
            out.binding = binding
            return out
        if value is MISSING and name in _ARRAY_WORDS:
            return getattr(self, f"_{name}")(tok)
        if value is MISSING:
            if self.fn_params is not None:
                self._unknown_in_function(tok)
            if name in POVC_WORDS:
                return tok.retyped("POVC_WORD", name)
            if name in POVRAY_KEYWORDS:
                error = SceneError.at(tok, f"'{name}' is a POV-Ray keyword povc does not support yet")
                if self.declaring is not None:
                    return tok.retyped("UNSUPPORTED", error)     # the declaration fails, not the scene
                raise error
            raise SceneError.at(tok, f"unknown identifier '{cut(name)}'")
        if isinstance(value, Unread):
            raise value.used_at(tok, name)
        if isinstance(value, Unsupported):
            if self.declaring is not None:
                return tok.retyped("UNSUPPORTED", value.error)
            raise value.used_at(tok, name)
        if isinstance(value, Macro):
            self._call_macro(value, tok)
            return None
        if isinstance(value, DataFile):
            raise SceneError.at(tok, f"file identifier '{name}' can be used only in #read, #write, "
                                "#fclose and defined()")
        if isinstance(value, Spline) and self._peek() is not None and self._peek().type == "LPAR":
            if self.fn_params is not None:
                raise SceneError.at(tok, f"spline '{name}' cannot be called in a function: declare "
                                    f"one with function {{ spline {{ {name} }} }}")
            return self._spline_call(tok, value)
        if isinstance(value, PovArray):
            peek = self._peek()
            if peek is not None and peek.type == "LSQB":
                return self._element_token(tok, value)
        out = tok.retyped(value_token_type(value), value)
        out.binding = binding               # a symbol table or a Ref (macro arguments by reference)
        return out

    def _directive(self, hash_tok):
        name_tok = self._raw()
        if name_tok is None:
            raise SceneError.at(hash_tok, "expected a directive after '#'")
        name = str(name_tok)
        handler = getattr(self, f"_d_{name}", None)
        if handler is None and name not in DIRECTIVES and (
                name_tok.type != "IDENTIFIER" or name in POVRAY_KEYWORDS or self.lookup(name) is not MISSING):
            # as in POV-Ray, a '#' before anything but a directive ('#}', '#sphere') is ignored
            self._current().pos -= 1
            return None
        if handler is None:
            if name in POVRAY_KEYWORDS:
                raise SceneError.at(name_tok, f"'{name}' is a POV-Ray keyword povc does not support yet")
            raise SceneError.at(name_tok, f"unknown directive '#{name}'")
        return handler(name_tok, hash_tok)

    def _d_default(self, tok, hash_tok):
        self.unread(tok)             # '#default { ... }' is a statement for the parser
        return hash_tok

    version_given = False

    def _d_version(self, tok, hash_tok):
        tokens = self.collect_value(tok)
        value = self.evaluate(tokens, "expression")
        if not isinstance(value, float):
            raise SceneError.at(tokens[0], "#version needs a float")
        self.version = language_version(value)
        self.version_given = True
        if self.version > NEWEST_LANGUAGE_VERSION:
            raise SceneError.at(tokens[0], f"Your scene file requires POV-Ray version {self.version:g} or later!")

    def check_macro_version(self, tok):
        """POV-Ray refuses to define or call a macro under a #version before 3.1."""
        if self.version < MACRO_LANGUAGE_VERSION:
            hundredths = round(self.version * 100)
            whole = math.trunc(hundredths / 100)
            raise SceneError.at(tok, f"Macros require #version 3.1 or later but #version "
                                     f"{whole:x}.{hundredths - whole * 100:02d} is set.")



assert all(d in POVRAY_KEYWORDS for d in DIRECTIVES)
