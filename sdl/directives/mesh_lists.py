"""A mesh2 list written by a loop, read as one MESH_LIST token.

The lexer folds a mesh2 list of literal numbers into one MESH_LIST token
(``sdl.lexer.mesh_lists``); a list a ``#while`` writes (``uv_vectors { N,
#while ... <i/(N-1), j/(N-1)>, ... #end }``) reaches the statement as tens
of thousands of evaluated tokens, each going through the LALR parser and
the transformer with the whole mesh.  Here such a list's evaluated tokens
are gathered as they arrive and, where they are the plain form -- a count,
then vectors of the list's size, commas between them optional -- each
entry is evaluated alone (its expression program is the same on every
pass) and the list becomes the MESH_LIST token the lexer would have made of
the same values.  Anything else (a texture index after a face, an entry
that is not a vector of the list's size, a value that fails) is handed on
as its tokens, for the statement's parse to read or report as before.
"""
from __future__ import annotations

import numpy as np

from ..errors import SceneError
from ..lexer import PovToken
from ..values import Vector
from .collect import OPERAND_END

# The mesh2 list keywords and how many numbers each entry of theirs has.
LIST_SIZES = {"VERTEX_VECTORS": 3, "NORMAL_VECTORS": 3, "UV_VECTORS": 2, "FACE_INDICES": 3,
              "NORMAL_INDICES": 3, "UV_INDICES": 3}

# Shorter lists are left to the statement's parse: no gain (as the lexer's LITERAL_LIST_MIN).
MIN_LIST_TOKENS = 64


def opens_mesh_list(out) -> bool:
    """Whether the tokens so far end with a mesh2 list's keyword and its '{'."""
    return len(out) >= 2 and out[-1].type == "LBRACE" and out[-2].type in LIST_SIZES


def _items(body):
    """The token ranges ``(i, j)`` of the values a list's tokens hold, as the grammar's
    ``expression (_comma expression)* [","]`` splits them (no comparison outside parentheses, so a
    '<' after a complete value starts the next vector), or None where that is not plain: two
    commas, brackets left open, or two values side by side that are not a value and a vector."""
    items, start, parens, angles, previous = [], 0, 0, 0, None
    for i, tok in enumerate(body):
        kind = tok.type
        if parens:
            parens += 1 if kind == "LPAR" else -1 if kind == "RPAR" else 0
            previous = kind
            continue
        complete = previous in OPERAND_END
        if kind == "COMMA" and angles == 0:
            if i == start:
                return None             # an empty value
            items.append((start, i))
            start, previous = i + 1, None
            continue
        if kind == "LESSTHAN":
            if complete:
                if angles:
                    return None         # a vector after a complete component
                items.append((start, i))
                start = i
            angles += 1
        elif kind == "MORETHAN":
            if not angles:
                return None
            angles -= 1
        elif kind == "LPAR":
            parens = 1
        elif kind == "RPAR":
            return None
        elif complete and kind not in _CONTINUES and kind != "COMMA":
            return None                 # two values side by side: the parser's to read
        previous = kind
    if parens or angles:
        return None
    if start < len(body):
        items.append((start, len(body)))
    return items


# the tokens that continue a complete value (within a list's own level)
_CONTINUES = frozenset({"PLUS", "MINUS", "STAR", "SLASH", "DOT"})


def folded_list(body, size, evaluate):
    """The MESH_LIST token standing for a list's evaluated tokens (a count, then vectors of ``size``),
    or None where they are not that plain form or a value in them fails."""
    items = _items(body)
    if items is None or len(items) < 2:
        return None
    try:
        count = evaluate(body[slice(*items[0])], "expression")
        values = [evaluate(body[i:j], "expression") for i, j in items[1:]]
    except (SceneError, ValueError, ArithmeticError):
        return None                     # the statement's parse reports it, in its place
    if type(count) is not float:
        return None
    for v in values:
        if type(v) is not Vector or len(v) != size:
            return None
    first = body[0]
    return PovToken("MESH_LIST", str(first), first.line, first.column, first.filename,
                    (count, np.array(values, dtype=float).reshape(-1, size)), first.start_pos)


class MeshLists:
    """The stream's reading of a mesh2 list's contents (for ``Collector`` and ``StatementReader``)."""

    def read_mesh_list(self, out):
        """Where ``out`` (a statement's tokens so far) ends with a mesh2 list's keyword and '{', add
        the list's evaluated tokens up to its closing '}' (left unread, as is a '{' inside it): one
        MESH_LIST token where the list is plain and long."""
        if not opens_mesh_list(out):
            return
        body = []
        while True:
            tok = self.next()
            if tok is None:
                break
            if tok.type in ("LBRACE", "RBRACE"):
                self.unread(tok)
                break
            body.append(tok)
        folded = None if len(body) < MIN_LIST_TOKENS else folded_list(body, LIST_SIZES[out[-2].type],
                                                                           self.evaluate)
        out.extend(body if folded is None else [folded])
