"""photons { ... } in global_settings, objects and lights (``tracer/photons/settings.py``), with
POV-Ray's checks of their values."""
from __future__ import annotations

import dataclasses

from tracer.photons.photon_file import PhotonFileError, read_surface_photons
from tracer.photons.settings import PhotonFlags, PhotonSettings

from ..values import to_float


@dataclasses.dataclass
class ObjectPhotons:
    """An object's photons { } as read: the switches it sets, applied in order."""
    items: list


@dataclasses.dataclass
class LightPhotons:
    """A light_source's photons { } as read."""
    items: list


class PhotonRules:
    """The rules of the three photons blocks."""

    def photons_global(self, c):
        s = PhotonSettings(origin=self.origin())
        for i, (name, value) in enumerate(c):
            if name == "noop":
                continue
            if name == "media":
                s.media_steps, s.media_spacing = value
            elif name == "save_file":
                # POV-Ray keeps one file name: the last of load_file and save_file decides
                if not isinstance(value, str):
                    self.fail(i, "expected the photon map file's name")
                s.save_file = value if self.write_file is None else self.convert(i, value, self.write_file)
                s.load_file = None
            elif name == "load_file":
                s.save_file = None
                s.load_file = self.data_file(i, value, "photon map file")
                try:
                    read_surface_photons(s.load_file)      # checked here, read again when the photons are
                except (OSError, PhotonFileError) as e:
                    self.fail(i, f"Could not load photon map ({value}): {e}")
            elif name == "gather":
                s.min_gather, s.max_gather = value
            elif name == "expand_thresholds":
                s.expand_tolerance, s.expand_min = value
            elif name == "radius":
                s.radius, s.radius_multiplier, s.media_radius, s.media_radius_multiplier = value
            else:
                setattr(s, name, value)
        if s.max_gather <= 0:
            # POV-Ray: a max gather count of 0 means no photon map
            return "photons", None
        if s.min_gather < 0:
            self.fail(0, "min_gather_count cannot be negative.")
        if s.min_gather > s.max_gather:
            self.fail(0, "min_gather_count must be less than max_gather_count.")
        if s.count == 0 and s.spacing <= 0:
            self.fail(0, "photons { spacing } must be greater than zero")
        if s.count < 0:
            self.fail(0, "photons { count } must be greater than zero")
        return "photons", s

    def _float(self, c, i, what):
        return self.convert(i, c[i], to_float, f"a float {what}")

    def ph_spacing(self, c):
        return "spacing", self._float(c, 0, "spacing")

    def ph_count(self, c):
        return "count", int(self._float(c, 0, "count"))

    def ph_gather(self, c):
        return "gather", (int(self._float(c, 0, "gather")), int(self._float(c, 1, "gather")))

    def ph_media(self, c):
        steps = int(self._float(c, 1, "media"))     # after the MEDIA token
        if steps < 0:
            self.fail(1, "max media steps must be non-negative.")
        factor = 1.0 if c[2] is None else self._float(c, 2, "media")
        if factor <= 0.0:
            self.fail(2, "media spacing factor must be greater than zero.")
        return "media", (steps, factor)

    def ph_jitter(self, c):
        return "jitter", self._float(c, 0, "jitter")

    def ph_max_trace_level(self, c):
        return "max_trace_level", int(self._float(c, 0, "max_trace_level"))

    def ph_adc_bailout(self, c):
        return "adc_bailout", self._float(c, 0, "adc_bailout")

    def ph_autostop(self, c):
        return "autostop", self._float(c, 0, "autostop")

    def ph_expand_thresholds(self, c):
        tolerance, count = self._float(c, 0, "expand_thresholds"), self._float(c, 1, "expand_thresholds")
        # POV-Ray warns and clamps negative thresholds to 0
        return "expand_thresholds", (max(0.0, tolerance), max(0, int(count)))

    def ph_radius(self, c):
        # radius [surface gather radius], [its multiplier], [media radius], [its multiplier]
        if len(c) > 4:
            self.fail(4, "photons { radius } takes at most four values")
        vals = [self._float(c, i, "radius") for i in range(len(c))] + [-1.0, 1.0, -1.0, 1.0][len(c):]
        return "radius", tuple(vals)

    def ph_load_file(self, c):
        return "load_file", c[0]

    def ph_save_file(self, c):
        return "save_file", c[0]

    def photons_object(self, c):
        return ObjectPhotons(list(c))

    def photons_light(self, c):
        return LightPhotons(list(c))

    def ph_target(self, c):
        return "target", 1.0 if c[0] is None else self._float(c, 0, "target")

    def _on(self, c, what, default=None):
        if c[0] is None:
            return default
        return self._float(c, 0, what) > 0.0

    def ph_refraction(self, c):
        return "refraction", int(self._float(c, 0, "refraction")) != 0

    def ph_reflection(self, c):
        return "reflection", int(self._float(c, 0, "reflection")) != 0

    def ph_collect(self, c):
        return "collect", self._on(c, "collect", True)

    def ph_pass_through(self, c):
        return "pass_through", True if c[0] is None else int(self._float(c, 0, "pass_through")) != 0

    def split_union(self, c):
        # an object modifier: whether POV-Ray links a union's members to the scene one by one
        return ObjectPhotons([("split_union", int(self._float(c, 0, "split_union")) != 0)])

    def ph_area_light(self, c):
        return "area_light", True


def object_flags(mod: ObjectPhotons, flags: PhotonFlags | None) -> PhotonFlags:
    """The object's photon flags after its photons { } block (or split_union) ``mod``."""
    flags = PhotonFlags() if flags is None else dataclasses.replace(flags)
    for name, value in mod.items:
        if name == "target":
            flags.target = max(value, 0.0)
        else:
            setattr(flags, name, value)
    if flags.pass_through and flags.target > 0 and flags.refraction is not False:
        # POV-Ray: "Cannot use pass_through with refraction & target."
        if flags.refraction:
            flags.pass_through = False
        else:
            flags.refraction = False
    return flags


def light_flags(mod: LightPhotons) -> PhotonFlags:
    """A light's photon flags from its photons { } block."""
    flags = PhotonFlags()
    for name, value in mod.items:
        setattr(flags, name, value)
    return flags
