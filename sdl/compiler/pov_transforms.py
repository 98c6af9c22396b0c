"""Transform statements as POV-Ray holds them: a (matrix, inverse) pair of 4x4 row-vector
matrices built the way its parser builds each one (rotate about x, then y, then z, each
composed by a full 4x4 product; a scale's inverse by reciprocals; a translate's by negation).

Only trace()'s normal on a cone or cylinder needs them (sdl/compiler/cone_frames.py): POV-Ray
composes each statement into the cone's own frame, and the products' rounding and signed zeros
reach the printed normal.  ``PovTransform`` is a ``tracer.Transform`` that keeps how to build its pair.
"""
from __future__ import annotations

import math

import numpy as np

from tracer import Transform


class PovTransform(Transform):
    """A tracer transform that also keeps how to build POV-Ray's own (matrix, inverse) rows:
    ``source`` is (a function, its argument), called only when trace() needs them."""
    __slots__ = ("source",)

    @classmethod
    def keeping(cls, transform: Transform, build, argument) -> "PovTransform":
        out = cls(transform.matrix, transform.inverse)
        out.source = (build, argument)
        return out


def identity():
    return [[1.0 if i == j else 0.0 for j in range(4)] for i in range(4)]


def times(a, b):
    """The 4x4 product a * b, each element summed in POV-Ray's order."""
    return [[a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j] + a[i][3] * b[3][j]
             for j in range(4)] for i in range(4)]


def compose(rows, then):
    """POV-Ray's Compose_Transforms: ``then``'s matrix after, its inverse before."""
    return times(rows[0], then[0]), times(then[1], rows[1])


def transposed(m):
    return [list(row) for row in zip(*m)]


def translation_rows(v):
    matrix, inverse = identity(), identity()
    matrix[3][:3] = [float(x) for x in v]
    inverse[3][:3] = [-float(x) for x in v]
    return matrix, inverse


def scaling_rows(v):
    matrix, inverse = identity(), identity()
    for k in range(3):
        matrix[k][k], inverse[k][k] = float(v[k]), 1.0 / float(v[k])
    return matrix, inverse


def rotation_rows(degrees):
    """rotate <a, b, c>: x, then y, then z, each by a 4x4 product (the inverse, transposed ones)."""
    angles = [float(a) * (math.pi / 180.0) for a in degrees]
    cos, sin = [math.cos(a) for a in angles], [math.sin(a) for a in angles]
    matrix = identity()
    matrix[1][1] = matrix[2][2] = cos[0]
    matrix[1][2], matrix[2][1] = sin[0], 0.0 - sin[0]
    inverse = transposed(matrix)
    for axis, (i, j) in ((1, (0, 2)), (2, (0, 1))):
        about = identity()
        about[i][i] = about[j][j] = cos[axis]
        if axis == 1:                        # y: the sine's signs the other way round
            about[i][j], about[j][i] = 0.0 - sin[axis], sin[axis]
        else:
            about[i][j], about[j][i] = sin[axis], 0.0 - sin[axis]
        matrix = times(matrix, about)
        inverse = times(transposed(about), inverse)
    return matrix, inverse


def rows_of(transform: Transform):
    """POV-Ray's pair for a transform statement: kept where the compiler made it, else read from
    the tracer's matrices (exact for moves and scales)."""
    source = getattr(transform, "source", None)
    if source is not None:
        build, argument = source
        return build(argument)
    return (np.asarray(transform.matrix).T.tolist(), np.asarray(transform.inverse).T.tolist())


def matrix_rows(argument):
    """``matrix <12 numbers>``: its rows as written; the inverse the tracer's, which is POV-Ray's
    cofactor inverse (``tracer.transform.cofactor_inverse``)."""
    values, transform = argument
    matrix = [list(values[3 * r:3 * r + 3]) + [0.0] for r in range(4)]
    matrix[3][3] = 1.0
    return matrix, np.asarray(transform.inverse).T.tolist()


def block_rows(argument):
    """``transform { ... }``: its statements composed in order; ``inverse`` swaps the pair."""
    items, inverse = argument
    rows = (identity(), identity())
    for item in items:
        rows = compose(rows, rows_of(item))
    return (rows[1], rows[0]) if inverse else rows
