"""translate, rotate, scale, matrix and ``transform { ... }`` to ``tracer.Transform``."""
from __future__ import annotations

from tracer import IDENTITY, Transform

from ..checks import warn_at
from .pov_transforms import (PovTransform, block_rows, matrix_rows, rotation_rows, scaling_rows,
                             translation_rows)


class GeneralTransform(PovTransform):
    """A ``matrix`` or ``transform { }``: POV-Ray applies it to a sphere as to an ellipsoid
    (sdl/compiler/negative_radius.py), where a move, a rotation or a uniform scale keeps it round."""
    __slots__ = ()
    general = True


class Inverse:
    """``inverse`` inside ``transform { ... }``: the transform so far is inverted."""


INVERSE = Inverse()
# POV-Ray's EPSILON: a matrix column whose entries are all smaller scales by zero
MATRIX_EPSILON = 1e-10


class TransformRules:
    """The transformation rules."""

    def translate(self, c):
        v = self.vec3(c, 0)
        return PovTransform.keeping(Transform.translate(v), translation_rows, v)

    def rotate(self, c):
        v = self.vec3(c, 0)
        return PovTransform.keeping(Transform.rotate(v), rotation_rows, v)

    def scale(self, c):
        """As POV-Ray: a component of 0 is changed to 1, with POV-Ray's warning."""
        factors = self.vec3(c, 0).copy()
        for axis, name in enumerate("XYZ"):
            if factors[axis] == 0.0:
                warn_at(self.token(0), f"Illegal Value: Scale {name} by 0.0. Changed to 1.0.")
                factors[axis] = 1.0
        return PovTransform.keeping(Transform.scale(factors), scaling_rows, factors)

    def matrix(self, c):
        """As POV-Ray: a column of the 3x3 part that is all (nearly) 0 gets a 1 on the diagonal,
        with POV-Ray's warning."""
        if len(c) != 12:
            self.fail(0, f"matrix needs 12 numbers, found {len(c)}")
        values = [self.num(c, i) for i in range(12)]
        for column in range(3):
            if all(abs(values[3 * row + column]) < MATRIX_EPSILON for row in range(3)):
                warn_at(self.token(0), "Illegal matrix column: Scale by 0.0. Changed to 1.0.")
                values[4 * column] = 1.0
        t = Transform.from_pov_matrix(values)
        return GeneralTransform.keeping(t, matrix_rows, (values, t))

    def transform_ref(self, c):
        return c[0].data

    def transform_inverse(self, c):
        return INVERSE

    def transform_block(self, c):
        result, inverse = IDENTITY, False
        items = []
        for item in c:
            if item is INVERSE:
                inverse = not inverse
            else:
                result = result.then(item)
                items.append(item)
        if inverse:
            result = result.inverted()
        return GeneralTransform.keeping(result, block_rows, (items, inverse))
