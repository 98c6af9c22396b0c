"""``povc ray``: trace the primary ray through one pixel and show every node's intervals.

    povc ray scenes/11_csg_classic.pov 80 60 +W160 +H120

prints, for each node of the scene tree that the ray meets, the interval
list it produced (entry t, exit t, and which leaf surface made each end),
then the final hit: t, point, normal and object.
"""
from __future__ import annotations

from pathlib import Path

from tracer.explain import explain_ray, format_report
from tracer.image_projection import camera_rays

from .options import RenderOptions
from .povc import load


def explain_pixel(scene_path, x: int, y: int, options: RenderOptions) -> str:
    model = load(Path(scene_path), options)
    if not (0 <= x < options.width and 0 <= y < options.height):
        raise ValueError(f"pixel ({x}, {y}) is outside the {options.width}x{options.height} image")
    o, d, _ = camera_rays(model.camera, options.width, options.height, [float(x)], [float(y)])
    report = explain_ray(model, o[0], d[0])
    return f"pixel ({x}, {y}) of {options.width}x{options.height}\n" + format_report(report)
