#!/usr/bin/env python3
"""What every POV-Ray distribution scene parses to: a list to compare before and after a parser change.

Each scene (``compare.discover.distribution_scenes``, animations at their still clock) is parsed
alone, in one process, under a per-scene time limit (``signal.alarm``); its outcome is the parse
time and either what the model holds (top-level objects, every node under them, lights, whether
there is a camera) or the error as povc reports it (``FILE:LINE:COL: message``), or ``timeout``.
Writes one JSON object (scene name -> outcome); with ``--against OLD.json`` it prints the scenes
whose outcome differs (times aside) and exits 1 when there is any.

Usage (the venv's python, the tree on PYTHONPATH)::

    python benchmarks/parse_outcomes.py --out /tmp/before.json [--limit-s 60] [--only NAME ...]
    python benchmarks/parse_outcomes.py --out /tmp/after.json --against /tmp/before.json
"""
from __future__ import annotations

import argparse
import json
import os
import signal
import sys
import tempfile
import time

import sdl
from compare.discover import distribution_root, distribution_scenes
from tracer.node import walk


class _Late(Exception):
    """The scene's time limit passed."""


def _alarm(signum, frame):
    raise _Late()


def outcome(path, output_folder, limit_s) -> dict:
    """The outcome of parsing one scene at 80x60."""
    signal.signal(signal.SIGALRM, _alarm)
    signal.alarm(limit_s)
    start = time.perf_counter()
    try:
        scene = sdl.load_scene(path, width=80, height=60, output_folder=output_folder)
        result = {"objects": len(scene.objects), "nodes": sum(1 for _ in walk(scene.objects)),
                  "lights": len(scene.lights), "camera": scene.camera is not None}
    except _Late:
        result = {"error": "timeout"}
    except sdl.SceneError as e:
        result = {"error": str(e)}
    except Exception as e:          # noqa: BLE001 -- any other failure is an outcome too
        result = {"error": f"{type(e).__name__}: {e}"}
    finally:
        signal.alarm(0)
    result["seconds"] = round(time.perf_counter() - start, 3)
    return result


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True)
    parser.add_argument("--against")
    parser.add_argument("--limit-s", type=int, default=60)
    parser.add_argument("--only", nargs="*")
    args = parser.parse_args(argv)
    root = distribution_root()
    if root is None:
        print("no POV-Ray distribution scenes found", file=sys.stderr)
        return 2
    entries, _ = distribution_scenes(root)
    if args.only:
        entries = [e for e in entries if e.name in args.only]
    sys.setrecursionlimit(max(sys.getrecursionlimit(), 20000))
    results = {}
    with tempfile.TemporaryDirectory() as folder:
        cwd = os.getcwd()
        for entry in entries:
            os.chdir(entry.path.parent)
            results[entry.name] = outcome(str(entry.path), folder, args.limit_s)
            os.chdir(cwd)
            print(entry.name, results[entry.name], flush=True)
    with open(args.out, "w") as f:
        json.dump(results, f, indent=1, sort_keys=True)
    if not args.against:
        return 0
    with open(args.against) as f:
        before = json.load(f)
    changed = 0
    for name in sorted(set(before) | set(results)):
        old = {k: v for k, v in before.get(name, {}).items() if k != "seconds"}
        new = {k: v for k, v in results.get(name, {}).items() if k != "seconds"}
        if old != new:
            changed += 1
            print(f"CHANGED {name}: {old} -> {new}")
    print(f"{len(results)} scenes, {changed} changed")
    return 1 if changed else 0


if __name__ == "__main__":
    sys.exit(main())
