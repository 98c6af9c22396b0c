"""The ``povc explain`` page: one pixel's ray tree, CSG interval bars, instancing and shape views as one
self-contained HTML file (inline SVG, PNGs as data URIs; no script, no external reference).

Everything drawn comes from the records of ``tracer/explain_tree.py`` (the ray tree),
``tracer/explain.py`` (interval lists, node-space rays) and ``tracer/explain_shapes.py``;
the page only lays them out, placing world points on the thumbnail where the camera sees them
(``tracer/image_projection.py``, for every camera type).  Every number a test may check is also written, full precision,
in a ``data-`` attribute of the element that draws it.
"""
from __future__ import annotations

import base64
import html
import io
import struct
import zlib

import numpy as np

from tracer.csg import CSG
from tracer.explain_shapes import NORMAL_METHODS
from tracer.image_projection import image_points
from tracer.instance import Instance

RAY_COLOURS = {"primary": "#ffffff", "reflected": "#33ddff", "refracted": "#ff66ff",
               "total internal reflection": "#ff9933"}
SHADOW_FREE, SHADOW_BLOCKED = "#ffee44", "#ff3333"
SEGMENT_POINTS = 24           # points along each drawn ray, closer together near its start
MAX_LANES = 16                 # a CSG node with more operands shows only those the ray meets
BAR_COLOURS = ["#4e79a7", "#59a14f", "#9c755f", "#b07aa1", "#76b7b2", "#edc948"]
STYLE = """
body { font-family: sans-serif; margin: 1.5em; color: #222; max-width: 1100px; }
h1 { font-size: 1.4em; } h2 { font-size: 1.15em; margin-top: 2em; border-bottom: 1px solid #ccc; }
table { border-collapse: collapse; font-size: 0.9em; } td, th { border: 1px solid #ddd; padding: 2px 6px; }
th { background: #f3f3f3; } code { font-size: 0.95em; } .note { color: #555; font-size: 0.9em; }
svg.raytree image { image-rendering: pixelated; }
.blocked { color: #b00; } .free { color: #070; } .side { display: inline-block; vertical-align: top; margin-right: 2em; }
"""


# -- small pieces ------------------------------------------------------------------------------------
def png_data_uri(pixels: np.ndarray) -> str:
    """An 8-bit RGB image (H, W, 3) as a ``data:image/png`` URI (zlib alone: no image library)."""
    pixels = np.ascontiguousarray(pixels, np.uint8)
    h, w = pixels.shape[:2]
    raw = b"".join(b"\x00" + pixels[row].tobytes() for row in range(h))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
           + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))
    return "data:image/png;base64," + base64.b64encode(png).decode("ascii")


def figure_data_uri(fig) -> str:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=90, bbox_inches="tight")
    return "data:image/png;base64," + base64.b64encode(buf.getvalue()).decode("ascii")


def _e(text) -> str:
    return html.escape(str(text), quote=True)


def _num(v) -> str:
    return "inf" if v == np.inf else "-inf" if v == -np.inf else f"{v:.6g}"


def _r(v) -> str:
    """A float in full precision (repr), for the data- attributes tests read back."""
    return repr(float(v))


def _vec(v) -> str:
    return "&lt;" + ", ".join(f"{c:.4g}" for c in v) + "&gt;"


def where(node) -> str:
    """FILE:LINE of the SDL statement that made ``node`` (empty when it came from Python)."""
    if node is None or not node.origin:
        return ""
    return node.origin.rsplit(":", 1)[0]


def label(node) -> str:
    if node is None:
        return "?"
    return f"{node.name} ({where(node)})" if where(node) else node.name


# -- the ray tree --------------------------------------------------------------------------------------
def ray_tree_svg(tree, camera, width, height, thumbnail) -> str:
    """The thumbnail with every ray of the tree drawn where the camera sees it (for any camera: a
    segment is drawn as a polyline of points along it, so bending cameras show it curved)."""
    th, tw = thumbnail.shape[:2]
    sx, sy = tw / width, th / height
    segments, circles = [], []          # (a, b, colour, dash, title); (point, colour)
    for ray in tree.rays:
        far = ray.point if np.isfinite(ray.t) else ray.origin + 1e3 * ray.direction
        if ray.kind != "primary":
            segments.append((ray.origin, far, RAY_COLOURS[ray.kind], "",
                             f"ray {ray.index}: {ray.kind}, level {ray.level}"))
        for s in ray.shadows:
            end = s.origin + (s.blocker_t if s.blocked else s.distance) * s.direction
            segments.append((s.origin, end, SHADOW_BLOCKED if s.blocked else SHADOW_FREE, "2,1",
                             f"shadow ray of ray {ray.index} to light {s.light}: {'blocked' if s.blocked else 'free'}"))
        if np.isfinite(ray.t):
            circles.append((ray.point, RAY_COLOURS[ray.kind]))
    along = np.linspace(0.0, 1.0, SEGMENT_POINTS)[:, None] ** 2
    points = [a + along * (b - a) for a, b, *_ in segments] + [p[None, :] for p, _ in circles]
    seen = image_points(camera, width, height, np.concatenate(points)) * [sx, sy] if points else np.zeros((0, 2))
    parts = [f'<svg width="{2 * tw}" height="{2 * th}" '
             f'viewBox="0 0 {tw} {th}" class="raytree">',
             f'<image width="{tw}" height="{th}" href="{png_data_uri(thumbnail)}"/>']
    for k, (_, _, colour, dash, what) in enumerate(segments):
        style = f' stroke-dasharray="{dash}"' if dash else ""
        for run in _visible_runs(seen[k * SEGMENT_POINTS:(k + 1) * SEGMENT_POINTS], tw):
            xy = " ".join(f"{x:.2f},{y:.2f}" for x, y in run)
            parts.append(f'<polyline points="{xy}" fill="none" stroke="{colour}" stroke-width="0.8"{style}>'
                         f'<title>{_e(what)}</title></polyline>')
    for k, (_, colour) in enumerate(circles):
        p = seen[len(segments) * SEGMENT_POINTS + k]
        if not np.isnan(p).any():
            parts.append(f'<circle cx="{p[0]:.2f}" cy="{p[1]:.2f}" r="1.6" fill="none" '
                         f'stroke="{colour}" stroke-width="0.6"/>')
    px, py = (tree.x + 0.5) * sx, (tree.y + 0.5) * sy
    parts.append(f'<rect x="{px - 2.5:.2f}" y="{py - 2.5:.2f}" width="5" height="5" fill="none" '
                 f'stroke="#ff0000" stroke-width="0.7"><title>pixel ({tree.x}, {tree.y})</title></rect>')
    parts.append("</svg>")
    return "".join(parts)


def _visible_runs(q, span):
    """The stretches of projected points q (M, 2) to join: split where a point is unseen or the
    picture jumps (a panoramic or spherical camera's seam)."""
    runs, run = [], []
    for p in q:
        if np.isnan(p).any() or (run and np.abs(p - run[-1]).max() > span / 4):
            if len(run) > 1:
                runs.append(run)
            run = [] if np.isnan(p).any() else [p]
            continue
        run.append(p)
    if len(run) > 1:
        runs.append(run)
    return runs


def ray_tree_table(tree, leaves) -> str:
    rows = ["<table class='rays'><tr><th>ray</th><th>from</th><th>kind</th><th>level</th><th>weight</th>"
            "<th>t</th><th>object hit (SDL)</th><th>colour brought back</th></tr>"]
    for r in tree.rays:
        obj = leaves.get(r.leaf) if np.isfinite(r.t) else None
        hit = _e(label(obj)) if np.isfinite(r.t) else "nothing: the background"
        colour = " ".join(f"{c:.4f}" for c in r.color) if r.color is not None else ""
        rows.append(f"<tr class='ray' data-index='{r.index}' data-kind='{_e(r.kind)}' data-t='{_r(r.t)}' "
                    f"data-level='{r.level}' data-weight='{_r(r.weight)}' data-parent='{r.parent}' data-leaf='{r.leaf}' data-where='{_e(where(obj))}'><td>{r.index}</td>"
                    f"<td>{'camera' if r.parent < 0 else f'ray {r.parent}'}</td><td>{_e(r.kind)}</td>"
                    f"<td>{r.level}</td><td>{r.weight:.4g}</td><td>{_num(r.t)}</td><td>{hit}</td>"
                    f"<td>{colour}</td></tr>")
    rows.append("</table>")
    rows.append("<h3>Shadow rays</h3><table class='shadows'><tr><th>from ray</th><th>light</th><th>distance</th>"
                "<th>verdict</th><th>light arriving</th></tr>")
    for r in tree.rays:
        traced = {s.light for s in r.shadows if s.at_hit}
        for k in range(len(tree.light_positions)) if np.isfinite(r.t) else ():
            if k not in traced:
                rows.append(f"<tr class='unlit' data-ray='{r.index}' data-light='{k}'><td>{r.index}</td>"
                            f"<td>{k} at {_vec(tree.light_positions[k])}</td><td></td><td>no shadow ray: the "
                            "surface faces away from this light, or the light is shadowless, or leaves the "
                            "point dark (a spotlight's cone, fading)</td><td></td></tr>")
        for s in r.shadows:
            if s.blocked:
                b = leaves.get(s.blocker_leaf)
                verdict = (f"<span class='blocked'>blocked at t={_num(s.blocker_t)} by {_e(label(b))}</span>")
            else:
                verdict = "<span class='free'>reaches the point</span>"
            if not s.at_hit:
                verdict += " (from a point along the ray: light scattered by media)"
            rows.append(f"<tr class='shadow' data-ray='{r.index}' data-light='{s.light}' data-at-hit='{int(s.at_hit)}' "
                        f"data-blocked='{int(s.blocked)}' data-blocker='{s.blocker_leaf}'><td>{r.index}</td>"
                        f"<td>{s.light} at {_vec(tree.light_positions[s.light])}</td><td>{_num(s.distance)}</td>"
                        f"<td>{verdict}</td><td>{' '.join(f'{c:.3g}' for c in s.passed)}</td></tr>")
    rows.append("</table>")
    return "".join(rows)


# -- CSG interval bars -----------------------------------------------------------------------------------
def _span(rows):
    finite = [v for row in rows for pair in row for v in pair if np.isfinite(v)]
    if not finite:
        return 0.0, 1.0
    lo, hi = min(finite), max(finite)
    pad = 0.08 * max(hi - lo, 1e-6)
    return lo - pad, hi + pad


def csg_bars_svg(row, hit_t) -> str:
    """One CSG node: a bar per operand (only those the ray meets, past MAX_LANES operands), the
    untrimmed and the final result along t."""
    names = [f"{'minus ' if i and row.node.operation == 'difference' else ''}{label(c)}"
             for i, (c, _) in enumerate(row.operands)]
    result = [(a, b) for a, b, _, _ in row.intervals]
    lanes = [(n, pairs, BAR_COLOURS[i % len(BAR_COLOURS)], "operand")
             for i, (n, (_, pairs)) in enumerate(zip(names, row.operands))]
    missed = 0
    if len(lanes) > MAX_LANES:
        kept = [lane for lane in lanes if lane[1]]
        missed, lanes = len(lanes) - len(kept), kept
    lanes.append((f"{row.node.operation} (result)", result, "#e15759", "result"))
    lo, hi = _span([p for _, p, _, _ in lanes])
    left, lane_h, plot_w = 260, 22, 560
    x = lambda t: left + (min(max(t, lo), hi) - lo) / (hi - lo) * plot_w
    h = lane_h * (len(lanes) + 2)
    out = [f'<svg width="{left + plot_w + 20}" height="{h}" class="csg" '
           f'data-node="{_e(label(row.node))}">']
    for k, (name, pairs, colour, role) in enumerate(lanes):
        y = lane_h * k + 4
        out.append(f'<text x="4" y="{y + 13}" font-size="11">{_e(name)}</text>')
        out.append(f'<line x1="{left}" y1="{y + 9}" x2="{left + plot_w}" y2="{y + 9}" stroke="#ccc"/>')
        for a, b in pairs:
            out.append(f'<rect class="bar {role}" x="{x(a):.2f}" y="{y + 2}" width="{max(x(b) - x(a), 1.0):.2f}" '
                       f'height="14" fill="{colour}" data-t-in="{_r(a)}" data-t-out="{_r(b)}">'
                       f'<title>{_num(a)} .. {_num(b)}</title></rect>')
    # what the sliver tolerance removed: untrimmed intervals (or gaps) the result lacks
    removed = _removed(row.untrimmed or [], result)
    y = lane_h * (len(lanes) - 1) + 4
    for a, b in removed:
        out.append(f'<rect class="sliver" x="{x(a) - 2:.2f}" y="{y}" width="{max(x(b) - x(a), 0) + 4:.2f}" '
                   f'height="18" fill="none" stroke="#000" stroke-dasharray="2,1" data-t-in="{_r(a)}" '
                   f'data-t-out="{_r(b)}"><title>sliver removed: {_num(a)} .. {_num(b)}</title></rect>')
    if hit_t is not None and lo <= hit_t <= hi:
        out.append(f'<line class="hit" x1="{x(hit_t):.2f}" y1="0" x2="{x(hit_t):.2f}" y2="{h - lane_h}" '
                   f'stroke="#000" stroke-width="1.5" data-t="{_r(hit_t)}"><title>the hit: t={_num(hit_t)}</title></line>')
    ty = h - 6
    for k in range(6):
        t = lo + (hi - lo) * k / 5
        out.append(f'<text x="{x(t):.1f}" y="{ty}" font-size="10" text-anchor="middle">{t:.3g}</text>')
    out.append(f'<text x="4" y="{ty}" font-size="10">t along the ray'
               + (f' ({missed} operands the ray misses not drawn)' if missed else '') + '</text></svg>')
    return "".join(out)


def _removed(untrimmed, result):
    kept = {(round(a, 12), round(b, 12)) for a, b in result}
    return [(a, b) for a, b in untrimmed if (round(a, 12), round(b, 12)) not in kept]


# -- instancing ------------------------------------------------------------------------------------------
def _panel(title, o, d, span, t, box):
    """A 2D view of the ray o + t d over ``span`` (t0, t1), its point at ``t`` and the box ``box``,
    on the two axes the direction moves along most."""
    size, pad = 260, 20
    axes = [int(a) for a in sorted(np.argsort(-np.abs(d))[:2])]
    a, p = o + span[0] * d, o + span[1] * d
    pts = [a[axes], p[axes]] + ([box[0][axes], box[1][axes]] if box is not None else [])
    lo, hi = np.min(pts, axis=0), np.max(pts, axis=0)
    scale = (size - 2 * pad) / max(float(np.max(hi - lo)), 1e-9)
    xy = lambda q: (pad + (q[axes][0] - lo[0]) * scale, size - pad - (q[axes][1] - lo[1]) * scale)
    out = [f'<svg width="{size}" height="{size + 20}">'
           f'<rect width="{size}" height="{size}" fill="#fafafa" stroke="#ccc"/>']
    if box is not None:
        (x0, y0), (x1, y1) = xy(box[0]), xy(box[1])
        out.append(f'<rect x="{min(x0, x1):.1f}" y="{min(y0, y1):.1f}" width="{abs(x1 - x0):.1f}" '
                   f'height="{abs(y1 - y0):.1f}" fill="#dde8f5" stroke="#4e79a7"/>')
    (ax, ay), (bx, by) = xy(a), xy(p)
    (hx, hy) = xy(o + t * d) if np.isfinite(t) else (bx, by)
    out.append(f'<line x1="{ax:.1f}" y1="{ay:.1f}" x2="{bx:.1f}" y2="{by:.1f}" stroke="#e15759" stroke-width="1.5"/>'
               f'<text x="{ax:.1f}" y="{ay - 4:.1f}" font-size="9">t={span[0]:.3g}</text>'
               f'<text x="{bx:.1f}" y="{by - 4:.1f}" font-size="9">t={span[1]:.3g}</text>'
               f'<circle cx="{hx:.1f}" cy="{hy:.1f}" r="4" fill="none" stroke="#000"/>'
               f'<text x="4" y="{size + 14}" font-size="11">{_e(title)} ({"xyz"[axes[0]]} right, '
               f'{"xyz"[axes[1]]} up)</text></svg>')
    return "".join(out)


def instance_section(row, world_o, world_d, t) -> str:
    """The world ray and the instance's object-space ray (inverse transform, same t), side by side."""
    node = row.node
    lo, ld = row.local_origin, row.local_direction
    inside = [v for pair in row.intervals for v in pair[:2] if np.isfinite(v)] + ([t] if np.isfinite(t) else [])
    first, last = (min(inside), max(inside)) if inside else (0.0, 1.0)
    margin = 0.5 * max(last - first, 1e-3)
    span = (max(first - margin, 0.0), last + margin)
    world_point = world_o + t * world_d if np.isfinite(t) else None
    local_point = lo + t * ld if np.isfinite(t) else None
    back = node.transform.point(local_point[None, :])[0] if local_point is not None else None
    agree = "" if back is None else (f"<p class='check' data-gap='{_r(np.linalg.norm(back - world_point))}'>"
                                     f"The object-space point carried back by the transform: {_vec(back)} "
                                     f"(|difference| = {np.linalg.norm(back - world_point):.3g}).</p>")
    outer = "world space" if row.depth == 0 else "the parent's space"
    m = np.asarray(node.transform.matrix)
    matrix = "<br>".join(" ".join(f"{v: .4g}" for v in m[r]) for r in range(3))
    return (f"<div class='instance' data-node='{_e(label(node))}' data-t='{_r(t)}'>"
            f"<h3>{_e(label(node))}</h3>"
            f"<div class='side'>{_panel(outer, world_o, world_d, span, t, node.outline_bounds())}"
            f"<p>o = {_vec(world_o)}<br>d = {_vec(world_d)}<br>"
            f"{'' if world_point is None else f'o + t d = {_vec(world_point)}'}</p></div>"
            f"<div class='side'>{_panel('object space', lo, ld, span, t, node.local_bounds())}"
            f"<p>o' = M<sup>-1</sup> o = {_vec(lo)}<br>d' = M<sup>-1</sup> d = {_vec(ld)} (not renormalised)<br>"
            f"{'' if local_point is None else f'o&prime; + t d&prime; = {_vec(local_point)}'}</p></div>"
            f"<p>t = {_num(t)} on both rays. The transform M (rows, the last column the translation):<br>"
            f"<code>{matrix}</code></p>{agree}</div>")


def csg_and_instances(report, hit_t) -> str:
    parts = []
    for row in report.nodes:
        if isinstance(row.node, CSG) and row.operands is not None:
            parts.append(f"<h3>{_e(label(row.node))}: {row.node.operation}, depth {row.depth}</h3>"
                         + csg_bars_svg(row, hit_t))
    csg = "".join(parts) or "<p class='note'>The ray meets no CSG node.</p>"
    inst = []
    for row in report.nodes:
        placed = isinstance(row.node, Instance) or (not row.node.children() and not row.node.transform.is_identity)
        if placed and row.intervals:
            t = hit_t if hit_t is not None and row.intervals[0][0] <= hit_t <= row.intervals[-1][1] \
                else row.intervals[0][0]
            inst.append(instance_section(row, row.placed_origin, row.placed_direction, t))
    return csg, "".join(inst) or "<p class='note'>The ray meets no instanced or transformed object.</p>"

