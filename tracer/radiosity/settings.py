"""global_settings { radiosity { ... } }: the values of the block and those derived per bounce."""
from __future__ import annotations

from dataclasses import dataclass

# POV-Ray's limits for the block's values (radiosity.h)
MAX_NEAREST_COUNT = 20
MAX_RECURSION_LIMIT = 20
DIRECTION_POOL = 1600            # the sample directions drawn from unless ``count`` names more


@dataclass
class RadiositySettings:
    """The radiosity block, with POV-Ray 3.7's defaults."""
    brightness: float = 1.0
    count: int = 35
    pool: int = DIRECTION_POOL                # ``count N, M``: M, the directions the samples cycle through
    error_bound: float = 1.8
    gray_threshold: float = 0.0
    low_error_factor: float = 0.5
    minimum_reuse: float = 0.015
    maximum_reuse: float = 0.2
    nearest_count: int = 5
    recursion_limit: int = 2
    max_sample: float = -1.0
    adc_bailout: float = 0.01
    normal: bool = False
    media: bool = False
    subsurface: bool = False       # its sample rays see subsurface light (tracer/subsurface)
    pretrace_start: float = 0.08
    pretrace_end: float = 0.04
    always_sample: bool = False
    default_importance: float = 1.0           # #default { radiosity { importance } }'s last value: misses' importance

    def bounce(self, depth: int) -> "Bounce":
        """What POV-Ray derives for samples taken ``depth`` bounces below the image (0: seen directly)."""
        return Bounce(rays=max(5, int(self.count * 0.5 ** depth)),
                      reuse_count=self.nearest_count if depth == 0 else (min(2, self.nearest_count) if depth == 1 else 1),
                      error_factor=2.0 ** depth,
                      min_reuse=self.minimum_reuse * 2.0 ** depth,
                      max_reuse=self.maximum_reuse * 2.0 ** depth,
                      trace_level=int(1.5 * (depth + 1)),
                      weight=(0.5 * self.brightness) ** (depth + 1))


@dataclass(frozen=True)
class Bounce:
    """Per-bounce values (POV-Ray's RadiosityRecursionSettings)."""
    rays: int                 # sample rays per new sample
    reuse_count: int          # cached samples' weight (x4) enough not to take a new one
    error_factor: float       # scales the error bound
    min_reuse: float          # a sample's radius, at least this fraction of its distance to the camera
    max_reuse: float          # and at most this one
    trace_level: int          # trace level sample rays start at
    weight: float             # their weight, for adc_bailout
