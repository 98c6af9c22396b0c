"""What the compiled kernels buy: whole ``povc render`` runs with and without them.

    .venv/bin/python benchmarks/kernels_ablation.py [SCENES...] [--reps 3] [--size 640x480]

Each scene is rendered alternately with the kernels and with ``POVC_KERNELS=numpy``
(every ray through the numpy shapes), ``--reps`` times, each run a fresh process;
the medians of povc's own render time and of the whole process's wall time are
printed as a markdown table, with the ratio.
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


def run(scene: Path, size: str, kernels: bool) -> tuple[float, float]:
    env = dict(os.environ)
    if not kernels:
        env["POVC_KERNELS"] = "numpy"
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
    print(f"| scene ({args.size}) | numpy render s | compiled render s | ratio | numpy wall s | compiled wall s | ratio |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for scene in scenes:
        with_k, without = [], []
        for _ in range(args.reps):
            without.append(run(scene, args.size, False))
            with_k.append(run(scene, args.size, True))
        med = lambda runs, k: statistics.median(r[k] for r in runs)
        print(f"| {scene.stem} | {med(without, 1):.2f} | {med(with_k, 1):.2f} | "
              f"{med(with_k, 1) / med(without, 1):.2f}× | {med(without, 0):.2f} | {med(with_k, 0):.2f} | "
              f"{med(with_k, 0) / med(without, 0):.2f}× |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
