"""What the compiled kernels buy: whole ``povc render`` runs with and without them.

    .venv/bin/python benchmarks/kernels_ablation.py [SCENES...] [--reps 3] [--size 640x480]

Each scene is rendered in turn with ``POVC_KERNELS=numpy`` (every ray through
the numpy shapes), ``POVC_KERNELS=hits`` (the kernels find the hits, numpy
shades stage by stage) and the kernels in full (whole ray trees where the
scene allows), ``--reps`` times, each run a fresh process; the medians of
povc's own render time and of the whole process's wall time are printed as a
markdown table, with the ratios to the numpy run.
"""
from __future__ import annotations

import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DEFAULT = ["01_sphere", "02_primitives", "11_csg_classic", "13_merge", "14_csg_tori",
           "16_instances", "20_iso_sphere_torus", "30_julia", "31_sphereflake", "32_height_field_image",
           "35_patterns", "demo"]


MODES = ("numpy", "hits", "")          # POVC_KERNELS for each column ("": the kernels in full)


def run(scene: Path, size: str, mode: str) -> tuple[float, float]:
    env = dict(os.environ)
    env["POVC_KERNELS"] = mode
    w, h = size.split("x")
    with tempfile.TemporaryDirectory() as tmp:
        command = [str(Path(sys.executable).parent / "povc"), "render", str(scene),
                   "-o", str(Path(tmp) / "out.png"), f"+W{w}", f"+H{h}", "-A"]
        start = time.perf_counter()
        out = subprocess.run(command, capture_output=True, text=True, env=env, cwd=scene.parent)
        wall = time.perf_counter() - start
    if out.returncode != 0:
        raise SystemExit(f"{scene}: {out.stderr.strip()}")
    render = float(re.search(r", ([0-9.]+)s, ", out.stdout + out.stderr).group(1))
    return wall, render


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("scenes", nargs="*")
    p.add_argument("--reps", type=int, default=3)
    p.add_argument("--size", default="640x480")
    args = p.parse_args()
    scenes = [Path(s) for s in args.scenes] or [ROOT / "scenes" / f"{n}.pov" for n in DEFAULT]
    print(f"| scene ({args.size}) | numpy render s | hits compiled | ratio | all compiled | ratio "
          f"| numpy wall s | hits compiled | ratio | all compiled | ratio |")
    print("|---|" + "---:|" * 10)
    for scene in scenes:
        runs = {mode: [] for mode in MODES}
        for _ in range(args.reps):
            for mode in MODES:
                runs[mode].append(run(scene, args.size, mode))
        cells = []
        for k in (1, 0):                       # render, then wall
            base = statistics.median(r[k] for r in runs["numpy"])
            cells.append(f"{base:.2f}")
            for mode in MODES[1:]:
                m = statistics.median(r[k] for r in runs[mode])
                cells += [f"{m:.2f}", f"{m / base:.2f}×"]
        print(f"| {scene.stem} | " + " | ".join(cells) + " |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
