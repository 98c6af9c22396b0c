"""Scene files to ``tracer.Scene``: the top-level statement loop.

The loop takes one statement's tokens at a time from the directive stream
(a keyword and its balanced braces), parses them from the grammar's
``statement`` rule and lets the compiler build the model objects, which
are added to the scene in order.
"""
from __future__ import annotations

import gc
import os

import numpy as np

from tracer import Node, Scene, noise
from tracer.fog import Fog
from tracer.rainbow import Rainbow
from tracer.deep_stack import MAX_OBJECT_DEPTH, call_deep, frames_for, object_depth
from tracer.node import carried_lights, walk
from tracer.normals import NO_PATTERN, normal_frames
from tracer.uv_coords import check_uv_mapping
from tracer.unshare import unshare_normal_placements
from tracer.scene import Settings, SkySphere

from .camera import CameraSpec
from .clock import STILL
from .compiler import Compiler, settings_from
from .compiler.media import mark_hollow_media
from .compiler.modifiers import at_top_level
from .compiler.negative_radius import place as place_negative_spheres
from .directives import TokenStream
from .errors import SceneError
from .expression_programs import ExpressionPrograms
from .file_access import AccessDenied, FileAccess
from .file_names import DEFAULT_OUTPUT_FILE_TYPE
from .finite_model import FiniteModel
from .values import finite_result
from .lexer import lex_text, parse_tokens
from .light import Light, LightUnion
from .limits import DEFAULT as DEFAULT_LIMITS
from .statement_reader import StatementReader
from .paths import POVRAY_INCLUDE_DIRS
from .placed_defaults import PlacedDefaults
from . import radiosity_default

# Lone tokens whose value is their data, by start symbol.
_NUMERIC = ("NUMBER", "FLOAT_ID", "VECTOR_ID", "COLOR_ID")
_SIMPLE = {
    "expression": _NUMERIC,
    "value": _NUMERIC + ("STRING", "STRING_ID", "PIGMENT_ID", "FINISH_ID", "NORMAL_ID", "TEXTURE_ID",
                         "TRANSFORM_ID", "CAMERA_ID", "OBJECT_ID", "FUNCTION_ID", "FUNCTION_LIT",
                         "COLOR_MAP_ID", "ARRAY_ID", "INTERIOR_ID", "SKY_SPHERE_ID", "FOG_ID", "RAINBOW_ID", "MATERIAL_ID", "MEDIA_ID",
                         "SPLINE_ID"),
    "string": ("STRING", "STRING_ID"),
}

# A parse makes millions of small objects and few cycles: the garbage collector's youngest
# generation is collected after this many allocations instead of Python's 700, and what was
# alive before the parse (modules, the grammar's tables) is frozen out of its older sweeps
_PARSE_GC_THRESHOLD = 100_000

# Deep macro recursion needs a deeper Python stack than the default: at least this, and more
# for each level of nesting Max_Nesting allows
_RECURSION_LIMIT = 20000


class _Builder:
    """One scene being read: the stream, the compiler and the scene."""

    def __init__(self, make_stream, width, height, robust_isosurfaces=False, clock=STILL,
                 limits=DEFAULT_LIMITS, output_file_type=DEFAULT_OUTPUT_FILE_TYPE):
        self.scene = Scene()
        self.finite_model = FiniteModel()     # every statement's model checked finite (sdl.finite_model),
        # made first: the scene's extreme literals, counted as its file is read, trip its scan
        self.lightless_subtrees: set[int] = set()     # ids of objects found without lights inside
        self.compiler = Compiler(width=width, height=height, version=lambda: self.stream.version,
                                 robust_isosurfaces=robust_isosurfaces, clock=clock)
        self.limits = self.compiler.limits = limits
        self.expressions = ExpressionPrograms(self.compiler)
        self.stream = make_stream(self.evaluate)
        self.statements = StatementReader(self.stream, self._build_member)
        self.stream.object_reader = self.statements       # a #declare'd CSG's members built alike
        self.compiler.string_charset = self.stream.string_charset     # one charset: literals read, fonts chosen
        self.stream.set_limits(limits)
        self.compiler.find_file = self.find_file
        self.compiler.write_file = self.write_file
        self.compiler.gamma_mode = self.gamma_mode
        self.compiler.output_file_type = output_file_type     # an image named without extension is of its type
        self.placed_defaults = PlacedDefaults()

    def _read_statements(self):
        while True:
            tokens = self._statement_tokens()
            if tokens is None:
                break
            result = self.compiler.transform(parse_tokens(tokens, "statement"))
            self.finite_model.check_statement(result, tokens[0])
            self.finite_model.check_statement(self.compiler.default_texture, tokens[0], "this #default")
            self._add(result)

    def gamma_mode(self):
        """POV-Ray's gamma handling so far: (3.7's: #version 3.7 or later, the assumed_gamma given or None)."""
        s = self.stream
        corrected = bool(getattr(s, "version_given", False) and s.version >= 3.7)
        assumed = self.scene.settings.assumed_gamma if getattr(self, "assumed_gamma_given", False) else None
        return corrected, assumed

    def find_file(self, name):
        """A data file (height field image) as POV-Ray finds it: the scene's folder, then +L paths."""
        s = self.stream
        folders = [s._current().folder if s.frames else ".", *s.library_paths, *s.include_dirs]
        if os.path.isabs(name):
            folders = [""]
        access = getattr(s, "file_access", None)
        for folder in folders:
            candidate = os.path.join(folder, name)
            if access is not None and (os.path.exists(candidate) or os.path.isabs(name)):
                try:
                    access.check_read(candidate, name)
                except AccessDenied as e:
                    raise ValueError(str(e)) from None
            if os.path.isfile(candidate):
                return candidate
        return None

    def write_file(self, name):
        """The real path a file the scene writes at render time (a photon map) will have: its
        folder's permission is checked now (ValueError where it is not permitted)."""
        s = self.stream
        access = getattr(s, "file_access", None) or FileAccess.for_scene(
            s._current().folder if s.frames else ".", [*s.library_paths, *s.include_dirs])
        try:
            return access.resolve(name, True)
        except AccessDenied as e:
            raise ValueError(str(e)) from None

    def evaluate(self, tokens, start):
        if len(tokens) == 1 and tokens[0].type in _SIMPLE.get(start, ()):
            return tokens[0].data          # a lone number or identifier: no parse needed
        if (len(tokens) == 3 and start == "expression" and tokens[0].type == "LPAR"
                and tokens[2].type == "RPAR" and tokens[1].type in _NUMERIC):
            return tokens[1].data          # one in parentheses (rand(R), a #while's (N)): the same
        value = self.expressions.run(tokens, start)
        if start in ("arguments", "value_list"):     # macro arguments, array initialisers
            return [self.compiler.resolve(v) for v in value]
        return self.compiler.resolve(value) if start == "value" else value

    def run(self) -> Scene:
        with self.finite_model.watching():      # numpy's inf and NaN trip the finite scan too
            self._read_statements()
        self.scene.default_texture = self.compiler.default_texture
        self.placed_defaults.apply(self.scene.objects, self.compiler.default_texture)
        radiosity_default.apply(self.scene.objects, self.compiler.default_importance, self.scene.settings.radiosity)
        _check_object_depth(self.scene)
        mark_hollow_media(self.scene.objects)
        if any(n.texture is not None and n.texture.normal is not None for n in walk(self.scene.objects)):
            unshare_normal_placements(self.scene.objects)      # each placement its own normal frame
            normal_frames(self.scene.objects)        # ValueError: a normal with no single frame
        check_uv_mapping(self.scene)                 # ValueError: uv_mapping where povc has no uv yet
        _check_normal_patterns(self.scene)
        # POV-Ray corrects gamma when the scene says assumed_gamma, or is written for 3.7;
        # a scene with neither is rendered as 3.6 did, its values going to the file as they are
        stream = self.stream
        self.scene.settings.language_version = float(stream.version) if getattr(
            stream, "version_given", False) else 3.62
        if (not getattr(self, "noise_generator_given", False) and getattr(stream, "version_given", False)
                and stream.version < 3.5):
            self.scene.settings.noise_generator = 1     # POV-Ray's default for a scene ending below 3.5
        self.scene.settings.gamma_correction = bool(
            getattr(self, "assumed_gamma_given", False)
            or (getattr(stream, "version_given", False) and stream.version >= 3.7))
        return self.scene

    def _statement_tokens(self):
        return self.statements.statement()

    def _build_member(self, tokens):
        """A CSG member's model value, parsed and compiled as soon as it is read."""
        return self.compiler.transform(parse_tokens(tokens, "statement"))

    def _add(self, result):
        if result is None:
            return
        if isinstance(result, Node):
            if self.compiler.negative_spheres:
                result = place_negative_spheres(result)
                if result is None:
                    return
            self.placed_defaults.note(len(self.scene.objects), self.compiler.default_texture)
            radiosity_default.note(result, self.compiler.default_importance)
            self.scene.add(at_top_level(result))
            self.scene.lights.extend(carried_lights(result, self.lightless_subtrees))
        elif isinstance(result, (Light, LightUnion)):
            for light in result.lights if isinstance(result, LightUnion) else [result]:
                self.scene.lights.append(light.light)
                if light.looks_like is not None:
                    self.placed_defaults.note(len(self.scene.objects), self.compiler.default_texture)
                    self.scene.add(at_top_level(light.looks_like))
        elif isinstance(result, CameraSpec):
            self.scene.camera = result.build()
        elif isinstance(result, SkySphere):
            self.scene.sky_sphere = result
        elif isinstance(result, Fog):
            self.scene.fogs.append(result)
        elif isinstance(result, Rainbow):
            self.scene.rainbows.append(result)
        elif result[0] == "atmosphere":
            self.scene.atmosphere.append(result[1])
        elif result[0] == "background":
            color = np.asarray(result[1], dtype=np.float64)
            self.scene.background = np.asarray(color, dtype=float)
        elif result[0] == "global_settings":
            settings_from(result[1], self.scene.settings)
            # as in POV-Ray, the noise generator holds from here on for what the parse evaluates too
            # (#debug of a pattern function, a macro sampling a pigment)
            noise.settings.generator = int(self.scene.settings.noise_generator)
            if any(name == "assumed_gamma" for name, _ in result[1]):
                self.assumed_gamma_given = True
            if any(name == "noise_generator" for name, _ in result[1]):
                self.noise_generator_given = True


def _check_object_depth(scene):
    """Refuse, at its place, an object nested deeper than the renderer walks (declared objects
    placed in one another reach any depth, whatever Max_Nesting allows the braces)."""
    for obj in scene.objects:
        depth = object_depth([obj])
        if depth > MAX_OBJECT_DEPTH:
            where = (obj.origin or "<unknown>:0:0").rsplit(":", 2)
            raise SceneError(where[0], int(where[1]), int(where[2]),
                             f"this object nests {depth} levels deep (objects, unions and CSG inside one "
                             f"another); povc renders at most {MAX_OBJECT_DEPTH}")


def _check_normal_patterns(scene):
    """POV-Ray's "No normal type given." for a shape whose normal has settings but no pattern
    (``#default { normal { bump_size 1 } }`` is one, for the normals that copy it)."""
    def patternless(texture):
        normal = None if texture is None else texture.normal
        return normal is not None and normal.kind == NO_PATTERN

    stack, seen = [(obj, None) for obj in scene.objects], set()
    while stack:
        node, inherited = stack.pop()
        if (id(node), id(inherited)) in seen:
            continue
        seen.add((id(node), id(inherited)))
        texture = node.texture if node.texture is not None else inherited
        children = list(node.children())
        if not children and patternless(texture if texture is not None else scene.default_texture):
            where = (node.origin or "<unknown>:0:0").rsplit(":", 2)
            raise SceneError(where[0], int(where[1]), int(where[2]), "No normal type given (a normal needs a pattern)")
        stack.extend((child, texture) for child in children)


def _build(make_stream, width, height, result=lambda builder, scene: scene, robust_isosurfaces=False,
           clock=STILL, limits=DEFAULT_LIMITS, output_file_type=DEFAULT_OUTPUT_FILE_TYPE):
    builder = None

    def work():
        nonlocal builder
        saved = noise.settings.generator        # a parse starts with POV-Ray's default generator
        noise.settings.generator = Settings().noise_generator
        thresholds = gc.get_threshold()
        gc.freeze()
        gc.set_threshold(max(thresholds[0], _PARSE_GC_THRESHOLD), *thresholds[1:])
        try:
            builder = _Builder(make_stream, width, height, robust_isosurfaces, clock, limits,
                               output_file_type)
            return result(builder, builder.run())
        finally:
            noise.settings.generator = saved
            gc.set_threshold(*thresholds)
            gc.unfreeze()

    try:
        return call_deep(work, max(_RECURSION_LIMIT, frames_for(limits.nesting)), "sdl-parse")
    except RecursionError:
        last = builder.stream.last if builder is not None else None
        raise SceneError.at(last, "recursion too deep (a macro or include calls itself without end?)") from None
    except SceneError:
        raise
    except (ValueError, OverflowError) as e:        # e.g. a camera that cannot be built, int(inf)
        last = builder.stream.last if builder is not None else None
        raise SceneError.at(last, str(e)) from None


def load_scene(path, *, width=160, height=120, library_paths=(), declares=None,
               robust_isosurfaces=False, clock=STILL, output_folder=None, read_paths=(),
               write_paths=(), max_loop_iterations=None, limits=DEFAULT_LIMITS,
               output_file_type=DEFAULT_OUTPUT_FILE_TYPE) -> Scene:
    """Read a POV-Ray scene file into a ``tracer.Scene``; every problem is a SceneError.

    ``robust_isosurfaces`` makes every isosurface use the robust root search;
    ``clock`` (an ``sdl.clock.SceneClock``) is the animation frame being parsed.  The scene's
    #fopen may use its own folder, the library paths, ``output_folder`` and the user's
    ``read_paths`` and ``write_paths`` (``sdl.file_access``).  A #while or #for going round
    ``max_loop_iterations`` times (10 million by default) stops the scene as endless;
    ``limits`` (``sdl.limits.Limits``) bounds the rest of what the parse may spend;
    ``output_file_type`` (the render's +F letter) is the type of an image named without extension.
    """
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise SceneError(path, 0, 0, "cannot open scene file")
    library_paths = [os.fspath(p) for p in library_paths]
    declares = {k: finite_result(float(v)) if isinstance(v, (int, float)) else v for k, v in (declares or {}).items()}

    def make_stream(evaluate):
        stream = TokenStream(path, evaluate, library_paths=library_paths,
                             include_dirs=POVRAY_INCLUDE_DIRS, declares=declares)
        stream.file_access = FileAccess.for_scene(
            os.path.dirname(os.path.abspath(path)), [*library_paths, *POVRAY_INCLUDE_DIRS],
            output_folder, read_paths, write_paths)
        if max_loop_iterations:
            stream.max_loop_iterations = int(max_loop_iterations)
        return stream

    return _build(make_stream, width, height, robust_isosurfaces=robust_isosurfaces, clock=clock,
                  limits=limits, output_file_type=output_file_type)


def _text_stream(text, filename, library_paths, max_loop_iterations=None):
    library_paths = [os.fspath(p) for p in library_paths]

    def make_stream(evaluate):
        tokens = lex_text(text, filename)
        folder = os.path.dirname(os.path.abspath(filename)) if filename != "<string>" else os.getcwd()
        stream = TokenStream.from_tokens(tokens, folder, evaluate, library_paths=library_paths,
                                         include_dirs=POVRAY_INCLUDE_DIRS)
        stream.file_access = FileAccess.for_scene(folder, [*library_paths, *POVRAY_INCLUDE_DIRS])
        if max_loop_iterations:
            stream.max_loop_iterations = int(max_loop_iterations)
        return stream
    return make_stream


def parse_text(text, filename="<string>", *, width=160, height=120, library_paths=(),
               robust_isosurfaces=False, max_loop_iterations=None, limits=DEFAULT_LIMITS) -> Scene:
    """Like ``load_scene`` for scene text held in memory."""
    return _build(_text_stream(text, filename, library_paths, max_loop_iterations), width, height,
                  robust_isosurfaces=robust_isosurfaces, limits=limits)


def parse_declarations(text, filename="<string>", *, width=160, height=120, library_paths=(),
                       clock=STILL) -> dict:
    """The global identifiers a scene text declares (for tests and debugging)."""
    return _build(_text_stream(text, filename, library_paths), width, height,
                  lambda builder, scene: dict(builder.stream.globals), clock=clock)
