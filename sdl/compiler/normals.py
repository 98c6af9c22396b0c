"""normal { ... }: every normal pattern and its modifiers, slope_map, normal_map, bump_map.

A normal block compiles to a ``NormalEdit`` (``sdl.materials``) holding a
ready ``tracer.normals.Normal`` when it names a pattern or an identifier,
its modifiers applied here so each error is reported where its modifier is.
As in POV-Ray, a new pattern starts from a copy of the normal it replaces
(the object's, or the default texture's for declarations and map entries)
and so keeps that normal's amount unless it gives its own.
"""
from __future__ import annotations

import numpy as np

from tracer.normals import NO_PATTERN, Normal
from tracer.patterns.image_map import ImageMap, image_pixels, image_placement, palette_indices

from ..materials import NormalEdit, PatternMod, normal_modified, pattern_pigment
from ..values import to_vector


class NormalRules:
    """The rules of normal blocks."""

    # normal { [Id] [pattern [amount]] modifiers }
    def normal(self, c):
        base = c[0].data.copy() if c[0] is not None else None
        if c[1] is None:
            if base is None:
                return NormalEdit(None, list(c[2:]))        # changes the normal it is applied to
            return NormalEdit(self._normal_with(base, c, 2), [])
        body, explicit = c[1]
        explicit = explicit or self._sets_amount(c[2:])
        if base is not None and not explicit:
            body = body.with_setting("amount", base.amount)     # a new pattern keeps the copied normal's amount
        return NormalEdit(self._normal_with(body, c, 2), [], inherits_amount=base is None and not explicit)

    @staticmethod
    def _sets_amount(mods):
        return any(isinstance(m, tuple) and m[0] == "amount" for m in mods)

    def _fresh_normal(self, body, explicit, mods):
        """A normal of its own pattern in a map or list: POV-Ray starts it from a copy of the default
        texture's normal, so it keeps that amount unless it gives one."""
        default = self.default_texture.normal
        if default is not None and not explicit and not self._sets_amount(mods):
            body = body.with_setting("amount", default.amount)
        return body

    def _normal_with(self, normal, c, first):
        """``normal`` with the modifiers c[first:] applied, each error reported where its modifier is."""
        for i in range(first, len(c)):
            normal = self.convert(i, normal, normal_modified, c[i])
        if normal.kind == "average" and normal.normal_map is None:
            self.fail(None, "an average normal needs a normal_map")
        return normal

    def normal_body(self, c):
        """(the normal, whether it gave its amount)."""
        normal = c[0]
        if c[1] is not None:
            normal = normal.with_setting("amount", self.num(c, 1, "a float amount"))
        return normal, c[1] is not None

    def nrm_pattern(self, c):
        return Normal(str(c[0]), source=pattern_pigment(str(c[0])))

    def nrm_vector_pattern(self, c):
        return Normal(str(c[0]), source=self.convert(1, c[1], lambda v: pattern_pigment(str(c[0]), v)))

    def nrm_arms_pattern(self, c):
        arms = int(self.num(c, 1, f"a float number of {c[0]} arms"))
        return Normal(str(c[0]), source=PatternMod("arms", arms).apply(pattern_pigment(str(c[0]))))

    def nrm_special_pattern(self, c):
        """The fractals, image_pattern, density_file, tiling and pavement as normals (their values'
        sampled gradient); slope, aoi and the object pattern need the hit, not a point."""
        source = c[0]
        if getattr(source, "needs_surface", False) or source.pattern == "object":
            self.fail(0, f"the '{source.pattern}' pattern in a normal is not supported yet")
        return Normal(source.pattern, source=source)

    def nrm_pigment_pattern(self, c):
        return Normal("pigment_pattern", source=c[0])

    def nrm_function_pattern(self, c):
        return Normal("function", source=self.pigment_function_pattern(c))

    # checker normal { A } normal { B }, hexagon N1 N2 N3 ...: a normal for each block value 0, 1, ...
    def nrm_block_list(self, c):
        return self._normal_list(Normal(str(c[0]), source=pattern_pigment(str(c[0]))), c[1:], 1)

    def nrm_checker_list(self, c):
        return self._normal_list(Normal("checker"), c, 0)

    def _normal_list(self, normal, edits, first):
        limit = {"checker": 2, "brick": 2, "hexagon": 3, "square": 4, "triangular": 6}[normal.kind]
        if len(edits) > limit:
            self.fail(first + limit, f"{normal.kind} takes at most {limit} normals")
        entries = []
        for i, edit in enumerate(edits):
            entry = edit.apply(self.default_texture.normal if edit.inherits_amount else None)
            if entry is None or entry.kind == NO_PATTERN:
                self.fail(first + i, f"each normal of a {normal.kind} normal needs a pattern")
            entries.append((float(i), entry))
        return normal.with_setting("normal_map", tuple(entries))

    def normal_only_name(self, c):
        return str(c[0])

    def nrm_normal_only(self, c):
        return Normal(c[0])

    def nrm_bump_map(self, c):
        """bump_map { file items }: the image read as it is stored (POV-Ray does not gamma-decode it)."""
        path, items, amount = c[0], {}, None
        self.image_options_in_place(c, "bump_map")
        for i, item in enumerate(c[1:], 1):
            key, value = item
            if key == "amount":
                amount = value
            elif key == "unsupported" and value == "use_index":
                items["use_index"] = True
            elif key == "use_color":
                items.pop("use_index", None)
            elif key in ("unsupported", "index", "filter_all", "transmit_all"):
                self.fail(i, f"'{value if key == 'unsupported' else key}' in a bump_map is not supported")
            else:
                items[key] = value
        try:
            image = ImageMap(image_pixels(path, items.get("gamma")), map_type=items.get("map_type", 0),
                             interpolate=items.get("interpolate", 0), once=items.get("once", False),
                             **image_placement(items))
            indices = palette_indices(path) if items.get("use_index") else None
        except (ValueError, OSError) as e:
            self.fail(0, str(e))
        if indices is not None:
            planes = np.zeros(indices.shape + (5,))
            planes[..., 0] = indices
            indices = ImageMap(planes, map_type=image.map_type, interpolate=image.interpolate, once=image.once,
                               repeat=image.repeat, offset=image.offset)
        normal = Normal("bump_map", image=image, bump_indices=indices)
        return normal if amount is None else normal.with_setting("amount", amount)

    def nrm_bump_size(self, c):
        return ("amount", self.num(c, 0, "a float bump_size"))

    def nrm_noise_generator(self, c):
        n = self.num(c, 0, "a float noise_generator")
        if int(n) not in (1, 2, 3):
            self.fail(0, "noise_generator must be 1, 2 or 3")
        return ("noise_generator", int(n))

    def nrm_accuracy(self, c):
        return ("accuracy", self.num(c, 0, "a float accuracy"))

    def nrm_no_bump_scale(self, c):
        return ("no_bump_scale", True)

    def nrm_size(self, c):
        return ("size", self.num(c, 0, "a float facets size"))

    def nrm_coords(self, c):
        return ("coords", self.num(c, 0, "a float facets coords"))

    def nrm_slope_map(self, c):
        if not c:
            self.fail(None, "a slope_map needs at least one entry")
        return ("slope_map", tuple(c))

    def slope_map_entry(self, c):
        value = self.num(c, 0, "a float slope_map value")
        point = self.convert(1, c[1], to_vector, 2, "a slope_map <height, slope>")
        return (value, float(point[0]), float(point[1]))

    def nrm_normal_map(self, c):
        if not c:
            self.fail(None, "a normal_map needs at least one entry")
        return ("normal_map", tuple(c))

    def normal_map_entry(self, c):
        value = None if c[0] is None else self.num(c, 0, "a float normal_map value")
        base = c[1].data.copy() if c[1] is not None else None
        if c[2] is None:
            if base is None:
                self.fail(None, "a normal_map entry needs a normal pattern")
            return value, self._normal_with(base, c, 3)
        body, explicit = c[2]
        if base is not None:
            body = body if explicit or self._sets_amount(c[3:]) else body.with_setting("amount", base.amount)
        else:
            body = self._fresh_normal(body, explicit, c[3:])
        return value, self._normal_with(body, c, 3)
