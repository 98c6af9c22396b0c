"""The token stream: reads tokens from a stack of frames and evaluates directives.

POV-Ray's language is a macro language evaluated as it is read.  The
stream hands out *scene* tokens only: directives (#declare, #if, #while,
#macro, #include, ...) are carried out as they are met, identifiers are
replaced by typed value tokens (FLOAT_ID, OBJECT_ID, ...) and macro calls
are expanded in place.

Frames are token index ranges: a file, an included file, a macro body.
Loops don't copy tokens; a #while or #for remembers where it started in
its frame and jumps back.  Macro calls push a frame instead of recursing
per token, so deep macro recursion costs a few Python calls per level
(for the directive being evaluated when the call was made).
"""
from __future__ import annotations

import math
import os
import sys
from dataclasses import dataclass, field

from tracer import Finish, Node, Pigment, Texture, Transform
from tracer.fog import Fog
from tracer.functions import Function
from tracer.normals import Normal
from tracer.patterns import ColorMap
from tracer.scene import Interior, SkySphere

from .arrays import MAX_DIMENSIONS, ElementRef, NameRef, PovArray, Ref
from .camera import CameraSpec
from .errors import SceneError, UnsupportedFunction
from .functions import (DEFAULT_ALIASES, DEFAULT_PARAMS, InternalRef, declared_by_functions_inc,
                        internal_function, make_function)
from .keywords import DIRECTIVES, POVRAY_KEYWORDS
from .lexer import PovToken, lex_file, parse_tokens
from .light import Light
from .values import Color, Vector, truth
from .values import type_name as values_type_name

# The token type of a value, by its class (the first that matches).
_VALUE_TYPES = [
    ((Function, UnsupportedFunction), "FUNCTION_ID"), (Color, "COLOR_ID"), (Vector, "VECTOR_ID"),
    (str, "STRING_ID"), ((Node, Light), "OBJECT_ID"), (Pigment, "PIGMENT_ID"), (Finish, "FINISH_ID"),
    (Normal, "NORMAL_ID"), (Texture, "TEXTURE_ID"), (Transform, "TRANSFORM_ID"), (CameraSpec, "CAMERA_ID"),
    (Interior, "INTERIOR_ID"), (SkySphere, "SKY_SPHERE_ID"), (Fog, "FOG_ID"), (ColorMap, "COLOR_MAP_ID"),
    (PovArray, "ARRAY_ID"),
]


class Unsupported:
    """A declared value povc cannot build yet; using it reports why, at the use."""

    def __init__(self, error: SceneError):
        self.error = error

    @staticmethod
    def covers(error: SceneError) -> bool:
        return "not support" in error.message or "not supported" in error.message

    def used_at(self, tok, name) -> SceneError:
        e = self.error
        return SceneError.at(tok, f"{e.message} (in '{name}', declared at {e.filename}:{e.line}:{e.column})")


def value_token_type(value) -> str:
    """The token type the parser knows a value by (FLOAT_ID, OBJECT_ID, ...)."""
    if isinstance(value, float):
        return "FLOAT_ID"
    for cls, name in _VALUE_TYPES:
        if isinstance(value, cls):
            return name
    raise TypeError(f"no token type for {type(value).__name__}")


# Directives that open a block closed by #end.
_OPENERS = {"if", "ifdef", "ifndef", "while", "for", "switch", "macro"}

# Tokens that can end an expression: a directive after one of these ends a
# #declare that has no semicolon.
_OPERAND_END = {
    "NUMBER", "STRING", "FLOAT_ID", "VECTOR_ID", "COLOR_ID", "STRING_ID", "OBJECT_ID",
    "PIGMENT_ID", "FINISH_ID", "NORMAL_ID", "TEXTURE_ID", "TRANSFORM_ID", "CAMERA_ID", "RPAR", "MORETHAN",
    "RBRACE", "X", "Y", "Z", "T", "U", "V", "PI", "TRUE", "FALSE", "YES", "NO", "ON", "OFF",
    "CLOCK", "CLOCK_DELTA", "CLOCK_ON", "IMAGE_WIDTH", "IMAGE_HEIGHT", "VERSION", "FRAME_NUMBER",
    "INITIAL_FRAME", "FINAL_FRAME", "INITIAL_CLOCK", "FINAL_CLOCK",
    "RED", "GREEN", "BLUE", "FILTER", "TRANSMIT", "GRAY", "GREY", "FUNCTION_LIT", "FUNCTION_ID",
    "COLOR_MAP_ID", "ARRAY_ID", "INTERIOR_ID", "SKY_SPHERE_ID", "FOG_ID",
}

# Keywords that start a block value or a statement.
BLOCK_STARTS = {
    "SPHERE", "BOX", "PLANE", "CYLINDER", "CONE", "DISC", "TORUS", "OBJECT", "LIGHT_SOURCE",
    "UNION", "INTERSECTION", "DIFFERENCE", "MERGE", "CAMERA", "PIGMENT", "FINISH", "TEXTURE",
    "TRANSFORM", "BACKGROUND", "GLOBAL_SETTINGS", "ISOSURFACE", "COLOR_MAP", "COLOUR_MAP", "HEIGHT_FIELD", "JULIA_FRACTAL",
    "INTERIOR", "QUADRIC", "SKY_SPHERE", "FOG",
}

MAX_FRAMES = 1000

# The identifier every povc stream predefines (povc's version), so that
# scenes can write povc-only things under #ifdef (povc).
POVC_VERSION = 0.1

# povc's extension words (inside isosurface): handed to the parser as
# POVC_WORD where no identifier of that name is declared.
POVC_WORDS = {"robust", "normal_method"}

# A function { ... } whose body starts with one of these is a kind povc
# cannot evaluate: declaring it is fine (functions.inc does), using it is not.
_UNSUPPORTED_FUNCTION_BODIES = {"pattern", "pigment", "spline", "transform"}

# Words the evaluator reads itself (method _<word>): arrays, random streams, extents.
_ARRAY_WORDS = {"array", "dimensions", "dimension_size", "seed", "rand", "min_extent", "max_extent"}

# min_extent()/max_extent() of an unbounded object, as POV-Ray reports it.
_HUGE_EXTENT = 1e10

# Function parameters may be named by these keywords as well as identifiers.
_AXIS_TOKENS = {"X", "Y", "Z", "U", "V", "T"}


@dataclass
class Macro:
    name: str
    params: list
    tokens: list
    start: int
    end: int
    token: PovToken
    kind = "macro"


@dataclass
class Control:
    """An open #if/#while/#for/#switch in a frame."""
    kind: str
    token: PovToken
    resume: int = 0          # #while: index of its condition; #for: index of its body
    var: str = ""            # #for
    stop: float = 0.0
    step: float = 1.0


@dataclass
class Frame:
    tokens: list
    pos: int
    end: int
    scope: dict | None = None        # a new symbol table (include, macro call)
    controls: list = field(default_factory=list)
    kind: str = "file"
    folder: str = "."


class TokenStream:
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
        self.frames = [Frame(tokens, 0, len(tokens), folder=folder)]
        return self

    # --------------------------------------------------------------- reading
    def next(self) -> PovToken | None:
        """The next scene token, or None at the end of the scene."""
        while True:
            if self.pushback:                   # also a token a directive handed back
                return self.pushback.pop()
            tok = self._raw()
            if tok is None:
                return None
            self.last = tok
            if tok.type == "HASH":
                out = self._directive(tok)
                if out is not None:
                    return out
            elif tok.type == "IDENTIFIER":
                out = self._identifier(tok)
                if out is not None:
                    return out
            elif tok.type == "BAD_CHARACTER":
                if str(tok) == "^" and self.fn_params is not None:
                    raise SceneError.at(tok, "POV-Ray functions have no '^' operator: use pow(a, b)")
                raise SceneError.at(tok, f"unexpected character {str(tok)!r}")
            elif tok.type == "FUNCTION":
                return self.read_function(tok)
            else:
                return tok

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

    # ----------------------------------------------------------- identifiers
    def lookup(self, name):
        value = self._find(name)[1]
        return value

    def _find(self, name):
        """(binding, value) of a name: binding is the symbol table holding it, or a Ref."""
        for f in reversed(self.frames):
            if f.scope is not None and name in f.scope:
                value = f.scope[name]
                if isinstance(value, Ref):
                    return value, value.get(_MISSING)
                return f.scope, value
        return self.globals, self.globals.get(name, _MISSING)

    def _identifier(self, tok):
        name = str(tok)
        if self.fn_params is not None and name in self.fn_params:
            return tok.retyped("FN_PARAM", self.fn_params[name])
        if name == "defined":
            return self._defined(tok)
        binding, value = self._find(name)
        if value is _MISSING and name in _ARRAY_WORDS:
            return getattr(self, f"_{name}")(tok)
        if value is _MISSING:
            if self.fn_params is not None:
                self._unknown_in_function(tok)
            if name in POVC_WORDS:
                return tok.retyped("POVC_WORD", name)
            if name in POVRAY_KEYWORDS:
                error = SceneError.at(tok, f"'{name}' is a POV-Ray keyword povc does not support yet")
                if self.declaring is not None:
                    return tok.retyped("UNSUPPORTED", error)     # the declaration fails, not the scene
                raise error
            raise SceneError.at(tok, f"unknown identifier '{name}'")
        if isinstance(value, Unsupported):
            if self.declaring is not None:
                return tok.retyped("UNSUPPORTED", value.error)
            raise value.used_at(tok, name)
        if isinstance(value, Macro):
            self._call_macro(value, tok)
            return None
        if isinstance(value, PovArray):
            peek = self._peek()
            if peek is not None and peek.type == "LSQB":
                return self._element_token(tok, value)
        out = tok.retyped(value_token_type(value), value)
        out.binding = binding               # a symbol table or a Ref (macro arguments by reference)
        return out

    # ---------------------------------------------------------------- arrays
    def _subscripts(self, tok, dims, what) -> list:
        """``[i][j]...``: one float per dimension, each read through the stream."""
        out = []
        for k, size in enumerate(dims, 1):
            opener = self.next()
            if opener is None or opener.type != "LSQB":
                raise SceneError.at(opener or tok, f"expected '[' ({what} has {len(dims)} "
                                    f"dimension{'s' if len(dims) != 1 else ''}) but found "
                                    f"{'end of file' if opener is None else repr(str(opener))}")
            tokens = self._collect_balanced(opener, "LSQB", "RSQB")
            if len(tokens) == 2:
                raise SceneError.at(opener, "expected an expression between '[' and ']'")
            value = self.evaluate(tokens[1:-1], "expression")
            out.append((value, tokens[1], size, k))
        return out

    def _element_index(self, tok, array: PovArray) -> int:
        indices = []
        for value, at, size, k in self._subscripts(tok, array.dims, f"array '{tok}'"):
            try:
                indices.append(PovArray.subscript(value, size, k))
            except ValueError as e:
                raise SceneError.at(at, f"array '{tok}': {e}") from None
        return array.flat_index(indices)

    def _element_token(self, tok, array: PovArray):
        """``A[i]...``: the element's value as a typed token bound to the element."""
        index = self._element_index(tok, array)
        value = array.items[index]
        if value is None:
            raise SceneError.at(tok, f"attempt to access uninitialized array element "
                                f"{tok}{array.subscripts_text(index)}")
        out = tok.retyped(value_token_type(value), value)
        out.binding = ElementRef(array, index)
        return out

    def _array(self, tok):
        """``array[N]...[M] [{ initialisers }]`` as one ARRAY_ID token."""
        dims = []
        while True:
            peek = self._peek()
            if peek is None or peek.type != "LSQB":
                break
            if len(dims) == MAX_DIMENSIONS:
                raise SceneError.at(peek, f"an array has at most {MAX_DIMENSIONS} dimensions")
            ((value, at, _, _),) = self._subscripts(tok, (0,), "'array'")
            if not isinstance(value, float) or int(value) < 1:
                raise SceneError.at(at, "an array dimension's size must be a float of at least 1")
            dims.append(int(value))
        if not dims:
            raise SceneError.at(tok, "expected '[' and a size after 'array'")
        array = PovArray(dims)
        peek = self._peek()
        if peek is not None and peek.type == "LBRACE":
            items = self._initialisers(self.next(), dims)
            for i, item in enumerate(items):
                try:
                    array.set(i, item[0])
                except ValueError as e:
                    raise SceneError.at(item[1], str(e)) from None
        return tok.retyped("ARRAY_ID", array)

    def _initialisers(self, opener, dims) -> list:
        """The (value, token) pairs of ``{ ... }`` for an array of sizes ``dims``, in order."""
        if len(dims) > 1:
            out = []
            while True:
                t = self.next()
                if t is None:
                    raise SceneError.at(opener, "'{' of the array initialiser is never closed")
                if t.type == "RBRACE":
                    break
                if t.type != "LBRACE":
                    raise SceneError.at(t, f"expected '{{' (an initialiser of {dims[1]} elements "
                                        f"for the next dimension) but found '{t}'")
                out += self._initialisers(t, dims[1:])
                sep = self.next()
                if sep is not None and sep.type == "RBRACE":
                    break
                if sep is None or sep.type != "COMMA":
                    raise SceneError.at(sep or t, "expected ',' or '}' in the array initialiser")
            found = len(out) // math.prod(dims[1:])
        else:
            tokens = self._collect_balanced(opener, "LBRACE", "RBRACE")[1:-1]
            if not tokens:
                out, found = [], 0
            else:
                values = self.evaluate(tokens, "value_list")
                # where each element starts, for messages (commas inside vectors may shift it)
                starts = [tokens[0]] + [tokens[j + 1] for j, t in enumerate(tokens[:-1]) if t.type == "COMMA"]
                out = [(v, starts[i] if i < len(starts) else opener) for i, v in enumerate(values)]
                found = len(out)
        if found != dims[0]:
            raise SceneError.at(opener, f"the array initialiser has {found} element"
                                f"{'s' if found != 1 else ''} but the dimension has size {dims[0]}")
        return out

    def _array_argument(self, tok, what):
        """``(A ...)`` of dimensions()/dimension_size(): the array and the tokens after it."""
        tokens = self._collect_parens(tok, what)
        if len(tokens) < 3 or tokens[1].type != "ARRAY_ID":
            at = tokens[1] if len(tokens) > 2 else tokens[0]
            raise SceneError.at(at, f"{what}() needs an array identifier")
        return tokens[1].data, tokens[2:-1]

    @staticmethod
    def _number(tok, value):
        return PovToken("NUMBER", f"{value:g}", tok.line, tok.column, tok.filename, float(value))

    # -------------------------------------------------------- random streams
    def _float_argument(self, tok, what) -> tuple:
        tokens = self._collect_parens(tok, what)
        value = self.evaluate(tokens, "expression")
        if not isinstance(value, float):
            raise SceneError.at(tokens[1] if len(tokens) > 2 else tok,
                                f"{what}() needs a float but found {values_type_name(value)}")
        return value, tokens

    def _seed(self, tok):
        """``seed(n)``: a new random stream; its value is the stream's number."""
        value, _ = self._float_argument(tok, "seed")
        self.random_streams.append(int(value) & 0xFFFFFFFF)
        return self._number(tok, len(self.random_streams) - 1)

    def _rand(self, tok):
        """``rand(S)``: the stream's next number in [0, 1], the same sequence as POV-Ray 3.7's."""
        value, tokens = self._float_argument(tok, "rand")
        index = int(value)
        if not 0 <= index < len(self.random_streams) or index != value:
            raise SceneError.at(tokens[1], "rand() needs a random stream made by seed()")
        state = (self.random_streams[index] * 1812433253 + 12345) & 0xFFFFFFFF
        self.random_streams[index] = state
        return self._number(tok, state / 4294967295.0)

    # ---------------------------------------------------------------- extents
    def _extent(self, tok, what, pick):
        tokens = self._collect_parens(tok, what)
        value = self.evaluate(tokens[1:-1], "value") if len(tokens) > 2 else None
        if not isinstance(value, Node):
            raise SceneError.at(tokens[1] if len(tokens) > 2 else tok,
                                f"{what}() needs an object but found {values_type_name(value)}")
        box = value.bounds()
        if box is None:
            box = ((-_HUGE_EXTENT,) * 3, (_HUGE_EXTENT,) * 3)
        corner = [min(max(float(c), -_HUGE_EXTENT), _HUGE_EXTENT) for c in box[pick]]
        return tok.retyped("VECTOR_ID", Vector(corner))

    def _min_extent(self, tok):
        return self._extent(tok, "min_extent", 0)

    def _max_extent(self, tok):
        return self._extent(tok, "max_extent", 1)

    def _dimensions(self, tok):
        array, rest = self._array_argument(tok, "dimensions")
        if rest:
            raise SceneError.at(rest[0], "dimensions() takes one array")
        return self._number(tok, len(array.dims))

    def _dimension_size(self, tok):
        array, rest = self._array_argument(tok, "dimension_size")
        if not rest or rest[0].type != "COMMA" or len(rest) < 2:
            raise SceneError.at(rest[0] if rest else tok, "dimension_size() takes (array, dimension)")
        k = self.evaluate(rest[1:], "expression")
        if not isinstance(k, float):
            raise SceneError.at(rest[1], "dimension_size()'s dimension must be a float")
        k = int(k)
        return self._number(tok, array.dims[k - 1] if 1 <= k <= len(array.dims) else 0)

    def _defined(self, tok):
        self._expect_raw("LPAR", tok, "'(' after defined")
        name = self._expect_raw("IDENTIFIER", tok, "an identifier")
        found = self._is_defined(name)
        self._expect_raw("RPAR", name, "')'")
        value = 1.0 if found else 0.0
        return PovToken("NUMBER", str(int(value)), tok.line, tok.column, tok.filename, value)

    def _is_defined(self, name) -> bool:
        """Whether an identifier (or, with subscripts after it, an array element) has a value."""
        value = self.lookup(str(name))
        peek = self._peek()
        if isinstance(value, PovArray) and peek is not None and peek.type == "LSQB":
            return value.items[self._element_index(name, value)] is not None
        return value is not _MISSING

    # ------------------------------------------------------------- functions
    def read_function(self, tok):
        """``function [(params)] { body }`` as one FUNCTION_LIT token carrying the function."""
        params, explicit = list(DEFAULT_PARAMS), False
        peek = self._peek()
        if peek is not None and peek.type not in ("LPAR", "LBRACE"):
            return self._sized_function(tok)
        if peek is not None and peek.type == "LPAR":
            params, explicit = self._function_params(self.next()), True
        opener = self.next()
        if opener is None or opener.type != "LBRACE":
            raise SceneError.at(opener or tok, f"expected '{{' after 'function' but found "
                                f"{'end of file' if opener is None else repr(str(opener))}")
        first = self._peek()
        if first is not None and str(first) in _UNSUPPORTED_FUNCTION_BODIES:
            self._skip_block(opener)
            value = UnsupportedFunction(f"{first} functions ('{{name}}') are not supported yet",
                                        origin=tok.where)
            return tok.retyped("FUNCTION_LIT", value)
        names = dict(DEFAULT_ALIASES) if not explicit else {p: p for p in params}
        body = self._function_body(opener, names)
        tree = self.evaluate(body, "fn_body")
        if isinstance(tree, InternalRef):
            value = internal_function(tree, params, explicit, tok.where)
        else:
            value = make_function(params, tree, tok, tok.where)
        return tok.retyped("FUNCTION_LIT", value)

    def _sized_function(self, tok):
        """``function W, H { body }`` (height_field): FUNCTION, the size tokens, then FUNCTION_LIT."""
        sizes, depth = [], 0
        while True:
            peek = self._peek()
            if peek is None:
                raise SceneError.at(tok, "expected '{' after the function's size")
            if peek.type == "LBRACE" and depth == 0:
                break
            t = self.next()
            depth += {"LPAR": 1, "RPAR": -1}.get(t.type, 0)
            sizes.append(t)
        body = self.read_function(tok)
        for t in [body, *reversed(sizes)]:
            self.unread(t)
        return tok

    def _function_params(self, opener) -> list:
        """``(a, b, c)`` after 'function': the parameter names (raw: they are not looked up)."""
        names = []
        while True:
            t = self._raw()
            if t is None:
                raise SceneError.at(opener, "the function's parameter list is never closed")
            if t.type == "RPAR" and not names:
                return names
            if t.type != "IDENTIFIER" and t.type not in _AXIS_TOKENS:
                raise SceneError.at(t, f"expected a parameter name but found '{t}'")
            if str(t) in names:
                raise SceneError.at(t, f"parameter '{t}' appears twice")
            names.append(str(t))
            sep = self._raw()
            if sep is not None and sep.type == "RPAR":
                return names
            if sep is None or sep.type != "COMMA":
                raise SceneError.at(sep or t, "expected ',' or ')' in the function's parameter list")

    def _function_body(self, opener, names) -> list:
        """The body's tokens (without its braces), parameters as FN_PARAM tokens."""
        saved, self.fn_params = self.fn_params, names
        out, depth = [], 0
        try:
            while True:
                t = self.next()
                if t is None:
                    raise SceneError.at(opener, "'{' of the function is never closed")
                if t.type == "RBRACE" and depth == 0:
                    break
                depth += {"LBRACE": 1, "RBRACE": -1}.get(t.type, 0)
                if t.type in _AXIS_TOKENS and not (out and out[-1].type == "DOT"):
                    if str(t) not in names:
                        raise SceneError.at(t, f"'{t}' is not a parameter of this function")
                    t = t.retyped("FN_PARAM", names[str(t)])
                elif t.type == "QMARK":
                    raise SceneError.at(t, "POV-Ray functions have no '?:' operator: use select()")
                elif t.type == "BANG":
                    raise SceneError.at(t, "POV-Ray functions have no '!' operator")
                elif t.type == "__ANON_1":          # '=='
                    raise SceneError.at(t, "POV-Ray functions compare with '=', not '=='")
                out.append(t)
        finally:
            self.fn_params = saved
        if not out:
            raise SceneError.at(opener, "the function has an empty body")
        return out

    def _skip_block(self, opener):
        depth = 1
        while depth:
            t = self._raw()
            if t is None:
                raise SceneError.at(opener, "'{' of the function is never closed")
            depth += {"LBRACE": 1, "RBRACE": -1}.get(t.type, 0)

    def _unknown_in_function(self, tok):
        name = str(tok)
        nxt = self._peek()
        if nxt is not None and nxt.type == "LPAR":
            if name == self.declaring:
                raise SceneError.at(tok, f"function '{name}' calls itself (recursion is not allowed)")
            hint = ""
            if declared_by_functions_inc(name):
                hint = ' (#include "functions.inc" declares it)'
            raise SceneError.at(tok, f"unknown function '{name}'{hint}")
        raise SceneError.at(tok, f"unknown identifier '{name}' in function: "
                            "not a parameter or a declared float")

    # ---------------------------------------------------------------- macros
    def _call_macro(self, macro: Macro, tok):
        opener = self.next()
        if opener is None or opener.type != "LPAR":
            raise SceneError.at(opener or tok, f"expected '(' after macro name '{macro.name}'")
        tokens = self._collect_balanced(opener, "LPAR", "RPAR")
        args = self.evaluate(tokens, "arguments")
        if len(args) != len(macro.params):
            raise SceneError.at(tok, f"macro '{macro.name}' takes {len(macro.params)} "
                                f"argument{'s' if len(macro.params) != 1 else ''} but was given {len(args)}")
        if len(self.frames) >= MAX_FRAMES:
            raise SceneError.at(tok, f"macro '{macro.name}' nests too deeply (more than {MAX_FRAMES} calls)")
        scope = dict(zip(macro.params, args))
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

    # ----------------------------------------------------------- collecting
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
            elif tok.type == close_type:
                depth -= 1
        return out

    def _collect_parens(self, after, what) -> list:
        tok = self.next()
        if tok is None or tok.type != "LPAR":
            raise SceneError.at(tok or after, f"expected '(' after {what}")
        return self._collect_balanced(tok, "LPAR", "RPAR")

    def collect_value(self, after) -> list:
        """The tokens of a #declare's right-hand side (the ';' is consumed, not returned).

        A block (sphere {...}, pigment {...}) ends at its closing brace; an
        expression ends at ';', at a directive after a complete operand, or
        at a '}' or statement keyword that cannot continue it.
        """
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
                if out[-1].type in _OPERAND_END and not inner:
                    break
            tok = self.next()
            if tok is None:
                break
            if depth == 0 and tok.type == "SEMICOLON":
                if not out:
                    raise SceneError.at(tok, "expected a value before ';'")
                return out
            if depth == 0 and out and (tok.type == "RBRACE" or
                                       (tok.type in BLOCK_STARTS and out[-1].type in _OPERAND_END)):
                self.unread(tok)
                break
            out.append(tok)
            if tok.type in ("FUNCTION_LIT", "ARRAY_ID") and len(out) == 1:
                # a function ends at its '}' (what follows is not read: it may use the name)
                nxt = self._peek()
                if nxt is not None and nxt.type == "SEMICOLON" and not self.pushback:
                    self._raw()
                return out
            if tok.type in ("LBRACE", "LPAR"):
                depth += 1
            elif tok.type in ("RBRACE", "RPAR"):
                depth -= 1
                if depth == 0 and tok.type == "RBRACE" and out[0].type in BLOCK_STARTS:
                    nxt = self._peek()
                    if out[0].type == "TEXTURE" and nxt is not None and nxt.type == "TEXTURE":
                        error = SceneError.at(nxt, "layered textures (texture { ... } texture { ... }) "
                                              "are not supported yet")
                        self._skip_layers()
                        return out + [nxt.retyped("UNSUPPORTED", error)]
                    if nxt is not None and nxt.type == "SEMICOLON" and not self.pushback:
                        self._raw()
                    return out
        if not out:
            raise SceneError.at(after, "expected a value after '='")
        return out

    def _skip_layers(self):
        """Read past the further texture { ... } blocks of a layered texture."""
        while True:
            nxt = self._peek()
            if nxt is None or nxt.type != "TEXTURE":
                break
            depth = 0
            while True:
                tok = self.next()
                if tok is None:
                    return
                if tok.type == "LBRACE":
                    depth += 1
                elif tok.type == "RBRACE":
                    depth -= 1
                    if depth == 0:
                        break
        nxt = self._peek()
        if nxt is not None and nxt.type == "SEMICOLON" and not self.pushback:
            self._raw()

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

    def _condition(self, after, what) -> bool:
        tokens = self._collect_parens(after, what)
        value = self.evaluate(tokens, "expression")
        try:
            return truth(value)
        except ValueError as e:
            raise SceneError.at(tokens[1] if len(tokens) > 1 else tokens[0], str(e)) from None

    # -------------------------------------------------------------- skipping
    def _skip(self, opener, stop_at=()) -> tuple:
        """Skip raw tokens to the #end closing the current block (or to a #else etc. at depth 0).

        Returns (directive name, its token); the stream is left just after the name.
        """
        f = self._current()
        depth = 0
        tokens, i, end = f.tokens, f.pos, f.end
        while i < end:
            if tokens[i].type == "HASH" and i + 1 < end:
                name = str(tokens[i + 1])
                if name in _OPENERS:
                    depth += 1
                elif name == "end":
                    if depth == 0:
                        f.pos = i + 2
                        return name, tokens[i + 1]
                    depth -= 1
                elif depth == 0 and name in stop_at:
                    f.pos = i + 2
                    return name, tokens[i + 1]
                i += 2
                continue
            i += 1
        raise SceneError.at(opener, f"#{opener} has no matching #end")

    # ------------------------------------------------------------ directives
    def _directive(self, hash_tok):
        name_tok = self._raw()
        if name_tok is None:
            raise SceneError.at(hash_tok, "expected a directive after '#'")
        name = str(name_tok)
        handler = getattr(self, f"_d_{name}", None)
        if handler is None and name not in DIRECTIVES and (
                name_tok.type != "IDENTIFIER" or name in POVRAY_KEYWORDS or self.lookup(name) is not _MISSING):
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
        self.version = value
        self.version_given = True

    def _declare(self, tok, local):
        name_tok = self._raw()
        if name_tok is not None and name_tok.type == "IDENTIFIER" and str(name_tok) == "deprecated":
            # '#declare deprecated [once] "message" Name = ...': povc gives no warning on use
            name_tok = self._raw()
            if name_tok is not None and str(name_tok) == "once":
                name_tok = self._raw()
            if name_tok is None or name_tok.type != "STRING":
                raise SceneError.at(name_tok or tok, "expected the message string after 'deprecated'")
            name_tok = self._raw()
        if name_tok is None or name_tok.type != "IDENTIFIER":
            if name_tok is not None and str(name_tok).isidentifier():
                raise SceneError.at(name_tok, f"cannot #{tok} '{name_tok}': it is a POV-Ray keyword")
            raise SceneError.at(name_tok or tok, f"expected an identifier after #{tok}")
        element = None
        peek = self._peek()
        if peek is not None and peek.type == "LSQB":       # #declare A[i]... = value
            array = self.lookup(str(name_tok))
            if not isinstance(array, PovArray):
                raise SceneError.at(peek, f"'{name_tok}' is not an array: it cannot take a subscript")
            element = ElementRef(array, self._element_index(name_tok, array))
        nxt = self._raw()
        if nxt is None or nxt.type != "EQUAL":
            raise SceneError.at(nxt or name_tok, f"expected '=' after '{name_tok}'")
        saved, self.declaring = self.declaring, str(name_tok)
        try:
            tokens = self.collect_value(nxt)
        finally:
            self.declaring = saved
        name = str(name_tok)
        missing = next((t for t in tokens if t.type == "UNSUPPORTED"), None)
        if missing is not None and element is None:
            # as include files declare far more than a scene uses, a declaration povc
            # cannot build is an error only where it is used
            self.assign(name, Unsupported(missing.data), local)
            return
        try:
            value = self.evaluate(tokens, "value")
        except SceneError as e:
            if element is not None or not Unsupported.covers(e):
                raise
            self.assign(name, Unsupported(e), local)
            return
        if isinstance(value, PovArray):
            value = value.copy()                # as in POV-Ray, arrays are copied by #declare
        if element is not None:
            try:
                element.set(value)
            except ValueError as e:
                raise SceneError.at(tokens[0], f"array '{name}': {e}") from None
            return
        if isinstance(self.lookup(name), Macro):
            raise SceneError.at(name_tok, f"'{name}' is a macro")
        if getattr(value, "name", None) == "function" and tokens[0].type == "FUNCTION_LIT":
            value.name = name                   # an anonymous function gets its declared name
        self.assign(name, value, local)

    def assign(self, name, value, local):
        """``#local``: the innermost symbol table.  ``#declare``: as POV-Ray 3.7 does, the
        nearest table already holding the name, else the global one.  A by-reference
        macro parameter assigns the caller's identifier."""
        scope = self._scope(True) if local else self._owner(name)
        old = scope.get(name)
        if isinstance(old, Ref):
            old.set(value)
        else:
            scope[name] = value

    def _owner(self, name) -> dict:
        for f in reversed(self.frames):
            if f.scope is not None and name in f.scope:
                return f.scope
        return self.globals

    def _scope(self, local) -> dict:
        if local:
            for f in reversed(self.frames):
                if f.scope is not None:
                    return f.scope
        return self.globals

    def _d_declare(self, tok, hash_tok):
        self._declare(tok, local=False)

    def _d_local(self, tok, hash_tok):
        self._declare(tok, local=True)

    def _d_undef(self, tok, hash_tok):
        name = self._expect_raw("IDENTIFIER", tok, "an identifier after #undef")
        for f in reversed(self.frames):
            if f.scope is not None and str(name) in f.scope:
                del f.scope[str(name)]
                return
        self.globals.pop(str(name), None)

    def _d_include(self, tok, hash_tok):
        filename = self.collect_string(tok, "#include")
        path = self._find_include(filename, tok)
        if len(self.frames) >= MAX_FRAMES:
            raise SceneError.at(tok, "includes nest too deeply")
        tokens = lex_file(path, self._display(path))
        self.frames.append(Frame(tokens, 0, len(tokens), {}, kind="include",
                                 folder=os.path.dirname(os.path.abspath(path))))

    @staticmethod
    def _display(path):
        rel = os.path.relpath(path)
        return path if rel.startswith("..") else rel

    def _find_include(self, filename, tok):
        folders = [self._current().folder, *self.library_paths, *self.include_dirs]
        if os.path.isabs(filename):
            folders = [""]
        for folder in folders:
            candidate = os.path.join(folder, filename)
            if os.path.isfile(candidate):
                return candidate
        raise SceneError.at(tok, f"cannot find include file '{filename}'")

    def _d_debug(self, tok, hash_tok):
        sys.stderr.write(self.collect_string(tok, "#debug"))

    def _d_warning(self, tok, hash_tok):
        sys.stderr.write(f"{tok.filename}:{tok.line}:{tok.column}: warning: "
                         f"{self.collect_string(tok, '#warning')}\n")

    def _d_error(self, tok, hash_tok):
        raise SceneError.at(tok, self.collect_string(tok, "#error"))

    # conditionals
    def _d_if(self, tok, hash_tok):
        self._branch(tok, self._condition(tok, "#if"))

    def _d_ifdef(self, tok, hash_tok):
        self._branch(tok, self._defined_test(tok))

    def _d_ifndef(self, tok, hash_tok):
        self._branch(tok, not self._defined_test(tok))

    def _defined_test(self, tok) -> bool:
        self._expect_raw("LPAR", tok, f"'(' after #{tok}")
        name = self._raw()
        if name is None or name.type == "RPAR":
            raise SceneError.at(name or tok, f"expected an identifier in #{tok}")
        if name.type != "IDENTIFIER":
            self._expect_raw("RPAR", name, "')'")
            return False
        found = self._is_defined(name)
        self._expect_raw("RPAR", name, "')'")
        return found

    def _branch(self, tok, taken):
        """Enter the first true branch of an #if chain, or skip the whole chain."""
        while not taken:
            name, at = self._skip(tok, stop_at=("else", "elseif"))
            if name == "end":
                return
            taken = name == "else" or self._condition(at, "#elseif")
        self._current().controls.append(Control("if", tok))

    def _d_else(self, tok, hash_tok):
        f = self._current()
        control = f.controls[-1] if f.controls else None
        if control is None or control.kind not in ("if", "switch"):
            raise SceneError.at(tok, "#else without #if")
        if control.kind == "switch":
            return                      # falling through into the default case
        self._skip(tok)
        f.controls.pop()

    def _d_elseif(self, tok, hash_tok):
        f = self._current()
        if not f.controls or f.controls[-1].kind != "if":
            raise SceneError.at(tok, "#elseif without #if")
        self._skip(tok)
        f.controls.pop()

    # loops
    def _d_while(self, tok, hash_tok):
        f = self._current()
        resume = f.pos
        if self._condition(tok, "#while"):
            f.controls.append(Control("while", tok, resume))
        else:
            self._skip(tok)

    def _d_for(self, tok, hash_tok):
        opener = self._expect_raw("LPAR", tok, "'(' after #for")
        var = self._expect_raw("IDENTIFIER", opener, "a loop variable")
        comma = self._expect_raw("COMMA", var, "','")
        rest = self._collect_balanced(comma.retyped("LPAR", None), "LPAR", "RPAR")
        bounds = self.evaluate(rest, "arguments")
        if len(bounds) not in (2, 3) or not all(isinstance(b, float) for b in bounds):
            raise SceneError.at(tok, "#for needs (variable, start, end [, step]) with float bounds")
        start, stop = bounds[0], bounds[1]
        step = bounds[2] if len(bounds) == 3 else 1.0
        if step == 0:
            raise SceneError.at(tok, "#for step must not be zero")
        self._scope(local=True)[str(var)] = start
        f = self._current()
        if self._for_continues(start, stop, step):
            f.controls.append(Control("for", tok, f.pos, str(var), stop, step))
        else:
            self._skip(tok)

    @staticmethod
    def _for_continues(value, stop, step):
        return value <= stop + 1e-10 if step > 0 else value >= stop - 1e-10

    def _d_end(self, tok, hash_tok):
        f = self._current()
        if not f.controls:
            raise SceneError.at(tok, "#end without an open #if, #while, #for or #switch")
        control = f.controls[-1]
        if control.kind == "while":
            f.pos = control.resume
            if not self._condition(control.token, "#while"):
                f.controls.pop()
                self._skip(control.token)
        elif control.kind == "for":
            value = self.lookup(control.var)
            if not isinstance(value, float):
                raise SceneError.at(control.token, f"#for variable '{control.var}' is no longer a float")
            value += control.step
            self._scope(local=True)[control.var] = value
            if self._for_continues(value, control.stop, control.step):
                f.pos = control.resume
            else:
                f.controls.pop()
        else:
            f.controls.pop()

    def _d_break(self, tok, hash_tok):
        f = self._current()
        for depth, control in enumerate(reversed(f.controls)):
            if control.kind in ("switch", "while", "for"):
                for _ in range(depth + 1):
                    self._skip(tok)
                del f.controls[len(f.controls) - depth - 1:]
                return
        raise SceneError.at(tok, "#break outside #switch, #while or #for")

    # switch
    def _d_switch(self, tok, hash_tok):
        tokens = self._collect_parens(tok, "#switch")
        value = self.evaluate(tokens, "expression")
        if not isinstance(value, float):
            raise SceneError.at(tokens[1], "#switch needs a float")
        while True:
            name, at = self._skip(tok, stop_at=("case", "range", "else"))
            if name == "end":
                return
            if name == "else" or self._case_matches(at, name, value):
                self._current().controls.append(Control("switch", tok))
                return

    def _case_matches(self, at, name, value) -> bool:
        tokens = self._collect_parens(at, f"#{name}")
        args = self.evaluate(tokens, "arguments")
        if not all(isinstance(a, float) for a in args) or len(args) != (1 if name == "case" else 2):
            raise SceneError.at(at, f"#{name} needs {'a float' if name == 'case' else 'two floats'}")
        if name == "case":
            return abs(args[0] - value) <= 1e-10
        return args[0] <= value <= args[1]

    def _fall_through(self, tok, hash_tok):
        f = self._current()
        if not f.controls or f.controls[-1].kind != "switch":
            raise SceneError.at(tok, f"#{tok} outside #switch")
        self._collect_parens(tok, f"#{tok}")      # the next case runs too (no #break)

    _d_case = _d_range = _fall_through

    # macros
    def _d_macro(self, tok, hash_tok):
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


class _Missing:
    def __repr__(self):
        return "<missing>"


_MISSING = _Missing()

assert all(d in POVRAY_KEYWORDS for d in DIRECTIVES)
