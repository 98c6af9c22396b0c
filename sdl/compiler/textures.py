"""texture { ... }, finish { ... }, normal { ... } and interior { ... }.

Blocks compile to edits (``sdl.materials``) applied where they are used;
``resolve`` turns an edit that is declared or made the default into the
thing itself, against the current default texture.
"""
from __future__ import annotations

import copy

import numpy as np

from tracer import Checker, Transform
from tracer.normals import KINDS as NORMAL_KINDS, Normal
from tracer.scene import Interior

from .. import values
from ..errors import SceneError
from ..materials import (FinishEdit, LayeredEdit, NormalEdit, PatternedEdit, PatternMod, PigmentEdit, TextureEdit,
                         finish_item)


class TextureMapEntries(list):
    """The (value, TextureEdit) entries of a texture_map { ... }."""
from ..values import to_color


class TextureRules:
    """The rules of textures, finishes, normals and interiors."""

    def finish(self, c):
        base = c[0].data if c[0] is not None else None
        return FinishEdit(base, list(c[1:]))

    # normal { [Id] [bumps|dents|wrinkles [amount]] modifiers }
    def normal(self, c):
        base = c[0].data.copy() if c[0] is not None else None
        body = c[1] if c[1] is not None else base
        return NormalEdit(body, list(c[2:]))

    def normal_body(self, c):
        name = str(c[0]) if isinstance(c[0], str) else "pigment_pattern"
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

    def interior(self, c):
        out = copy.copy(c[0].data) if c[0] is not None else Interior()
        for name, value in c[1:]:
            if name == "media":           # several media add up (sdl/compiler/media.py)
                value = out.media + (value,)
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
        for i, m in enumerate(mods, 1):
            if not isinstance(m, Transform):
                self.fail(i, "a checker texture takes only transforms")
        return PatternedEdit(pattern=Checker(), mods=mods, entries=[(0.0, c[0]), (1.0, second)])

    def texture_average(self, c):
        return None

    def texture_map(self, c):
        if not c:
            self.fail(0, "a texture_map needs at least one entry")
        return TextureMapEntries(c)

    def texture_map_patterned_entry(self, c):
        value = None if c[0] is None else self.num(c, 0, "a float texture_map value")
        return value, self.patterned_texture(c[1:])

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
            if normal is None:
                raise ValueError("a declared normal needs a pattern (bumps, dents or wrinkles)")
            return normal
        if isinstance(value, TextureEdit):
            return value.build(d)
        return value
