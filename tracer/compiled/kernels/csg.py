"""CSG programs on interval lists: a leaf pushes a primitive's crossings, an operator merges the two lists on top."""

from ..layout import BOUND, CLIP, INF, INTERSECTION, INVERT, ISOSURFACE, LEAF, PARAMETRIC, UNION
from ..jit import kernel
from ...shapes.base import GHOST
from .primitives import all_crossings
from .rows import iso_crossings, parametric_crossings


@kernel(inline=True)
def _inside(op, a, b):
    if op == UNION:
        return a or b
    if op == INTERSECTION:
        return a and b
    return a and not b


@kernel(inline=True)
def _combine(op, tol, st, sp, spart, sn, sstart, x, y, tt, tp, tpart):
    """List ``x`` := op(list x, list y) on the stack (tracer/intervals.py's ``combine``)."""
    i, j, m = 0, 0, 0
    in_a, in_b = sstart[x], sstart[y]
    before = _inside(op, in_a, in_b)
    start = before
    while i < sn[x] or j < sn[y]:
        if j >= sn[y] or (i < sn[x] and st[x, i] <= st[y, j]):
            t, p, part = st[x, i], sp[x, i], spart[x, i]
            in_a = not in_a
            i += 1
        else:
            t, p, part = st[y, j], sp[y, j], spart[y, j]
            in_b = not in_b
            j += 1
        state = _inside(op, in_a, in_b)
        if state != before:
            tt[m], tp[m], tpart[m] = t, p, part
            m += 1
        before = state
    # slivers: two consecutive crossings closer than the tolerance cancel (greedily), not the two
    # equal ones of a leaf (a surface without volume, entering and leaving at once)
    n = 0
    k = 0
    while k < m:
        if tol > 0 and k + 1 < m and tt[k + 1] - tt[k] < tol and not (tt[k + 1] == tt[k] and tp[k + 1] == tp[k]):
            k += 2
            continue
        st[x, n], sp[x, n], spart[x, n] = tt[k], tp[k], tpart[k]
        n += 1
        k += 1
    sn[x] = n
    sstart[x] = start


@kernel(inline=True)
def _clip(st, sp, spart, sn, sstart, x, y):
    """List ``x`` := its crossings inside the solid of list ``y`` (tracer/clip.py), no surfaces added."""
    inside, j, m = sstart[y], 0, 0
    for i in range(sn[x]):
        t = st[x, i]
        while j < sn[y] and st[y, j] < t:
            inside = not inside
            j += 1
        if inside:
            st[x, m], sp[x, m], spart[x, m] = t, sp[x, i], spart[x, i]
            m += 1
    sn[x] = m


@kernel(inline=True)
def _bound(st, sn, sstart, x, y):
    """List ``x`` := itself if the ray meets the solid of list ``y`` at t > 0 (starts inside it or
    crosses it ahead: tracer/clip.py's ``meets_in_front``), else empty."""
    inside = sstart[y]
    for j in range(sn[y]):
        if st[y, j] > 0.0:
            return
        inside = not inside
    if not inside:
        sn[x] = 0
        sstart[x] = False


@kernel
def csg(kind, inv, par, first, count, prog_op, prog_arg, prog_tol, ox, oy, oz, dx, dy, dz,
         tmin, tmax, st, sp, spart, sn, sstart, tt, tp, tpart, scratch_t, scratch_part, functions):
    """First crossing in (tmin, tmax) of a CSG program's result: (t, leaf primitive, part)."""
    top = 0
    for pc in range(first, first + count):
        op = prog_op[pc]
        if op == LEAF:
            leaf = prog_arg[pc]
            if kind[leaf] == ISOSURFACE:
                n, start = iso_crossings(kind, inv, par, leaf, ox, oy, oz, dx, dy, dz, scratch_t, scratch_part,
                                          functions)
            elif kind[leaf] == PARAMETRIC:
                n, start = parametric_crossings(inv, par, leaf, ox, oy, oz, dx, dy, dz, scratch_t, scratch_part,
                                                functions)
            else:
                n, start = all_crossings(kind, inv, par, leaf, ox, oy, oz, dx, dy, dz, scratch_t, scratch_part)
            for k in range(n):
                st[top, k], sp[top, k], spart[top, k] = scratch_t[k], leaf, scratch_part[k]
            sn[top] = n
            sstart[top] = start
            top += 1
        elif op == INVERT:
            sstart[top - 1] = not sstart[top - 1]
        elif op == CLIP:
            _clip(st, sp, spart, sn, sstart, top - 2, top - 1)
            top -= 1
        elif op == BOUND:
            _bound(st, sn, sstart, top - 2, top - 1)
            top -= 1
        else:
            _combine(op, prog_tol[pc], st, sp, spart, sn, sstart, top - 2, top - 1, tt, tp, tpart)
            top -= 1
    for k in range(sn[0]):
        t = st[0, k]
        if t > tmin and t < tmax and spart[0, k] != GHOST:
            return t, sp[0, k], spart[0, k]
    return INF, -1, 0
