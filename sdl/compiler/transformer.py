"""The Compiler: parse trees to values and tracer model objects, one method per grammar rule.

``Compiler.transform`` walks a tree bottom-up like Lark's Transformer, but
remembers the tree being reduced so that a method can report an error at
the first token of any of its children (``self.fail(i, message)``).  Value
errors from ``values`` (wrong types, division by zero, singular transforms)
are reported at the rule's first token.  The rules are mixins, one module
per part of the language, beside this one.
"""
from __future__ import annotations

import numpy as np
from lark import Token, Transformer, Tree

from tracer import Texture

from ..charset import Charset
from ..clock import STILL
from ..errors import SceneError
from ..file_names import extensions_note, names_tried
from ..limits import DEFAULT as DEFAULT_LIMITS
from ..finite_model import finite_float, finite_vector
from .camera import CameraRules
from .environment import EnvironmentRules
from .expressions import ExpressionRules
from .functions import FunctionRules
from .height_field import HeightFieldRules
from .isosurface import IsosurfaceRules
from .parametric import ParametricRules
from .light_groups import LightGroupRules
from .lights import LightRules
from .media import MediaRules
from .meshes import MeshRules
from .modifiers import ModifierRules
from .normals import NormalRules
from .objects import ObjectRules
from .patterns import PatternRules
from .photons import PhotonRules
from .pigments import PigmentRules
from .settings import SettingsRules
from .subsurface import SubsurfaceRules
from .radiosity import RadiosityRules
from .rainbow import RainbowRules
from .text import TextRules
from .textures import TextureRules
from .transforms import TransformRules
from .uv_mapping import UVMappingRules
from .warps import WarpRules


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


def _placed(error: SceneError, tree) -> SceneError:
    """``error`` at the first token under ``tree`` when it has none (or as it is)."""
    token = first_token(tree)
    return SceneError.at(token, error.message) if token is not None else error


class Compiler(ExpressionRules, TransformRules, PigmentRules, PatternRules, TextureRules, NormalRules, CameraRules,
               ObjectRules, ModifierRules, LightRules, EnvironmentRules, SettingsRules, FunctionRules, IsosurfaceRules,
               ParametricRules, HeightFieldRules, TextRules, MeshRules, WarpRules, MediaRules, RadiosityRules, PhotonRules, UVMappingRules,
               LightGroupRules, RainbowRules, SubsurfaceRules, Transformer):
    """Evaluates parse trees; holds the state statements change (#default texture)."""
    limits = DEFAULT_LIMITS     # the loader's sdl.limits.Limits for this parse

    def __init__(self, *, width: int, height: int, version=lambda: 3.7, robust_isosurfaces=False,
                 clock=STILL):
        super().__init__(visit_tokens=False)
        self.robust_isosurfaces = robust_isosurfaces
        self.clock = clock                       # the frame's animation values (sdl.clock)
        self.width, self.height = width, height
        self.version = version
        self.string_charset = Charset()          # shared with the directive stream by sdl.loader
        self.default_texture = Texture()
        self._tree = None
        self._rules = {}                         # rule name -> (bound method, whether it is lazy)

    def transform(self, tree):
        if not isinstance(tree, Tree):
            return tree
        rule = self._rules.get(tree.data)
        if rule is None:            # a rule's method, looked up once (a parse reduces millions of rules)
            method = getattr(self, tree.data)
            rule = self._rules[tree.data] = (method, getattr(method, "lazy", False))
        method, lazy = rule
        if lazy:
            self._tree = tree
            return self._call(method, tree, tree.children)
        try:
            children = [self.transform(c) if isinstance(c, Tree) else c for c in tree.children]
        except SceneError as e:
            if e.line == 0:
                raise _placed(e, tree) from None
            raise
        self._tree = tree
        return self._call(method, tree, children)

    def _call(self, method, tree, children):
        try:
            return method(children)
        except SceneError as e:
            if e.line == 0 and tree.children:     # a rule with no token of its own (an empty
                raise _placed(e, tree) from None  # map): the place of what holds it
            raise
        except ValueError as e:      # includes the tracer's SingularTransformError
            raise SceneError.at(first_token(tree), str(e)) from None
        except OverflowError as e:
            if "integer" in str(e):  # int() of an inf a scene gave (a count, a size)
                raise SceneError.at(first_token(tree), f"a whole number is needed here ({e})") from None
            # Python's own float arithmetic in a model constructor (a power, exp) past 1.8e308
            raise SceneError.at(first_token(tree), "this statement's numbers overflow a double (more than "
                                "about 1.8e308) where povc builds its model; POV-Ray carries inf, povc "
                                "refuses non-finite numbers") from None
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

    find_file = None            # set by the loader: name -> path or None
    write_file = None           # set by the loader: name -> the permitted real path to write (ValueError)

    def data_file(self, i, name, what, extensions=()):
        """The path of the data file ``name`` (child ``i``) as the loader finds it (the scene's
        folder, then the library paths), each of the type's ``extensions`` appended as POV-Ray
        appends them (``sdl/file_names.py``); fails naming ``what``."""
        if not isinstance(name, str):
            self.fail(i, f"expected the {what}'s file name")
        if self.find_file is None:
            return name
        for candidate in names_tried(name, extensions):
            path = self.find_file(candidate)
            if path is not None:
                return path
        self.fail(i, f"cannot find {what} '{name}'{extensions_note(name, extensions)}")

    def origin(self, token=None) -> str:
        t = token if token is not None else self.token()
        return f"{t.filename}:{t.line}:{t.column}"

    def vec3(self, children, i, what="a vector"):
        return np.asarray(self.convert(i, children[i], finite_vector, what))

    def num(self, children, i, what="a float"):
        return self.convert(i, children[i], finite_float, what)

    def statement(self, c):
        return c[0]

    def empty_statement(self, c):
        return None
