"""texture { ... }, finish { ... } and interior { ... } (normal { ... }: normals.py).

Blocks compile to edits (``sdl.materials``) applied where they are used;
``resolve`` turns an edit that is declared or made the default into the
thing itself, against the current default texture.
"""
from __future__ import annotations

import copy
import math

import numpy as np

from tracer import Checker, Transform
from tracer.patterns import PatternPigment
from tracer.patterns.image_map import (ImageMap, image_pixels, image_placement, is_indexed_image, is_palette_png,
                                       palette_indices)
from tracer.patterns.material_map import MaterialIndex
from tracer.normals import NO_PATTERN
from tracer.patterns.warps import Warp
from tracer.scene import Interior

from .. import values
from ..checks import refraction_index, warn_at
from ..errors import SceneError
from ..legacy_finish import WARNINGS
from ..materials import (NO_BUMP_SCALE, FinishEdit, LayeredEdit, NormalEdit, PatternedEdit, PatternMod, PigmentEdit,
                         TextureEdit, finish_item)
from ..materials import InteriorTextureEdit, Material, MaterialTransform


class TextureMapEntries(list):
    """The (value, TextureEdit) entries of a texture_map { ... }."""
from ..values import to_color, to_vector


class TextureRules:
    """The rules of textures, finishes and interiors."""

    def finish(self, c):
        base = c[0].data if c[0] is not None else None
        items = []
        for item in c[1:]:
            items.extend(item if isinstance(item, list) else [item])
        return FinishEdit(base, items)

    def material(self, c):
        items = c[0].data.declared() if c[0] is not None else []
        return Material(items + [MaterialTransform(m) if isinstance(m, Transform) else m for m in c[1:]])

    def interior(self, c):
        out = copy.copy(c[0].data) if c[0] is not None else Interior(ior_given=False)
        for name, value in c[1:]:
            if name == "media":           # several media add up (sdl/compiler/media.py)
                value = out.media + (value,)
            setattr(out, name, value)
            if name == "ior":             # (POV-Ray keeps a dispersion only with an ior)
                out.ior_given = True
        return out

    def interior_ior(self, c):
        return "ior", refraction_index(self.num(c, 0, "a float index of refraction"))

    def interior_dispersion(self, c):
        """The ratio of the index for violet to that for red (tracer/dispersion.py)."""
        return "dispersion", self.num(c, 0, "a float dispersion")

    def interior_dispersion_samples(self, c):
        """How many bands of the spectrum a dispersed ray is split into: at least 2, as POV-Ray says."""
        samples = int(self.num(c, 0, "a float number of dispersion samples"))
        if samples < 2:
            self.fail(0, "Dispersion samples minimum is 2.")
        return "dispersion_samples", samples

    def interior_fade_distance(self, c):
        return "fade_distance", self.num(c, 0, "a float distance")

    def interior_fade_power(self, c):
        return "fade_power", self.num(c, 0, "a float power")

    def interior_caustics(self, c):
        """POV-Ray keeps 45 times the value written (the exponent of its faked caustics)."""
        return "caustics", 45.0 * self.num(c, 0, "a float caustics")

    def interior_refraction(self, c):
        """The old refraction amount (sdl/legacy_finish.py): a plain or layered texture's finish
        replaces it, 1 unless the finish gives one, as POV-Ray's Post_Process does."""
        warn_at(self.token(0), WARNINGS["refraction"])
        return "refraction", self.num(c, 0, "a float refraction")

    def interior_fade_color(self, c):
        return "fade_color", np.asarray(self.convert(0, c[0], to_color), dtype=float)[:3]

    def _finish_rule(name):
        def rule(self, c):
            return self.convert(0, c[0], lambda v: finish_item(name, v))
        return rule

    ambient, brilliance, phong_size = _finish_rule("ambient"), _finish_rule("brilliance"), _finish_rule("phong_size")

    metallic, emission = _finish_rule("metallic"), _finish_rule("emission")

    def roughness(self, c):
        """POV-Ray keeps 1/roughness; roughness 0 is kept as an exponent of 0, with its warning."""
        name, value = self.convert(0, c[0], lambda v: finish_item("roughness", v))
        if value == 0.0:
            warn_at(self.token(0), "Zero roughness used.")
            value = math.inf                  # the kernels' 1/roughness is then POV-Ray's 0
        return name, value

    crand = _finish_rule("crand")

    def _with_albedo(self, c, name):
        """``diffuse|phong|specular [albedo] value``: albedo rescales the value once the finish is
        read (``FinishEdit.apply``), so that 1 reflects all the light."""
        item = self.convert(1, c[1], lambda v: finish_item(name, v))
        return [item, ("albedo", name)] if c[0] is not None else item

    def phong(self, c):
        return self._with_albedo(c, "phong")

    def specular(self, c):
        return self._with_albedo(c, "specular")

    def diffuse(self, c):
        """``diffuse [albedo] A [, B]``: B lights the surface from behind (0 unless given, as in POV-Ray)."""
        back = 0.0 if c[2] is None else self.num(c, 2, "a float backside diffuse")
        item = self._with_albedo(c, "diffuse")
        return (item if isinstance(item, list) else [item]) + [("diffuse_back", back)]

    def reflection(self, c):
        """``reflection C`` (old syntax): the same colour at every angle."""
        _, color = self.convert(0, c[0], lambda v: finish_item("reflection", v))
        return [("reflection", color), ("reflection_min", None), ("reflection_falloff", 1.0), ("fresnel", False)]

    def reflection_block(self, c):
        """``reflection { min [, max] [fresnel [on]] [falloff f] [exponent e] [metallic [m]] }``."""
        _, low = self.convert(0, c[0], lambda v: finish_item("reflection", v))
        high = low if c[1] is None else self.convert(1, c[1], lambda v: finish_item("reflection", v))[1]
        items = [("reflection", high), ("reflection_min", low)]
        for token, value in c[2:]:
            name = str(token)
            if name == "fresnel":
                fresnel = 1.0 if value is None else value
                if fresnel not in (0.0, 1.0):
                    raise SceneError.at(token, "fresnel must be true or false")
                items.append(("fresnel", bool(fresnel)))
                if fresnel and c[1] is None:
                    # with one colour, Fresnel reflection goes from none to it
                    items.append(("reflection_min", np.zeros(3)))
            elif name == "falloff":
                items.append(("reflection_falloff", value))
            elif name == "exponent":
                items.append(("reflection_exponent", self._exponent(token, value)))
            else:
                items.append(("reflection_metallic", 1.0 if value is None else value))
        return items

    @staticmethod
    def _exponent(token, value):
        if value == 0.0:
            raise SceneError.at(token, "a reflection exponent of 0 divides by zero (POV-Ray stores 1/exponent)")
        return value

    def reflection_exponent(self, c):
        return "reflection_exponent", self._exponent(c[0], self.num(c, 0, "a float reflection_exponent"))

    def conserve_energy(self, c):
        return "conserve_energy", True

    # the old interior keywords of a finish (sdl/legacy_finish.py), with POV-Ray's warnings
    def finish_ior(self, c):
        warn_at(self.token(0), WARNINGS["ior"])
        return "legacy_ior", refraction_index(self.num(c, 0, "a float index of refraction"))

    def finish_caustics(self, c):
        warn_at(self.token(0), WARNINGS["caustics"])
        return "legacy_caustics", self.num(c, 0, "a float caustics")

    def finish_refraction(self, c):
        warn_at(self.token(0), WARNINGS["refraction"])
        return "legacy_refraction", self.num(c, 0, "a float refraction")

    def irid(self, c):
        """``irid { amount [thickness t] [turbulence v] }``: thin-film interference."""
        items = [("irid", self.num(c, 0, "a float irid amount"))]
        return items + list(c[1:])

    def irid_thickness(self, c):
        return "irid_thickness", self.num(c, 0, "a float film thickness")

    def irid_turbulence(self, c):
        """POV-Ray takes a vector and keeps its x."""
        return "irid_turbulence", float(self.convert(0, c[0], lambda v: to_vector(v, 3, "a turbulence vector"))[0])

    def reflection_mod(self, c):
        value = c[1]
        if value is not None and not isinstance(value, float):
            self.fail(1, f"expected a float after '{c[0]}' but found {values.type_name(value)}")
        return c[0], value

    def texture(self, c):
        base = c[0].data if c[0] is not None else None
        return TextureEdit(base, list(c[1:]))

    def interior_texture(self, c):
        return InteriorTextureEdit(self.texture(c))

    def patterned_interior_texture(self, c):
        """interior_texture { PATTERN modifiers texture_map { ... } } (or average): a texture map inside."""
        return InteriorTextureEdit(self.patterned_texture(c))

    # interior_texture { checker | object | material_map | tiles ... }: the same bodies as texture { }
    def checker_interior_texture(self, c):
        return InteriorTextureEdit(self.checker_texture(c))

    def object_interior_texture(self, c):
        return InteriorTextureEdit(self.object_texture(c))

    def material_map_interior_texture(self, c):
        return InteriorTextureEdit(self.material_map_texture(c))

    def tiles_interior_texture(self, c):
        return InteriorTextureEdit(self.tiles_texture(c))

    def tex_no_bump_scale(self, c):
        return NO_BUMP_SCALE

    def layered_texture(self, c):
        return LayeredEdit(layers=list(c), legacy=float(self.version()) <= 3.1)

    # texture { PATTERN modifiers texture_map { ... } } and texture { average texture_map { ... } }
    def patterned_texture(self, c):
        maps = [k for k, m in enumerate(c) if isinstance(m, TextureMapEntries)]
        if len(maps) != 1:
            self.fail(0, "a patterned texture needs one texture_map" if not maps
                      else "a patterned texture takes one texture_map")
        mods = [m for m in c[1:] if not isinstance(m, TextureMapEntries)]
        entries = list(c[maps[0]])
        if c[0] is None:
            entries = [(1.0 if v is None else v, t) for v, t in entries]     # average: weight 1 unless given
        elif any(v is None for v, _ in entries):
            self.fail(maps[0], "a texture_map entry needs a value (only an average's may be left out)")
        for i, m in enumerate(c[1:], 1):
            if isinstance(m, PatternMod) and m.name == "color_map":
                self.fail(i, "a texture pattern takes a texture_map, not a color_map or pigment_map")
            if isinstance(m, PatternMod) and c[0] is not None:
                self.convert(i, c[0], m.check)
        return PatternedEdit(pattern=c[0], mods=mods, entries=entries)

    def checker_texture(self, c):
        """texture { checker texture { A } [texture { B }] modifiers }: A and B in alternate cubes."""
        second = c[1] if isinstance(c[1], TextureEdit) else TextureEdit()
        mods = [m for m in c[1:] if not isinstance(m, TextureEdit)]
        for i, m in enumerate(c[1:], 1):
            if not isinstance(m, (Transform, Warp, PatternMod, TextureEdit)) or getattr(m, "name", "").endswith("_map"):
                self.fail(i, "a checker texture takes only transforms, warps and pattern modifiers")
        return PatternedEdit(pattern=Checker(), mods=mods, entries=[(0.0, c[0]), (1.0, second)])

    def object_texture(self, c):
        """texture { object { OBJ texture { A } [, texture { B }] } modifiers }: B inside the object, A
        outside (the object pattern's values 1 and 0), a missing B the default texture."""
        pattern = PatternPigment("object")
        pattern.object = self._pattern_object(c)
        inside = next((t for t in c[3:4] if isinstance(t, TextureEdit)), TextureEdit())
        mods = [m for m in c[3:] if not isinstance(m, TextureEdit)]
        for i, m in enumerate(c[3:], 3):
            if isinstance(m, PatternMod) and m.name == "color_map":
                self.fail(i, "an object texture takes textures, not a color_map or pigment_map")
        return PatternedEdit(pattern=pattern, mods=mods, entries=[(0.0, c[2]), (1.0, inside)])

    def material_map_texture(self, c):
        """texture { material_map { FILE [once interpolate map_type] texture { } ... } transforms }: the
        image's palette index (or red * 255) at each point picks a texture (tracer/patterns/material_map.py);
        the image is read as stored, without gamma, as POV-Ray reads it."""
        path, items = c[0], {}
        textures = [k for k, m in enumerate(c) if isinstance(m, TextureEdit)]
        self.image_options_in_place(c[:textures[0]], "material_map")
        for i in range(1, textures[0]):
            key, value = c[i]
            if key == "premultiplied":
                continue            # the map reads the stored values, premultiplied or not
            if key not in ("map_type", "interpolate", "once", "repeat", "offset"):
                name = value if key == "unsupported" else key.replace("_all", " all").replace("index", "filter")
                self.fail(i, f"'{name}' is not an option of a material_map (once, interpolate, map_type, "
                             f"repeat, offset)")
            items[key] = value
        if path.lower().endswith((".gif", ".iff")) or (is_indexed_image(path) and not is_palette_png(path)):
            self.fail(0, "a material_map of a palette image other than a PNG is not supported yet")
        try:
            pixels = image_pixels(path)
            indices = palette_indices(path)
            pixels[..., 3] = -1.0 if indices is None else indices      # the index channel (MaterialIndex)
            image = ImageMap(pixels, map_type=items.get("map_type", 0), interpolate=items.get("interpolate", 0),
                             once=items.get("once", False), **image_placement(items))
        except (ValueError, OSError) as e:
            self.fail(0, str(e))
        pattern = MaterialIndex(image, len(textures))
        mods = [m for m in c[textures[-1] + 1:]]
        return PatternedEdit(pattern=pattern, mods=mods, entries=[(float(k), c[i]) for k, i in enumerate(textures)])

    def tiles_texture(self, c):
        """texture { tiles { texture { A } tile2 texture { B } } modifiers }: POV-Ray's old spelling of a
        checker texture, A in the cubes of value 1 and B in those of 0."""
        return self.checker_texture([c[1], c[0], *c[2:]])

    def texture_average(self, c):
        return None

    def texture_map(self, c):
        if not c:
            self.fail(0, "a texture_map needs at least one entry")
        return TextureMapEntries(c)

    def texture_map_patterned_entry(self, c):
        value = None if c[0] is None else self.num(c, 0, "a float texture_map value")
        return value, self.patterned_texture(c[1:])

    def _texture_map_body_entry(self, c, body):
        """``[value BODY]`` of a texture_map, BODY one texture { } takes (POV-Ray parses entries with
        Parse_Texture): checker, tiles, object, material_map."""
        value = None if c[0] is None else self.num(c, 0, "a float texture_map value")
        whole = self._tree              # (the body's errors point at its own children)
        self._tree = copy.copy(whole)
        self._tree.children = whole.children[1:]
        try:
            return value, body(c[1:])
        finally:
            self._tree = whole

    def checker_texture_map_entry(self, c):
        return self._texture_map_body_entry(c, self.checker_texture)

    def tiles_texture_map_entry(self, c):
        return self._texture_map_body_entry(c, self.tiles_texture)

    def object_texture_map_entry(self, c):
        return self._texture_map_body_entry(c, self.object_texture)

    def material_map_texture_map_entry(self, c):
        return self._texture_map_body_entry(c, self.material_map_texture)

    def texture_map_entry(self, c):
        value = None if c[0] is None else self.num(c, 0, "a float texture_map value")
        base = c[1].data if c[1] is not None else None
        return value, TextureEdit(base, list(c[2:]))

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
            if normal is None or normal.kind == NO_PATTERN:
                raise ValueError("a declared normal needs a pattern")
            return normal
        if isinstance(value, TextureEdit):
            return value.build(d)
        return value
