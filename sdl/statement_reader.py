"""One statement's tokens, each direct member of a CSG built as its closing brace arrives.

A union written by a loop or a macro (100,000 spheres, a sphereflake) is one
statement of hundreds of thousands of tokens; parsed whole, each token passes
through the LALR parser once and the parse tree of the whole union exists at
once, and no two such unions share a token-type sequence for the parse cache.
Here each object directly inside a union, intersection, difference or merge
body is parsed and compiled alone as soon as its closing brace is read (its
token types repeat from member to member, so the cached parse shape is reused),
and stands in the statement as one BUILT_OBJECT token whose value is the built
object (or light).  The grammar takes that token as a CSG member
(``csg_child``); the compiler hands its value back as it is.  As in POV-Ray,
an object is built as its text is read.

The token has the member's first token's place and text, so that an error the
CSG reports about a member is at the member's keyword, as before.  A member
that fails to build is left as its tokens, so that the whole statement's parse
reports the error as it always did.  A ``#declare``'s CSG value is read here
too (``sdl.directives.collect``).
"""
from __future__ import annotations

from .errors import SceneError
from .keywords import object_keywords, statement_starts
from .lexer import PovToken

BUILT_OBJECT = "BUILT_OBJECT"

# The bodies whose direct members are built one at a time (grammar: csg).
CSG_KEYWORDS = frozenset({"UNION", "INTERSECTION", "DIFFERENCE", "MERGE"})


def built_token(first: PovToken, value) -> PovToken:
    """The BUILT_OBJECT token standing for an object built from tokens starting at ``first``."""
    return PovToken(BUILT_OBJECT, str(first), first.line, first.column, first.filename, value,
                    first.start_pos)


class StatementReader:
    """Reads statements from a directive stream (``next``, ``check_nesting``).

    ``build(tokens)`` parses and compiles one object's tokens (from the
    grammar's ``statement`` rule) into its model value.
    """

    def __init__(self, stream, build):
        self.stream = stream
        self.build = build
        self.objects = object_keywords()

    def statement(self):
        """The next statement's tokens (None at the end of the scene).

        A keyword starts a statement of its balanced braces; any other token
        is a statement of its own, for the parser to report.
        """
        stream = self.stream
        first = stream.next()
        if first is None:
            return None
        stream.check_clock(first)
        if first.type not in statement_starts():
            return [first]
        return self.block(first, 0)

    def block(self, first, depth: int) -> list:
        """``first`` and the tokens through its matching '}' (or to the end of the scene).

        ``depth`` is how many braces are open around ``first``.  Inside a CSG
        body, each object keyword at the body's own level starts a member that
        is read by this same method and built at once.
        """
        stream, objects = self.stream, self.objects
        out = [first]
        csg_level = None               # the brace depth of a CSG body opened right after first
        level, opened = 0, False
        pending_csg = first.type in CSG_KEYWORDS
        while not (opened and level == 0):
            tok = stream.next()
            if tok is None:
                break
            kind = tok.type
            if not opened and kind != "LBRACE" and depth > 0:
                out.append(tok)          # not a block: the parser reports it where it stands
                return out
            if kind == "LBRACE":
                level, opened = level + 1, True
                stream.check_nesting(tok, depth + level)
                if pending_csg and level == 1:
                    csg_level = 1
                pending_csg = False
                out.append(tok)
                stream.read_mesh_list(out)       # a long mesh2 list as one token (sdl.directives.mesh_lists)
                continue
            pending_csg = False
            if kind == "RBRACE":
                level -= 1
                out.append(tok)
                continue
            if level == csg_level and kind in objects:
                member = self.block(tok, depth + level)
                built = self._built(member)
                if built is None:
                    out.extend(member)
                else:
                    out.append(built)
                continue
            if kind in CSG_KEYWORDS and opened:
                out.extend(self.block(tok, depth + level))   # a nested CSG, its members built
                continue
            out.append(tok)
        return out

    def _built(self, member):
        """The BUILT_OBJECT token of a member, or None to leave its tokens to the whole statement's
        parse: where building it fails (the statement's parse then reports the error in its order,
        as it did before members were built alone) or it holds a keyword povc does not support (a
        declaration holding one fails only where it is used)."""
        if any(t.type == "UNSUPPORTED" for t in member):
            return None
        try:
            value = self.build(member)
        except SceneError:
            return None
        return built_token(member[0], value)
