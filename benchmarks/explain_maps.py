#!/usr/bin/env python3
"""Each ``povc explain --map`` against the render's own time (issue 23: "within a few times").

    python benchmarks/explain_maps.py [SCENE.pov ...] [--size 320x240] [--reps 3]

For each scene (default: the project's isosurface and julia scenes), the render
(``compare.povc.trace``: tracing only, after one untimed warm-up) and each map
that applies (``tracer.explain_maps.frame_map``, the scene loaded afresh) are
timed ``--reps`` times, alternating; medians of wall time are printed as a
Markdown table with the ratio map / render.  On a shared machine the ratios
are steadier than the seconds.
"""
from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

from compare.options import parse
from compare.povc import load, trace
from tracer.explain_maps import MAPS, frame_map

ROOT = Path(__file__).resolve().parent.parent
DEFAULT = {"26_iso_max_gradient.pov": ("depth", "normals", "steps", "gradient"),
           "20_iso_sphere_torus.pov": ("depth", "normals", "steps", "gradient"),
           "27_iso_robust.pov": ("steps",),
           "30_julia.pov": ("depth", "iterations")}


def _seconds(run) -> float:
    start = time.perf_counter()
    run()
    return time.perf_counter() - start


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("scenes", nargs="*")
    p.add_argument("--size", default="320x240")
    p.add_argument("--reps", type=int, default=3)
    args = p.parse_args(argv)
    width, height = (int(v) for v in args.size.split("x"))
    opts = parse([f"+W{width}", f"+H{height}"])
    plan = {Path(s): tuple(MAPS) for s in args.scenes} or {ROOT / "scenes" / s: k for s, k in DEFAULT.items()}
    print(f"| scene | render s | map | map s | map / render |\n|---|---|---|---|---|")
    for scene, kinds in plan.items():
        model = load(scene, opts)
        trace(model, opts)                                  # warm-up: caches, tables
        renders, maps = [], {k: [] for k in kinds}
        for _ in range(args.reps):
            renders.append(_seconds(lambda: trace(model, opts)))
            for kind in kinds:
                fresh = load(scene, opts)
                maps[kind].append(_seconds(lambda: frame_map(fresh, width, height, kind)))
        render = statistics.median(renders)
        for kind, times in maps.items():
            t = statistics.median(times)
            print(f"| {scene.name} | {render:.2f} | {kind} | {t:.2f} | {t / render:.1f}x |", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
