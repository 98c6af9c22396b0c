#!/usr/bin/env python3
"""Parse times of scenes under two povc trees and POV-Ray, side by side, as a Markdown table.

Each parse is a fresh process (``sdl.load_scene`` at 80x60, the scene's folder as working
directory, POV-Ray's include folder as library path) timed around the call: wall and CPU
seconds, and with ``--calls`` the number of Python function calls cProfile counts over the
parse (a count the machine's load does not change).  The trees take turns, ``--reps`` times
each; the table gives each tree's lowest CPU seconds.  POV-Ray's "Parse Time" is read from
its statistics (``+W80 +H60 -D -F``, once per scene).

Usage (the venv's python)::

    python benchmarks/parse_side_by_side.py --before /tmp/base --after . SCENE.pov ... \\
        [--reps 2] [--calls] [--out docs/bench/parsing_s16.md]
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

from compare.bench_runner import parse_povray_log

INCLUDE = "/usr/share/povray-3.7/include"

# the child: parse one scene, print one JSON line
_CHILD = r"""
import cProfile, json, os, resource, sys, tempfile, time
import sdl, sdl.loader, tracer.deep_stack as deep
from tracer.node import walk
path, include, calls = sys.argv[1], sys.argv[2], sys.argv[3] == "1"
profile = cProfile.Profile() if calls else None
if calls:
    plain = deep.call_deep
    def profiled(fn, frames, name="sdl-parse"):
        def run():
            profile.enable()
            try:
                return fn()
            finally:
                profile.disable()
        return plain(run, frames, name)
    sdl.loader.call_deep = profiled
def cpu():
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime
c, t = cpu(), time.perf_counter()
scene = sdl.load_scene(path, width=80, height=60, output_folder=tempfile.mkdtemp(), library_paths=[include])
out = {"tree": os.path.dirname(os.path.dirname(sdl.__file__)), "cpu_s": cpu() - c, "wall_s": time.perf_counter() - t, "objects": len(scene.objects),
       "nodes": sum(1 for _ in walk(scene.objects))}
if calls:
    import pstats
    out["calls"] = pstats.Stats(profile).total_calls
print(json.dumps(out))
"""


def povc_parse(tree: str, scene: Path, calls: bool) -> dict:
    env = dict(os.environ, PYTHONPATH=str(Path(tree).resolve()))
    # run in the scene's folder: ``-c`` puts the working directory before PYTHONPATH
    done = subprocess.run([sys.executable, "-c", _CHILD, str(scene.resolve()), INCLUDE, "1" if calls else "0"],
                          env=env, cwd=scene.resolve().parent, capture_output=True, text=True, check=True)
    return json.loads(done.stdout.strip().splitlines()[-1])


def povray_parse(scene: Path) -> float | None:
    with tempfile.TemporaryDirectory() as folder:
        done = subprocess.run(["povray", f"+I{scene.name}", "+W80", "+H60", "-D", "-F", f"+L{INCLUDE}",
                               f"+O{folder}/x.png", "+GS"], cwd=scene.parent, capture_output=True, text=True)
    return parse_povray_log(done.stderr + done.stdout)["parse_s"]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenes", nargs="+", type=Path)
    parser.add_argument("--before", required=True)
    parser.add_argument("--after", required=True)
    parser.add_argument("--reps", type=int, default=2)
    parser.add_argument("--calls", action="store_true")
    parser.add_argument("--out")
    args = parser.parse_args(argv)
    rows = ["| scene | CPU s before | CPU s after | after/before | wall s before / after | "
            "calls before / after | POV-Ray parse s | same model |", "|---|---:|---:|---:|---:|---:|---:|---|"]
    for scene in args.scenes:
        runs = {"before": [], "after": []}
        for rep in range(args.reps):
            for side in ("before", "after"):
                runs[side].append(povc_parse(getattr(args, side), scene, args.calls and rep == 0))
                print(scene.name, side, runs[side][-1], file=sys.stderr, flush=True)
        best = {side: min(r["cpu_s"] for r in rs) for side, rs in runs.items()}
        wall = {side: min(r["wall_s"] for r in rs) for side, rs in runs.items()}
        calls = {side: rs[0].get("calls") for side, rs in runs.items()}
        same = all((r["objects"], r["nodes"]) == (runs["before"][0]["objects"], runs["before"][0]["nodes"])
                   for rs in runs.values() for r in rs)
        pov = povray_parse(scene)
        call_text = "—" if calls["before"] is None else f"{calls['before']:,} / {calls['after']:,}"
        rows.append(f"| {scene.name} | {best['before']:.2f} | {best['after']:.2f} | "
                    f"{best['after'] / best['before']:.2f} | {wall['before']:.1f} / {wall['after']:.1f} | "
                    f"{call_text} | {'—' if pov is None else f'{pov:.2f}'} | {'yes' if same else 'NO'} |")
    table = "\n".join(rows)
    print(table)
    if args.out:
        Path(args.out).write_text(table + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
