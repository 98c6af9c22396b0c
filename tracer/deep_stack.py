"""Deep recursive work: a thread with a large stack and a raised recursion limit.

The parser recurses with the scene's macros and braces, the renderer's walks
(CSG intervals, the flat table, bounds) with the nesting of its objects.  Both
run in such a thread, so that a scene nested as deep as Max_Nesting lets it
reaches the end of its walks instead of Python's default recursion limit.
"""
from __future__ import annotations

import sys
import threading

STACK_BYTES = 1024 * 1024 * 1024    # reserved, not committed: pages are touched only as used
# The deepest object nesting the renderer walks: 20,000 levels of unions overflowed a 512 MB stack
# (about 26 kB a level), 12,000 did not; the loader refuses deeper scenes at their place
MAX_OBJECT_DEPTH = 10000
# Python frames the renderer's walks use per level of object nesting, with room to spare
FRAMES_PER_LEVEL = 12
# the frames a render needs besides its objects' nesting
BASE_FRAMES = 20000


def object_depth(objects) -> int:
    """The deepest nesting of the object trees ``objects`` (a primitive alone is 1), walked
    without recursion; a node shared by several parents (a declared object placed again) is
    measured once."""
    depth = {}                      # id(node) -> its subtree's depth
    for root in objects:
        stack = [(root, False)]
        while stack:
            node, children_done = stack.pop()
            if id(node) in depth:
                continue
            children = list(node.children())
            if children_done or not children:
                depth[id(node)] = 1 + max((depth[id(c)] for c in children), default=0)
                continue
            stack.append((node, True))
            stack.extend((c, False) for c in children if id(c) not in depth)
    return max((depth[id(o)] for o in objects), default=0)


def frames_for(depth: int) -> int:
    """The recursion limit a render of objects nested ``depth`` deep needs."""
    return BASE_FRAMES + FRAMES_PER_LEVEL * depth


def call_deep(fn, frames: int, name: str = "povc-deep"):
    """``fn()`` in a thread with a STACK_BYTES stack and a recursion limit of at least
    ``frames``; its result, or its exception raised here."""
    result, error = [], []

    def target():
        old = sys.getrecursionlimit()
        sys.setrecursionlimit(max(old, frames))
        try:
            result.append(fn())
        except BaseException as e:          # handed back to the caller's thread
            error.append(e)
        finally:
            sys.setrecursionlimit(old)

    old_size = threading.stack_size()
    try:
        threading.stack_size(STACK_BYTES)
        thread = threading.Thread(target=target, name=name, daemon=True)
    finally:
        threading.stack_size(old_size)
    thread.start()
    thread.join()
    if error:
        raise error[0]
    return result[0]
