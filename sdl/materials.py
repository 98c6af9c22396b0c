"""Pigment, finish and texture blocks as edits of a base.

In POV-Ray a block modifies something that already exists: ``finish { phong
1 }`` changes a copy of the default finish in ``#declare`` and ``texture{}``
but the object's own finish when it is an object modifier, and ``pigment {
scale 2 }`` rescales the object's current pigment.  So a parsed block is an
edit, applied to whatever base its context provides.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from tracer import IDENTITY, Checker, Finish, Solid, Texture, Transform
from tracer.patterns import PATTERNS, AveragePigment, ColorMap, PatternPigment, PigmentMap, lookup
from tracer.patterns.image_map import ImageMap
from tracer.patterns.pigments import PigmentChecker
from tracer.patterns.warps import TurbulenceWarp, Warp
from tracer.normals import NO_PATTERN, Normal
from tracer.textures import Average, Layered, TextureMap, is_composite

from .values import to_color, to_float, to_vector


def _rgb(v, what):
    """A finish colour (``ambient 0.2`` or ``ambient rgb <..>``) as three floats."""
    if isinstance(v, float):
        return np.full(3, v)
    return np.asarray(to_color(v)[:3], dtype=np.float64)


@dataclass
class PigmentEdit:
    """``pigment { [body] transforms }``; ``body`` is a ready pigment or None (keep the base's)."""
    body: object = None
    transforms: list = field(default_factory=list)
    kind = "pigment"

    def apply(self, base):
        pigment = self.body.copy() if self.body is not None else base.copy()
        for t in self.transforms:
            if isinstance(t, PatternMod):
                pigment = t.apply(pigment)
            elif isinstance(t, ColorMap):
                pigment = PatternMod("color_map", t).apply(pigment)
            elif isinstance(t, Warp):
                pigment = pigment.warped(t)
            else:
                pigment = pigment.transformed(t)
        return pigment


@dataclass
class NormalEdit:
    """``normal { [Id] [pattern [amount]] modifiers }``: ``body`` a ready Normal or None (the base's).

    ``mods`` are transforms, pattern modifiers and (setting, value) pairs, in order (``normal_modified``).
    A block with neither a pattern nor a base normal changes nothing.
    """
    body: object = None
    mods: list = field(default_factory=list)
    # the body is a new pattern with no amount of its own: it takes the base's (POV-Ray copies the base first)
    inherits_amount: bool = False
    kind = "normal"

    def apply(self, base):
        normal = self.body if self.body is not None else base
        if normal is None:
            if not self.mods:
                return None
            normal = Normal(NO_PATTERN)         # settings for the normals that copy it (#default)
        normal = normal.copy()
        if self.inherits_amount and base is not None:
            normal = normal.with_setting("amount", base.amount)
        for m in self.mods:
            normal = normal_modified(normal, m)
        return normal


# the normals that take neither a slope_map nor a normal_map (as in POV-Ray)
_NO_MAPS = ("checker", "brick", "hexagon", "square", "triangular", "bump_map")


def normal_modified(normal, mod):
    """A copy of ``normal`` with one modifier applied: a transform, a warp, a pattern modifier (PatternMod:
    turbulence, wave, frequency, a pattern's own) or a (setting, value) pair (``amount``,
    ``normal_map`` ...); a ValueError names what does not fit."""
    if isinstance(mod, Transform):
        return normal.transformed(mod)
    if isinstance(mod, Warp):
        return normal.warped(mod)
    if isinstance(mod, PatternMod):
        if normal.kind == "facets" and mod.name == "metric":
            return normal.with_setting("metric", mod.value)
        if normal.source is None:
            raise ValueError(f"'{mod.name}' is not a modifier of the {normal.kind} normal")
        out = normal.copy()
        out.source = mod.apply(normal.source)
        return out
    name, value = mod
    if name in ("size", "coords") and normal.kind != "facets":
        raise ValueError(f"'{name}' is a modifier of facets only, not of {normal.kind}")
    if name == "normal_map":
        if normal.kind in ("facets",) + _NO_MAPS:
            raise ValueError(f"a {normal.kind} normal takes no normal_map")
        if normal.kind != "average" and any(v is None for v, _ in value):
            raise ValueError("a normal_map entry needs a value (only an average's may be left out)")
        value = tuple((1.0 if v is None else v, n) for v, n in value)
    if name == "slope_map" and normal.kind in ("facets", "average") + _NO_MAPS:
        raise ValueError(f"a {normal.kind} normal takes no slope_map")
    return normal.with_setting(name, value)


@dataclass
class PatternMod:
    """One pattern modifier (turbulence, octaves, ..., color_map) for a pattern pigment.

    POV-Ray keeps the pigment's transforms and warps ahead of its turbulence
    whatever their order in the block, as ``PatternPigment`` does; a plain
    colour ignores these modifiers, a checker, image_map or average takes only
    the turbulence and its octaves, omega and lambda.  A pattern's own
    modifier (agate_turb, crackle's form ...) on another pattern is an error,
    as in POV-Ray.
    """
    name: str
    value: object

    def apply(self, pigment):
        if self.name == "quick_color":
            # the colour shown below +Q6 (compare/quality.py); any pigment keeps one
            out = pigment.copy()
            out.quick_color = np.asarray(to_color(self.value), dtype=np.float64)
            return out
        if isinstance(pigment, Solid):
            return pigment
        if self.name == "unweighted_pigment_map":
            self.check(pigment)
            return PatternMod("color_map", self.value).apply(pigment)
        if isinstance(pigment, AveragePigment) and self.name == "color_map":
            if not isinstance(self.value, PigmentMap):
                raise ValueError("an average pigment takes a pigment_map, not a color_map")
            out = pigment.copy()
            out.pigment_map = self.value
            return out
        if self.name in CLASSIC_TURBULENCE and isinstance(pigment, (Checker, ImageMap, AveragePigment)):
            return with_classic_turbulence(pigment, self.name, self.value)
        if not isinstance(pigment, PatternPigment):
            raise ValueError(f"'{self.name}' is not supported on a {type(pigment).__name__.lower()} pigment")
        self.check(pigment)
        pigment = pigment.copy()
        if self.name == "turbulence":
            pigment.turbulence = np.broadcast_to(np.asarray(self.value, float), (3,)).copy()
        elif self.name == "wave" and isinstance(self.value, tuple):
            pigment.wave, pigment.wave_exponent = self.value
        else:
            setattr(pigment, {"lambda": "lam"}.get(self.name, self.name), self.value)
        return pigment

    def check(self, pigment):
        """A ValueError if this is another pattern's own modifier (``solid`` on bozo), or a
        pigment_map with entries without weight on anything but an average."""
        if self.name == "unweighted_pigment_map" and not isinstance(pigment, AveragePigment):
            raise ValueError("a pigment_map entry needs a value (only an average's may be left out)")
        if not isinstance(pigment, PatternPigment):
            return
        owners = [p.name for p in PATTERNS.values() if self.name in p.params]
        if owners and self.name not in lookup(pigment.pattern).params:
            raise ValueError(f"'{self.name}' is a modifier of {' and '.join(owners)} only, "
                             f"not of {pigment.pattern}")


# the modifiers of a pigment's own turbulence
CLASSIC_TURBULENCE = ("turbulence", "octaves", "omega", "lambda")


def with_classic_turbulence(pigment, name, value):
    """A copy of a checker, image_map or average pigment with one setting of its own turbulence
    changed: POV-Ray warps their point by it after all their warps, as for a pattern."""
    out = pigment.copy()
    old = out.classic_turbulence or TurbulenceWarp(0.0)
    settings = {"turbulence": old.turbulence, "octaves": old.octaves, "omega": old.omega, "lam": old.lam}
    settings[{"lambda": "lam"}.get(name, name)] = value
    settings["octaves"] = int(settings["octaves"])
    out.classic_turbulence = TurbulenceWarp(**settings)
    return out


def color_map(entries) -> ColorMap:
    """``color_map { [v C] ... }`` (or the old ``[v1, v2 C1 C2]``) as a ColorMap."""
    out = []
    for items in entries:
        if len(items) == 2:
            out.append((to_float(items[0], "a float colour map value"), to_color(items[1])))
        elif len(items) == 4:
            out.append((to_float(items[0], "a float colour map value"), to_color(items[2])))
            out.append((to_float(items[1], "a float colour map value"), to_color(items[3])))
        else:
            raise ValueError("a colour map entry is [value colour] or [value1, value2 colour1 colour2]")
    if not out:
        raise ValueError("a colour map needs at least one entry")
    return ColorMap(out)


def function_pigment(function) -> PatternPigment:
    """The function pattern: ``function``'s value at the point (tracer/patterns/function.py)."""
    pigment = PatternPigment("function")
    pigment.function = function
    return pigment


def pigment_pattern_pigment(pigment) -> PatternPigment:
    """pigment_pattern: ``pigment``'s grey as the value (tracer/patterns/pigment_pattern.py)."""
    out = PatternPigment("pigment_pattern")
    out.pigment = pigment
    return out


def pattern_pigment(name, vector=None) -> PatternPigment:
    """A pigment of the registered pattern ``name``; ``vector`` the SDL's vector for one that takes it."""
    if lookup(name).vector:
        v = np.asarray(to_vector(vector, 3, f"a {name} vector"), dtype=np.float64)
        return PatternPigment(name, vector=v)
    return PatternPigment(name)


# finish keyword -> (attribute, converter)
_FINISH_ITEMS = {
    "ambient": ("ambient", _rgb), "emission": ("emission", _rgb), "reflection": ("reflection", _rgb),
    "diffuse": ("diffuse", to_float), "diffuse_back": ("diffuse_back", to_float), "brilliance": ("brilliance", to_float),
    "phong": ("phong", to_float), "phong_size": ("phong_size", to_float),
    "specular": ("specular", to_float), "roughness": ("roughness", to_float),
    "metallic": ("metallic", to_float), "crand": ("crand", to_float),
}


@dataclass
class FinishEdit:
    """``finish { [Name] items }``: items are (keyword, value) already checked."""
    base: Finish | None = None
    items: list = field(default_factory=list)
    kind = "finish"

    def apply(self, base: Finish) -> Finish:
        finish = (self.base if self.base is not None else base).copy()
        albedo = []
        for name, value in self.items:
            if name == "albedo":
                albedo.append(value)
            else:
                setattr(finish, name, value)
        # POV-Ray rescales for albedo once the block is read, with its final settings (subsurface
        # light reads the value as written)
        finish.raw_diffuse = finish.diffuse
        if "diffuse" in albedo:
            finish.diffuse *= (finish.brilliance + 1.0) / 2.0
            finish.diffuse_back *= (finish.brilliance + 1.0) / 2.0
        if "phong" in albedo:
            finish.phong *= (finish.phong_size + 1.0) / 2.0
        if "specular" in albedo:
            r = 1.0 / finish.roughness
            finish.specular *= (r + 2.0) / (4.0 * (2.0 - 2.0 ** (-r / 2.0)))
        return finish


def finish_item(name: str, value):
    """Check and convert one finish item; ValueError on a wrong type."""
    attribute, convert = _FINISH_ITEMS[name]
    if name == "metallic" and value is None:
        return attribute, 1.0
    return attribute, convert(value, name) if convert is _rgb else convert(value, f"a float for {name}")


class _NoBumpScale:
    """``texture { no_bump_scale }``: an item of a texture edit (the one instance NO_BUMP_SCALE)."""
    kind = "no_bump_scale"

    def __repr__(self):
        return "NO_BUMP_SCALE"


NO_BUMP_SCALE = _NoBumpScale()


@dataclass
class TextureEdit:
    """``texture { [Name] pigment{} normal{} finish{} transforms }``, in order."""
    base: Texture | None = None
    items: list = field(default_factory=list)
    kind = "texture"

    def build(self, default: Texture) -> Texture:
        texture = (self.base if self.base is not None else default).copy()
        for item in self.items:
            if item is not NO_BUMP_SCALE:
                texture = modify_texture(texture, item)
        if any(item is NO_BUMP_SCALE for item in self.items):
            # POV-Ray gives the texture's flag to its normal once the texture is read, wherever it stood
            if is_composite(texture):
                raise ValueError("no_bump_scale on a layered or patterned texture is not supported yet")
            if texture.normal is not None:
                texture = texture.copy()
                texture.normal = texture.normal.with_setting("no_bump_scale", True)
        return texture


@dataclass
class InteriorTextureEdit:
    """``interior_texture { … }`` of an object: a texture's edit, for the inside of its surface."""
    edit: TextureEdit
    kind = "interior_texture"


@dataclass
class LayeredEdit(TextureEdit):
    """``texture { ... } texture { ... } ...``: the layers' edits as written, the bottom one first."""
    layers: list = field(default_factory=list)
    legacy: bool = False            # written for POV-Ray 3.1 or older

    def build(self, default: Texture) -> Layered:
        return layered([edit.build(default) for edit in self.layers], self.legacy)


@dataclass
class Material:
    """``material { [M] texture {...} interior {...} transforms }``: what it gives the object it
    modifies, in order: TextureEdits, an Interior and MaterialTransforms."""
    items: list = field(default_factory=list)
    kind = "material"

    def declared(self) -> list:
        """The items as a material { M ... } that names this one takes them: as in POV-Ray a
        declared material's transforms moved its own textures only, so they are folded into them."""
        out = []
        for item in self.items:
            if isinstance(item, MaterialTransform):
                out = [MovedTexture(edit=x, transform=item.transform) if isinstance(x, TextureEdit) else x for x in out]
            else:
                out.append(item)
        return out


@dataclass
class MaterialTransform:
    """A transform inside a material: it moves the object's textures given so far (and the
    interior, which has nothing to move in povc), not the object."""
    transform: Transform


@dataclass
class MovedTexture(TextureEdit):
    """A texture edit whose texture is then moved by ``transform`` (a declared material's transform)."""
    edit: TextureEdit | None = None
    transform: Transform = IDENTITY

    def build(self, default: Texture):
        return self.edit.build(default).transformed(self.transform)


def layered(textures, legacy=False) -> Layered:
    """Textures as written (the bottom first; each may be layered itself) stacked into one,
    the last on top; a patterned texture cannot be a layer (POV-Ray's errors).

    POV-Ray turns filter into transmit in the upper layers of scenes written for 3.1 or
    older; povc refuses those layers rather than render them otherwise.
    """
    if legacy and any(c[3] != 0 for t in textures[1:] for layer in t.plain() for c in layer.pigment.colours()):
        raise ValueError("filter in an upper layer of a texture in a #version 3.1 (or older) scene "
                         "(POV-Ray turns it into transmit) is not supported yet")
    top_first = []
    for k, texture in enumerate(reversed(textures)):
        if is_composite(texture) and not isinstance(texture, Layered):
            raise ValueError("cannot layer over a patterned texture (texture_map, average)" if k
                             else "cannot layer a patterned texture (texture_map, average) over another")
        top_first += texture.plain()
    return Layered(top_first)


@dataclass
class PatternedEdit(TextureEdit):
    """``texture { PATTERN modifiers texture_map { [v T] ... } }`` or ``texture { average texture_map
    { [weight T] ... } transforms }``: ``pattern`` the pattern pigment (None for average), ``mods`` its
    modifiers and transforms in order, ``entries`` (value, TextureEdit) of the map."""
    pattern: object = None
    mods: list = field(default_factory=list)
    entries: list = field(default_factory=list)

    def build(self, default: Texture):
        entries = [(v, edit.build(default)) for v, edit in self.entries]
        if self.pattern is None:
            average = Average(entries)
            for m in self.mods:
                if isinstance(m, Warp):
                    average = average.warped(m)
                elif isinstance(m, Transform):
                    average = average.transformed(m)
                elif m.name in CLASSIC_TURBULENCE:     # (its own turbulence, after every warp, as a pigment's)
                    average = with_classic_turbulence(average, m.name, m.value)
                else:
                    raise ValueError(f"'{m.name}' on an average texture is not supported yet")
            return average
        return TextureMap(PigmentEdit(self.pattern, list(self.mods)).apply(self.pattern), entries)


def flatten(texture: Texture) -> Texture:
    """The same texture with its transform moved into the pigment (finishes are not spatial)."""
    if is_composite(texture):
        return texture
    if texture.transform is IDENTITY or texture.transform.is_identity:
        return texture
    normal = None if texture.normal is None else texture.normal.transformed(texture.transform)
    return Texture(texture.pigment.transformed(texture.transform), texture.finish, IDENTITY,
                   interior=texture.interior, normal=normal)


def modify_texture(texture: Texture, item) -> Texture:
    """A copy of ``texture`` with one pigment/finish edit or transform applied."""
    if isinstance(item, Transform):
        return texture.transformed(item)
    if isinstance(texture, Layered):
        # a pigment, normal or finish changes the top layer
        texture = texture.copy()
        texture.layers[0] = modify_texture(texture.layers[0], item)
        return texture
    if is_composite(texture):
        raise ValueError(f"a patterned texture (texture_map, average) takes only transforms, not a {item.kind}")
    texture = flatten(texture.copy())
    if isinstance(item, PigmentEdit):
        texture.pigment = item.apply(texture.pigment)
    elif isinstance(item, FinishEdit):
        texture.finish = item.apply(texture.finish)
    elif isinstance(item, NormalEdit):
        texture.normal = item.apply(texture.normal)
    else:
        raise TypeError(item)
    return texture


def solid(color) -> Solid:
    return Solid(np.asarray(to_color(color), dtype=np.float64))


def tiling(name, colors) -> PatternPigment:
    """``brick|hexagon|square|triangular [colour, ...]``: colour i for the tiles of value i.

    As in POV-Ray, the colours not given are the pattern's default ones.
    """
    defaults = [c for _, c in lookup(name).default_map]
    if len(colors) > len(defaults):
        raise ValueError(f"{name} takes at most {len(defaults)} colours, not {len(colors)}")
    given = [to_color(c) for c in colors]
    entries = [(float(i), c) for i, c in enumerate(given + defaults[len(given):])]
    return PatternPigment(name, entries)


def block_pigments(name, edits):
    """``checker|brick|hexagon|… pigment { } pigment { } …``: whole pigments for the blocks (each
    from black, as a pigment_map's entry); the blocks not given are black (POV-Ray's empty entries,
    not the pattern's default colours).  Plain colours make the colour pigment the kernel knows."""
    pigments = [edit.apply(Solid((0, 0, 0))) for edit in edits]
    blocks = 2 if name == "checker" else len(lookup(name).default_map)
    if len(pigments) > blocks:
        raise ValueError(f"{name} takes at most {blocks} pigments, not {len(pigments)}")
    pigments = pigments + [Solid((0, 0, 0)) for _ in range(blocks - len(pigments))]
    if all(p.is_constant for p in pigments):
        if name == "checker":
            return Checker(pigments[0].color, pigments[1].color)
        return PatternPigment(name, [(float(i), p.color) for i, p in enumerate(pigments)])
    if name == "checker":
        return PigmentChecker(*pigments)
    return PatternPigment(name, PigmentMap([(float(i), p) for i, p in enumerate(pigments)]))


def checker(colors) -> Checker:
    defaults = [(0, 0, 1, 0, 0), (0, 1, 0, 0, 0)]   # blue and green, as POV-Ray
    given = [np.asarray(to_color(c), dtype=np.float64) for c in colors]
    c1, c2 = (given + defaults[len(given):])[:2]
    return Checker(c1, c2)
