"""Identifier tables: #declare, #local, #undef, defined(), and values as typed tokens.

Each include file and macro call has its own table (a frame's ``scope``);
``#declare`` writes to the nearest table that already holds the name, else
the global one, as POV-Ray 3.7 does.  A value povc cannot build yet is
declared as ``Unsupported`` and reported where it is used.
"""
from __future__ import annotations

from operator import attrgetter

from tracer import Finish, Node, Pigment, Texture, Transform
from tracer.textures import COMPOSITES
from tracer.fog import Fog
from tracer.rainbow import Rainbow
from tracer.media import Media
from tracer.functions import Function
from tracer.functions.pigment import PatternFunction, PigmentFunction
from tracer.normals import Normal
from tracer.patterns import ColorMap
from tracer.scene import Interior, SkySphere

from ..arrays import ElementRef, PovArray, Ref
from ..camera import CameraSpec
from ..errors import SceneError, UnsupportedFunction
from ..lexer import PovToken
from ..light import Light, LightUnion
from ..materials import Material
from ..splines import Spline
from ..values import Color, Vector, stored
from ..vector_functions import VECTOR_FUNCTIONS
from .macros import Macro
from .rvalues import as_colour_value, refuse_colour_keywords_in_expression


_TYPE = attrgetter("type")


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


# The token type of a value, by its class (the first that matches).
_VALUE_TYPES = [
    ((Function, PatternFunction, PigmentFunction, UnsupportedFunction, *VECTOR_FUNCTIONS), "FUNCTION_ID"),
    (Color, "COLOR_ID"), (Vector, "VECTOR_ID"),
    (str, "STRING_ID"), ((Node, Light, LightUnion), "OBJECT_ID"), (Pigment, "PIGMENT_ID"), (Finish, "FINISH_ID"),
    (Normal, "NORMAL_ID"), ((Texture, *COMPOSITES), "TEXTURE_ID"), (Transform, "TRANSFORM_ID"), (CameraSpec, "CAMERA_ID"),
    (Interior, "INTERIOR_ID"), (SkySphere, "SKY_SPHERE_ID"), (Fog, "FOG_ID"), (Rainbow, "RAINBOW_ID"), (Media, "MEDIA_ID"),
    (ColorMap, "COLOR_MAP_ID"), (PovArray, "ARRAY_ID"), (Material, "MATERIAL_ID"), (Spline, "SPLINE_ID"),
]


# The token type found for each concrete class (the first match in _VALUE_TYPES never changes).
_TYPE_OF_CLASS: dict = {}


def value_token_type(value) -> str:
    """The token type the parser knows a value by (FLOAT_ID, OBJECT_ID, ...)."""
    if isinstance(value, float):
        return "FLOAT_ID"
    name = _TYPE_OF_CLASS.get(type(value))
    if name is not None:
        return name
    for cls, name in _VALUE_TYPES:
        if isinstance(value, cls):
            _TYPE_OF_CLASS[type(value)] = name
            return name
    raise TypeError(f"no token type for {type(value).__name__}")


class _Missing:
    def __repr__(self):
        return "<missing>"


MISSING = _Missing()


class Unread:
    """A name a ``#read`` met the end of its file with: POV-Ray adds the symbol with no value,
    so ``#ifdef`` and ``defined()`` find it, and using it is an error."""
    kind = "identifier without a value"

    def used_at(self, tok, name) -> SceneError:
        return SceneError.at(tok, f"'{name}' has no value: the #read that declared it met the end "
                                  "of its file (POV-Ray: Cannot assign uninitialized identifier)")


UNREAD = Unread()


class Symbols:
    """Looking names up and binding them, in the frames' symbol tables."""

    def lookup(self, name):
        value = self._find(name)[1]
        return value

    def _find(self, name):
        """(binding, value) of a name: binding is the symbol table holding it, or a Ref."""
        for f in reversed(self.frames):
            if f.scope is not None and name in f.scope:
                value = f.scope[name]
                if isinstance(value, Ref):
                    return value, value.get(MISSING)
                return f.scope, value
        return self.globals, self.globals.get(name, MISSING)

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
        return value is not MISSING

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
        name = str(name_tok)
        if element is None and isinstance(self.lookup(name), _VALUE_TYPES[0][0]):
            # POV-Ray's Parse_Declare refuses a visible function's name, for #local too
            raise SceneError.at(name_tok, "Redeclaring functions is not allowed - #undef the function first!")
        # as in POV-Ray the symbol table is chosen where the directive starts: a value that
        # ends inside a macro's body (#local V = M() where M's body holds 'Q;') is not the macro's
        scope = self._target_scope(name, local)
        saved, self.declaring = self.declaring, name
        try:
            tokens = self.replay_value()        # sdl.directives.value_spans: never a refused name
            replayed = tokens is not None
            if not replayed:
                tokens = self.collect_value(nxt)
        finally:
            self.declaring = saved
        missing = None if replayed or "UNSUPPORTED" not in map(_TYPE, tokens) else \
            next(t for t in tokens if t.type == "UNSUPPORTED")
        if missing is not None and element is not None:
            raise missing.data          # an array element cannot hold the refusal for later
        if missing is not None and element is None:
            # as include files declare far more than a scene uses, a declaration povc
            # cannot build is an error only where it is used
            self.assign(name, Unsupported(missing.data), local, scope)
            return
        refuse_colour_keywords_in_expression(tokens, self.version)
        tokens = as_colour_value(tokens, self.version)
        try:
            value = self.evaluate(tokens, "value")
        except SceneError as e:
            if element is not None or not Unsupported.covers(e):
                raise
            self.assign(name, Unsupported(e), local, scope)
            return
        if isinstance(value, PovArray):
            value = value.copy()                # as in POV-Ray, arrays are copied by #declare
        value = stored(value)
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
        self.assign(name, value, local, scope)

    def _target_scope(self, name, local) -> dict:
        """``#local``: the innermost symbol table.  ``#declare``: as POV-Ray 3.7 does, the
        nearest table already holding the name, else the global one."""
        return self._scope(True) if local else self._owner(name)

    def assign(self, name, value, local, scope=None):
        """Bind ``name`` in ``scope`` (by default the table ``_target_scope`` chooses now).
        A by-reference macro parameter assigns the caller's identifier."""
        if scope is None:
            scope = self._target_scope(name, local)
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
