"""The keyword sets the stream and the loader use are read from the grammar.

A new shape is its grammar rule (an alternative of ``object``) and its
compile method: nothing else lists its keyword by hand.
"""
from lark import Lark

from sdl import keywords
from sdl.lexer import token_parser


def _object_alternative_starts():
    """The first terminal of each alternative of ``object``, walking down nonterminals."""
    rules = token_parser().rules
    by_origin = {}
    for rule in rules:
        by_origin.setdefault(rule.origin.name, []).append(rule.expansion)
    out, todo, seen = set(), ["object"], set()
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        seen.add(name)
        for expansion in by_origin[name]:
            first = expansion[0]
            if first.is_term:
                out.add(first.name)
            else:
                todo.append(first.name)
    return out


def test_every_object_keyword_is_a_statement_start_and_a_block_start():
    """Every terminal starting an alternative of the grammar's object rule starts a statement and a block."""
    starts = _object_alternative_starts()
    assert {"SPHERE", "BOX", "QUADRIC", "ISOSURFACE", "UNION", "OBJECT", "LIGHT_SOURCE"} <= starts
    assert starts <= keywords.statement_starts()
    assert starts <= keywords.block_starts()
    assert keywords.object_keywords() == starts


def test_statements_and_blocks_that_are_not_objects_stay_listed():
    assert {"CAMERA", "BACKGROUND", "GLOBAL_SETTINGS", "HASH", "DEFAULT", "SKY_SPHERE", "FOG"} \
        <= keywords.statement_starts()
    assert {"CAMERA", "PIGMENT", "FINISH", "TEXTURE", "TRANSFORM", "COLOR_MAP", "COLOUR_MAP", "INTERIOR",
            "SKY_SPHERE", "FOG"} <= keywords.block_starts()
    assert "SEMICOLON" not in keywords.statement_starts()     # ';' alone is a statement of one token


def test_a_new_shape_in_the_grammar_is_an_object_keyword():
    """first_terminals follows alternatives, inlined rules and optional prefixes down to terminals."""
    grammar = r'''
        start: object+
        ?object: sphere | blob | csg
        sphere: SPHERE "{" NUMBER "}"
        blob: [HASH] BLOB "{" NUMBER "}"
        csg: (UNION | MERGE) "{" object* "}"
        SPHERE: "sphere"
        BLOB: "blob"
        UNION: "union"
        MERGE: "merge"
        HASH: "#"
        %import common.NUMBER
        %ignore " "
    '''
    parser = Lark(grammar, parser="lalr", maybe_placeholders=True)
    assert keywords.first_terminals(parser.rules, "object") == {"SPHERE", "BLOB", "HASH", "UNION", "MERGE"}
