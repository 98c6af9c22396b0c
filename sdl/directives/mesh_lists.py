"""A mesh2 list written by a loop, read as one MESH_LIST token.

The lexer folds a mesh2 list of literal numbers into one MESH_LIST token
(``sdl.lexer.mesh_lists``); a list a ``#while`` writes (``uv_vectors { N,
#while ... <i/(N-1), j/(N-1)>, ... #end }``) reaches the statement as tens
of thousands of evaluated tokens, each going through the LALR parser and
the transformer with the whole mesh.  Here such a list's evaluated tokens
are gathered as they arrive and, where they are the plain form -- a count,
then vectors of the list's size, commas between them optional -- each
vector is evaluated alone (its expression program is the same on every
pass) and the list becomes the MESH_LIST token the lexer would have made of
the same values.  Anything else (a texture index after a face, an entry
that is not a ``<...>`` vector, a value that fails) is handed on as its
tokens, for the statement's parse to read or report as before.
"""
from __future__ import annotations

import numpy as np

from ..errors import SceneError
from ..lexer import PovToken
from ..values import Vector

# The mesh2 list keywords and how many numbers each entry of theirs has.
LIST_SIZES = {"VERTEX_VECTORS": 3, "NORMAL_VECTORS": 3, "UV_VECTORS": 2, "FACE_INDICES": 3,
              "NORMAL_INDICES": 3, "UV_INDICES": 3}

# Shorter lists are left to the statement's parse: no gain (as the lexer's LITERAL_LIST_MIN).
MIN_LIST_TOKENS = 64


def opens_mesh_list(out) -> bool:
    """Whether the tokens so far end with a mesh2 list's keyword and its '{'."""
    return len(out) >= 2 and out[-1].type == "LBRACE" and out[-2].type in LIST_SIZES


def _entries(body, start):
    """The token ranges ``(i, j)`` of the vectors ``body[start:]`` lists (``<`` through ``>``, commas
    between them optional, one trailing comma allowed), or None where it lists anything else."""
    out, i, n = [], start, len(body)
    while i < n:
        if body[i].type != "LESSTHAN":
            return None
        depth, j = 0, i + 1
        while j < n:
            kind = body[j].type
            if kind == "LPAR":
                depth += 1
            elif kind == "RPAR":
                depth -= 1
            elif depth == 0 and kind == "MORETHAN":
                break
            elif depth == 0 and kind == "LESSTHAN":
                return None            # a vector inside a vector's component: the parser's to read
            j += 1
        if j == n:
            return None
        out.append((i, j + 1))
        i = j + 1
        if i < n and body[i].type == "COMMA":
            i += 1
            if i == n:
                break                  # the one trailing comma
            if body[i].type != "LESSTHAN":
                return None
    return out


def _count_end(body):
    """Where the count's tokens end (before the first '<' outside parentheses), or None."""
    depth = 0
    for i, tok in enumerate(body):
        kind = tok.type
        if kind == "LPAR":
            depth += 1
        elif kind == "RPAR":
            depth -= 1
        elif depth == 0 and kind == "LESSTHAN":
            return i
        elif depth == 0 and kind == "COMMA" and i + 1 < len(body) and body[i + 1].type != "LESSTHAN":
            return None                # two values before the first vector
    return None


def folded_list(body, size, evaluate):
    """The MESH_LIST token standing for a list's evaluated tokens (count, then vectors of ``size``),
    or None where they are not that plain form or a value in them fails."""
    end = _count_end(body)
    if not end:
        return None
    count_tokens = body[:end - 1] if body[end - 1].type == "COMMA" else body[:end]
    ranges = _entries(body, end)
    if not count_tokens or not ranges:
        return None
    try:
        count = evaluate(count_tokens, "expression")
        values = [evaluate(body[i:j], "expression") for i, j in ranges]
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
