"""What a scene says about photons: global_settings { photons { } } and the photons { } blocks of
objects and lights, as POV-Ray 3.7's parser leaves them (its defaults)."""
from __future__ import annotations

from dataclasses import dataclass


@dataclass
class PhotonSettings:
    """global_settings { photons { ... } }: how densely photons are shot and how they are gathered."""
    spacing: float = 1.0            # the distance between photons at one unit from the light (times a target's)
    count: int = 0                  # or about how many to shoot: the spacing is estimated from it
    min_gather: int = 20
    max_gather: int = 100
    jitter: float = 0.4
    autostop: float = 0.5
    expand_tolerance: float = 0.2
    expand_min: int = 35
    max_trace_level: int = -1       # -1: the scene's max_trace_level
    adc_bailout: float = -1.0       # -1: the scene's adc_bailout
    radius: float = -1.0            # the smallest gather radius; -1: estimated from the photons
    radius_multiplier: float = 1.0
    media_radius: float = -1.0      # the media photons' smallest gather radius; -1: estimated
    media_radius_multiplier: float = 1.0
    media_steps: int = 0            # media { MAX_STEPS, FACTOR }: 0, no photons deposited in media
    media_spacing: float = 1.0      # their spacing along a photon's path, times the photons'
    origin: str = ""                # where the block is (FILE:LINE:COL)
    load_file: str | None = None    # a photon map file read instead of shooting (photon_file.py)
    save_file: str | None = None    # or the file the photons shot are written to


@dataclass
class PhotonFlags:
    """An object's or a light's photons { }: None where the block leaves a switch unset (POV-Ray's
    on and off flags are separate: unset is neither)."""
    target: float = 0.0             # the spacing multiplier of a target (0: not a target)
    refraction: bool | None = None
    reflection: bool | None = None
    collect: bool = True
    pass_through: bool = False
    area_light: bool = False        # lights: shoot from every point of the area light
    split_union: bool = True        # a union's members are POV-Ray's objects (targets) one by one

    def refracts(self, light: "PhotonFlags") -> bool:
        """Whether photons of ``light`` refract through this object (POV-Ray's merged flags)."""
        return _merged(self.refraction, light.refraction)

    def reflects(self, light: "PhotonFlags") -> bool:
        return _merged(self.reflection, light.reflection)


NO_FLAGS = PhotonFlags()


def _merged(obj, light) -> bool:
    """On where the object says on and the light does not say off, or the light on and the object not off."""
    return (obj is True and light is not False) or (light is True and obj is not False)
