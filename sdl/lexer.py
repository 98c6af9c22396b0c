"""Files to tokens: one Lark grammar, two Lark instances.

``lex_file`` lexes a file once with the grammar's basic lexer and caches the
token list, so loops and macros re-read index ranges instead of re-lexing.
``parse_tokens`` parses a list of tokens with the same grammar's LALR parser.
Tokens are ``PovToken``: Lark tokens that also know their file and carry a
value (a number's float, a string's text, a typed identifier's value).
"""
from __future__ import annotations

import copy
import functools
import os
import re
import warnings
from pathlib import Path

import numpy as np
from lark import Lark, Token, Tree
from lark.exceptions import UnexpectedToken
from lark.lexer import BasicLexer, Lexer, PatternStr

from . import parser_cache
from .colour_starts import refuse_non_colour_pigment_bodies
from .errors import EXAMPLES, SceneError, parse_error_message
from .values import NON_FINITE, note_float

GRAMMAR = Path(__file__).with_name("grammar.lark")
STARTS = ["statement", "value", "expression", "arguments", "value_list", "macro_params", "string",
          "fn_body"]


class PovToken(Token):
    """A Lark token that knows its file and may carry a value."""
    __slots__ = ("filename", "data", "binding")   # binding: where an identifier's value lives

    def __new__(cls, type_, value, line, column, filename, data=None, start_pos=0):
        # Lark's Token.__new__ made directly: a parse makes a token for each identifier it reads
        self = str.__new__(cls, value)
        self.type, self.value, self.start_pos, self.line, self.column = type_, value, start_pos, line, column
        self.end_line = self.end_column = self.end_pos = None
        self.filename = filename
        self.data = data
        return self

    def retyped(self, type_, data) -> "PovToken":
        """The same token as another type with a value (identifier -> FLOAT_ID ...)."""
        return PovToken(type_, str(self), self.line, self.column, self.filename, data)

    @property
    def where(self) -> str:
        return f"{self.filename}:{self.line}:{self.column}"


class _ListLexer(Lexer):
    """Hands the parser a ready-made token list."""

    def __init__(self, lexer_conf):
        pass

    def lex(self, data):
        return iter(data)


@functools.lru_cache(maxsize=None)
def _grammar_text() -> str:
    return GRAMMAR.read_text()


class _KeywordCallback:
    """Retype a token whose text is a keyword (Lark's UnlessCallback, by dict lookup)."""

    def __init__(self, keywords: dict):
        self.keywords = keywords

    def __call__(self, token):
        keyword = self.keywords.get(token.value)
        if keyword is not None:
            token.type = keyword
        return token


class _FileLexer:
    """Lexes file text with the terminals of the parser's own grammar.

    Built from the parser's lexer configuration, so the grammar's tables are
    loaded once, not twice.  Lark's scanner is one regular expression of all
    terminals in its priority order; the text is scanned with it directly
    (``tokens``), as Lark's lexer would match it, without Lark's per-token
    objects and line counter.  A name that is also a keyword is retyped by a
    dict lookup (Lark matches a second expression of all keywords against
    every name).
    """

    def __init__(self, parser: Lark):
        self.terminals = parser.terminals
        conf = copy.copy(parser.lexer_conf)
        conf.skip_validation = True       # the parser's own build checked the terminals
        lexer = BasicLexer(conf)          # the terminals in Lark's priority order
        if lexer.user_callbacks or conf.g_regex_flags or conf.use_bytes:
            raise RuntimeError("the grammar's lexer options need Lark's own lexer")
        # as Lark's lexer: a string terminal that a regular expression terminal of its priority
        # matches whole (a keyword, matched as a name) is left out of the scan and found by
        # its text in that terminal's token; here by a dict lookup, not a second expression
        strings = [t for t in lexer.terminals if isinstance(t.pattern, PatternStr)]
        self.keywords: dict = {}          # IDENTIFIER text that is a keyword -> the keyword's type
        embedded = set()
        for term in lexer.terminals:
            if isinstance(term.pattern, PatternStr):
                continue
            expression = re.compile(term.pattern.to_regexp())
            for keyword in strings:
                text = keyword.pattern.value
                if keyword.priority != term.priority or not _matches_whole(expression, text):
                    continue
                if term.name != "IDENTIFIER" or keyword.pattern.flags:
                    raise RuntimeError(f"the terminal {keyword.name} needs a lexer callback povc's lexer lacks")
                self.keywords[text] = keyword.name
                embedded.add(keyword.name)
        scanned = [t for t in lexer.terminals if t.name not in embedded]
        self.pattern = re.compile("|".join(f"(?P<{t.name}>{t.pattern.to_regexp()})" for t in scanned))
        self.ignored = frozenset(lexer.ignore_types)

    def tokens(self, text, start, end):
        """(type, text, position) of each token of ``text[start:end]``, comments and white space
        left out; a position no terminal matches is a token of type None (one character)."""
        keywords, ignored = self.keywords, self.ignored
        pos = start
        for m in self.pattern.finditer(text, start, end):
            at = m.start()
            # characters no terminal matched, one at a time (a match found further on is the one
            # a scan from each of them would find: no terminal looks behind or starts with \b)
            while pos < at:
                yield None, text[pos], pos
                pos += 1
            pos = m.end()
            kind = m.lastgroup
            if kind in ignored:
                continue
            value = m.group()
            if kind == "IDENTIFIER":
                kind = keywords.get(value, kind)
            yield kind, value, at
        while pos < end:
            yield None, text[pos], pos
            pos += 1


def _matches_whole(expression, text) -> bool:
    """Whether ``expression`` matching at the start of ``text`` takes all of it (Lark's test)."""
    m = expression.match(text)
    return m is not None and m.group(0) == text


@functools.lru_cache(maxsize=None)
def file_lexer() -> _FileLexer:
    return _FileLexer(token_parser())


@functools.lru_cache(maxsize=None)
def token_parser() -> Lark:
    return parser_cache.load(_grammar_text(), lexer=_ListLexer, start=STARTS, maybe_placeholders=True)


@functools.lru_cache(maxsize=None)
def terminal_text() -> dict:
    """Terminal name -> its literal text ('RBRACE' -> '}'), for messages."""
    out = {}
    for t in file_lexer().terminals:
        if isinstance(t.pattern, PatternStr):
            out[t.name] = t.pattern.value
    return out


def unescape(body: str) -> str:
    """A string literal's body with its escapes read (\\n, \\", \\u00e9 …), as POV-Ray reads them."""
    escapes = {"n": "\n", "t": "\t", "r": "\r", "\\": "\\", '"': '"', "'": "'", "a": "\a",
               "b": "\b", "f": "\f", "v": "\v"}
    out, i = [], 0
    while i < len(body):
        c = body[i]
        if c == "\\" and body[i + 1:i + 2] == "u" and len(body[i + 2:i + 6]) == 4:
            try:                        # \uXXXX: the character of that hexadecimal code, as in POV-Ray
                out.append(chr(int(body[i + 2:i + 6], 16)))
                i += 6
                continue
            except ValueError:
                pass
        if c == "\\" and i + 1 < len(body):
            out.append(escapes.get(body[i + 1], "\\" + body[i + 1]))
            i += 2
        else:
            out.append(c)
            i += 1
    return "".join(out)


def lex_text(text: str, filename: str) -> list[PovToken]:
    """All tokens of a text; comments and whitespace dropped.

    A character no terminal matches becomes a BAD_CHARACTER token, so that
    it is an error only where it is read (not in a skipped #if branch).  A mesh2 list
    written as plain numbers and vectors becomes one MESH_LIST token (``mesh_lists``).
    """
    out: list[PovToken] = []
    done, line = 0, 1
    for start, end, token in mesh_lists(text, filename):
        line = _lex_piece(text, done, start, line, filename, out)
        token.line = line + text.count("\n", start, token.start_pos)
        token.column = token.start_pos - text.rfind("\n", 0, token.start_pos)
        out.append(token)
        line = token.line + text.count("\n", token.start_pos, end)
        done = end
    _lex_piece(text, done, len(text), line, filename, out)
    return out


def _cut(text: str, limit: int = 40) -> str:
    """A token's text as a message shows it: cut when long."""
    return text if len(text) <= limit else text[:limit] + "..."


def _lex_piece(text, start, end, line, filename, out) -> int:
    """Append the tokens of text[start:end] (its first line being ``line``); returns its last line."""
    last_newline = text.rfind("\n", 0, start)        # the line's start, for columns
    counted = start                                   # newlines are counted up to here
    for kind, value, pos in file_lexer().tokens(text, start, end):
        newlines = text.count("\n", counted, pos)
        if newlines:
            line += newlines
            last_newline = text.rfind("\n", counted, pos)
        counted = pos
        column = pos - last_newline
        data = None
        if kind is None:
            if text.startswith("/*", pos):
                raise SceneError(filename, line, column, "unterminated comment")
            if text.startswith('"', pos):
                raise SceneError(filename, line, column, "unterminated string")
            kind = "BAD_CHARACTER"
        elif kind == "NUMBER":
            data = note_float(float(value))    # an extreme literal makes the model be scanned
            if data == float("inf"):
                raise SceneError(filename, line, column, f"the number {_cut(value)} is too large "
                                 "(more than about 1.8e308)")
        elif kind == "STRING":
            data = unescape(value[1:-1])
        elif kind == "STAR" and out and out[-1].type == "SLASH" and out[-1].start_pos == pos - 1:
            raise SceneError(filename, out[-1].line, out[-1].column, "unterminated comment")
        out.append(PovToken(kind, value, line, column, filename, data, pos))
    return line + text.count("\n", counted, end)


# A mesh2 list of literal numbers: its keyword, its brace, then numbers, vectors, commas and
# white space only, up to its closing brace (anything else, a directive, an identifier or a
# comment, leaves the list to the parser, token by token).
_MESH_LIST = re.compile(r"\b(?:vertex_vectors|normal_vectors|uv_vectors|face_indices|normal_indices|uv_indices)"
                        r"\s*\{([-+0-9.eE,<>\s]*)\}")
_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")
_VECTOR = re.compile(r"<([^<>]*)>")
LITERAL_LIST_MIN = 64       # shorter lists are left to the parser: no gain


def _in_comment_or_string(text, pos) -> bool:
    """Whether ``pos`` may lie in a comment or a string (then a list there is left to the lexer)."""
    line = text[text.rfind("\n", 0, pos) + 1:pos]
    return (text.rfind("/*", 0, pos) > text.rfind("*/", 0, pos) or "//" in line or line.count('"') % 2 == 1)


def mesh_lists(text, filename):
    """(start, end, MESH_LIST token) of each long mesh2 list of literals in the text: the token
    stands for the list's contents, its data (count, entries (n, k)), as the parser would read
    them (a list whose numbers do not fall into a count and vectors of one size is left alone)."""
    for m in _MESH_LIST.finditer(text):
        body = m.group(1)
        if len(body) < LITERAL_LIST_MIN or _in_comment_or_string(text, m.start()):
            continue
        vectors = body.count("<")
        if vectors == 0 or body.count(">") != vectors or len(_NUMBER.findall(body[:body.index("<")])) != 1:
            continue
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")         # numpy warns where it stops early: then the counts differ
            try:
                numbers = np.fromstring(body.translate(_BRACKETS), sep=",")
            except ValueError:                       # newer numpy: data it cannot read to the end
                continue
        size = (len(numbers) - 1) // vectors
        if size not in (2, 3) or len(numbers) != 1 + size * vectors or not _well_formed(body, size):
            continue
        token = PovToken("MESH_LIST", body, 0, 0, filename, (float(numbers[0]), numbers[1:].reshape(-1, size)),
                         m.start(1))
        yield m.start(1), m.end(1), token


_BRACKETS = str.maketrans("<>", "  ")


def _well_formed(body, size) -> bool:
    """Whether a sample of the list's vectors (its first and some along it) are vectors of ``size``
    numbers, each number alone between its commas (the counts agree already)."""
    step = max(1, len(body) // 64)
    for at in range(0, len(body), step):
        piece = body[at:at + 400]
        for v in _VECTOR.findall(piece[piece.find("<"):] if "<" in piece else ""):
            parts = v.split(",")
            if len(parts) != size or any(_NUMBER.fullmatch(x.strip()) is None for x in parts):
                return False
    return True


_file_cache: dict[str, tuple[float, list[PovToken], int]] = {}


def lex_file(path: str, display_name: str | None = None) -> list[PovToken]:
    """The tokens of a file, lexed once per file (and again only if it changed); its extreme
    literals counted in NON_FINITE each time, as a fresh lexing counts them."""
    key = os.path.abspath(path)
    mtime = os.path.getmtime(key)
    cached = _file_cache.get(key)
    if cached is None or cached[0] != mtime:
        with open(key, encoding="utf-8", errors="replace") as f:
            text = f.read()
        before = NON_FINITE.made
        cached = (mtime, lex_text(text, display_name or path), NON_FINITE.made - before)
        _file_cache[key] = cached
    else:
        NON_FINITE.made += cached[2]
    return cached[1]


# Parse trees by the sequence of token types they were parsed from.  An LALR
# parser looks at nothing but the types, so the same sequence (a macro body,
# a loop's expressions, evaluated again and again with other values) always
# gives a tree of the same shape: it is parsed once and rebuilt around the
# new tokens, which carry the values.
_shapes: dict = {}


def _shape_of(tree, position):
    """The tree with each token leaf replaced by its index in the token list (None: not cacheable)."""
    children = []
    for c in tree.children:
        if isinstance(c, Tree):
            shape = _shape_of(c, position)
            if shape is None:
                return None
            children.append(shape)
        elif c is None:
            children.append(None)
        else:
            index = position.get(id(c))
            if index is None:
                return None
            children.append(index)
    return (tree.data, children)


def _rebuild(shape, tokens):
    data, children = shape
    return Tree(data, [tokens[c] if type(c) is int else (None if c is None else _rebuild(c, tokens))
                       for c in children])


def cached_shape(key):
    """The parse shape cached for ``(start, token types)`` (see ``parse_tokens``), or None."""
    return _shapes.get(key)


# the token-type sequences whose pigment check looked at a declared vector's value (sdl/colour_starts.py)
_pigment_values_checked: set = set()


def parse_tokens(tokens: list, start: str):
    """Parse a token list from rule ``start`` into a Lark tree; errors become SceneError."""
    key = (start, tuple(t.type for t in tokens))
    shape = _shapes.get(key)
    if shape is not None:
        if key in _pigment_values_checked:          # its verdict depends on a declared vector's size
            refuse_non_colour_pigment_bodies(tokens)
        return _rebuild(shape, tokens)
    if refuse_non_colour_pigment_bodies(tokens):    # a shape is cached only once this passed
        _pigment_values_checked.add(key)
    try:
        tree = token_parser().parse(tokens, start=start)
        position = {id(t): i for i, t in enumerate(tokens)}
        # a token object listed twice could not tell its places apart in a rebuilt tree
        shape = _shape_of(tree, position) if len(position) == len(tokens) else None
        if shape is not None:
            _shapes[key] = shape
        return tree
    except UnexpectedToken as e:
        token = e.token
        if not isinstance(token, PovToken):        # $END: report after the last token
            token = tokens[-1] if tokens else None
            e.token = Token("$END", "")
        raise SceneError.at(token, parse_error_message(e, terminal_text(), _match_example(e, start))) from None


def _match_example(error, start):
    """The message of a malformed snippet that fails in the same parser state, if any."""
    state = getattr(error.state, "position", None)
    if state is None:
        return None
    fallback = None
    for message, snippets in _example_states(start):
        for snippet_state, token_type in snippets:
            if snippet_state == state:
                if token_type == error.token.type:
                    return message
                fallback = fallback or message
    return fallback


@functools.lru_cache(maxsize=None)
def _example_states(start):
    table = []
    for message, snippets in EXAMPLES:
        states = []
        for snippet in snippets:
            try:
                token_parser().parse(lex_text(snippet, "<example>"), start=start)
            except UnexpectedToken as e:
                states.append((e.state.position, e.token.type))
        table.append((message, tuple(states)))
    return tuple(table)
