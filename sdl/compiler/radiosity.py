"""global_settings { radiosity { ... } }: POV-Ray 3.7's radiosity block, checked as POV-Ray checks it; an
object's radiosity { importance }."""
from __future__ import annotations

from dataclasses import dataclass

from tracer.no_radiosity import NESTED_MEMBER
from tracer.radiosity import RadiositySettings

from ..errors import SceneError
from ..finite_model import finite_float
from ..values import to_float
from tracer.radiosity.settings import DIRECTION_POOL, MAX_NEAREST_COUNT, MAX_RECURSION_LIMIT

# keyword -> (attribute, kind)
_ITEMS = {
    "pretrace_start": ("pretrace_start", float), "pretrace_end": ("pretrace_end", float),
    "brightness": ("brightness", float), "count": ("count", int), "nearest_count": ("nearest_count", int),
    "error_bound": ("error_bound", float), "recursion_limit": ("recursion_limit", int),
    "low_error_factor": ("low_error_factor", float), "gray_threshold": ("gray_threshold", float),
    "minimum_reuse": ("minimum_reuse", float), "maximum_reuse": ("maximum_reuse", float),
    "adc_bailout": ("adc_bailout", float), "always_sample": ("always_sample", bool),
    "max_sample": ("max_sample", float), "normal": ("normal", bool), "media": ("media", bool),
    "subsurface": ("subsurface", bool),
}

# POV-Ray's messages for values out of range (parse.cpp)
_RANGES = {
    "pretrace_start": (lambda v: 0.0 < v <= 1.0, "Radiosity pretrace start must be greater than 0 and no higher than 1."),
    "pretrace_end": (lambda v: 0.0 < v <= 1.0, "Radiosity pretrace end must be greater than 0 and no higher than 1."),
    "brightness": (lambda v: v > 0.0, "Radiosity brightness must be a positive number."),
    "count": (lambda v: v > 0, "Radiosity count must be a positive number."),
    "error_bound": (lambda v: v > 0.0, "Radiosity error bound must be a positive number."),
    "gray_threshold": (lambda v: 0.0 <= v <= 1.0, "Radiosity gray threshold must be from 0.0 to 1.0."),
    "low_error_factor": (lambda v: v > 0.0, "Radiosity low error factor must be a positive number."),
    "maximum_reuse": (lambda v: v > 0.0, "Radiosity maximum reuse must be a positive number."),
    "minimum_reuse": (lambda v: v >= 0.0, "Radiosity minimum reuse can not be a negative number."),
    "nearest_count": (lambda v: 1 <= v <= MAX_NEAREST_COUNT,
                      f"Radiosity nearest count must be a value from 1 to {MAX_NEAREST_COUNT}."),
    "recursion_limit": (lambda v: 1 <= v <= MAX_RECURSION_LIMIT,
                        f"Radiosity recursion limit must be in the range 1 to {MAX_RECURSION_LIMIT}."),
    "adc_bailout": (lambda v: v > 0.0, "ADC Bailout must be a positive number."),
}


def _number(token, value) -> float:
    try:
        return finite_float(value, f"a float after {token}")
    except ValueError as e:
        raise SceneError.at(token, str(e)) from None


# tracer/no_radiosity.py: a marked object in a union or merge inside an intersection, difference or merge
NO_RADIOSITY_MEMBER = NESTED_MEMBER


@dataclass
class RadiosityImportance:
    """An object's ``radiosity { importance F }``: the share of a sample's rays that may end on it."""
    value: float


class RadiosityRules:
    """The rules of the radiosity block, and of an object's."""

    def radiosity_object(self, c):
        value = None
        for item in c:
            value = item
        return RadiosityImportance(value)

    # #default { radiosity { importance F } }'s F as it stands, None unset (sdl/radiosity_default.py)
    default_importance = None

    def default_radiosity(self, c):
        for value in c:
            self.default_importance = value
        return None

    def radiosity_object_item(self, c):
        value = self.convert(0, c[0], to_float, "a float importance")
        if not 0.0 < value <= 1.0:
            self.fail(0, "Radiosity importance must be greater than 0.0 and at most 1.0.")
        return value

    radiosity_on = False            # a radiosity block was read (no_radiosity on a CSG member is refused with it)

    def radiosity_item(self, c):
        return c

    def radiosity(self, c):
        settings = RadiositySettings()
        given = set()
        for item in c[2:-1]:                    # radiosity { items }
            word, i = str(item[0]), item[0]
            name, kind = _ITEMS[word]
            value = _number(i, item[1])
            value = bool(int(value) != 0) if kind is bool else (int(value) if kind is int else value)
            ok, message = _RANGES.get(word, (None, None))
            if ok is not None and not ok(value):
                raise SceneError.at(i, message)
            second = item[3] if len(item) > 3 else None
            if word == "count":
                pool = DIRECTION_POOL if second is None else int(_number(i, second))
                if pool < value:
                    raise SceneError.at(i, "Radiosity count can not be more than direction pool size (count 2nd value).")
                settings.pool = pool
            elif word == "nearest_count" and second is not None:
                adaptive = int(_number(i, second))
                if adaptive < 0 or adaptive >= value:
                    raise SceneError.at(i, "Radiosity nearest count for adaptive pretrace must be non-negative and smaller "
                                    "than general nearest count.")
                if adaptive:
                    raise SceneError.at(i, "radiosity nearest_count's second value (adaptive pretrace) is not supported yet")
            elif second is not None:
                raise SceneError.at(i, f"radiosity {word} takes one value")
            given.add(word)
            setattr(settings, name, value)
        if settings.pretrace_end > settings.pretrace_start:
            self.fail(0, "Radiosity pretrace end must be smaller than or equal to pretrace start.")
        if settings.minimum_reuse > settings.maximum_reuse * 0.5:
            if "minimum_reuse" not in given:
                settings.minimum_reuse = settings.maximum_reuse * 0.5
            elif "maximum_reuse" not in given:
                settings.maximum_reuse = settings.minimum_reuse * 2.0
            elif settings.minimum_reuse >= settings.maximum_reuse:
                self.fail(0, "Radiosity maximum_reuse must be larger than minimum_reuse.")
        self.radiosity_on = True
        self.radiosity_at = c[0]
        if getattr(self, "no_radiosity_member_at", None) is not None:
            raise SceneError.at(self.no_radiosity_member_at, NO_RADIOSITY_MEMBER)
        return "radiosity", settings
