"""Parse trees to values and tracer model objects: one method per grammar rule.

``Compiler.transform`` walks a tree bottom-up like Lark's Transformer, but
remembers the tree being reduced so that a method can report an error at
the first token of any of its children (``self.fail(i, message)``).  Value
errors from ``values`` (wrong types, division by zero, singular transforms)
are reported at the rule's first token.  ``ternary`` is lazy: only the
chosen branch is evaluated, so ``(N = 0 ? 0 : 1 / N)`` works.
"""
from __future__ import annotations


import copy

import numpy as np
from lark import Token, Transformer, Tree

import tracer.node
from tracer import IDENTITY, Node, Pigment, PointLight, Settings, Solid, Texture, Transform
from tracer.clip import Clipped
from tracer.fog import Fog
from tracer.patterns import PigmentMap
from tracer.scene import LIGHT_DEFAULTS, Interior, SkySphere
from tracer.csg import Difference, Intersection, Merge, Union
from tracer.instance import Instance
from tracer.normals import KINDS as NORMAL_KINDS, Normal
from tracer.shapes import Box, Cone, Cylinder, Disc, Plane, Quadric, Sphere, Torus
from tracer.shapes.height_field import HeightField
from tracer.shapes.isosurface import Isosurface
from tracer.shapes.julia import JuliaFractal

from . import values
from .camera import CameraSpec
from .errors import SceneError
from .functions import FunctionRules, call_numeric
from .isosurface import IsosurfaceRules
from .heightfield import HeightFieldRules
from .light import Light
from .materials import (FinishEdit, NormalEdit, PatternMod, PigmentEdit, TextureEdit, checker, color_map,
                        finish_item, flatten, pattern_pigment, solid)
from .values import Color, Vector, to_color, to_float, to_vector

_CSG = {"union": Union, "intersection": Intersection, "difference": Difference, "merge": Merge}

_CONSTANTS = {
    "x": Vector((1, 0, 0)), "y": Vector((0, 1, 0)), "z": Vector((0, 0, 1)),
    "t": Vector((0, 0, 0, 1)), "u": Vector((1, 0)), "v": Vector((0, 1)),
    "pi": float(np.pi), "true": 1.0, "yes": 1.0, "on": 1.0, "false": 0.0, "no": 0.0, "off": 0.0,
    # a still image, as POV-Ray renders one without animation options
    "clock": 0.0, "clock_delta": 0.0, "clock_on": 0.0, "frame_number": 0.0, "initial_frame": 0.0,
    "final_frame": 0.0, "initial_clock": 0.0, "final_clock": 0.0,
}


class Flag(str):
    """An object modifier without a value: no_shadow, inverse, open, hollow."""


class ClipBy:
    """The objects of a clipped_by { ... } modifier."""

    def __init__(self, objects):
        self.objects = objects


def first_token(tree):
    """The first token under a tree (or the token itself)."""
    if isinstance(tree, Token):
        return tree
    if isinstance(tree, Tree):
        for c in tree.children:
            t = first_token(c)
            if t is not None:
                return t
    return None


def _fresh_copy(node: Node) -> Node:
    """A shallow copy of a node that counts as a separate leaf."""
    return node.clone()


class Compiler(FunctionRules, IsosurfaceRules, HeightFieldRules, Transformer):
    """Evaluates parse trees; holds the state statements change (#default texture).

    The rules of the function language and of isosurface are in
    sdl/functions.py and sdl/isosurface.py.
    """

    def __init__(self, *, width: int, height: int, version=lambda: 3.7, robust_isosurfaces=False):
        super().__init__(visit_tokens=False)
        self.robust_isosurfaces = robust_isosurfaces
        self.width, self.height = width, height
        self.version = version
        self.default_texture = Texture()
        self._tree = None

    # ------------------------------------------------------------ machinery
    def transform(self, tree):
        if not isinstance(tree, Tree):
            return tree
        method = getattr(self, tree.data)
        if getattr(method, "lazy", False):
            self._tree = tree
            return self._call(method, tree, tree.children)
        children = [self.transform(c) if isinstance(c, Tree) else c for c in tree.children]
        self._tree = tree
        return self._call(method, tree, children)

    def _call(self, method, tree, children):
        try:
            return method(children)
        except SceneError:
            raise
        except ValueError as e:      # includes the tracer's SingularTransformError
            raise SceneError.at(first_token(tree), str(e)) from None
        finally:
            self._tree = tree

    def token(self, i=None):
        """The first token of child ``i`` of the rule being reduced (or of the rule)."""
        tree = self._tree
        if i is None:
            return first_token(tree)
        return first_token(tree.children[i]) or first_token(tree)

    def fail(self, i, message):
        raise SceneError.at(self.token(i), message)

    def convert(self, i, value, conv, *args):
        """``conv(value)``; a ValueError is reported at child ``i``."""
        try:
            return conv(value, *args)
        except ValueError as e:
            raise SceneError.at(self.token(i), str(e)) from None

    def origin(self, token=None) -> str:
        t = token if token is not None else self.token()
        return f"{t.filename}:{t.line}:{t.column}"

    def vec3(self, children, i, what="a vector"):
        return np.asarray(self.convert(i, children[i], to_vector, 3, what))

    def num(self, children, i, what="a float"):
        return self.convert(i, children[i], to_float, what)

    # ---------------------------------------------------------- expressions
    def number(self, c):
        return c[0].data

    def ident(self, c):
        return c[0].data

    def constant(self, c):
        name = str(c[0])
        if name == "image_width":
            return float(self.width)
        if name == "image_height":
            return float(self.height)
        if name == "version":
            return float(self.version())
        return _CONSTANTS[name]

    def vector(self, c):
        return Vector(self.convert(i, v, to_float, "a float vector component") for i, v in enumerate(c))

    def neg(self, c):
        return values.negate(c[0])

    def not_op(self, c):
        return values.logical_not(c[0])

    def ternary(self, trees):
        cond = self.transform(trees[0])
        self._tree = Tree("ternary", trees)
        if not isinstance(cond, float):
            self.fail(0, "a conditional (?:) must evaluate to a float")
        return self.transform(trees[1] if values.truth(cond) else trees[2])
    ternary.lazy = True

    def dot(self, c):
        return values.dot(c[0], c[1])

    def dot_name(self, c):
        return str(c[0])

    func_name = string_func = dot_name

    def call(self, c):
        return values.call(c[0], c[1] or [])

    def call_args(self, c):
        return list(c)

    def function_call(self, c):
        return call_numeric(c[0].data, c[1] or [], c[0])

    # colours: parts set channels of a colour that starts black
    def color_of(self, c):
        color = list(self.convert(0, c[0], to_color))
        return self._set_channels(color, c[1:])

    def color_parts(self, c):
        return self._set_channels([0.0] * 5, c)

    @staticmethod
    def _set_channels(color, parts):
        for channels in parts:
            for index, value in channels.items():
                color[index] = value
        return Color(color)

    def _channels(self, value, indices, srgb=False):
        comps = (value,) * len(indices) if isinstance(value, float) else values.promote(value, len(indices))
        if not isinstance(value, (float, Vector, Color)):
            self.fail(0, f"expected a colour vector but found {values.type_name(value)}")
        out = {i: float(v) for i, v in zip(indices, comps)}
        if srgb:
            for i in indices[:3]:
                out[i] = values.srgb_to_linear(out[i])
        return out

    def rgb(self, c): return self._channels(c[0], (0, 1, 2))
    def rgbf(self, c): return self._channels(c[0], (0, 1, 2, 3))
    def rgbt(self, c): return self._channels(c[0], (0, 1, 2, 4))
    def rgbft(self, c): return self._channels(c[0], (0, 1, 2, 3, 4))
    def srgb(self, c): return self._channels(c[0], (0, 1, 2), True)
    def srgbf(self, c): return self._channels(c[0], (0, 1, 2, 3), True)
    def srgbt(self, c): return self._channels(c[0], (0, 1, 2, 4), True)
    def srgbft(self, c): return self._channels(c[0], (0, 1, 2, 3, 4), True)

    def _one_channel(index):
        def channel(self, c):
            return {index: self.num(c, 0, "a float colour component")}
        return channel

    red, green, blue = _one_channel(0), _one_channel(1), _one_channel(2)
    filter, transmit = _one_channel(3), _one_channel(4)

    # strings
    def string_literal(self, c):
        return c[0].data

    def string_id(self, c):
        return c[0].data

    def string_call(self, c):
        return values.string_call(c[0], c[1] or [])

    # ------------------------------------------------------------- values
    def id_value(self, c):
        return c[0].data

    def arguments(self, c):
        return [] if c == [None] else list(c)

    def value_list(self, c):
        return list(c)

    def macro_params(self, c):
        return [] if c == [None] else [str(t) for t in c]

    # ----------------------------------------------------------- transforms
    def translate(self, c):
        return Transform.translate(self.vec3(c, 0))

    def rotate(self, c):
        return Transform.rotate(self.vec3(c, 0))

    def scale(self, c):
        return Transform.scale(self.vec3(c, 0))

    def matrix(self, c):
        if len(c) != 12:
            self.fail(0, f"matrix needs 12 numbers, found {len(c)}")
        return Transform.from_pov_matrix([self.num(c, i) for i in range(12)])

    def transform_ref(self, c):
        return c[0].data

    def transform_inverse(self, c):
        return Flag("inverse")

    def transform_block(self, c):
        result, inverse = IDENTITY, False
        for item in c:
            if isinstance(item, Flag):
                inverse = not inverse
            else:
                result = result.then(item)
        return result.inverted() if inverse else result

    # ------------------------------------------------------------- textures
    def pigment(self, c):
        body, transforms = c[0], c[1:]
        return PigmentEdit(body, list(transforms))

    def pigment_map(self, c):
        if not c:
            raise SceneError.at(None, "a pigment_map needs at least one entry")
        return PatternMod("color_map", PigmentMap(c))

    def pigment_map_entry(self, c):
        value = self.num(c, 0, "a float pigment_map value")
        pigment = PigmentEdit(c[1], list(c[2:])).apply(Solid((0, 0, 0)))
        return value, pigment

    def pigment_ref(self, c):
        return c[0].data

    def pigment_color(self, c):
        return self.convert(0, c[0], solid)

    def pigment_checker(self, c):
        return self.convert(0, list(c), checker)

    # pattern pigments and their modifiers
    def pattern_name(self, c):
        return str(c[0])

    def pigment_pattern(self, c):
        return pattern_pigment(c[0])

    def pigment_gradient(self, c):
        return self.convert(0, c[0], lambda v: pattern_pigment("gradient", v))

    def color_map(self, c):
        if len(c) == 1 and isinstance(c[0], Token):
            return c[0].data
        return color_map(c)

    def color_map_entry(self, c):
        return list(c)

    def _pattern_float(name, convert=float, check=None):
        def rule(self, c):
            v = self.num(c, 0, f"a float {name}")
            if check is not None:
                v = check(v)
            return PatternMod(name, convert(v))
        return rule

    pat_octaves = _pattern_float("octaves", int, lambda v: min(max(int(v), 1), 10))
    pat_omega, pat_lambda = _pattern_float("omega"), _pattern_float("lambda")
    pat_frequency, pat_phase = _pattern_float("frequency"), _pattern_float("phase")

    def pat_noise_generator(self, c):
        n = self.num(c, 0, "a float noise_generator")
        if int(n) not in (1, 2, 3):
            self.fail(0, "noise_generator must be 1, 2 or 3")
        return PatternMod("noise_generator", int(n))

    def wave_type(self, c):
        return str(c[0])

    def pat_agate_turb(self, c):
        return PatternMod("agate_turb", self.num(c, 0, "a float agate_turb"))

    def pat_wave(self, c):
        return PatternMod("wave", c[0][:-len("_wave")])

    def pat_poly_wave(self, c):
        return PatternMod("wave", ("poly", 1.0 if c[0] is None else self.num(c, 0, "a float exponent")))

    def pat_turbulence(self, c):
        return PatternMod("turbulence", self.vec3(c, 0, "a float or vector turbulence"))

    def finish(self, c):
        base = c[0].data if c[0] is not None else None
        return FinishEdit(base, list(c[1:]))

    # normal { [Id] [bumps|dents|wrinkles [amount]] modifiers }
    def normal(self, c):
        base = c[0].data.copy() if c[0] is not None else None
        body = c[1] if c[1] is not None else base
        return NormalEdit(body, list(c[2:]))

    def normal_body(self, c):
        name = str(c[0])
        if name not in NORMAL_KINDS:
            self.fail(0, f"the '{name}' normal pattern is not supported yet "
                      f"(povc has {', '.join(NORMAL_KINDS)})")
        amount = 0.5 if c[1] is None else self.num(c, 1, "a float amount")
        return Normal(name, amount)

    def nrm_bump_size(self, c):
        return ("amount", self.num(c, 0, "a float bump_size"))

    def nrm_noise_generator(self, c):
        return ("noise_generator", int(self.num(c, 0, "a float noise_generator")))

    def normal_unsupported_word(self, c):
        return c[0]

    def nrm_unsupported(self, c):
        self.fail(0, f"'{c[0]}' in a normal is not supported yet")

    def clipped_by(self, c):
        return ClipBy([self._instance(o.data, o) if isinstance(o, Token) else o for o in c])

    def interior(self, c):
        out = copy.copy(c[0].data) if c[0] is not None else Interior()
        for name, value in c[1:]:
            setattr(out, name, value)
        return out

    def interior_ior(self, c):
        return "ior", self.num(c, 0, "a float index of refraction")

    def interior_fade_distance(self, c):
        return "fade_distance", self.num(c, 0, "a float distance")

    def interior_fade_power(self, c):
        return "fade_power", self.num(c, 0, "a float power")

    def interior_fade_color(self, c):
        return "fade_color", np.asarray(self.convert(0, c[0], to_color), dtype=float)[:3]

    def _finish_rule(name):
        def rule(self, c):
            return self.convert(0, c[0], lambda v: finish_item(name, v))
        return rule

    ambient, diffuse, brilliance = _finish_rule("ambient"), _finish_rule("diffuse"), _finish_rule("brilliance")
    phong, phong_size, specular = _finish_rule("phong"), _finish_rule("phong_size"), _finish_rule("specular")
    roughness, reflection = _finish_rule("roughness"), _finish_rule("reflection")
    metallic, emission = _finish_rule("metallic"), _finish_rule("emission")

    def reflection_block(self, c):
        """``reflection { [min,] max ... }``: povc's finish has one reflection colour."""
        low = self.convert(0, c[0], lambda v: finish_item("reflection", v))
        if c[1] is not None:
            high = self.convert(1, c[1], lambda v: finish_item("reflection", v))
            if not np.allclose(low[1], high[1]):
                self.fail(1, "variable reflection (reflection { min, max }) is not supported yet")
            low = high
        for i, (token, value) in enumerate(c[2:], 2):
            name = str(token)
            # no-ops accepted: fresnel off, metallic 0, exponent 1, falloff (min = max)
            harmless = {"fresnel": value is not None and not values.truth(value),
                        "metallic": value is not None and value == 0.0,
                        "exponent": value == 1.0, "falloff": True}[name]
            if not harmless:
                raise SceneError.at(token, f"'{name}' is a POV-Ray keyword povc does not support yet "
                                    "(in reflection { ... })")
        return low

    def reflection_mod(self, c):
        value = c[1]
        if value is not None and not isinstance(value, float):
            self.fail(1, f"expected a float after '{c[0]}' but found {values.type_name(value)}")
        return c[0], value

    def texture(self, c):
        base = c[0].data if c[0] is not None else None
        return TextureEdit(base, list(c[1:]))

    # resolving edits outside objects (#declare, #default): against the default texture
    def resolve(self, value):
        """A block value as the thing it declares: edits become pigments, finishes, textures."""
        d = self.default_texture
        if isinstance(value, PigmentEdit):
            return value.apply(d.pigment)
        if isinstance(value, FinishEdit):
            return value.apply(d.finish)
        if isinstance(value, NormalEdit):
            normal = value.apply(d.normal)
            if normal is None:
                raise ValueError("a declared normal needs a pattern (bumps, dents or wrinkles)")
            return normal
        if isinstance(value, TextureEdit):
            return value.build(d)
        return value

    # --------------------------------------------------------------- camera
    def camera(self, c):
        keyword, declared, items = c[0], c[1], c[2:]
        if declared is not None:
            spec = declared.data.copy()
            for i, item in enumerate(items, 2):
                if not isinstance(item, Transform):
                    self.fail(i, "only transforms may modify a declared camera")
                spec.transform = spec.transform.then(item)
        else:
            spec = CameraSpec()
            for item in items:
                if isinstance(item, Transform):
                    spec.transform = spec.transform.then(item)
                elif item is not None:
                    name, value = item
                    setattr(spec, name, value)
                    spec.given.add(name)
        try:
            spec.build()                    # report an impossible camera here, at its keyword
        except ValueError as e:
            raise SceneError.at(keyword, str(e)) from None
        return spec

    def cam_perspective(self, c):
        return "orthographic", False

    def cam_orthographic(self, c):
        return "orthographic", True

    def _cam_vector(name):
        def rule(self, c):
            return name, self.vec3(c, 0, f"a vector for {name}")
        return rule

    cam_location, cam_look_at = _cam_vector("location"), _cam_vector("look_at")
    cam_right, cam_up = _cam_vector("right"), _cam_vector("up")
    cam_sky, cam_direction = _cam_vector("sky"), _cam_vector("direction")

    def cam_cylinder(self, c):
        raise SceneError.at(c[0], f"the cylinder camera ('cylinder {self.num(c, 1):g}') is not "
                            "supported yet: povc renders perspective and orthographic cameras")

    def cam_angle(self, c):
        return "angle", self.num(c, 0, "a float angle")

    # -------------------------------------------------------------- objects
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

    def light_source(self, c):
        location = self.vec3(c, 1, "a vector location")
        color = self.convert(2, c[2], to_color)
        light = PointLight(location, np.asarray(color[:3]))
        value = Light(light, self.origin(c[0]))
        for i, mod in enumerate(c[3:], 3):
            if isinstance(mod, Transform):
                value = value.transformed(mod)
            elif mod == "shadowless":
                # as in POV-Ray, shadowless is a kind of light: it undoes spotlight and cylinder
                value.light.shadowless = True
                value.light.kind = "point"
            else:
                self._light_mod(value.light, mod, i)
        return value

    def _light_mod(self, light, mod, i):
        """One light_source modifier, in order (POV-Ray's rules for which kind allows what)."""
        name, v = mod
        if name in ("spotlight", "cylinder"):
            light.kind = "spot" if name == "spotlight" else "cylinder"
            light.shadowless = False
            light.radius, light.falloff = LIGHT_DEFAULTS[light.kind]
            light.tightness = 0.0
            light.parallel = light.parallel or name == "cylinder"
        elif name == "parallel":
            light.parallel = True
        elif name in ("point_at", "radius", "falloff", "tightness"):
            if light.kind == "point" and not (name == "point_at" and light.parallel):
                self.fail(i, f"'{name}' needs a spotlight or cylinder light"
                          + (" (or a parallel one)" if name == "point_at" else ""))
            if name == "point_at":
                light.point_at = self.vec3([v], 0, "a vector point_at")
            else:
                setattr(light, name, self.convert(i, v, to_float, f"a float {name}"))
        else:
            setattr(light, name, self.convert(i, v, to_float, f"a float {name}"))

    def light_spotlight(self, c):
        return ("spotlight", None)

    def light_cylinder(self, c):
        return ("cylinder", None)

    def light_parallel(self, c):
        return ("parallel", None)

    def light_point_at(self, c):
        return ("point_at", c[0])

    def light_radius(self, c):
        return ("radius", c[0])

    def light_falloff(self, c):
        return ("falloff", c[1])             # after the FALLOFF token

    def light_tightness(self, c):
        return ("tightness", c[0])

    def light_fade_distance(self, c):
        return ("fade_distance", c[0])

    def light_fade_power(self, c):
        return ("fade_power", c[0])

    def flag(self, c):
        flag = Flag(c[0])
        if str(c[0]) == "hollow":
            # hollow [on|off]: the value travels with the flag
            flag.on = True if len(c) < 2 or c[1] is None else values.truth(c[1])
        return flag

    # modifiers, in order
    def apply_mods(self, node, mods, first_index):
        if isinstance(node, Light):
            for i, mod in enumerate(mods, first_index):
                if not isinstance(mod, Transform):
                    self.fail(i, "only transforms may modify a light_source here")
                node = node.transformed(mod)
            return node
        textures = 0
        for i, mod in enumerate(mods, first_index):
            if isinstance(mod, TextureEdit):
                textures += 1
                if textures == 2:
                    self.fail(i, "layered textures (texture { ... } texture { ... }) are not supported yet")
            if isinstance(mod, Transform):
                node.transformed(mod)
            elif isinstance(mod, Flag):
                self._flag(node, mod, i)
            elif isinstance(mod, TextureEdit):
                node.texture = mod.build(self.default_texture)
            elif isinstance(mod, PigmentEdit):
                texture = self._own_texture(node)
                texture.pigment = mod.apply(texture.pigment)
            elif isinstance(mod, FinishEdit):
                texture = self._own_texture(node)
                texture.finish = mod.apply(texture.finish)
            elif isinstance(mod, NormalEdit):
                texture = self._own_texture(node)
                texture.normal = mod.apply(texture.normal)
            elif isinstance(mod, Interior):
                self._set_interior(node, mod)
            elif isinstance(mod, ClipBy):
                self._refuse_open_solids(node, i, "clipped by another object")
                for obj in mod.objects:
                    self._refuse_open_solids(obj, i, "used in clipped_by")
                # later modifiers (transforms, textures) act on the clipped whole
                node = Clipped(node, mod.objects, origin=node.origin)
            else:
                self.fail(i, f"unexpected {values.type_name(mod)} among object modifiers")
        return node

    def _flag(self, node, flag, i):
        if flag == "no_shadow":
            node.no_shadow = True
        elif flag == "inverse":
            node.inverse = not node.inverse
        elif flag == "open":
            if not isinstance(node, (Cone, Isosurface)):          # Cylinder is a Cone
                # (the message predates isosurface; tests pin its wording)
                self.fail(i, "'open' applies only to cylinder and cone")
            node.open = True
        elif flag == "hollow":
            # fog reaches inside hollow objects only (and tracer.wavefront hands the
            # flag down to CSG members that do not set their own, as POV-Ray does)
            node.hollow = getattr(flag, "on", True)

    def _set_interior(self, node, interior):
        """Give the object (and the textured parts of a CSG) this interior.

        The tracer keeps interiors with textures, so textures are copied
        (declared ones stay as they were); instances' shared targets are
        not touched.
        """
        self._own_texture(node).interior = interior
        stack = list(node.children()) if not isinstance(node, Instance) else []
        while stack:
            child = stack.pop()
            if child.texture is not None:
                child.texture = child.texture.copy()
                child.texture.interior = interior
            if not isinstance(child, Instance):
                stack.extend(child.children())

    def _own_texture(self, node) -> Texture:
        """The node's texture, ready to be modified in place (made from the default if none).

        An instance of a textured object gets a copy of that texture, moved
        up onto the instance, and the target's root is copied without it
        (the root's own texture would otherwise win at render time).
        """
        if node.texture is None:
            target = node.target if isinstance(node, Instance) else None
            if target is not None and target.texture is not None:
                node.texture = target.texture.transformed(node.transform)
                node.target = _fresh_copy(target)
                node.target.texture = None
            else:
                node.texture = self.default_texture.copy()
        node.texture = flatten(node.texture.copy())
        return node.texture

    # ------------------------------------------------------------ statements
    def statement(self, c):
        return c[0]

    def empty_statement(self, c):
        return None

    def sky_sphere(self, c):
        base = c[0].data if c[0] is not None else None
        sky = SkySphere() if base is None else SkySphere(list(base.pigments), base.transform, base.emission)
        for i, item in enumerate(c[1:]):
            if isinstance(item, Transform):
                sky.transform = sky.transform.then(item)
            elif isinstance(item, tuple) and item[0] == "emission":
                sky.emission = item[1]
            else:
                sky.pigments.append(item.apply(Solid((0, 0, 0))))
        return sky

    def fog(self, c):
        """fog { [F] items }: its items in order, on a copy of F (or on POV-Ray's defaults)."""
        fog = Fog() if c[0] is None else c[0].data.copy()
        for i, item in enumerate(c[1:], 1):
            if isinstance(item, Transform):
                # only the up vector turns (POV-Ray warns that translating it does nothing)
                fog.up = item.vector(fog.up)
                continue
            name, v = item
            if name == "value":
                if isinstance(v, Color):
                    fog.color = np.asarray(v, dtype=float)
                elif isinstance(v, float):
                    fog.distance = v        # POV-Ray: "Should use distance keyword."
                else:
                    self.fail(i, f"expected a colour or a float distance in fog but found {values.type_name(v)}")
            elif name == "color":
                fog.color = np.asarray(self.convert(i, v, to_color), dtype=float)
            elif name == "up":
                fog.up = self.vec3([v], 0, "a vector up")
            elif name == "turbulence":
                fog.turbulence = self.vec3([v], 0, "a float or vector turbulence")
            elif name in ("octaves", "omega", "lam"):
                if fog.turbulence is None:
                    fog.turbulence = np.zeros(3)          # as in POV-Ray: these make a turbulence
                value = self.convert(i, v, to_float, f"a float {name}")
                setattr(fog, name, min(max(int(value), 1), 10) if name == "octaves" else value)
            elif name == "type":
                fog.type = int(self.convert(i, v, to_float, "a float fog_type"))
                if fog.type not in (1, 2):
                    self.fail(i, "unknown fog_type (1: constant fog, 2: ground fog)")
            else:
                setattr(fog, name, self.convert(i, v, to_float, f"a float {name}"))
        length = float(np.sqrt(fog.up @ fog.up))
        fog.up = fog.up / length if length > 0 else fog.up
        return fog

    def fog_value(self, c):
        return ("value", c[0])

    def fog_distance(self, c):
        return ("distance", c[0])

    def fog_type(self, c):
        return ("type", c[0])

    def fog_offset(self, c):
        return ("offset", c[0])

    def fog_alt(self, c):
        return ("alt", c[0])

    def fog_turb_depth(self, c):
        return ("turb_depth", c[0])

    def fog_up(self, c):
        return ("up", c[0])

    def fog_turbulence(self, c):
        return ("turbulence", c[0])

    def fog_octaves(self, c):
        return ("octaves", c[0])

    def fog_omega(self, c):
        return ("omega", c[0])

    def fog_lambda(self, c):
        return ("lam", c[0])

    def sky_emission(self, c):
        return ("emission", np.asarray(self.convert(0, c[0], to_color), dtype=float)[:3])

    def background(self, c):
        return ("background", self.convert(0, c[0], to_color))

    def default_stmt(self, c):
        texture = self.default_texture.copy()
        for item in c[2:]:                      # after [#] default
            if isinstance(item, TextureEdit):
                texture = item.build(texture)
            elif isinstance(item, PigmentEdit):
                texture.pigment = item.apply(texture.pigment)
            elif isinstance(item, NormalEdit):
                texture = flatten(texture)
                texture.normal = item.apply(texture.normal)
            else:
                texture.finish = item.apply(texture.finish)
        self.default_texture = texture
        return None

    def global_settings(self, c):
        return ("global_settings", list(c))

    def assumed_gamma(self, c):
        return "assumed_gamma", self.num(c, 0)

    def max_trace_level(self, c):
        return "max_trace_level", int(self.num(c, 0))

    def adc_bailout(self, c):
        return "adc_bailout", self.num(c, 0)

    def noise_generator(self, c):
        n = self.num(c, 0, "a float noise_generator")
        if int(n) not in (1, 2, 3):
            self.fail(0, "noise_generator must be 1, 2 or 3")
        return "noise_generator", int(n)

    def charset(self, c):
        return "charset", None          # povc reads every file as UTF-8 (ASCII is a subset)

    def ambient_light(self, c):
        v = c[0]
        rgb = np.full(3, v) if isinstance(v, float) else np.asarray(self.convert(0, v, to_color)[:3])
        return "ambient_light", rgb


def _binary_rule(op):
    def rule(self, c):
        return values.binary(op, c[0], c[1])
    rule.__name__ = op
    return rule


for _op in values.BINARY:
    setattr(Compiler, _op, _binary_rule(_op))


def settings_from(items, settings: Settings) -> Settings:
    for name, value in items:
        if value is not None:
            setattr(settings, name, value)
    return settings
