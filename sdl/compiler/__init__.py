"""The compiler: parse trees to values and tracer model objects (``transformer.Compiler``,
one mixin of grammar rules per part of the language in the modules beside it).
"""
from .settings import settings_from
from .transformer import Compiler

__all__ = ["Compiler", "settings_from"]
