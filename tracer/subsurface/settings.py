"""global_settings { mm_per_unit  subsurface { samples A, B  radiosity B } }: POV-Ray 3.7's
subsurface light transport settings (its defaults: 50 and 50 samples, no radiosity)."""
from __future__ import annotations

from dataclasses import dataclass


@dataclass
class SubsurfaceSettings:
    """``samples_diffuse``: the points on the surface each hit gathers light from (the diffuse
    dipole's); ``samples_single``: the depths along the refracted eye ray per colour channel
    (single scattering); ``radiosity``: whether those points gather radiosity's light too."""
    samples_diffuse: int = 50
    samples_single: int = 50
    radiosity: bool = False
