"""``make teaching``: docs/teaching/, the course notes' topics walked through with the project's scenes.

    python -m compare.teaching [DIR]        (default docs/teaching)

For each topic, a short text in the notes' order, the ``povc explain`` page of one chosen pixel
(``explain.explain_page``) and, where it helps, a map over the frame (``explain.write_map``):
regenerated from the tracer every time, so the pictures never go stale.
"""
from __future__ import annotations

import os
import sys
from dataclasses import dataclass
from pathlib import Path

from . import options as pov_options
from .explain import explain_page, write_map
from .explain_page import STYLE, _e

ROOT = Path(__file__).resolve().parent.parent
SIZE = ("+W160", "+H120")


@dataclass
class Topic:
    slug: str
    title: str
    text: str                  # HTML: what to look at
    pixels: list               # [(scene file in scenes/ or a path in the repository, x, y, what the pixel shows)]
    maps: list                 # [(scene, map kind)]


TOPICS = [
    Topic("normals", "The normal on implicit surfaces",
          "An implicit surface f(x) = 0 has the gradient of f as its normal. POV-Ray approximates it by "
          "forward differences, f(x + &epsilon;) - f(x) per axis, with &epsilon; the isosurface's accuracy; "
          "central differences, f(x + &epsilon;) - f(x - &epsilon;), are one order more accurate; povc can "
          "also differentiate the function exactly. The pixel pages list the three normals at the hit "
          "and the angles between them; the map shows the forward/exact angle over the whole frame.",
          [("20_iso_sphere_torus.pov", 50, 60, "a blended sphere and torus")],
          [("20_iso_sphere_torus.pov", "normals")]),
    Topic("isosurface", "Finding the surface: the isosurface root search",
          "Along the ray, h(t) = f(o + t d) - threshold is sampled by halving the span inside the container; "
          "a piece is dropped when max_gradient says h cannot reach zero inside it. Each page plots h along "
          "the ray with the search's evaluations numbered in order, and draws every piece the search looked "
          "at as a bar at its halving depth: halved, dropped by the bound (h(a) + h(b) against max_gradient "
          "|D| (b - a), listed per piece), too short, the root where it stopped, and the pieces it never "
          "needed. Here a piece is dropped although h changes sign inside it: a missed root. Where the function is steeper than "
          "max_gradient, the search may step over roots: the gradient map shows where, with max_gradient "
          "marked on its colour bar; the steps map shows where the search works hardest (the silhouette).",
          [("26_iso_max_gradient.pov", 80, 60, "max_gradient set too low")],
          [("26_iso_max_gradient.pov", "gradient"), ("26_iso_max_gradient.pov", "steps")]),
    Topic("instancing", "Instancing: transform the ray, not the object",
          "A transformed shape is intersected as its canonical self: the ray is carried into object space "
          "by the inverse transform, P'(t) = M<sup>-1</sup>o + t M<sup>-1</sup>d, intersected there, and "
          "the point and normal carried back. Since the direction is not renormalised, t is the same on "
          "both rays: the notes' <i>t := ?</i> The pages draw both rays side by side. A declared object "
          "placed many times (object { Post }) is stored once: each placement is such a transform.",
          [("15_ellipsoid.pov", 60, 50, "an ellipsoid: a scaled, rotated unit sphere"),
           ("16_instances.pov", 80, 40, "a ring of instances of one declared union, itself instanced")],
          []),
    Topic("csg", "CSG on interval lists",
          "Each primitive reports every interval of t where the ray is inside it; a CSG node combines its "
          "operands' lists by its set operation and passes the result up; the hit is the result's first "
          "crossing. The result can be non-contiguous: the hollow shell B - A leaves two intervals. "
          "Intervals too small to be real (coincident faces) are removed: the bars mark any such sliver.",
          [("11_csg_classic.pov", 80, 60, "the classic difference"),
           ("12_csg_noncontiguous.pov", 80, 60, "a hollow shell: two separate intervals"),
           ("14_csg_tori.pov", 50, 50, "an intersection of tori"),
           ("25_iso_csg.pov", 80, 60, "CSG with an isosurface operand")],
          []),
    Topic("raytree", "The ray tree: shadows, reflection, refraction",
          "At each hit, one shadow ray per light (blocked or not, and by which object), then reflected and "
          "refracted rays one level deeper, each with the weight that decides (against adc_bailout) whether "
          "it is traced at all.",
          [("06_reflection.pov", 80, 70, "mirror balls: reflections two levels deep, shadows blocked"),
           ("28_glass.pov", 40, 60, "a glass sphere: refraction in and out")],
          []),
    Topic("cameras", "Cameras: a ray for every image point",
          "A camera is a map from image points to rays; a pinhole maps the image plane's grid straight, "
          "the other types bend it into angles. The ray tree is drawn where the camera sees each point "
          "along each ray, found by running the camera's own rays backwards, so under a fisheye or a "
          "panoramic camera the shadow rays are curves. The maps work the same for every camera: each "
          "evaluation of a search is counted at the pixel whose ray made it.",
          [("tests/data/cameras/fisheye.pov", 84, 64, "a fisheye camera (200 degrees): the red sphere"),
           ("tests/data/cameras/panoramic.pov", 84, 64, "a panoramic camera: the red sphere")],
          []),
    Topic("fractals", "Fractals and terrain",
          "Fractals are ray-traced by recursion on demand: the sphereflake is a macro that recurses to depth 4; "
          "a julia fractal is a 4D iteration whose escape count along the ray the page plots, and the map "
          "counts the iterations each pixel's search ran. Terrain: a "
          "height field's walk through its grid (the cells it tested), and a ridged multifractal isosurface.",
          [("31_sphereflake.pov", 80, 60, "a recursive sphereflake (a union of 7381 spheres)"),
           ("30_julia.pov", 80, 60, "a quaternion julia fractal"),
           ("33_height_field_function.pov", 80, 70, "a height field from a function"),
           ("34_terrain_ridged.pov", 80, 70, "ridged multifractal terrain")],
          [("30_julia.pov", "iterations")]),
]


def _scene(name: str) -> Path:
    """scenes/NAME (or NAME itself, a path in the repository) as the pages should name it: relative to
    where the command runs (make: the repository)."""
    return Path(os.path.relpath(ROOT / name if "/" in name else ROOT / "scenes" / name))


def build(out: Path) -> list[Path]:
    """Write DIR/index.html, one page per chosen pixel and the maps; returns the files written."""
    out.mkdir(parents=True, exist_ok=True)
    opts = pov_options.parse(list(SIZE))
    written, sections = [], []
    for topic in TOPICS:
        items = []
        for scene, x, y, what in topic.pixels:
            name = f"{Path(scene).stem}-{x}-{y}.html"
            (out / name).write_text(explain_page(_scene(scene), x, y, opts), encoding="utf-8")
            written.append(out / name)
            items.append(f"<li><a href='{name}'>{_e(scene)}, pixel ({x}, {y})</a>: {_e(what)}</li>")
        maps = []
        for scene, kind in topic.maps:
            folder = out / f"maps-{Path(scene).stem}"
            path = write_map(_scene(scene), kind, opts, folder)
            written.append(path)
            rel = path.relative_to(out).as_posix()
            maps.append(f"<figure><img src='{rel}' alt='{_e(kind)} map of {_e(scene)}' width='480'>"
                        f"<figcaption>{_e(scene)}: povc explain --map {kind}</figcaption></figure>")
        sections.append(f"<h2 id='{topic.slug}'>{_e(topic.title)}</h2><p>{topic.text}</p>"
                        f"<ul>{''.join(items)}</ul>{''.join(maps)}")
    toc = "".join(f"<li><a href='#{t.slug}'>{_e(t.title)}</a></li>" for t in TOPICS)
    index = (f"<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'><title>povc: what the tracer does"
             f"</title><style>{STYLE}</style></head><body><h1>What the tracer does, as pictures</h1>"
             f"<p>The course notes' topics, each shown on the project's scenes by <code>povc explain</code> "
             f"({' '.join(SIZE)}). Regenerate with <code>make teaching</code>.</p><ol>{toc}</ol>"
             f"{''.join(sections)}</body></html>")
    (out / "index.html").write_text(index, encoding="utf-8")
    return [out / "index.html"] + written


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    out = Path(argv[0]) if argv else ROOT / "docs" / "teaching"
    for path in build(out):
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
