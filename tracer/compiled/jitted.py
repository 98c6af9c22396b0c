"""The kernels compiled by numba's just-in-time compiler, for when the extension is missing.

The same ``@kernel`` functions the extension is built from (``jit.compile_marked``), and
the exports njit-ed with numba's on-disk cache in ``~/.cache/povc/numba/<hash of the
sources>`` (numba's own invalidation does not follow inlined callees across files, so the
cache is keyed by every source instead).  Importing this module imports numba and the
kernel sources; ``tracer.compiled`` does so only when it needs them.
"""
import os
from types import SimpleNamespace

from numba import config, njit

from . import jit, kernels
from .cache import cache_dir


def compile_kernels(source_hash: str) -> SimpleNamespace:
    """The exported kernels, each compiled on its first call (or loaded from the cache)."""
    os.environ.setdefault("NUMBA_CACHE_DIR", str(cache_dir() / "numba" / source_hash))
    config.CACHE_DIR = os.environ["NUMBA_CACHE_DIR"]
    jit.compile_marked(cache=True)
    return SimpleNamespace(**{name: njit(error_model="numpy", cache=True, nogil=True)(f)
                              for name, f in kernels.EXPORTS.items()})
