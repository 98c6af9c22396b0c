"""Keep freed memory in the process, so big temporary arrays cost no page faults.

A render allocates and frees arrays of a few megabytes per tile.  glibc's
malloc hands blocks that big straight back to the system when freed, and
every new one is then faulted in and zeroed page by page again: a cold
render spent about as long on that as on tracing.  Raising the thresholds
for mapping and trimming keeps those blocks in the heap for reuse.  One
arena for every thread: a render's worker thread reuses the blocks the main
thread freed, instead of faulting in an arena of its own.

Preparing a scene makes many small objects and few cycles, with the whole
scene alive: Python's garbage collector would walk every object of the scene
at each of its older sweeps (a third of the preparation of 10,000 spheres).
``fewer_collections`` holds the collector off meanwhile.
"""
from __future__ import annotations

import contextlib
import ctypes
import functools
import gc

# mallopt's parameters (malloc.h)
M_TRIM_THRESHOLD, M_MMAP_THRESHOLD, M_ARENA_MAX = -1, -3, -8
# The most glibc accepts for the mapping threshold on 64-bit systems.
MMAP_THRESHOLD = 32 << 20
TRIM_THRESHOLD = 256 << 20


@functools.lru_cache(maxsize=None)
def keep_freed_memory() -> bool:
    """Tell glibc's malloc to keep big freed blocks; False where there is no glibc."""
    try:
        libc = ctypes.CDLL(None)          # the process itself: libc is loaded already
        mallopt = libc.mallopt
    except (OSError, AttributeError):
        return False
    return (bool(mallopt(M_MMAP_THRESHOLD, MMAP_THRESHOLD)) and bool(mallopt(M_TRIM_THRESHOLD, TRIM_THRESHOLD))
            and bool(mallopt(M_ARENA_MAX, 1)))


@contextlib.contextmanager
def fewer_collections():
    """Within: no garbage collection.  After: what was made meanwhile joins the oldest generation
    without a sweep (``gc.freeze`` then ``gc.unfreeze`` move objects, they do not look at them), and
    the collector is on again if it was.  (Where the caller had frozen objects already, what was made
    is left young: unfreezing would thaw the caller's too.)"""
    enabled = gc.isenabled()
    frozen_before = gc.get_freeze_count() > 0
    gc.disable()
    try:
        yield
    finally:
        if not frozen_before:
            gc.freeze()
            gc.unfreeze()
        if enabled:
            gc.enable()
