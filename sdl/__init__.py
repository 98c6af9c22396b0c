"""povc's scene compiler: POV-Ray's Scene Description Language to ``tracer.Scene``.

Pipeline: tokens (``lexer``) -> directive evaluation (``directives``) ->
one statement at a time parsed by the grammar and built by ``compiler``.
"""
from .errors import SceneError
from .loader import load_scene, parse_text
from .paths import POVRAY_INCLUDE_DIRS

__all__ = ["SceneError", "POVRAY_INCLUDE_DIRS", "load_scene", "parse_text"]
