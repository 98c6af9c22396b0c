"""Shapes, ``object { ... }`` and CSG to tracer nodes.

A shape rule reads its arguments and hands the rest to ``apply_mods``
(``modifiers.py``).  A new primitive is its grammar rule and one method
here named after it.
"""
from __future__ import annotations

import sys

from lark import Token

from tracer import IDENTITY, Node, Transform
from tracer.csg import Difference, EmptySolid, Intersection, Merge, Union
from tracer.instance import Instance
from tracer.shapes import (BicubicPatch, Box, Cone, Cubic, Cylinder, Disc, Lathe, Ovus, Plane, Poly, Polygon,
                           Prism, Quadric, Quartic, Sor, Sphere, SphereSweep, Superellipsoid, Torus)
from tracer.polysolve import MAX_ORDER
from tracer.node import walk
from tracer.visibility import subtree_hidden_bits
from tracer.no_radiosity import refused_member
from tracer.blob_textures import TexturedBlob
from tracer.point_csg import POINT_TESTED_CSG, needs_point_tests
from tracer.shapes import polynomial
from tracer.shapes.lemon import Lemon
from tracer.shapes.blob import CYLINDER_COMPONENT, SPHERE_COMPONENT, Blob, BlobComponent

from .. import values
from ..errors import SceneError
from ..light import Light, LightUnion
from ..values import to_vector
from .cone_frames import remember as remember_cone
from .negative_radius import mark_sphere
from .radiosity import NO_RADIOSITY_MEMBER


class _Term:
    """One ``xyz(i, j, k): value`` of a polynomial { }: its powers and its coefficient."""
    __slots__ = ("powers", "value")

    def __init__(self, powers, value):
        self.powers, self.value = powers, value


class _Word(str):
    """A spline or sweep type word of prism, lathe: its name."""


class _SweepTolerance(float):
    """A sphere_sweep's ``tolerance``: its value."""


class _PatchSetting:
    """One setting of a bicubic_patch (type, u_steps, v_steps, flatness, accuracy, uv_vectors)."""
    __slots__ = ("name", "value")

    def __init__(self, name, value):
        self.name, self.value = name, value


def _warn(token, message):
    """A warning at the token's place, as POV-Ray gives it (the scene goes on)."""
    sys.stderr.write(f"{token.filename}:{token.line}:{token.column}: warning: {message}\n")


def _sphere(center, radius, origin):
    """A sphere node; of radius 0 an empty solid: POV-Ray's radius-0 sphere is never hit and
    holds no point (it parses it without a word), where a unit sphere scaled by 0 would be singular."""
    if radius == 0.0:
        return EmptySolid(center, origin=origin)
    return Sphere(center, radius, origin=origin)


def _drawn_components(components):
    """The blob components that can add to its field: POV-Ray's radius-0 component has an
    empty sphere of influence (it keeps it without a word; its coefficients divide by zero)."""
    return [part for part in components if part.radius2 != 0.0]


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

    negative_spheres = False        # whether the scene has one (sdl/compiler/negative_radius.py)

    def sphere(self, c):
        radius = self.num(c, 2, "a float")
        if radius < 0:
            # the sphere of radius |r|, drawn where POV-Ray's inside-out box lets it be seen
            self.negative_spheres = True
            node = mark_sphere(Sphere(self.vec3(c, 1, "a vector"), -radius, origin=self.origin(c[0])), self.token(2))
            return self.apply_mods(node, c[3:], 3)
        return self._shape(c, _sphere, 2, [self._V, self._F])

    def box(self, c):
        return self._shape(c, Box, 2, [self._V, self._V])

    def plane(self, c):
        return self._shape(c, Plane, 2, [self._V, self._F])

    def cylinder(self, c):
        def make(base, cap, radius, **kw):      # kept for trace()'s normal (cone_frames)
            return remember_cone(Cylinder(base, cap, radius, **kw), base, cap, radius, radius)
        return self._shape(c, make, 3, [self._V, self._V, self._F])

    def cone(self, c):
        def make(base, base_radius, cap, cap_radius, **kw):
            return remember_cone(Cone(base, base_radius, cap, cap_radius, **kw), base, cap, base_radius, cap_radius)
        return self._shape(c, make, 4, [self._V, self._F, self._V, self._F])

    def disc(self, c):
        hole = 0.0 if c[4] is None else self.num(c, 4)
        node = Disc(self.vec3(c, 1), self.vec3(c, 2), self.num(c, 3), hole, origin=self.origin(c[0]))
        return self.apply_mods(node, c[5:], 5)

    def torus(self, c):
        return self._shape(c, Torus, 2, [self._F, self._F])

    def ovus(self, c):
        """ovus { bottom_radius, top_radius }: a sphere (with POV-Ray's warning) when the top radius is
        at least twice the bottom one."""
        bottom, top = self.num(c, 1, "a float bottom radius"), self.num(c, 2, "a float top radius")
        if bottom < 0 or top < 0:
            self.fail(1, "Both Ovus radii must be positive")
        if not top < 2.0 * bottom:
            _warn(c[0], "Ovus second radius should be less than twice first radius; "
                        "substituting a sphere to ovus as it would be identical & simpler")
            node = _sphere((0.0, bottom, 0.0), top, origin=self.origin(c[0]))
        else:
            node = Ovus(bottom, top, origin=self.origin(c[0]))
        return self.apply_mods(node, c[3:], 3)

    def lemon(self, c):
        """lemon { <apex>, apex_radius, <base>, base_radius, inner_radius }: POV-Ray 3.8's checks, and its
        warning when the inner radius is raised to the smallest that reaches both rims."""
        apex, base = self.vec3(c, 1, "a vector apex"), self.vec3(c, 3, "a vector base")
        apex_radius, base_radius = self.num(c, 2, "a float apex radius"), self.num(c, 4, "a float base radius")
        inner = self.num(c, 5, "a float inner radius")
        try:
            node = Lemon(apex, apex_radius, base, base_radius, inner, origin=self.origin(c[0]))
        except ValueError as e:
            self.fail(5, str(e))
        if node.raised:
            _warn(c[0], f"Inner (last) radius of lemon is too small. Minimal would be "
                        f"{node.inner * node.length:g}. Value has been adjusted.")
        return self.apply_mods(node, c[6:], 6)

    def quadric(self, c):
        return self._shape(c, Quadric, 4, [self._V, self._V, self._V, self._F])

    def superellipsoid(self, c):
        exponents = lambda self, c, i: self.convert(i, c[i], to_vector, 2, "a 2-vector <e, n>")
        return self._shape(c, Superellipsoid, 1, [exponents])

    def _coefficients(self, c, i, order):
        """Child i as the term_count(order) coefficients of a polynomial surface."""
        count = polynomial.term_count(order)
        v = c[i]
        items = list(v) if isinstance(v, tuple) else None
        if items is None or len(items) != count:
            found = "a float" if isinstance(v, float) else f"{len(items)} values" if items else values.type_name(v)
            self.fail(i, f"a polynomial of order {order} needs <{count} coefficients>, found {found}")
        return items

    def _order(self, c, i):
        order = self.num(c, i, "the order of the polynomial")
        if order != int(order) or not 2 <= order <= MAX_ORDER:
            self.fail(i, f"the order of a poly must be a whole number from 2 to {MAX_ORDER}, not {order:g}")
        return int(order)

    def poly(self, c):
        order = self._order(c, 1)
        node = Poly(order, self._coefficients(c, 2, order), origin=self.origin(c[0]))
        return self.apply_mods(node, c[3:], 3)

    def cubic(self, c):
        node = Cubic(self._coefficients(c, 1, 3), origin=self.origin(c[0]))
        return self.apply_mods(node, c[2:], 2)

    def quartic(self, c):
        node = Quartic(self._coefficients(c, 1, 4), origin=self.origin(c[0]))
        return self.apply_mods(node, c[2:], 2)

    def polynomial(self, c):
        """polynomial { order, xyz(i, j, k): coefficient, ... }: the terms named by their powers."""
        order = self._order(c, 1)
        coefficients = [0.0] * polynomial.term_count(order)
        k = 2
        while k < len(c) and isinstance(c[k], _Term):
            (i, j, l), value = c[k].powers, c[k].value
            if min(i, j, l) < 0 or i + j + l > order:
                self.fail(k, f"xyz({i}, {j}, {l}) is not a term of a polynomial of order {order}")
            coefficients[polynomial.term_index(order, i, j, l)] = value
            k += 1
        node = Poly(order, coefficients, origin=self.origin(c[0]))
        return self.apply_mods(node, c[k:], k)

    # blob { ... }: its components (in the order written), its own items, then object modifiers
    def blob(self, c):
        components, threshold, mods = [], 1.0, []
        for i, item in enumerate(c[1:], 1):
            if isinstance(item, BlobComponent):
                components.append(item)
            elif isinstance(item, tuple) and item and item[0] == "threshold":
                threshold = item[1]
            elif isinstance(item, tuple) and item and item[0] == "hierarchy":
                pass                    # POV-Ray's bounding of the components: nothing visible
            elif item is not None:
                mods.append((i, item))
        if not components:
            self.fail(0, "a blob needs at least one component")
        drawn = _drawn_components(components)
        shape = TexturedBlob if any(getattr(part, "texture", None) is not None for part in drawn) else Blob
        node = shape(drawn, threshold, origin=self.origin(c[0])) if drawn else Union([], origin=self.origin(c[0]))
        return self.apply_mods_at(node, mods)

    def blob_threshold(self, c):
        return "threshold", self.num(c, 0, "a float threshold")

    def blob_hierarchy(self, c):
        return "hierarchy", None

    def blob_component(self, c):
        strength, radius = self.num(c, 0, "a float strength"), self.num(c, 1, "a float radius")
        return BlobComponent(SPHERE_COMPONENT, strength, radius, centre=self.vec3(c, 2))

    def blob_sphere(self, c):
        part = BlobComponent(SPHERE_COMPONENT, self.num(c, 3, "a float strength"), self.num(c, 2, "a float radius"),
                             centre=self.vec3(c, 1))
        return self._blob_component_mods(part, c, 4)

    def blob_cylinder(self, c):
        try:
            part = BlobComponent(CYLINDER_COMPONENT, self.num(c, 4, "a float strength"),
                                 self.num(c, 3, "a float radius"), base=self.vec3(c, 1), apex=self.vec3(c, 2))
        except ValueError as e:
            self.fail(0, str(e))
        return self._blob_component_mods(part, c, 5)

    def _blob_component_mods(self, part, c, first):
        """A component's transforms and textures (tracer/blob_textures.py): its texture, in the
        blob's space, moves with the transforms that follow it, as the component does."""
        holder = None           # a stand-in object that gathers the component's texture
        for i, mod in enumerate(c[first:], first):
            if isinstance(mod, Transform):
                part.transformed(mod.matrix)
                if holder is not None:
                    holder.transformed(mod)
                continue
            holder = holder or Node()
            self.apply_mods(holder, [mod], i)
        part.texture = None if holder is None else holder.texture
        return part

    def poly_term(self, c):
        powers = [self.num(c, n, "a power") for n in range(3)]
        if any(p != int(p) for p in powers):
            self.fail(0, "the powers of xyz( , , ) must be whole numbers")
        return _Term(tuple(int(p) for p in powers), self.num(c, 3, "a coefficient"))

    def spline_type(self, c):
        return _Word(c[0])

    sweep_type = spline_type

    def _numbers(self, c, i):
        """The index after the run of numbers and vectors from child i."""
        while i < len(c) and isinstance(c[i], (float, values.Vector)):
            i += 1
        return i

    def _points(self, c, first, count, what):
        """``count`` 2-d points from child ``first`` on (floats promoted to <f, f>, as POV-Ray does)."""
        end = self._numbers(c, first)
        if end - first != count:
            self.fail(first if end > first else first - 1,
                      f"{what} has {count} points but {end - first} are given")
        return [self.convert(k, c[k], to_vector, 2, "a 2-d point <x, y>") for k in range(first, end)], end

    def prism(self, c):
        """prism { [spline] [sweep] height1, height2, n, <points> ... }, as POV-Ray reads it."""
        spline, sweep, i = "linear_spline", "linear_sweep", 1
        while i < len(c) and isinstance(c[i], _Word):
            if c[i].endswith("_spline"):
                spline = str(c[i])
            else:
                sweep = str(c[i])
            i += 1
        if self._numbers(c, i) - i < 3:
            self.fail(i, "a prism needs height1, height2 and the number of points")
        h1, h2, count = (self.num(c, k) for k in (i, i + 1, i + 2))
        count = int(count)
        least = {"linear_spline": 3, "quadratic_spline": 5, "cubic_spline": 6}.get(spline)
        if least is not None and count < least:
            self.fail(i + 2, f"a prism with {spline} needs at least {least} points, not {count}")
        if spline == "bezier_spline" and (count % 4 != 0 or count == 0):
            self.fail(i + 2, "a prism with bezier_spline needs four points per segment")
        points, end = self._points(c, i + 3, count, "the prism")
        node = Prism(h1, h2, points, spline, sweep, origin=self.origin(c[0]))
        if node.status == "closed by povc":
            _warn(c[0], "linear prism not closed: closing it")
        elif node.status == "open":
            _warn(c[0], "prism not closed: ignoring it (as POV-Ray does)")
        return self.apply_mods(node, c[end:], end)

    def lathe(self, c):
        """lathe { [spline] n, <r, y> ... }, as POV-Ray reads it."""
        spline, i = "linear_spline", 2
        if c[1] is not None:
            spline = str(c[1])
        if self._numbers(c, i) == i:
            self.fail(i, "a lathe needs the number of points")
        count = int(self.num(c, i))
        least = {"linear_spline": 2, "quadratic_spline": 3, "cubic_spline": 4}.get(spline)
        if least is not None and count < least:
            self.fail(i, f"a lathe with {spline} needs at least {least} points, not {count}")
        if spline == "bezier_spline" and (count % 4 != 0 or count == 0):
            self.fail(i, "a lathe with bezier_spline needs four points per segment")
        points, end = self._points(c, i + 1, count, "the lathe")
        for k, (r, _) in enumerate(points):
            if 0 < k < count - 1 and r < 0:
                self.fail(i + 1 + k, "incorrect point in lathe: a radius below zero")
        node = Lathe(points, spline, origin=self.origin(c[0]))
        return self.apply_mods(node, c[end:], end)

    def sweep_spline(self, c):
        return _Word(c[0])

    def sweep_tolerance(self, c):
        return _SweepTolerance(self.num(c, 0, "a float tolerance"))

    def sphere_sweep(self, c):
        """sphere_sweep { spline n, <centre>, radius ... [tolerance t] }, as POV-Ray 3.7 reads it (its
        errors: no spline type, too few spheres for it); a negative radius is refused."""
        if c[1] is None:
            self.fail(2, "a sphere_sweep needs its spline type first: linear_spline, b_spline or cubic_spline")
        spline, least = str(c[1]), (2 if str(c[1]) == "linear_spline" else 4)
        count = int(self.num(c, 2, "the number of spheres"))
        if count < least:
            self.fail(2, f"a sphere_sweep with {spline} needs at least {least} spheres, not {count} "
                         "(POV-Ray: too few modeling spheres for interpolation type)")
        end = 3
        while end < len(c) and isinstance(c[end], (float, values.Vector)) and not isinstance(c[end], _SweepTolerance):
            end += 1
        if end - 3 != 2 * count:
            self.fail(end - 1 if end > 3 else 2, f"the sphere_sweep has {count} spheres but "
                                                 f"{(end - 3) / 2:g} are given (a centre and a radius each)")
        spheres = []
        for k in range(3, end, 2):
            centre, radius = self.vec3(c, k, "a vector centre"), self.num(c, k + 1, "a float radius")
            if radius < 0:
                self.fail(k + 1, f"povc does not support a sphere_sweep sphere of negative radius ({radius:g})")
            spheres.append((centre, radius))
        tolerance = None
        if end < len(c) and isinstance(c[end], _SweepTolerance):
            tolerance, end = float(c[end]), end + 1
        elif end < len(c) and c[end] is None:
            end += 1
        extra = {} if tolerance is None else {"tolerance": tolerance}
        node = SphereSweep(spline, spheres, origin=self.origin(c[0]), **extra)
        return self.apply_mods(node, c[end:], end)

    def sor(self, c):
        """sor { n, <r, y> ... }: at least four points, the radii not negative, the heights rising."""
        if self._numbers(c, 1) == 1:
            self.fail(1, "a sor needs the number of points")
        count = int(self.num(c, 1))
        if count < 4:
            self.fail(1, f"a surface of revolution needs at least four points, not {count}")
        points, end = self._points(c, 2, count, "the sor")
        for k, (r, y) in enumerate(points):
            if r < 0 or (1 < k < count - 1 and y <= points[k - 1][1]):
                self.fail(2 + k, "incorrect point in surface of revolution: radii must not be negative "
                                 "and heights must rise")
        node = Sor(points, origin=self.origin(c[0]))
        return self.apply_mods(node, c[end:], end)

    def polygon(self, c):
        """polygon { n, <points> }: at least three points, closed as POV-Ray closes them."""
        if self._numbers(c, 1) == 1:
            self.fail(1, "a polygon needs the number of its points")
        count = int(self.num(c, 1))
        if count < 3:
            self.fail(1, "a polygon needs at least three points")
        end = self._numbers(c, 2)
        if end - 2 != count:
            self.fail(2 if end > 2 else 1, f"the polygon has {count} points but {end - 2} are given")
        points = [self.vec3(c, k, "a point <x, y, z>") for k in range(2, end)]
        node = Polygon(points, origin=self.origin(c[0]))
        if node.closed_by_povc:
            _warn(c[0], "Polygon not closed. Closing it.")
        return self.apply_mods(node, c[end:], end)

    def object_ref(self, c):
        return self._instance(c[0].data, c[0])

    def _instance(self, target, token):
        if isinstance(target, (Light, LightUnion)):
            return target.transformed(IDENTITY)
        if not isinstance(target, Node):
            raise SceneError.at(token, f"expected an object but found {values.type_name(target)}")
        target = self.placed_light_groups(target, token)     # a group placed again: a copy
        return Instance(target, origin=self.origin(token))

    def built_object(self, c):
        """A CSG member built as it was read (sdl/statement_reader.py): its value as it is."""
        return c[0].data

    def object_stmt(self, c):
        target = c[1]
        if isinstance(target, Token):
            target = self._instance(target.data, target)
        return self.apply_mods(target, c[2:], 2)

    def csg(self, c):
        kind = str(c[0])
        members, lights, i = [], [], 1          # members: (index, object)
        while i < len(c) and isinstance(c[i], (Node, Light, LightUnion)):
            if isinstance(c[i], Node):
                members.append((i, c[i]))
            else:
                lights.extend(c[i].lights if isinstance(c[i], LightUnion) else [c[i]])
                # POV-Ray's CSG passes over a light; its looks_like is an object of the union
                for light in lights:
                    if light.looks_like is not None and kind != "union":
                        self.fail(i, f"a light_source with looks_like inside {kind} is not supported yet")
            i += 1
        if not members and kind == "union":
            return self.apply_mods(LightUnion(lights, self.origin(c[0])), c[i:], i)
        if not members:
            self.fail(0, f"a {kind} of light sources only is not supported (POV-Ray makes it a union)")
        if kind != "union":
            for k, child in members:
                self._refuse_open_solids(child, k, f"inside {kind}")
                if subtree_hidden_bits(child):
                    self.fail(k, f"no_image or no_reflection on a member of {kind} is not supported yet "
                                 "(on the whole object it is)")
                if refused_member(child, kind == "merge") is not None:
                    if self.radiosity_on:
                        self.fail(k, NO_RADIOSITY_MEMBER)
                    self.no_radiosity_member_at = self.token(k)
        children = [child for _, child in members] + [l.looks_like for l in lights if l.looks_like is not None]
        make = _CSG[kind]
        if kind in POINT_TESTED_CSG and any(needs_point_tests(child) for child in children):
            make = POINT_TESTED_CSG[kind]       # height fields, julia fractals: POV-Ray's inside tests
        node = make(children, origin=self.origin(c[0]))
        node.carried_lights = tuple(light.light for light in lights)
        return self.apply_mods(node, c[i:], i)

    def _refuse_open_solids(self, node, i, where):
        """Open prisms and sors, and lathes of an open profile: their solid reaches beyond their surface (povc's CSG reads a solid's
        inside from its crossings)."""
        stack = [node]
        while stack:
            n = stack.pop()
            if where != "clipped by another object":
                if isinstance(n, (Prism, Sor)) and n.open:
                    self.fail(i, f"an open {n.keyword} {where} is not supported yet (povc's CSG needs its caps)")
                if isinstance(n, Lathe) and not n.closed:
                    self.fail(i, f"a lathe whose profile is not closed {where} is not supported yet (povc's "
                                 f"CSG needs a closed profile)")
            stack.extend(n.children())

    # -- bicubic_patch ------------------------------------------------------------------
    def _patch_setting(name):
        def rule(self, c):
            return _PatchSetting(name, self.num(c, 0, f"a float {name}"))
        rule.__name__ = f"patch_{name}"
        return rule

    patch_type, patch_u_steps, patch_v_steps = _patch_setting("type"), _patch_setting("u_steps"), _patch_setting("v_steps")
    patch_flatness, patch_accuracy = _patch_setting("flatness"), _patch_setting("accuracy")
    del _patch_setting

    def patch_uv_vectors(self, c):
        return _PatchSetting("uv_vectors", [self.convert(k, c[k], to_vector, 2, "a uv vector <u, v>") for k in range(4)])

    def bicubic_patch(self, c):
        """bicubic_patch { type 0|1 [u_steps n] [v_steps m] [flatness f] 16 points }, as POV-Ray reads it."""
        settings = {"type": -1, "u_steps": 0, "v_steps": 0, "flatness": 0.0}
        i = 1
        while i < len(c) and isinstance(c[i], _PatchSetting):
            settings[c[i].name] = c[i].value
            i += 1
        end = self._numbers(c, i)
        if i < end and isinstance(c[i], float):
            self.fail(i, "the old form of bicubic_patch (bare floats before the points) is not supported: "
                         "write type, u_steps, v_steps and flatness")
        kind = int(settings["type"])
        if kind > 1:
            _warn(c[0], "Patch type no longer supported. Using type 1.")
            kind = 1
        if kind < 0:
            self.fail(0, "Undefined bicubic patch type: a bicubic_patch needs type 0 or 1")
        if end - i != 16:
            self.fail(end - 1 if end > i else 0, f"a bicubic_patch needs 16 control points, {end - i} are given")
        points = [self.vec3(c, k, "a control point <x, y, z>") for k in range(i, end)]
        try:
            node = BicubicPatch(points, patch_type=kind, u_steps=int(settings["u_steps"]),
                                v_steps=int(settings["v_steps"]), flatness=float(settings["flatness"]),
                                origin=self.origin(c[0]))
        except ValueError as e:
            self.fail(0, str(e))
        node.uv_vectors = settings.get("uv_vectors")     # its corners' uv (tracer/uv_coords.py), None: POV-Ray's
        return self.apply_mods(node, c[end:], end)
