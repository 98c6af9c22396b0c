"""Kernel code: plain Python functions that numba compiles, written once.

The math the tracer runs in compiled code (each shape's crossings and normal,
noise, the function machine, CSG, the hierarchy walk, shading) is written as
ordinary Python functions on scalars and arrays, marked ``@kernel``.  Marking
costs nothing: importing a shape's module does not import numba, and at run
time the tracer calls the compiled extension built from these functions,
never the Python functions themselves.

When the kernels are compiled (``python -m tracer.compiled.build`` ahead of
time, or just in time when that build is missing), :func:`compile_marked`
first replaces every marked function, in every tracer module that holds it,
by its numba dispatcher.  numba reads a function's globals when it compiles
it, so from then on marked functions call each other compiled, and each piece
of math has exactly one definition for every path that runs it.
"""
from __future__ import annotations

import sys
import types

# options of every kernel: numpy's rules for division by zero (inf and nan, no exception)
_OPTIONS = {"error_model": "numpy"}
_marked: dict[int, tuple] = {}           # id(function) -> (function, inline)


def kernel(function=None, *, inline: bool = False):
    """Mark ``function`` as kernel code (``inline=True``: numba inlines it into its callers)."""
    def mark(f):
        _marked[id(f)] = (f, inline)
        return f
    return mark if function is None else mark(function)


def variant(function, *, inline: bool = False):
    """A second kernel with ``function``'s code (say, an inlined copy of one also called on its own)."""
    copy = types.FunctionType(function.__code__, function.__globals__, function.__name__,
                              function.__defaults__, function.__closure__)
    copy.__qualname__ = function.__qualname__ + ("_inlined" if inline else "_copy")
    return kernel(copy, inline=inline)


def marked_functions() -> list:
    """Every function marked ``@kernel`` in the modules imported so far."""
    return [f for f, _ in _marked.values()]


def compile_marked(cache: bool = False) -> dict:
    """Replace each marked function by its numba dispatcher wherever a tracer module holds it.

    Returns {id(function): dispatcher}.  ``cache``: numba keeps the machine code on disk
    (in ``NUMBA_CACHE_DIR``), for the just-in-time kernels.
    """
    from numba import njit      # only the build and the just-in-time fallback need numba

    dispatchers = {}
    for key, (f, inline) in _marked.items():
        options = dict(_OPTIONS, cache=cache)
        if inline:
            options["inline"] = "always"
        dispatchers[key] = njit(**options)(f)
    for name, module in list(sys.modules.items()):
        if module is None or not name.startswith("tracer"):
            continue
        space = vars(module)
        for attr, value in list(space.items()):
            if callable(value) and id(value) in dispatchers and value is _marked[id(value)][0]:
                space[attr] = dispatchers[id(value)]
    return dispatchers
