"""``function [(params)] { body }`` read whole as one FUNCTION_LIT token.

Parameters come back as FN_PARAM tokens and declared floats as FLOAT_ID,
so outside values are captured when the function is declared; the body is
parsed from the grammar's ``fn_body`` rule (``sdl.functions`` makes the
function).  ``function W, H { ... }`` is height_field's sized form.
"""
from __future__ import annotations

from tracer import Checker, Pigment, Transform
from tracer.functions.pigment import PatternFunction, PigmentFunction
from tracer.patterns import PatternPigment

from ..errors import SceneError, UnsupportedFunction
from ..functions import (DEFAULT_ALIASES, DEFAULT_PARAMS, InternalRef, declared_by_functions_inc,
                         internal_function, make_function)
from ..vector_functions import SplineFunction, TransformFunction


# A function { ... } whose body starts with one of these is a vector function (sdl.vector_functions).
_VECTOR_FUNCTION_BODIES = {"spline", "transform"}


# Function parameters may be named by these keywords as well as identifiers.
_AXIS_TOKENS = {"X", "Y", "Z", "U", "V", "T"}


class FunctionLiterals:
    """Reading function literals and their parameters."""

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
        if first is not None and str(first) in ("pigment", "pattern"):
            if explicit:
                raise SceneError.at(tok, f"a {first} function takes no parameter list (it is called with x, y, z)")
            return self._pigment_function(opener, tok)
        if first is not None and str(first) in _VECTOR_FUNCTION_BODIES:
            if explicit:
                raise SceneError.at(tok, f"Function parameters for {first} functions are not allowed.")
            return tok.retyped("FUNCTION_LIT", self._vector_function(opener, tok))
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

    def _pigment_function(self, opener, tok):
        """``pigment { ... } }`` or ``pattern { ... } }`` after 'function {' as a FUNCTION_LIT token
        of a PigmentFunction or PatternFunction.

        The block is read as a declared pigment (made on the default texture's pigment, where
        POV-Ray starts from black: they differ only after #default); a pattern's block is read
        the same way, its colour map unused.  In a #declare, a pigment povc cannot build makes
        an UnsupportedFunction: the declaration fails, not the scene.
        """
        keyword = self.pushback.pop() if self.pushback else self._raw()
        kind = str(keyword)
        self.unread(keyword.retyped("PIGMENT", None))       # 'pattern' is parsed as 'pigment'
        tokens = self._tokens_to_close(opener)
        missing = next((t for t in tokens if t.type == "UNSUPPORTED"), None)
        if missing is not None:
            e = missing.data
            value = UnsupportedFunction(f"{e.message} (in the {kind} of function '{{name}}', at "
                                        f"{e.filename}:{e.line}:{e.column})", origin=tok.where)
            return tok.retyped("FUNCTION_LIT", value)
        pigment = self.evaluate(tokens, "value")
        if not isinstance(pigment, Pigment):
            raise SceneError.at(tokens[0], f"a {kind} function holds one {kind} {{ ... }}")
        if kind == "pigment":
            return tok.retyped("FUNCTION_LIT", PigmentFunction(pigment, origin=tok.where))
        if not isinstance(pigment, (PatternPigment, Checker)):
            raise SceneError.at(tokens[0], "a pattern function needs a pattern (bozo, gradient x, ...)")
        _check_function_pattern(pigment, tokens[0])
        return tok.retyped("FUNCTION_LIT", PatternFunction(pigment, origin=tok.where))

    def _tokens_to_close(self, opener) -> list:
        """The tokens up to the '}' closing the function opened at ``opener`` (that '}' read too)."""
        tokens, depth = [], 0
        while True:
            t = self.next()
            if t is None:
                raise SceneError.at(opener, "'{' of the function is never closed")
            if t.type == "RBRACE" and depth == 0:
                return tokens
            depth += {"LBRACE": 1, "RBRACE": -1}.get(t.type, 0)
            tokens.append(t)

    def _vector_function(self, opener, tok):
        """``spline { ... } }`` or ``transform { ... } }`` after 'function {': the function."""
        keyword = self.pushback.pop() if self.pushback else self._raw()
        if str(keyword) == "spline":
            brace = self.next()
            if brace is None or brace.type != "LBRACE":
                raise SceneError.at(brace or keyword, "expected '{' after 'spline'")
            function = SplineFunction(self.read_spline_block(brace), origin=tok.where)
            closer = self.next()
            if closer is None or closer.type != "RBRACE":
                raise SceneError.at(closer or brace, "expected '}' closing the spline function")
            return function
        self.unread(keyword)
        tokens = self._tokens_to_close(opener)
        transform = self.evaluate(tokens, "value")
        if not isinstance(transform, Transform):
            raise SceneError.at(tokens[0], "a transform function holds one transform { ... }")
        return TransformFunction(transform, origin=tok.where)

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
                if t.type in _AXIS_TOKENS:
                    if str(t) not in names:
                        raise SceneError.at(t, f"'{t}' is not a parameter of this function")
                    t = t.retyped("FN_PARAM", names[str(t)])
                elif t.type == "DOT":
                    out.append(t)
                    t = self._member_name(t)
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

    def _member_name(self, dot):
        """The word after a '.' in a function body as an FN_MEMBER token: as POV-Ray reads it, any
        name (x, red, hf, a declared name ...) is a member name, for the compiler to check."""
        t = self.pushback.pop() if self.pushback else self._raw()
        if t is None or not str(t).isidentifier():
            raise SceneError.at(t or dot, "expected a member name after '.' (x, red, gray ...)")
        return t.retyped("FN_MEMBER", str(t))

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


def _check_function_pattern(pigment, token):
    """POV-Ray's pattern functions take neither slope nor aoi (they need a surface hit) nor tiling,
    and fractal exterior types up to 6 only: its errors."""
    name = getattr(pigment, "pattern", None)
    if name in ("slope", "aoi", "tiling"):
        raise SceneError.at(token, f"'{name}' cannot be a pattern function's pattern (POV-Ray's take no {name})")
    exterior = getattr(pigment, "exterior", None) if name in ("mandel", "julia", "magnet") else None
    if exterior is not None and exterior[0] > 6:
        raise SceneError.at(token, "Invalid fractal pattern exterior type. Valid types are 0 to 6 "
                            "(in a pattern function).")
