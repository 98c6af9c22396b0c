"""``fade_distance`` and ``fade_power``: light dimmed with the distance it travels.

When both are set (fade_power > 0, fade_distance not 0), light at distance d is scaled by
2 / (1 + (d / fade_distance)^fade_power), whatever the light's type (POV-Ray's Attenuate_Light).
"""
from ..compiled.jit import kernel
from .base import LIGHT


@kernel(inline=True)
def faded(spec, k, depth, att):
    """The attenuation ``att`` of light ``k`` after it has come ``depth`` to the point."""
    if spec[k, LIGHT.FADES] != 0 and att > 0:
        att = att * (2.0 / (1.0 + (depth / spec[k, LIGHT.FADE_DISTANCE]) ** spec[k, LIGHT.FADE_POWER]))
    return att


def fades(light) -> bool:
    """Whether the light fades at all."""
    return light.fade_power > 0 and abs(light.fade_distance) > 1e-10


def fill(light) -> dict:
    """Its fields of the light's row."""
    return {LIGHT.FADE_DISTANCE: light.fade_distance, LIGHT.FADE_POWER: light.fade_power,
            LIGHT.FADES: float(fades(light))}
