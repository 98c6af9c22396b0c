"""Compiled kernels for the tracer's hot loops: built ahead of time, or just in time.

The kernels are plain numba-compatible Python marked ``@kernel``
(``tracer/compiled/jit.py``): the concepts in ``kernels/`` and each shape's own
math in ``tracer/shapes/``, each light type's in ``tracer/lights/``.  ``build.py`` compiles them at install time
(``make venv``) into an extension named after a hash of every source it is
built from (:data:`SOURCES`), so a stale build is never loaded and nothing
imports numba at run time.

When that extension is missing or stale, :func:`load` says so once, loudly,
with the command that fixes it, and compiles the same kernels with numba's
just-in-time compiler instead, keeping the machine code in a per-user cache
(``~/.cache/povc/numba/<hash>``): the first such run compiles for minutes, later
ones load from the cache.  This is also the plan for numba's removal of
``pycc`` (the ahead-of-time compiler): the build step would then fill that
cache at install time (see the README).

``POVC_KERNELS=numpy`` runs the stages that still have a numpy twin in numpy
(:func:`load` returns None: the flat table's hierarchy walk, whole ray trees); the
primitives (the julia fractal among them), the height field's walk, noise, colour
maps and the isosurface search's bookkeeping are compiled either way.
``POVC_KERNELS=hits`` keeps the kernels for hits but shades in numpy stage by
stage (no whole ray trees in the kernel, ``tracer/paths.py``): for comparing
the two.  ``POVC_KERNELS=jit`` uses the just-in-time kernels even when the
extension is there (for working on the kernels without the 3-minute build).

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
import sys
from pathlib import Path

from .cache import cache_dir

HERE = Path(__file__).resolve().parent
TRACER = HERE.parent
BUILD_COMMAND = "make venv   (or: python -m tracer.compiled.build)"


def sources() -> list[Path]:
    """Every file the kernels are compiled from: this package, the shapes' and the light types'
    modules, the root solvers."""
    files = [*HERE.glob("*.py"), *HERE.glob("kernels/*.py"), *(TRACER / "shapes").glob("*.py"),
             *(TRACER / "lights").glob("*.py"),
             TRACER / "roots.py", TRACER / "polysolve.py"]
    return sorted(files, key=lambda p: p.relative_to(TRACER).as_posix())


@functools.lru_cache(maxsize=None)
def source_hash() -> str:
    digest = hashlib.sha1()
    for path in sources():
        digest.update(path.relative_to(TRACER).as_posix().encode() + b"\0" + path.read_bytes())
    return digest.hexdigest()[:12]


def module_name() -> str:
    """The extension's name: ``_kernels_`` and the first hex digits of the hash of its sources."""
    return f"_kernels_{source_hash()}"


def load():
    """The compiled kernels for the stages that still have a numpy twin (the flat table's hierarchy
    walk, whole ray trees): None with ``POVC_KERNELS=numpy``, which runs those stages in numpy (the
    primitives, the height field's walk, noise, colour maps and the isosurface search's
    bookkeeping always run compiled)."""
    if os.environ.get("POVC_KERNELS", "").lower() in ("numpy", "off", "0"):
        return None
    return get()


@functools.lru_cache(maxsize=None)
def get():
    """The compiled kernels: the extension, or the same kernels compiled just in time."""
    if os.environ.get("POVC_KERNELS", "").lower() == "jit":
        return just_in_time()
    try:
        return importlib.import_module(f"{__name__}.{module_name()}")
    except ImportError:
        print(f"povc: warning: the compiled kernels are not built for this source ({module_name()}); "
              f"run `{BUILD_COMMAND}`. Compiling them just in time meanwhile "
              f"(minutes on the first run, cached in {cache_dir() / 'numba'}).", file=sys.stderr)
        return just_in_time()


def just_in_time():
    """The exported kernels compiled by numba's JIT, cached on disk under the sources' hash."""
    # imported here alone: it imports numba and the kernel sources (half a second), which a
    # process with the extension never needs
    from .jitted import compile_kernels
    return compile_kernels(source_hash())


def whole_paths() -> bool:
    """Whether scenes the kernel can trace whole are traced so (not with ``POVC_KERNELS=hits``)."""
    return os.environ.get("POVC_KERNELS", "").lower() != "hits"
