"""SceneError, UnsupportedFunction, and Lark's parse errors as POV-Ray-style messages.

Every problem in a scene is reported as ``FILE:LINE:COL: message`` at the
token where it was found.  Lark reports *which* terminals it expected; that
is turned into a readable message here, and a small table of malformed
snippets (Lark's ``match_examples`` idea) gives better messages for common
mistakes.  The table doubles as test data.
"""
from __future__ import annotations


class SceneError(Exception):
    """A problem in a scene, located at the offending token."""

    def __init__(self, filename: str, line: int, column: int, message: str):
        self.filename, self.line, self.column, self.message = filename, line, column, message
        super().__init__(f"{filename}:{line}:{column}: {message}")

    @classmethod
    def at(cls, token, message: str) -> "SceneError":
        """An error at a token (anything with filename, line and column)."""
        if token is None:
            return cls("<unknown>", 0, 0, message)
        return cls(getattr(token, "filename", "<unknown>"), token.line or 0, token.column or 0, message)


class UnsupportedFunction:
    """A declared function povc cannot evaluate (yet): an error where it is used.

    functions.inc declares far more than a scene uses (pattern and pigment
    functions, internal functions the tracer lacks), so declaring one is
    fine; calling it reports ``message()``.
    """
    kind = "function"

    def __init__(self, reason: str, name: str = "function", origin: str = ""):
        self.reason, self.name, self.origin = reason, name, origin

    def message(self) -> str:
        return self.reason.replace("{name}", self.name)

    def __repr__(self):
        return f"UnsupportedFunction({self.message()!r})"


# Punctuation worth naming when the parser wants it, most telling first.
_PUNCTUATION = ["LBRACE", "RBRACE", "RPAR", "MORETHAN", "COMMA", "COLON", "LPAR"]

# Terminals a message never names: made by povc itself, never written (sdl/statement_reader.py).
_UNNAMED = {"BUILT_OBJECT"}

# Where the parser wants an expression, it expects these (among others).
_EXPRESSION_STARTS = {"NUMBER", "FLOAT_ID", "VECTOR_ID", "LESSTHAN", "LPAR"}

_TYPED_NAMES = {
    "FLOAT_ID": "float identifier", "VECTOR_ID": "vector identifier",
    "COLOR_ID": "colour identifier", "STRING_ID": "string identifier",
    "OBJECT_ID": "object identifier", "PIGMENT_ID": "pigment identifier",
    "FINISH_ID": "finish identifier", "NORMAL_ID": "normal identifier", "INTERIOR_ID": "interior identifier", "MATERIAL_ID": "material identifier", "SKY_SPHERE_ID": "sky_sphere identifier", "FOG_ID": "fog identifier", "RAINBOW_ID": "rainbow identifier", "MEDIA_ID": "media identifier", "TEXTURE_ID": "texture identifier",
    "TRANSFORM_ID": "transform identifier", "CAMERA_ID": "camera identifier",
}

# Malformed snippets -> the message to give when a parse error happens in the
# same parser state with the same kind of token.  ``{found}`` is replaced by
# a description of the offending token.
EXAMPLES: list[tuple[str, list[str]]] = [
    ("expected a vector expression but found {found}", [
        'sphere { "a", 1 }', 'box { "a", 1 }', 'cylinder { "a", 1, 1 }', 'cone { "a", 1, 1, 1 }',
        'disc { "a", y, 1 }', 'plane { "a", 1 }', 'light_source { "a", 1 }']),
    ("expected a float expression but found {found}", [
        'sphere { 0, "a" }', 'torus { "a", 1 }', 'torus { 1, "a" }']),
    ("expected '}' but found {found}", [
        'sphere { 0, 1 sphere', 'box { 0, 1 box', 'union { sphere { 0, 1 } translate x sphere']),
    ("expected an object modifier or '}' but found {found}", [
        'sphere { 0, 1 2 }', 'box { 0, 1 2 }', 'sphere { 0, 1 translate x 2 }']),
]


# How much of a token a message shows (a token may be megabytes long).
SHOWN_CHARACTERS = 60


def cut(text) -> str:
    """A token's text as a message shows it: at most SHOWN_CHARACTERS, '...' where cut."""
    text = str(text)
    return text if len(text) <= SHOWN_CHARACTERS else text[:SHOWN_CHARACTERS] + "..."


def describe_token(token) -> str:
    """How a token is named in a message: 'sphere', '}', string "a", float identifier 'R'."""
    if token is None or token.type == "$END":
        return "end of file"
    if token.type in _TYPED_NAMES:
        return f"{_TYPED_NAMES[token.type]} '{cut(token)}'"
    if token.type == "STRING":
        return f"string {cut(token)}"
    return f"'{cut(token)}'"


def describe_expected(expected, terminal_text) -> str:
    """A short description of a set of expected terminal names."""
    names = set(expected)
    if {"SPHERE", "CAMERA", "HASH"} <= names:
        return "an object, camera, light_source or other statement"
    punct = [n for n in _PUNCTUATION if n in names]
    if punct and not (names & _EXPRESSION_STARTS and "RBRACE" not in names):
        return " or ".join(f"'{terminal_text.get(n, n)}'" for n in punct[:2])
    if names & _EXPRESSION_STARTS:
        return "an expression"
    words = sorted(f"'{terminal_text.get(n, n)}'" for n in names
                   if not n.startswith("__") and n not in _UNNAMED)
    if len(words) > 6:
        words = words[:6] + ["..."]
    return "one of " + ", ".join(words) if len(words) > 1 else (words[0] if words else "something else")


def parse_error_message(error, terminal_text, example_message=None) -> str:
    """The message for a Lark UnexpectedToken."""
    found = describe_token(error.token)
    if example_message:
        return example_message.replace("{found}", found)
    return f"expected {describe_expected(error.expected, terminal_text)} but found {found}"
