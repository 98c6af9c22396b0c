"""Where POV-Ray reads colour keywords in a value it assigns (``#declare``, ``#local``, a macro's argument).

POV-Ray reads such a value as a colour, with ``rgb``, ``filter``, ``transmit`` ... wherever it
likes, only where the value starts with a colour keyword (``color Red transmit 0.5``,
``rgb 1 filter 0.2``) or, in a scene written for a version before 3.5, with a declared colour.
Any other value is an expression, which knows no colour keywords: ``Red transmit 0.5``,
``0.5 * Red filter 1`` or ``Red + rgb 1`` stop POV-Ray 3.5 and later with a parse error.
povc's grammar reads a colour with its modifiers as one operand of any expression, so the
values that POV-Ray refuses are found here, by their tokens, before they are evaluated.
"""
from __future__ import annotations

from operator import attrgetter

from lark import Token

from ..errors import SceneError
from .collect import OPERAND_END

# the tokens that start a colour (POV-Ray's COLOUR_TOKEN and COLOUR_KEY_TOKEN)
COLOUR_KEYWORDS = frozenset({
    "COLOR", "COLOUR", "RGB", "RGBF", "RGBT", "RGBFT", "SRGB", "SRGBF", "SRGBT", "SRGBFT",
    "RED", "GREEN", "BLUE", "FILTER", "TRANSMIT",
})

_TYPE = attrgetter("type")

# the version from which a declared colour starts an expression, not a colour
EXPRESSION_COLOUR_VERSION = 3.5


# the keywords that may follow a colour's expression, each with its float
COLOUR_MODIFIERS = frozenset({"RED", "GREEN", "BLUE", "FILTER", "TRANSMIT"})


def starts_old_colour(tokens, version: float) -> bool:
    """Whether POV-Ray reads the assigned value as a colour because a declared colour starts it
    (before 3.5): its expression, then modifiers that apply to the whole (``Red*0.5 filter 1``)."""
    return bool(tokens) and tokens[0].type == "COLOR_ID" and version < EXPRESSION_COLOUR_VERSION


def as_colour_value(tokens, version: float) -> list:
    """The tokens of an assigned value as povc's grammar reads POV-Ray's: an old colour value
    (:func:`starts_old_colour`) with ``color`` in front, so its modifiers take the whole expression."""
    if starts_old_colour(tokens, version):
        return [Token.new_borrow_pos("COLOR", "color", tokens[0])] + list(tokens)
    return tokens


def as_colour_values(tokens, version: float) -> list:
    """Assigned values one after another (a macro call's arguments inside their parentheses, an array
    initialiser's elements) with ``color`` in front of each old colour value, as :func:`as_colour_value`
    does for one: before 3.5 POV-Ray reads ``M(Red*0.5 filter 1)`` as a colour with filter 1, and
    ``M(Red*0.5 filter 1 Blue transmit 0.5)`` as two colours (its commas are optional)."""
    if version >= EXPRESSION_COLOUR_VERSION or not any(t.type == "COLOR_ID" for t in tokens):
        return tokens
    out = list(tokens)
    for k in reversed(list(_value_starts(tokens))):
        if out[k].type == "COLOR_ID":
            out.insert(k, Token.new_borrow_pos("COLOR", "color", out[k]))
    return out


def _value_starts(tokens):
    """Indices where an assigned value starts: after each top-level comma, and at a declared colour
    that follows a whole operand outside brackets and vectors (``1 Blue``, ``Red filter 1 Blue``),
    not one that a modifier keyword takes (``filter F``) or an operator joins (``Red + Blue``)."""
    depth = angles = 0
    start = True
    for k, tok in enumerate(tokens):
        kind = tok.type
        if start:
            start = False
            yield k
        elif depth == 0 and angles == 0 and kind == "COLOR_ID" and _ends_operand(tokens, k - 1):
            yield k
        if kind in ("LPAR", "LBRACE", "LSQB"):
            depth += 1
        elif kind in ("RPAR", "RBRACE", "RSQB"):
            depth -= 1
        elif kind == "LESSTHAN" and (k == 0 or tokens[k - 1].type not in OPERAND_END):
            angles += 1
        elif kind == "MORETHAN" and angles:
            angles -= 1
        elif kind == "COMMA" and depth == 0 and angles == 0:
            start = True


def _ends_operand(tokens, k) -> bool:
    """Whether token ``k`` ends an operand: a colour modifier keyword does only as a component (``.red``)."""
    kind = tokens[k].type
    if kind in COLOUR_MODIFIERS:
        return k > 0 and tokens[k - 1].type == "DOT"
    return kind in OPERAND_END


def _top_level_keywords(tokens):
    """(index, token) of the colour keywords outside braces (``.red`` is a component, not one)."""
    depth = 0
    for k, tok in enumerate(tokens):
        if tok.type == "LBRACE":
            depth += 1
        elif tok.type == "RBRACE":
            depth -= 1
        elif depth == 0 and tok.type in COLOUR_KEYWORDS and not (k and tokens[k - 1].type == "DOT"):
            yield k, tok


def refuse_colour_keywords_in_expression(tokens, version: float) -> None:
    """SceneError at the first colour keyword of an assigned value that POV-Ray reads as an
    expression; in an old colour value, at the first one inside its expression (``Red + rgb 1``)
    or after its modifiers began."""
    if not tokens or tokens[0].type in COLOUR_KEYWORDS or COLOUR_KEYWORDS.isdisjoint(map(_TYPE, tokens)):
        return
    old_colour = starts_old_colour(tokens, version)
    modifiers = False
    for k, tok in _top_level_keywords(tokens):
        if old_colour and tok.type in COLOUR_MODIFIERS and (modifiers or tokens[k - 1].type in OPERAND_END):
            modifiers = True
            continue
        if old_colour:
            raise SceneError.at(tok, f"color keyword '{tok}' found in a colour's expression: POV-Ray expects a "
                                     "numeric expression there (only red, green, blue, filter and transmit may "
                                     "follow the expression)")
        raise SceneError.at(tok, f"color keyword '{tok}' found in an expression: POV-Ray {EXPRESSION_COLOUR_VERSION:g} "
                                 "and later read colour keywords only at the start of a colour (as in "
                                 "'color Red transmit 0.5')")


def refuse_colour_keywords_in_arguments(tokens, version: float) -> None:
    """The same for each argument of a macro call: ``tokens`` are its parenthesised arguments."""
    if COLOUR_KEYWORDS.isdisjoint(map(_TYPE, tokens)):
        return
    for argument in _assigned_values(tokens[1:-1], version):
        refuse_colour_keywords_in_expression(argument, version)


def refuse_colour_keywords_in_elements(tokens, version: float) -> None:
    """The same for each element of an array initialiser (POV-Ray reads each as an assigned
    value): ``tokens`` are those between its braces."""
    for element in _assigned_values(tokens, version):
        refuse_colour_keywords_in_expression(element, version)


def _assigned_values(tokens, version: float) -> list:
    """The values of a list as POV-Ray reads them: between commas, and before 3.5 also from each
    declared colour that starts one without a comma (:func:`_value_starts`)."""
    if version >= EXPRESSION_COLOUR_VERSION or not any(t.type == "COLOR_ID" for t in tokens):
        return split_values(tokens)
    starts = list(_value_starts(tokens)) + [len(tokens)]
    out = []
    for a, b in zip(starts, starts[1:]):
        value = tokens[a:b]
        if value and value[-1].type == "COMMA":         # the comma that ends it
            value = value[:-1]
        out.append(value)
    return out


def split_values(tokens) -> list:
    """Comma-separated values as their token lists: commas inside brackets, braces and vector
    literals (a '<' where no operand ends before it, up to its '>') do not separate."""
    out, current, depth, angles = [], [], 0, 0
    for k, tok in enumerate(tokens):
        if tok.type in ("LPAR", "LBRACE", "LSQB"):
            depth += 1
        elif tok.type in ("RPAR", "RBRACE", "RSQB"):
            depth -= 1
        elif tok.type == "LESSTHAN" and (k == 0 or tokens[k - 1].type not in OPERAND_END):
            angles += 1
        elif tok.type == "MORETHAN" and angles:
            angles -= 1
        elif tok.type == "COMMA" and depth == 0 and angles == 0:
            out.append(current)
            current = []
            continue
        current.append(tok)
    if current:
        out.append(current)
    return out
