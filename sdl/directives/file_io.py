"""User files: ``#fopen ID "name" read|write|append``, ``#read (ID, V1, V2, ...)``,
``#write (ID, items...)``, ``#fclose ID`` and ``file_exists("name")``, as POV-Ray 3.7 does them,
inside the folders ``sdl.file_access`` permits.

Reading follows POV-Ray's: the file is read as scene tokens; a data item is a
number literal with its signs, a vector ``<a, b [, c, d, e]>`` of them (2 to 5
numbers: a uv vector, a vector, a 4-D vector or a colour) or a string literal.
After an item one token is read: a comma is skipped, anything else is lost
(items must be separated by commas), and the end of the file there ends the
file at once.  At the end of the file the file identifier is undefined, so
``#while (defined(ID))`` loops over a file; a variable not yet read keeps its
value, and a new name the end of the file meets is declared without a value
(``#ifdef`` finds it, using it is an error), as in POV-Ray 3.7.  A new
variable is declared globally.

Writing: a string as it is, a float as C's ``%g``, a vector as ``<%g,%g,...>``
followed by a space; after a binary word (``uint8``, ``sint16be`` …) numbers up to the
next comma as raw bytes (``sdl.binary_write``).
"""
from __future__ import annotations

import os

from ..binary_write import FORMATS, encoded
from ..charset import as_text, literal
from ..errors import SceneError
from ..file_access import AccessDenied, FileAccess, open_text
from ..lexer import lex_text
from ..values import Color, Vector, stored, type_name
from .symbols import MISSING, UNREAD

_MODES = {"read": "r", "write": "w", "append": "a"}


class DataFile:
    """An open user file: a reading position in its tokens, or a text stream written to."""
    kind = "file identifier"

    def __init__(self, name, path, mode, tokens=None, stream=None):
        self.name, self.path, self.mode = name, path, mode
        self.tokens, self.pos, self.stream = tokens, 0, stream

    def close(self):
        if self.stream is not None:
            self.stream.close()
            self.stream = None


class FileIO:
    """The file directives and file_exists()."""

    def _access(self) -> FileAccess:
        access = getattr(self, "file_access", None)
        if access is None:
            access = self.file_access = FileAccess.for_scene(self.frames[0].folder if self.frames else ".",
                                                             [*self.library_paths, *self.include_dirs])
        return access

    def _resolve(self, name, tok, writing):
        search = [] if writing else self._read_search()
        try:
            return self._access().resolve(name, writing, search)
        except AccessDenied as e:
            raise SceneError.at(tok, str(e)) from None

    def _d_fopen(self, tok, hash_tok):
        name = self._expect_raw("IDENTIFIER", tok, "a file identifier after #fopen")
        filename = self.collect_string(name, "#fopen's file identifier")
        mode_tok = self.pushback.pop() if self.pushback else self._raw()
        mode = str(mode_tok) if mode_tok is not None else ""
        if mode not in _MODES:
            raise SceneError.at(mode_tok or tok, f"expected read, write or append after #fopen's file name "
                                f"but found {repr(mode) if mode_tok is not None else 'end of file'}")
        path = self._resolve(filename, mode_tok, mode != "read")
        try:
            if mode == "read":
                with open_text(path, "r") as f:
                    tokens = lex_text(f.read(), self._display(path))
                handle = DataFile(str(name), path, mode, tokens=tokens)
            else:
                handle = DataFile(str(name), path, mode, stream=open_text(path, _MODES[mode]))
        except OSError as e:
            raise SceneError.at(mode_tok, f"Cannot open user file {filename} ({mode}): {e.strerror}") from None
        old = self.globals.get(str(name))
        if isinstance(old, DataFile):
            old.close()
        self.globals[str(name)] = handle

    def _file_id(self, tok, what) -> DataFile:
        name = self._expect_raw("IDENTIFIER", tok, f"a file identifier in {what}")
        handle = self.lookup(str(name))
        if not isinstance(handle, DataFile):
            found = "an undeclared identifier" if handle is MISSING else type_name(handle)
            raise SceneError.at(name, f"{what} needs a file identifier opened by #fopen, but '{name}' is {found}")
        return handle

    def _d_fclose(self, tok, hash_tok):
        peek = self._peek()
        if peek is None or peek.type != "IDENTIFIER" or not isinstance(self.lookup(str(peek)), DataFile):
            # as in POV-Ray, #fclose of anything else (a file the end of reading closed) drops the word
            if peek is not None:
                self.pushback.pop() if self.pushback else self._raw()
            return
        handle = self._file_id(tok, "#fclose")
        handle.close()
        self._forget_file(handle)

    def _forget_file(self, handle):
        if self.globals.get(handle.name) is handle:
            del self.globals[handle.name]

    # ---- #write ---------------------------------------------------------------

    def _d_write(self, tok, hash_tok):
        opener = self._expect_raw("LPAR", tok, "'(' after #write")
        handle = self._file_id(tok, "#write")
        if handle.stream is None:
            raise SceneError.at(tok, f"Cannot write to file {os.path.basename(handle.path)} because the file "
                                "is open for reading only.")
        self._skip_one_comma()
        pieces = []
        for fmt, segment in self._write_segments(opener):
            items = self.evaluate(segment, "arguments") if len(segment) > 2 else []
            if fmt is None:
                pieces += [_written(item, segment[0], self.version) for item in items]
            else:
                pieces.append(_binary(fmt, items, segment[0]))
        handle.stream.write("".join(pieces))
        handle.stream.flush()

    def _write_segments(self, opener):
        """The items of a #write up to its ')': (binary format or None, tokens as an argument
        list) for each run of items, a binary word's run ending at the next comma (POV-Ray's)."""
        segments, fmt, current = [], None, []
        parens = angles = 0                 # outside parentheses every '<' opens a vector

        def close():
            if current:
                segments.append((fmt, [opener, *current, opener.retyped("RPAR", None)]))
            current.clear()

        while True:
            peek = self._peek()
            if peek is not None and peek.type == "IDENTIFIER" and str(peek) in FORMATS and parens == 0 \
                    and angles == 0:
                close()
                fmt = str(self._raw())
                continue
            t = self.next()
            if t is None:
                raise SceneError.at(opener, "#write has no closing ')'")
            if parens == 0 and angles == 0 and t.type in ("RPAR", "COMMA"):
                close()
                if t.type == "RPAR":
                    return segments
                fmt = None
                continue
            if t.type in ("LPAR", "LSQB"):
                parens += 1
            elif t.type in ("RPAR", "RSQB"):
                parens -= 1
            elif parens == 0 and t.type == "LESSTHAN":
                angles += 1
            elif parens == 0 and t.type == "MORETHAN":
                angles -= 1
            current.append(t)

    # ---- #read ----------------------------------------------------------------

    def _d_read(self, tok, hash_tok):
        self._expect_raw("LPAR", tok, "'(' after #read")
        handle = self._file_id(tok, "#read")
        if handle.tokens is None:
            raise SceneError.at(tok, f"Cannot read from file {os.path.basename(handle.path)} because the file "
                                "is open for writing only.")
        self._skip_one_comma()
        ended = False
        while True:
            t = self._raw()
            if t is None:
                raise SceneError.at(tok, "#read has no closing ')'")
            if t.type == "RPAR":
                break
            if t.type == "COMMA" and ended:
                continue
            if t.type != "IDENTIFIER":
                raise SceneError.at(t, f"expected an identifier in #read but found '{t}'")
            target, declared = self._read_target(t)
            if not ended:
                value, ended = self._read_item(handle)
                if value is not None:
                    target(stored(value))
                elif not declared:
                    target(UNREAD)      # the name exists, without a value (POV-Ray's Add_Symbol first)
                self._skip_one_comma()
        if ended:
            self._forget_file(handle)

    def _skip_one_comma(self):
        peek = self._peek()
        if peek is not None and peek.type == "COMMA":
            self._raw()

    def _file_exists(self, tok):
        """``file_exists("name")``: 1 where the scene may read such a file, else 0; a folder
        counts, as POV-Ray's test (opening it for reading) succeeds on one, "" included."""
        tokens = self._collect_parens(tok, "file_exists")
        name = self.evaluate(tokens[1:-1], "string") if len(tokens) > 2 else None
        if not isinstance(name, str):
            raise SceneError.at(tokens[0], "file_exists() needs a string (the file's name)")
        try:
            found = os.path.exists(self._access().resolve(name, False, self._read_search()))
        except AccessDenied:
            found = False
        return self._number(tok, 1.0 if found else 0.0)

    def _read_search(self):
        return [self._current().folder, *self.library_paths, *self.include_dirs]

    def _read_target(self, name_tok):
        """(a function that assigns the identifier ``name_tok`` names, whether it has a value)."""
        name = str(name_tok)
        binding, value = self._find(name)
        if value is MISSING or value is UNREAD:
            return (lambda v: self.globals.__setitem__(name, v)), False
        if not (isinstance(value, (float, str)) or (isinstance(value, Vector) and len(value) == 3)):
            raise SceneError.at(name_tok, f"expected an undeclared identifier, a float, vector or string "
                                f"identifier in #read but '{name}' is {type_name(value)}")
        if isinstance(binding, dict):
            return (lambda v: binding.__setitem__(name, v)), True
        return binding.set, True

    def _data_token(self, handle):
        t = handle.tokens[handle.pos] if handle.pos < len(handle.tokens) else None
        handle.pos += 1
        return t

    def _signed_number(self, handle, t):
        sign = 1.0
        while t is not None and t.type == "PLUS":
            t = self._data_token(handle)
        if t is not None and t.type == "MINUS":
            sign, t = -1.0, self._data_token(handle)
        if t is None or t.type != "NUMBER":
            raise self._data_error(handle, t, "expected a float")
        return sign * t.data

    def _data_error(self, handle, t, message):
        where = handle.tokens[-1] if t is None and handle.tokens else t
        if where is None:
            return SceneError(handle.path, 1, 1, message)
        found = "end of file" if t is None else repr(str(t))
        return SceneError.at(where, f"{message} but found {found}")

    def _read_item(self, handle):
        """(the next data item or None at the end, whether the file ended)."""
        t = self._data_token(handle)
        if t is None:
            return None, True
        if t.type == "STRING":
            value = literal(t, self.string_charset.name, self.version)
        elif t.type in ("PLUS", "MINUS", "NUMBER"):
            value = self._signed_number(handle, t)
        elif t.type == "LESSTHAN":
            numbers = []
            while True:
                t = self._data_token(handle)
                if t is not None and t.type == "MORETHAN" and len(numbers) >= 2:
                    break
                if len(numbers) == 5:
                    raise self._data_error(handle, t, "Vector data too long:")
                numbers.append(self._signed_number(handle, t))
                nxt = handle.tokens[handle.pos] if handle.pos < len(handle.tokens) else None
                if nxt is not None and nxt.type == "COMMA":
                    handle.pos += 1
            value = Color(numbers) if len(numbers) == 5 else Vector(numbers)
        else:
            raise self._data_error(handle, t, "expected a float, vector, or string literal")
        after = self._data_token(handle)        # a comma, or a token POV-Ray drops
        return value, after is None


def _binary(fmt, items, where) -> str:
    """Numbers in a binary format, as text whose surrogate escapes are the bytes (sdl.file_access)."""
    numbers = []
    for item in items:
        if isinstance(item, float):
            numbers.append(item)
        elif isinstance(item, Vector) and 1 <= len(item) <= 5:
            numbers.extend(float(c) for c in item)
        else:
            raise SceneError.at(where, f"#write's binary '{fmt}' writes floats and vectors, not {type_name(item)}")
    return encoded(fmt, numbers).decode("utf-8", "surrogateescape")


def _written(item, where, version) -> str:
    """An item as #write writes it."""
    if isinstance(item, str):
        return as_text(item, version, errors="surrogateescape")     # the bytes POV-Ray writes
    if isinstance(item, float):
        return "%g" % item
    if isinstance(item, Color):
        raise SceneError.at(where, "#write takes no colour (POV-Ray expects a string, a float or a vector)")
    if isinstance(item, Vector):
        return "<" + ",".join("%g" % c for c in item) + "> "
    raise SceneError.at(where, f"#write writes strings, floats and vectors, not {type_name(item)}")
