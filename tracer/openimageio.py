"""OpenImageIO, imported on the first image read or written, not when povc starts.

Parsing a scene, ``povc --help`` and the processes that only compare numbers never touch an
image file; OpenImageIO and its C++ libraries cost about 45 ms to load (measured on the
project's machine), so every reader and writer asks for the module here.
"""
from __future__ import annotations


def openimageio():
    """The ``OpenImageIO`` module."""
    import OpenImageIO   # deferred: ~45 ms kept off processes that read or write no image
    return OpenImageIO
