"""global_settings { ... } and #default { ... }: settings for the whole scene."""
from __future__ import annotations

import sys

import numpy as np

from tracer import Settings

from ..checks import positive, trace_level
from ..materials import NormalEdit, PigmentEdit, TextureEdit, flatten
from ..values import to_color
from tracer.textures import is_composite


class SettingsRules:
    """The rules of global_settings and #default."""

    def default_stmt(self, c):
        texture = self.default_texture.copy()
        for item in c[2:]:                      # after [#] default
            if item is None:                    # (radiosity { importance }: the compiler keeps it)
                continue
            if isinstance(item, TextureEdit):
                texture = item.build(texture)
                if is_composite(texture):
                    self.fail(2, "the default texture cannot be layered or patterned")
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
        return "assumed_gamma", positive(self.num(c, 0), "the gamma value")

    def max_trace_level(self, c):
        return "max_trace_level", trace_level(self.num(c, 0), self.token(0))

    def adc_bailout(self, c):
        return "adc_bailout", self.num(c, 0)

    def noise_generator(self, c):
        n = self.num(c, 0, "a float noise_generator")
        if int(n) not in (1, 2, 3):
            self.fail(0, "noise_generator must be 1, 2 or 3")
        return "noise_generator", int(n)

    def irid_wavelength(self, c):
        """The wavelengths (red, green, blue) thin films interfere at (``irid`` finishes)."""
        v = c[0]
        rgb = np.full(3, v) if isinstance(v, float) else np.asarray(self.convert(0, v, to_color)[:3], dtype=float)
        return "irid_wavelength", rgb

    def number_of_waves(self, c):
        """number_of_waves: how many wave sources ripples and waves sum (at least 1, as POV-Ray makes it)."""
        return "number_of_waves", max(1, int(self.num(c, 0, "a float number_of_waves")))

    def hf_gray_16(self, c):
        """Ignored since POV-Ray 3.7, with its warning: grey output is an option (+FNg), not the scene's."""
        t = c[0]
        sys.stderr.write(f"{t.filename}:{t.line}:{t.column}: warning: in POV-Ray 3.7 and later 'hf_gray_16' "
                         "is an option (+FNg, Grayscale_Output=true), not a global setting; it is ignored here\n")
        return "hf_gray_16", None

    def charset_name(self, c):
        return str(c[0])

    def charset(self, c):
        # strings read from here on follow it (sdl.charset), and text { } picks its fonts' tables by it
        self.string_charset.name = c[0]
        return "charset", None

    def ambient_light(self, c):
        v = c[0]
        rgb = np.full(3, v) if isinstance(v, float) else np.asarray(self.convert(0, v, to_color)[:3])
        return "ambient_light", rgb


def settings_from(items, settings: Settings) -> Settings:
    for name, value in items:
        if value is not None:
            setattr(settings, name, value)
    return settings
