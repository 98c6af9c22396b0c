"""A parametric surface's numbers as the kernels read them: its record and its functions' programs.

``kernel_table`` builds, once per noise generator, a table of the one surface
(a ``par`` row pointing at its record's overflow rows, the three programs
end to end, their constants) with its precompute tables filled by the
kernels; the numpy path traces that table, and the flat table copies the
record into its own ``par`` and the programs after the isosurfaces'
(``place_programs``).
"""
from __future__ import annotations

import numpy as np

from . import compiled, noise
from .compiled.layout import PARAMETERS, PARAMETRIC_RECORD as REC
from .functions.program import OP, program
from .shapes.base import MORE

AXES = "xyz"


def programs(shape, generator):
    """The surface's three functions' stack-machine programs, or None if one needs numpy."""
    progs = [program(f, generator) for f in shape.functions]
    return None if any(p is None for p in progs) else progs


def _joined(progs, constants_before=0):
    """Programs end to end: (code, constants), each constant's index moved to where it lands."""
    code, constants = [], []
    for p in progs:
        c = p.code.copy()
        c[c[:, 0] == OP["CONST"], 1] += constants_before + sum(len(k) for k in constants)
        code.append(c)
        constants.append(p.constants)
    return code, constants


def _record(shape, lengths):
    depth, axes = shape.precompute if shape.precompute else (0, "")
    sectors = 1 << int(depth) if axes else 0
    starts, at = [], REC.WIDTH
    for a in AXES:
        starts.append(at if a in axes else -1)
        at += 2 * sectors if a in axes else 0
    fields = dict(SPHERE_CONTAINER=float(shape.container == "sphere"), LO=shape.lo, HI=shape.hi,
                  CENTER=shape.center, RADIUS=shape.radius, U_MIN=shape.u_range[0], V_MIN=shape.v_range[0],
                  U_MAX=shape.u_range[1], V_MAX=shape.v_range[1], ACCURACY=shape.accuracy,
                  MAX_GRADIENT=shape.max_gradient, FIRST=np.cumsum([0, *lengths[:2]]), LENGTH=lengths,
                  PRECOMPUTED=starts, SECTORS=sectors)
    record = np.zeros(at)
    for k, name in enumerate(REC._fields[:-1]):
        record[REC[k]:REC[k + 1]] = fields[name]
    return record


def kernel_table(shape):
    """(par, code, constants) of ``shape`` alone for the scene's noise generator (cached on it)."""
    generator = noise.settings.generator
    cache = shape.__dict__.setdefault("_kernel_tables", {})
    if generator not in cache:
        progs = programs(shape, generator)
        if progs is None:
            raise ValueError("a parametric surface's functions must compile for povc's function machine")
        code, constants = _joined(progs)
        record = _record(shape, [len(c) for c in code])
        par = np.zeros((1 + -(-len(record) // PARAMETERS), PARAMETERS))
        par[0, MORE] = 1
        par[1:].reshape(-1)[:len(record)] = record
        code = np.ascontiguousarray(np.concatenate(code))
        constants = np.ascontiguousarray(np.concatenate(constants))
        if shape.precompute:
            values, hashes = noise.tables()
            compiled.get().parametric_precompute(par, code, constants, values, hashes)
        cache[generator] = (par, code, constants)
    return cache[generator]


def place_programs(par, rows, parametric_rows, code, constants):
    """Append the programs of the flat table's parametric rows to ``code`` and ``constants`` (lists
    of arrays, the isosurfaces' already there) and point each record's FIRST at them, once per
    record (placements of one surface share theirs)."""
    done = set()
    for i in parametric_rows:
        first_row = int(par[i, MORE])
        if first_row in done:
            continue
        done.add(first_row)
        progs = programs(rows[i].shape, noise.settings.generator)
        start = sum(len(k) for k in code)
        more_code, more_constants = _joined(progs, sum(len(k) for k in constants))
        for k in range(3):
            at = REC.FIRST + k
            par[first_row + at // PARAMETERS, at % PARAMETERS] += start
        code.extend(more_code)
        constants.extend(more_constants)
