"""parametric { ... } to ``tracer.shapes.Parametric``: the compiler's rules for it.

As POV-Ray's parser reads it (parse.cpp's Parse_Parametric): three functions of
u and v (x, y and z of the surface; u is the functions' x, v their y), the
corners <u1, v1>, <u2, v2> of the (u, v) rectangle, then in any order
``contained_by { box | sphere }`` (default box { -1, 1 }), ``accuracy``
(0.001), ``max_gradient`` (1) and ``precompute depth, x, y, z`` (any of
the three axes, in that order; depth 1 to 20), and the object's modifiers.
``inverse`` changes nothing, as in POV-Ray: the surface has no inside.
"""
from __future__ import annotations

from tracer.parametric_table import kernel_table, programs
from tracer.shapes.parametric import Parametric

from ..functions import float_function
from ..values import to_vector
from .isosurface import IsoItem

MAX_PRECOMPUTE_DEPTH = 20


class ParamItem(dict):
    """Parametric constructor arguments set by one item (precompute)."""


class ParametricRules:
    def parametric(self, c):
        keyword = c[0]
        functions = []
        for i in (1, 2, 3):
            fn = self.convert(i, c[i].data, float_function)
            if len(fn.params) != 3:
                self.fail(i, f"a parametric needs functions of (u, v) written as functions of (x, y, z), but "
                             f"'{fn.name}' takes {len(fn.params)} parameter{'s' if len(fn.params) != 1 else ''}")
            functions.append(fn)
        low = self.convert(4, c[4], to_vector, 2, "a 2-vector <u, v>")
        high = self.convert(5, c[5], to_vector, 2, "a 2-vector <u, v>")
        settings, mods = {}, []
        for i, part in enumerate(c[6:], 6):
            if isinstance(part, (IsoItem, ParamItem)):
                settings.update(part)
            else:
                mods.append((i, part))
        if settings.get("accuracy", 1.0) <= 0:
            self.fail(0, "a parametric's accuracy must be positive")
        if settings.get("max_gradient", 1.0) <= 0:
            self.fail(0, "a parametric's max_gradient must be positive")
        node = Parametric(functions, tuple(low), tuple(high), table=kernel_table, origin=self.origin(keyword),
                          **settings)
        if programs(node, 2) is None:
            self.fail(1, "a parametric whose functions evaluate a pigment or pattern is not supported yet "
                         "(povc's function machine cannot run them)")
        for i, mod in mods:
            self.apply_mods(node, [mod], i)
        node.inverse = False            # POV-Ray's parametric ignores inverse (it has no inside)
        return node

    def param_precompute(self, c):
        depth = self.num(c, 0, "a float depth")
        if not 1 <= int(depth) <= MAX_PRECOMPUTE_DEPTH:
            self.fail(0, f"Precompute: invalid depth (POV-Ray takes 1 to {MAX_PRECOMPUTE_DEPTH})")
        axes = "".join(c[1:])
        if axes not in ("x", "y", "z", "xy", "xz", "yz", "xyz", ""):
            self.fail(1, "precompute names its axes in the order x, y, z, each once")
        return ParamItem(precompute=(int(depth), axes) if axes else None)

    def param_axis(self, c):
        return str(c[0])

