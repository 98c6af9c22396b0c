"""One ray, shown: the interval list every node of the scene tree produces for it.

This is the lecture's interval diagram for a real scene: for each node the
ray meets, the intervals (entry t, exit t) where the ray is inside it and
which leaf surface made each end; then the final hit.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .csg import CSG
from .lighting import face_forward, normalize
from .prepared_scene import PreparedScene
from .tolerances import MAX_DISTANCE


@dataclass
class NodeReport:
    depth: int
    node: object
    intervals: list            # [(t_in, t_out, leaf_in, leaf_out)]
    local_origin: np.ndarray | None = None      # the ray in the node's own space (its inverse
    local_direction: np.ndarray | None = None   # transform applied, not renormalised: same t)
    untrimmed: list | None = None  # a CSG node's intervals before slivers were dropped
    operands: list | None = None   # a CSG node's [(child, [(t_in, t_out)])], in its operation's order
    placed_origin: np.ndarray | None = None     # the ray in the space the node is placed in (its
    placed_direction: np.ndarray | None = None  # parent's node space; world space at depth 0)


@dataclass
class RayReport:
    origin: np.ndarray
    direction: np.ndarray
    nodes: list = field(default_factory=list)
    hit: dict | None = None


def _label(node) -> str:
    return f"{node.name} ({node.origin})" if node.origin else node.name


def explain_ray(scene, origin, direction, ps: PreparedScene | None = None) -> RayReport:
    """Trace one ray (world space) and record every node's intervals and the closest hit."""
    o = np.asarray(origin, dtype=np.float64).reshape(1, 3)
    d = normalize(np.asarray(direction, dtype=np.float64).reshape(1, 3))
    ps = PreparedScene(scene) if ps is None else ps
    report = RayReport(o[0], d[0])
    leaves = {}

    def visit(node, o, d, depth):
        leaves[node.leaf_id] = node
        iv = node.intervals(o, d)
        pairs = []
        for t_in, t_out, a, b in iv.pairs(0):
            pairs.append((t_in, t_out, None if a is None else int(iv.leaf[0, a]),
                          None if b is None else int(iv.leaf[0, b])))
        lo, ld = node.to_local(o, d)
        if pairs or depth == 0:
            row = NodeReport(depth, node, pairs, lo[0], ld[0], placed_origin=o[0], placed_direction=d[0])
            if isinstance(node, CSG) and node.items:
                # the same operation without its sliver tolerance: what the tolerance removed
                parts = [c.intervals(lo, ld) for c in node.items]
                row.operands = [(c, [(a, b) for a, b, _, _ in iv.pairs(0)]) for c, iv in zip(node.items, parts)]
                whole = node.combined(lo, ld, bool(node.inverse), 0.0)
                row.untrimmed = [(a, b) for a, b, _, _ in whole.pairs(0)]
            report.nodes.append(row)
        for child in node.children():
            visit(child, lo, ld, depth + 1)

    for obj in scene.objects:
        visit(obj, o, d, 0)
    hit = ps.root.hit(o, d, ps.min_hit, MAX_DISTANCE)
    if hit.found[0]:
        t = float(hit.t[0])
        report.hit = {
            "t": t,
            "point": o[0] + t * d[0],
            "normal": face_forward(normalize(hit.normal), d)[0],
            "object": leaves.get(int(hit.leaf[0])),
        }
    report.leaves = leaves
    return report


def format_report(report: RayReport) -> str:
    vec = lambda v: "<" + ", ".join(f"{c:.6g}" for c in v) + ">"
    t = lambda v: f"{v:.6g}"
    lines = [f"ray from {vec(report.origin)} along {vec(report.direction)}"]
    for row in report.nodes:
        pad = "  " * row.depth
        if not row.intervals:
            lines.append(f"{pad}{_label(row.node)}: missed")
            continue
        parts = []
        for t_in, t_out, a, b in row.intervals:
            def side(v, leaf):
                who = report.leaves.get(leaf)
                if who is None:
                    return t(v)
                where = ":".join(who.origin.rsplit(":", 2)[-2:]) if who.origin else ""
                return f"{t(v)} {who.name}" + (f"@{where}" if where else "")
            parts.append(f"({side(t_in, a)} .. {side(t_out, b)})")
        lines.append(f"{pad}{_label(row.node)}: " + " ".join(parts))
    if report.hit is None:
        lines.append("hit: none (background)")
    else:
        h = report.hit
        lines.append(f"hit: t={t(h['t'])} point {vec(h['point'])} normal {vec(h['normal'])} "
                     f"object {_label(h['object']) if h['object'] is not None else '?'}")
    return "\n".join(lines)
