"""Tables handed to the kernels, declared by their fields' names (``layout.py`` and ``tracer/lights``)."""
from collections import namedtuple

import numpy as np


def fields(table: str, *names, start: int = 0):
    """The columns of a table's row, by name (a name ``x:n`` takes n columns), and its WIDTH (the
    column after its last: a block of fields declared from ``start`` ends there).

    A named tuple, so that the kernels read ``FOG.TYPE`` as a constant too."""
    columns, k = [], start
    for name in names:
        name, _, width = name.partition(":")
        columns.append((name, k))
        k += int(width or 1)
    columns.append(("WIDTH", k))
    return namedtuple(table, [n for n, _ in columns])(*[c for _, c in columns])


def table_row(fields, **values) -> np.ndarray:
    """One row of a table, every field given by name (a vector fills its columns in order)."""
    names = fields._fields[:-1]
    if set(values) != set(names):
        raise ValueError(f"{type(fields).__name__}: fields {sorted(set(names) ^ set(values))} missing or unknown")
    row = np.zeros(fields.WIDTH)
    for k, name in enumerate(names):
        end = fields[k + 1]
        row[fields[k]:end] = values[name]
    return row
