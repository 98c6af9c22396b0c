"""Shapes, ``object { ... }`` and CSG to tracer nodes.

A shape rule reads its arguments and hands the rest to ``apply_mods``
(``modifiers.py``).  A new primitive is its grammar rule and one method
here named after it.
"""
from __future__ import annotations

from lark import Token

from tracer import IDENTITY, Node
from tracer.csg import Difference, Intersection, Merge, Union
from tracer.instance import Instance
from tracer.shapes import Box, Cone, Cylinder, Disc, Plane, Quadric, Sphere, Superellipsoid, Torus
from tracer.shapes.height_field import HeightField
from tracer.shapes.julia import JuliaFractal

from .. import values
from ..errors import SceneError
from ..light import Light
from ..values import to_vector


_CSG = {"union": Union, "intersection": Intersection, "difference": Difference, "merge": Merge}


class ObjectRules:
    """The rules of shapes, object and CSG."""

    def _shape(self, c, make, nargs, convs):
        keyword = c[0]
        args = [conv(self, c, i + 1) for i, conv in enumerate(convs)]
        node = make(*args, origin=self.origin(keyword))
        return self.apply_mods(node, c[1 + nargs:], 1 + nargs)

    _V = staticmethod(lambda self, c, i: self.vec3(c, i, "a vector"))
    _F = staticmethod(lambda self, c, i: self.num(c, i, "a float"))

    def sphere(self, c):
        return self._shape(c, Sphere, 2, [self._V, self._F])

    def box(self, c):
        return self._shape(c, Box, 2, [self._V, self._V])

    def plane(self, c):
        return self._shape(c, Plane, 2, [self._V, self._F])

    def cylinder(self, c):
        return self._shape(c, Cylinder, 3, [self._V, self._V, self._F])

    def cone(self, c):
        return self._shape(c, Cone, 4, [self._V, self._F, self._V, self._F])

    def disc(self, c):
        hole = 0.0 if c[4] is None else self.num(c, 4)
        node = Disc(self.vec3(c, 1), self.vec3(c, 2), self.num(c, 3), hole, origin=self.origin(c[0]))
        return self.apply_mods(node, c[5:], 5)

    def torus(self, c):
        return self._shape(c, Torus, 2, [self._F, self._F])

    def quadric(self, c):
        return self._shape(c, Quadric, 4, [self._V, self._V, self._V, self._F])

    def superellipsoid(self, c):
        exponents = lambda self, c, i: self.convert(i, c[i], to_vector, 2, "a 2-vector <e, n>")
        return self._shape(c, Superellipsoid, 1, [exponents])

    def object_ref(self, c):
        return self._instance(c[0].data, c[0])

    def _instance(self, target, token):
        if isinstance(target, Light):
            return target.transformed(IDENTITY)
        if not isinstance(target, Node):
            raise SceneError.at(token, f"expected an object but found {values.type_name(target)}")
        return Instance(target, origin=self.origin(token))

    def object_stmt(self, c):
        target = c[1]
        if isinstance(target, Token):
            target = self._instance(target.data, target)
        return self.apply_mods(target, c[2:], 2)

    def csg(self, c):
        kind = str(c[0])
        children, i = [], 1
        while i < len(c) and isinstance(c[i], (Node, Light)):
            if isinstance(c[i], Light):
                self.fail(i, f"a light_source inside {kind} is not supported yet")
            children.append(c[i])
            i += 1
        if kind != "union":
            for k, child in enumerate(children, 1):
                self._refuse_open_solids(child, k, f"inside {kind}")
        node = _CSG[kind](children, origin=self.origin(c[0]))
        return self.apply_mods(node, c[i:], i)

    def _refuse_open_solids(self, node, i, where):
        """Height fields and julia fractals report only their first crossing: not yet CSG-able."""
        stack = [node]
        while stack:
            n = stack.pop()
            if isinstance(n, (HeightField, JuliaFractal)):
                name = "height_field" if isinstance(n, HeightField) else "julia_fractal"
                self.fail(i, f"{name} {where} is not supported yet (povc finds only its first "
                             f"crossing, not its inside)")
            stack.extend(n.children())
