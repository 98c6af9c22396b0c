"""Affine transforms as 4x4 matrices, with their inverses kept alongside.

A node's ``transform`` maps its own (object) space to its parent's space.
Rays are carried into object space by the inverse; normals come back by
the inverse transpose.  Directions are never renormalised, so the ray
parameter ``t`` means the same point in every space.
"""
from __future__ import annotations

import numpy as np


class SingularTransformError(ValueError):
    """A transform that cannot be inverted (a zero scale, a degenerate matrix)."""


_EYE4 = np.eye(4)       # copied, never written


class Transform:
    __slots__ = ("matrix", "inverse")
    general = False         # a ``matrix`` or ``transform { }`` (sdl's GeneralTransform): see makes_ellipsoid

    def __init__(self, matrix=None, inverse=None):
        m = np.eye(4) if matrix is None else np.asarray(matrix, dtype=np.float64)
        if inverse is None:
            det = np.linalg.det(m[:3, :3])
            scale = max(np.abs(m[:3, :3]).max(), 1e-300) ** 3
            if not np.isfinite(det) or abs(det) <= 1e-14 * scale:
                raise SingularTransformError("transform is singular (zero scale or degenerate matrix)")
            inverse = np.linalg.inv(m)
        self.matrix = m
        self.inverse = np.asarray(inverse, dtype=np.float64)

    # -- constructors -------------------------------------------------------
    @classmethod
    def identity(cls) -> "Transform":
        return cls(np.eye(4), np.eye(4))

    @classmethod
    def translate(cls, v) -> "Transform":
        v = np.asarray(v, dtype=np.float64)
        m, i = _EYE4.copy(), _EYE4.copy()
        m[:3, 3] = v
        i[:3, 3] = -v
        return cls(m, i)

    @classmethod
    def scale(cls, v) -> "Transform":
        if type(v) is float:
            v = np.array((v, v, v))
        else:
            v = np.asarray(v, dtype=np.float64)
            if v.shape != (3,):
                v = np.broadcast_to(v, (3,))
        if 0.0 in v.tolist():
            raise SingularTransformError("scale by zero")
        m, i = np.zeros((4, 4)), np.zeros((4, 4))
        diagonal, inverse_diagonal = m.reshape(16), i.reshape(16)     # views: entries 0, 5, 10, 15
        diagonal[0:11:5] = v
        inverse_diagonal[0:11:5] = 1.0 / v
        diagonal[15] = inverse_diagonal[15] = 1.0
        return cls(m, i)

    @classmethod
    def rotate(cls, degrees) -> "Transform":
        """POV-Ray's rotate <a,b,c>: about x by a, then y by b, then z by c (left-handed)."""
        ax, ay, az = np.radians(np.broadcast_to(np.asarray(degrees, dtype=np.float64), (3,)))
        def rx(a):
            c, s = np.cos(a), np.sin(a)
            return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
        def ry(a):
            c, s = np.cos(a), np.sin(a)
            return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])
        def rz(a):
            c, s = np.cos(a), np.sin(a)
            return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
        r = rz(az) @ ry(ay) @ rx(ax)
        m = np.eye(4); m[:3, :3] = r
        i = np.eye(4); i[:3, :3] = r.T
        return cls(m, i)

    @classmethod
    def from_pov_matrix(cls, values) -> "Transform":
        """POV-Ray's ``matrix <v00..v32>``: 12 numbers, rows of a row-vector matrix; its inverse
        POV-Ray's, by cofactors (:func:`cofactor_inverse`), so printed normals agree to the bit."""
        v = np.asarray(values, dtype=np.float64).reshape(4, 3)
        m = np.eye(4)
        m[:3, :3] = v[:3].T
        m[:3, 3] = v[3]
        cls(m)                                  # SingularTransformError where it cannot be inverted
        return cls(m, np.array(cofactor_inverse(m.T.tolist())).T)

    # -- algebra --------------------------------------------------------------
    def then(self, other: "Transform") -> "Transform":
        """This transform followed by ``other``."""
        return Transform(other.matrix @ self.matrix, self.inverse @ other.inverse)

    def inverted(self) -> "Transform":
        return Transform(self.inverse, self.matrix)

    @property
    def is_identity(self) -> bool:
        return bool(np.array_equal(self.matrix, np.eye(4)))

    # -- application (arrays of shape (..., 3)) --------------------------------
    def point(self, p):
        m = self.matrix
        return p @ m[:3, :3].T + m[:3, 3]

    def vector(self, v):
        return v @ self.matrix[:3, :3].T

    def inverse_point(self, p):
        i = self.inverse
        return p @ i[:3, :3].T + i[:3, 3]

    def inverse_vector(self, v):
        return v @ self.inverse[:3, :3].T

    def normal(self, n):
        """Object-space normal to parent space: the inverse transpose (not renormalised)."""
        return n @ self.inverse[:3, :3]

    def __repr__(self):
        return f"Transform({self.matrix.tolist()})"


IDENTITY = Transform.identity()


def _minor(m, rows, cols) -> float:
    """The 3x3 determinant of ``m``'s ``rows`` x ``cols``, its six products summed in the order
    POV-Ray's MInvers sums them (diagonals down, then up from the last row)."""
    (a, b, c), (p, q, r) = (m[k] for k in rows), cols
    return (a[p] * b[q] * c[r] + a[q] * b[r] * c[p] + a[r] * b[p] * c[q]
            - c[p] * b[q] * a[r] - c[q] * b[r] * a[p] - c[r] * b[p] * a[q])


def cofactor_inverse(m) -> list:
    """The inverse of the 4x4 row-vector matrix ``m`` (lists) as POV-Ray's MInvers computes it:
    cofactors over the determinant expanded along the first row, each signed before dividing."""
    others = [tuple(k for k in range(4) if k != i) for i in range(4)]
    d = [[_minor(m, others[i], others[j]) for j in range(4)] for i in range(4)]
    det = m[0][0] * d[0][0] - m[0][1] * d[0][1] + m[0][2] * d[0][2] - m[0][3] * d[0][3]
    if det == 0.0:
        raise SingularTransformError("Singular matrix in MInvers.")
    return [[(d[j][i] if (i + j) % 2 == 0 else -d[j][i]) / det for j in range(4)] for i in range(4)]


def makes_ellipsoid(t: Transform) -> bool:
    """Whether POV-Ray turns a sphere transformed by ``t`` into an ellipsoid: a ``matrix`` or a
    ``transform { }``, or a scale that is not the same on every axis (moves, rotations and uniform
    scales keep it a sphere)."""
    if t.general:
        return True
    linear = t.matrix[:3, :3]
    gram = linear @ linear.T
    return not np.allclose(gram, gram[0, 0] * np.eye(3), rtol=0.0, atol=1e-12 * abs(gram[0, 0]))
