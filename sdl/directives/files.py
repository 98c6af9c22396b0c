"""#include (the scene's folder, then the +L library paths, then POV-Ray's own
include folders), and the messages a scene writes: #debug, #warning, #error.
"""
from __future__ import annotations

import os

from ..charset import as_text
from ..errors import SceneError
from ..file_access import AccessDenied
from ..lexer import lex_file
from .reader import MAX_FRAMES, Frame


class Files:
    """Include files as new frames, and the message directives."""

    def _d_include(self, tok, hash_tok):
        filename = self.collect_string(tok, "#include")
        path = self._find_include(filename, tok)
        if len(self.frames) >= MAX_FRAMES:
            raise SceneError.at(tok, "includes nest too deeply")
        tokens = lex_file(path, self._display(path))
        self.frames.append(Frame(tokens, 0, len(tokens), {}, kind="include",
                                 folder=os.path.dirname(os.path.abspath(path))))

    @staticmethod
    def _display(path):
        rel = os.path.relpath(path)
        return path if rel.startswith("..") else rel

    def _find_include(self, filename, tok):
        # POV-Ray looks in the folder it runs in (the scene's) and its library paths, never in the
        # including file's folder: a scene's own copy of an include shadows the library's everywhere
        folders = [self.frames[0].folder, *self.library_paths, *self.include_dirs]
        if os.path.isabs(filename):
            folders = [""]
        for folder in folders:
            candidate = os.path.join(folder, filename)
            access = getattr(self, "file_access", None)
            if access is not None and (os.path.isabs(filename) or os.path.exists(candidate)):
                try:
                    access.check_read(candidate, filename)
                except AccessDenied as e:
                    raise SceneError.at(tok, f"#include: {e}") from None
            if os.path.isfile(candidate):
                return candidate
        raise SceneError.at(tok, f"cannot find include file '{filename}'")

    def _d_debug(self, tok, hash_tok):
        self.write_message(as_text(self.collect_string(tok, "#debug"), self.version))

    def _d_warning(self, tok, hash_tok):
        self.write_message(f"{tok.filename}:{tok.line}:{tok.column}: warning: "
                           f"{as_text(self.collect_string(tok, '#warning'), self.version)}\n")

    def _d_error(self, tok, hash_tok):
        raise SceneError.at(tok, as_text(self.collect_string(tok, "#error"), self.version))
