"""Compiled kernels for the tracer's hot loops, built ahead of time.

``kernels.py`` is plain numba-compatible Python; ``build.py`` compiles it
into an extension module named after a hash of both files, so a stale build
is never loaded.  Nothing needs numba at run time: when the extension is
missing (numba or a C compiler was not there at install time), or when
``POVC_KERNELS=numpy`` is set, :func:`load` returns None and the tracer
answers every ray with its numpy shapes instead.  ``POVC_KERNELS=hits``
keeps the kernels for hits but shades in numpy stage by stage (no whole
ray trees in the kernel, ``tracer/paths.py``): for comparing the two.
``POVC_KERNELS=jit`` compiles ``kernels.py`` with numba just in time instead
of loading the extension (slow to start; for working on the kernels without
rebuilding them).

The extension's functions take their arrays exactly as declared in
``build.py`` (float64/int64, C order) and do not check the layout of what
they are given: callers pass ``np.ascontiguousarray`` of anything that may
be a view.
"""
from __future__ import annotations

import functools
import hashlib
import importlib
import os
from pathlib import Path

HERE = Path(__file__).resolve().parent


def module_name() -> str:
    """The extension's name: ``_kernels_`` and the first hex digits of the hash of its source
    and of how it is built."""
    digest = hashlib.sha1((HERE / "kernels.py").read_bytes() + (HERE / "build.py").read_bytes()).hexdigest()
    return f"_kernels_{digest[:12]}"


@functools.lru_cache(maxsize=None)
def load():
    """The compiled extension module, or None (the tracer then stays on numpy)."""
    mode = os.environ.get("POVC_KERNELS", "").lower()
    if mode in ("numpy", "off", "0"):
        return None
    if mode == "jit":
        return _just_in_time()
    try:
        return importlib.import_module(f"{__name__}.{module_name()}")
    except ImportError:
        return None


def _just_in_time():
    """The exported kernels, compiled by numba on their first call."""
    from types import SimpleNamespace

    from numba import njit

    from . import kernels
    from .build import EXPORTS
    return SimpleNamespace(**{name: njit(error_model="numpy", cache=True)(getattr(kernels, name)) for name in EXPORTS})


def whole_paths() -> bool:
    """Whether scenes the kernel can trace whole are traced so (not with ``POVC_KERNELS=hits``)."""
    return os.environ.get("POVC_KERNELS", "").lower() != "hits"
