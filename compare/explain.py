"""``povc explain SCENE.pov X Y [+W… +H…] [--out DIR]``: one pixel, shown as pictures.

Traces pixel (X, Y) with the recorder of ``tracer/explain_tree.py`` listening, walks the
primary ray through every node (``tracer/explain.py``), asks the isosurfaces, julia fractals
and height fields on the way what their searches did (``tracer/explain_shapes.py``), renders a
small picture of the scene, and writes DIR/index.html (``explain_page.py``, ``explain_plots.py``):
one self-contained page, no server, no network.  Exit 0, or 1 with a one-line message
(``FILE:LINE:COL: …`` for an error in the scene).
"""
from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

import numpy as np

import sdl
from tracer.explain import explain_ray
from tracer.explain_maps import MAPS, frame_map
from tracer.explain_shapes import height_field_view, isosurface_view, julia_view
from tracer.explain_tree import record_pixel
from tracer.image import to_uint8
from tracer.image_projection import camera_rays
from tracer.prepared_scene import PreparedScene
from tracer.scheduler import render_image
from tracer.shapes.height_field import HeightField
from tracer.shapes.isosurface import Isosurface
from tracer.shapes.julia import JuliaFractal

from . import options as pov_options
from . import povc
from .explain_page import STYLE, _e, _num, _r, _vec, csg_and_instances, label, ray_tree_svg, ray_tree_table, where
from .explain_plots import height_field_html, isosurface_html, julia_html, map_png

THUMBNAIL_WIDTH = 240
USAGE = "usage: povc explain SCENE.pov X Y [+W<n> +H<n> +L<dir>] [--out DIR]"


class ExplainError(Exception):
    """A problem to report in one line (exit 1)."""


class _Parser(argparse.ArgumentParser):
    """argparse, its usage errors raised as one-line ExplainErrors."""

    def error(self, message):
        raise ExplainError(message)


def _parser() -> argparse.ArgumentParser:
    p = _Parser(prog="povc explain", allow_abbrev=False, add_help=True,
                                description="Write one self-contained HTML page showing what the tracer "
                                            "did for one pixel: the ray tree, CSG interval lists, "
                                            "instancing, isosurface root search, fractal and height "
                                            "field views.")
    p.add_argument("scene", help="the .pov scene")
    p.add_argument("x", nargs="?", type=int, help="pixel column (0 is the left)")
    p.add_argument("y", nargs="?", type=int, help="pixel row (0 is the top)")
    p.add_argument("--out", metavar="DIR", help="folder for index.html (default: out/explain/SCENE-X-Y)")
    p.add_argument("--map", choices=tuple(MAPS),
                   help="instead of a pixel's page, a false-colour map of one quantity over the whole frame, "
                        "with a colour bar: " + "; ".join(f"{k}: {v}" for k, v in MAPS.items()))
    return p


def explain_page(scene_path: Path, x: int, y: int, opts) -> str:
    """The HTML page for pixel (x, y) of the scene rendered at the options' size."""
    width, height = opts.width, opts.height
    if not (0 <= x < width and 0 <= y < height):
        raise ExplainError(f"pixel ({x}, {y}) is outside the {width}x{height} image")
    model = povc.load(scene_path, opts)
    ps = PreparedScene(model)
    o, d, made = camera_rays(model.camera, width, height, [float(x)], [float(y)])
    report = explain_ray(model, o[0], d[0], ps)
    tree = record_pixel(model, width, height, x, y, ps)
    if not made[0]:
        # outside a fisheye's or omnimax's circle: the integrator traced a placeholder ray and blackened it
        tree.rays.clear()
        report.nodes.clear()
    tw = min(width, THUMBNAIL_WIDTH)
    th = max(1, round(height * tw / width))
    thumbnail = to_uint8(render_image(model, tw, th)[0])
    leaves = report.leaves
    primary = tree.rays[0] if tree.rays else None
    hit_t = primary.t if primary is not None and np.isfinite(primary.t) else None

    shapes = []
    for row in report.nodes:
        node = row.node
        if isinstance(node, Isosurface):
            shapes.append(isosurface_html(node, isosurface_view(node, row.local_origin, row.local_direction)))
        elif isinstance(node, JuliaFractal) and row.intervals:
            shapes.append(julia_html(node, julia_view(node, row.local_origin, row.local_direction)))
        elif isinstance(node, HeightField) and row.intervals:
            shapes.append(height_field_html(node, height_field_view(node, row.local_origin, row.local_direction)))
    csg, instances = csg_and_instances(report, hit_t)
    shadow_count = sum(len(r.shadows) for r in tree.rays)
    if primary is None:
        summary = "POV-Ray makes no ray through this pixel for this camera."
    elif hit_t is None:
        summary = "The primary ray meets nothing: the pixel is the background."
    else:
        obj = leaves.get(primary.leaf)
        summary = (f"The primary ray from {_vec(primary.origin)} along {_vec(primary.direction)} hits "
                   f"<b>{_e(label(obj))}</b> at t = {_num(primary.t)}, the point {_vec(primary.point)}.")
    colour = " ".join(f"{c:.4f}" for c in tree.color[:3])
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>povc explain {_e(scene_path.name)} ({x}, {y})</title>
<style>{STYLE}</style></head><body>
<h1>{_e(scene_path.name)}: pixel ({x}, {y}) of {width}&times;{height}</h1>
<p class="summary" data-hit-where="{_e(where(leaves.get(primary.leaf)) if hit_t is not None else '')}"
 data-hit-t="{_r(hit_t if hit_t is not None else np.inf)}" data-color="{' '.join(_r(c) for c in tree.color[:3])}">
{summary} The pixel's colour (linear): {colour}. {len(tree.rays)} rays and {shadow_count} shadow rays were traced.</p>
<p class="note">Traced by povc's numpy integrator with a recorder listening at its stages (closest hit,
shadow rays, reflection, refraction): the data below are the tracer's own, not a second computation.</p>
<h2>The ray tree</h2>
<div class="side">{ray_tree_svg(tree, model.camera, width, height, thumbnail)}
<p class="note">Red square: the pixel. White circle: the primary hit; cyan: reflected rays; magenta:
refracted; yellow dashes: shadow rays that reach their light; red dashes: blocked ones, up to the blocker.</p></div>
<div>{ray_tree_table(tree, leaves)}</div>
<h2>CSG on interval lists</h2>
<p class="note">Each CSG node along the primary ray: its operands' intervals along t (where the ray is
inside them), and its own result. Dashed boxes: intervals the sliver tolerance removed. The vertical
line: the hit the tracer chose.</p>
{csg}
<h2>Instancing</h2>
<p class="note">An instance keeps one stored object and carries the ray into its space by the inverse
transform. The direction is not renormalised, so the same t names the same point on both rays.</p>
{instances}
<h2>Isosurfaces, fractals and height fields</h2>
{''.join(shapes) or "<p class='note'>The primary ray meets no isosurface, julia fractal or height field.</p>"}
</body></html>
"""


def write_map(scene_path: Path, kind: str, opts, out: Path) -> Path:
    """DIR/map-KIND.png for the scene at the options' size; prints the map's range."""
    model = povc.load(scene_path, opts)
    m = frame_map(model, opts.width, opts.height, kind)
    out.mkdir(parents=True, exist_ok=True)
    path = out / f"map-{kind}.png"
    path.write_bytes(map_png(m, scene_path.name))
    known = m.values[np.isfinite(m.values)]
    if known.size:
        y, x = np.unravel_index(np.nanargmax(m.values), m.values.shape)
        print(f"{kind}: {known.min():.4g} .. {known.max():.4g} (the largest at pixel ({x}, {y})) over "
              f"{known.size} of {m.values.size} pixels")
    else:
        print(f"{kind}: applies to no pixel of this frame")
    return path


def main_explain(argv=None) -> int:
    """``povc explain``: write the page; 0, or 1 with a one-line message."""
    argv = list(sys.argv[1:] if argv is None else argv)
    if any(a in ("-h", "--help") for a in argv):
        _parser().print_help()
        return 0
    try:
        pov_args, rest = pov_options.split_args(argv)
        opts = pov_options.parse(pov_args)
        args = _parser().parse_args(rest)
        if not args.map and (args.x is None or args.y is None):
            raise ExplainError(USAGE)
        scene = Path(args.scene)
        if not scene.is_file():
            raise ExplainError(f"scene not found: {args.scene}")
        if args.map:
            out = Path(args.out) if args.out else Path("out", "explain", scene.stem)
            written = write_map(scene, args.map, opts, out)
        else:
            page = explain_page(scene, args.x, args.y, opts)
            out = Path(args.out) if args.out else Path("out", "explain", f"{scene.stem}-{args.x}-{args.y}")
            out.mkdir(parents=True, exist_ok=True)
            written = out / "index.html"
            written.write_text(page, encoding="utf-8")
    except sdl.SceneError as e:
        print(str(e), file=sys.stderr)
        return 1
    except (ExplainError, pov_options.OptionsError, ValueError) as e:
        print(f"povc explain: {e}", file=sys.stderr)
        return 1
    except OSError as e:
        print(f"povc explain: {e}", file=sys.stderr)
        return 1
    except Exception as e:            # a bug in povc: one line, no traceback (POVC_DEBUG=1 shows it)
        if os.environ.get("POVC_DEBUG"):
            raise
        print(f"povc explain: internal error ({type(e).__name__}: {e}); rerun with POVC_DEBUG=1 "
              "for the traceback", file=sys.stderr)
        return 1
    print(written)
    return 0


if __name__ == "__main__":
    sys.exit(main_explain())
