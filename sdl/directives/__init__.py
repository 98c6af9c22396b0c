"""The directive evaluator: a stream of scene tokens with #declare, #if, #while,
#macro, #include ... carried out as they are read (``stream.TokenStream``,
one mixin per concern in the modules beside it).
"""
from .stream import TokenStream

__all__ = ["TokenStream"]
