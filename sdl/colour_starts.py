"""Where POV-Ray decides by a colour's first token whether it may stand there, and its messages.

POV-Ray reads a pigment's body as a colour only when it starts with a colour keyword or a
declared colour: ``pigment { 0.5*Red filter 1 }`` or ``pigment { (Red) }`` stop it ("No matching }
in 'pigment', ... found instead") where ``pigment { Red*0.5 }`` is a colour.  In a colour map
entry a colour that starts with a float is an expression of five terms with no modifiers after it
(``[0 0.5*Red]``), or the first of the old two-colour form ``[v1 v2 color C1 color C2]``; a vector
cannot start one.  povc's grammar reads any expression in both places, so these are checked here:
the pigment by its tokens before the parse, the colour map entry by its parse tree.
"""
from __future__ import annotations

from lark import Token, Tree

from tracer.functions.pigment import PigmentFunction

from .errors import SceneError
from .vector_functions import VECTOR_FUNCTIONS as _VECTOR_FUNCTION_TYPES

# the words POV-Ray's messages call float functions, and vector functions (its token categories)
FLOAT_FUNCTIONS = frozenset("""
    abs acos acosh asc asin asinh atan atan2 atanh bitwise_and bitwise_or bitwise_xor ceil cos cosh
    defined degrees dimensions dimension_size div exp file_exists floor inside int ln log max min mod
    pow radians rand seed select sin sinh sqrt strcmp strlen tan tanh val vdot vlength
    pi true false yes no on off clock clock_delta clock_on image_width image_height version
    frame_number initial_frame final_frame initial_clock final_clock now
""".split())
VECTOR_FUNCTIONS = frozenset("""
    x y z t u v vaxis_rotate vcross vnormalize vrotate vturbulence trace min_extent max_extent
""".split())

# the keywords that start a colour (POV-Ray's COLOUR_TOKEN and its colour keyword category)
COLOUR_WORDS = frozenset("""
    color colour rgb rgbf rgbt rgbft srgb srgbf srgbt srgbft red green blue filter transmit
""".split())

# tokens that start an expression which is not a colour, when a pigment's body begins with them
_NOT_COLOUR_STARTS = frozenset({"NUMBER", "FLOAT_ID", "VECTOR_ID", "LPAR", "LESSTHAN", "MINUS", "PLUS",
                                "BANG", "FUNCTION_ID"}) | {w.upper() for w in FLOAT_FUNCTIONS | VECTOR_FUNCTIONS}

# the colour literal rules of the grammar and the keyword each starts with
_COLOUR_RULES = {"color_of": "color", "color_parts": None}


def pov_name(token) -> str:
    """A token as POV-Ray's "... found instead" names it: float function 'float constant', <, ..."""
    kind, text = token.type, str(token)
    if kind == "NUMBER":
        return "float function 'float constant'"
    if kind == "FLOAT_ID":
        return "float function 'float identifier'"
    if kind == "VECTOR_ID":
        return {2: "uv vector identifier", 4: "4d-vector identifier"}.get(
            _terms(token), "vector function 'vector identifier'")
    if kind == "COLOR_ID":
        return "colour identifier"
    if kind == "FUNCTION_ID":
        vector = isinstance(token.data, (PigmentFunction, *_VECTOR_FUNCTION_TYPES))
        return "vector function identifier" if vector else "function identifier"
    if text in FLOAT_FUNCTIONS:
        return f"float function '{text}'"
    if text in VECTOR_FUNCTIONS:
        return f"vector function '{text}'"
    if text in COLOUR_WORDS:
        return f"color keyword '{text}'"
    return text


def _terms(token) -> int:
    """How many terms a declared vector has (POV-Ray reads one of five as a colour identifier)."""
    data = token.data
    return len(data) if isinstance(data, tuple) else 3


def _colour_like(token) -> bool:
    """Whether POV-Ray reads the token as a colour identifier."""
    return token.type == "COLOR_ID" or (token.type == "VECTOR_ID" and _terms(token) == 5)


def refuse_non_colour_pigment_bodies(tokens) -> bool:
    """SceneError where a ``pigment {`` (after an optional ``uv_mapping``) starts with an expression
    that is not a colour, as POV-Ray refuses it (its pattern parser sees no pigment type there).
    Whether the verdict looked at a declared vector's value (a vector of five terms is a colour),
    so that another statement of the same token types must be checked again."""
    by_value = False
    for k in range(len(tokens) - 2):
        if tokens[k].type != "PIGMENT" or tokens[k + 1].type != "LBRACE":
            continue
        first = k + 2
        if tokens[first].type == "UV_MAPPING" and first + 1 < len(tokens):
            first += 1
        by_value = by_value or tokens[first].type == "VECTOR_ID"
        if tokens[first].type in _NOT_COLOUR_STARTS and not _colour_like(tokens[first]):
            raise SceneError.at(tokens[first], f"No matching }} in 'pigment', {pov_name(tokens[first])} "
                                               "found instead")
    return by_value


def _leading(tree):
    """(kind, token or rule) of what an expression tree starts with: 'colour' (a declared colour or
    a colour keyword), 'float', 'vector', or None where it cannot tell (a parenthesis leaves no token)."""
    while isinstance(tree, Tree):
        data = tree.data
        if data in _COLOUR_RULES:
            return "colour", tree
        if data in ("add", "sub", "mul", "div", "dot", "colour_modified"):
            tree = tree.children[0]
        elif data == "vector":
            return "vector", Token("LESSTHAN", "<")
        elif data == "neg":
            return "float", Token("MINUS", "-")
        elif data in ("call", "constant"):
            word = tree.children[0]
            token = word.children[0] if isinstance(word, Tree) else word
            return ("vector" if str(token) in VECTOR_FUNCTIONS else "float"), token
        elif data in ("trace_call", "inside_call", "function_call"):
            return ("vector" if data == "trace_call" else "float"), Token(data.upper(), data.split("_")[0])
        elif data in ("number", "ident") and tree.children and isinstance(tree.children[0], Token):
            tree = tree.children[0]
        else:
            return None, None
    if isinstance(tree, Token):
        if _colour_like(tree):
            return "colour", tree
        kind = {"NUMBER": "float", "FLOAT_ID": "float", "VECTOR_ID": "vector"}.get(tree.type)
        return kind, tree
    return None, None


def _modifier_of(tree):
    """The first modifier keyword of a colour with modifiers (``0.5*Red filter 1``), else None."""
    if isinstance(tree, Tree) and tree.data == "colour_modified" and len(tree.children) > 1:
        modifier = tree.children[1]
        return modifier.data if isinstance(modifier, Tree) else None
    return None


def _named(kind_token) -> str:
    kind, token = kind_token
    if isinstance(token, Tree):
        return "color keyword '" + (_COLOUR_RULES.get(token.data) or _first_keyword(token)) + "'"
    return pov_name(token) if token is not None else "an expression"


def _first_keyword(tree) -> str:
    first = tree.children[0] if tree.children else None
    return first.data if isinstance(first, Tree) else "rgb"


def check_colour_map_entry(trees, colours) -> tuple[int, str] | None:
    """(index among the colours, POV-Ray's message) where a colour map entry breaks POV-Ray's
    rules, or None.  ``trees`` are the colours' parse trees, ``colours`` their values (the first
    one a float for the old two-colour form); the first colour decides the form, by its first token."""
    kind, token = _leading(trees[0])
    if kind == "vector":
        return 0, f"Expected 'color', {_named((kind, token))} found instead"
    if kind == "colour":
        if len(trees) > 1:
            return 1, f"Expected ']', {_named(_leading(trees[1]))} found instead"
        return None
    if kind != "float":
        return None
    modifier = _modifier_of(trees[0])
    if modifier is not None:
        return 0, f"Expected ']', color keyword '{modifier}' found instead"
    terms = len(colours[0]) if hasattr(colours[0], "__len__") else 1
    if terms == 1:                                  # the old form: v2, a colour, color and a colour
        if len(trees) < 3:
            return len(trees) - 1, "Expected 'color', ] found instead"
        last = trees[2]
        if not (isinstance(last, Tree) and last.data == "color_of"):
            return 2, f"Expected 'color', {_named(_leading(last))} found instead"
        return None
    if terms != 5:
        return 0, "Illegal expression syntax in color_map."
    if len(trees) > 1:
        return 1, f"Expected ']', {_named(_leading(trees[1]))} found instead"
    return None
