#!/usr/bin/env python3
"""Do the project scenes render to the same pixels as a baseline commit?  (issue 14)

Renders every scene of ``scenes/*.pov`` and ``scenes/stress/*.pov`` with a
povc tree (``python -m compare.cli render``, a fresh process per scene, the
tree on ``PYTHONPATH``, the scene's folder as working directory) into float
images (EXR, linear light as the tracer computed it, float32), at two
settings:

* ``160x120``       : ``+W160 +H120 -A`` (no antialiasing);
* ``320x240_a0.3``  : ``+W320 +H240 +A0.3`` (adaptive antialiasing, jitter on);

and compares them with the baseline's images of the same scenes, pixel for
pixel.  Per scene it reports the largest absolute difference of any channel
in 1/255 of the 8-bit sRGB output (what ``povc render -o x.png`` writes:
the sRGB curve, rounded to the nearest code) and in linear float, and how
many pixels differ at all (8-bit; float).  The last line states the largest
difference over every scene.

Usage (the venv's python; the tree defaults to the one this file is in)::

    # once, with the baseline tree: write the reference images
    .venv/bin/python benchmarks/same_pixels.py --tree /work/baseline --write \\
        --baseline-dir /work/baseline_pixels

    # after a change: compare this tree against them
    .venv/bin/python benchmarks/same_pixels.py --baseline-dir /work/baseline_pixels \\
        [--threshold 0] [--float-threshold F] [--jobs 1|2] [--only 01_sphere stress/thin_torus]
        [--settings 160x120,320x240_a0.3] [--keep DIR] [--json report.json]

Exit status: 0 when every scene is within the thresholds (default: identical
8-bit output, ``--threshold 0``; the float threshold is off unless given),
1 when some scene differs by more, 2 when a render failed or a baseline
scene is missing from the tree.  A scene the baseline refuses (exit 1 with a
``FILE:LINE:COL`` error, e.g. ``stress/singular_matrix``) is recorded so in
the manifest, and the new tree must refuse it too (same exit status; a
changed message is shown, not counted as a failure).  Scenes in the tree that the baseline does
not have (new scenes) are listed and not compared.

``--jobs`` renders that many scenes at once (default 1; each render already
uses two worker threads or processes, so 2 is the most that makes sense on a
2-core machine).  ``--keep DIR`` keeps the new renders (same layout as the
baseline folder) for inspection; otherwise they go to a temporary folder.

The baseline folder holds ``<setting>/<scene>.exr`` (``stress/`` scenes in a
subfolder) and ``manifest.json`` (the commit, the settings, the scenes and
their render times).
"""
from __future__ import annotations

import argparse
import concurrent.futures
import datetime
import json
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from trees import describe_tree, tree_env

HERE_TREE = Path(__file__).resolve().parent.parent
SETTINGS = {
    "80x60": ["+W80", "+H60", "-A"],
    "160x120": ["+W160", "+H120", "-A"],
    "320x240_a0.3": ["+W320", "+H240", "+A0.3"],
}
SCENE_GLOBS = ["scenes/*.pov", "scenes/stress/*.pov"]
_POVC_LINE = re.compile(r"(\d+)x(\d+),\s*([\d.]+)s,\s*(\d+)\s+rays")


# ---- pixels -------------------------------------------------------------------

def read_float(path: Path) -> np.ndarray:
    """An EXR as float32 (H, W, 3), through OpenImageIO (as povc reads images)."""
    import OpenImageIO as oiio

    inp = oiio.ImageInput.open(os.fspath(path))
    if inp is None:
        raise OSError(f"cannot read image {path}: {oiio.geterror()}")
    try:
        spec = inp.spec()
        pixels = inp.read_image(0, 0, 0, min(3, spec.nchannels), oiio.FLOAT)
    finally:
        inp.close()
    pixels = np.asarray(pixels, dtype=np.float32).reshape(spec.height, spec.width, -1)
    if pixels.shape[2] == 1:
        pixels = np.repeat(pixels, 3, axis=2)
    return pixels


def to_srgb8(linear: np.ndarray) -> np.ndarray:
    """8-bit codes as povc writes a PNG (tracer/image.py at the baseline: sRGB curve, round)."""
    c = np.clip(linear.astype(np.float64), 0.0, 1.0)
    encoded = np.where(c <= 0.0031308, 12.92 * c, 1.055 * np.power(c, 1 / 2.4) - 0.055)
    return np.floor(np.clip(encoded, 0.0, 1.0) * 255 + 0.5).astype(np.int16)


def difference(base: np.ndarray, new: np.ndarray) -> dict:
    """Largest differences (8-bit codes and float) and counts of differing pixels."""
    if base.shape != new.shape:
        return {"error": f"sizes differ: baseline {base.shape}, new {new.shape}"}
    b8, n8 = to_srgb8(base), to_srgb8(new)
    d8 = np.abs(b8 - n8).max(axis=2)
    bnan, nnan = np.isnan(base), np.isnan(new)
    with np.errstate(invalid="ignore"):
        df = np.abs(base.astype(np.float64) - new.astype(np.float64))
    same_nan = bnan & nnan
    df = np.where(same_nan, 0.0, df)
    df = np.where(bnan ^ nnan, np.inf, df)            # NaN on one side only: a difference
    dfp = df.max(axis=2)
    return {"max_8bit": int(d8.max()), "px_8bit": int((d8 > 0).sum()),
            "max_float": float(dfp.max()), "px_float": int((dfp > 0).sum()),
            "pixels": int(d8.size), "nan_pixels_new": int(nnan.any(axis=2).sum())}


# ---- rendering ------------------------------------------------------------------

def find_scenes(tree: Path) -> list[str]:
    """Scene names relative to ``scenes/`` without ``.pov`` (``01_sphere``, ``stress/thin_torus``)."""
    out = []
    for pattern in SCENE_GLOBS:
        for p in sorted(tree.glob(pattern)):
            out.append(p.relative_to(tree / "scenes").with_suffix("").as_posix())
    return out


def render(python: str, tree: Path, scene: str, setting: str, out: Path,
           timeout: float) -> dict:
    path = tree / "scenes" / f"{scene}.pov"
    out.parent.mkdir(parents=True, exist_ok=True)
    if out.exists():
        out.unlink()
    cmd = [python, "-m", "compare.cli", "render", str(path), "-o", str(out), *SETTINGS[setting]]
    start = time.perf_counter()
    try:
        proc = subprocess.run(cmd, cwd=path.parent, env=tree_env(tree), capture_output=True,
                              text=True, errors="replace", timeout=timeout)
    except subprocess.TimeoutExpired:
        return {"ok": False, "error": f"timed out after {timeout:g}s"}
    wall = time.perf_counter() - start
    if proc.returncode != 0 or not out.is_file():
        text = (proc.stdout + proc.stderr).strip().replace(str(tree), "<tree>").splitlines()
        return {"ok": False, "exit": proc.returncode, "message": text[-1] if text else "",
                "error": f"exit {proc.returncode}: " + " | ".join(text[-3:])}
    m = None
    for m in _POVC_LINE.finditer(proc.stdout):
        pass
    return {"ok": True, "wall_s": wall, "render_s": float(m.group(3)) if m else None,
            "stderr": proc.stderr.strip()[-500:] or None}


# ---- the two modes ------------------------------------------------------------------

def run_all(jobs, tasks):
    """Run ``tasks`` (callables) on ``jobs`` threads, yielding results in order of completion."""
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        futures = {pool.submit(t): i for i, t in enumerate(tasks)}
        for f in concurrent.futures.as_completed(futures):
            yield futures[f], f.result()


def write_baseline(args, tree: Path, info: dict) -> int:
    base = Path(args.baseline_dir)
    scenes = select(find_scenes(tree), args.only)
    tasks, keys = [], []
    for setting in args.settings:
        for scene in scenes:
            out = base / setting / f"{scene}.exr"
            keys.append((setting, scene))
            tasks.append(lambda s=scene, st=setting, o=out:
                         render(args.python, tree, s, st, o, args.timeout))
    results = {}
    failed = 0
    for i, res in run_all(args.jobs, tasks):
        setting, scene = keys[i]
        results.setdefault(setting, {})[scene] = res
        if res["ok"]:
            status = f"{res['render_s']:.3f}s render, {res['wall_s']:.2f}s wall"
        elif res.get("exit") == 1:
            status = f"refused (recorded as this scene's outcome): {res['message']}"
        else:
            status = f"FAILED: {res['error']}"
            failed += 1
        print(f"{setting:13s} {scene:32s} {status}", flush=True)
    manifest = {"written": datetime.datetime.now().isoformat(timespec="seconds"),
                "tree": str(tree), **info, "settings": {k: SETTINGS[k] for k in args.settings},
                "scenes": scenes, "python": args.python,
                "renders": {st: {sc: {k: v for k, v in r.items() if k != "stderr"}
                                 for sc, r in sorted(d.items())}
                            for st, d in results.items()}}
    old = base / "manifest.json"
    if old.exists() and args.only:        # a partial rewrite keeps the other scenes' entries
        prev = json.loads(old.read_text())
        prev["scenes"] = sorted(set(prev.get("scenes", [])) | set(scenes))
        for st, d in manifest["renders"].items():
            prev.setdefault("renders", {}).setdefault(st, {}).update(d)
        manifest = prev
    base.mkdir(parents=True, exist_ok=True)
    old.write_text(json.dumps(manifest, indent=1) + "\n")
    refused = sum(1 for d in results.values() for r in d.values() if not r["ok"]) - failed
    print(f"\n{len(tasks) - failed - refused} images written to {base}; {refused} renders "
          f"refused by the scene (recorded), {failed} failed")
    return 2 if failed else 0


def select(scenes, only):
    if not only:
        return scenes
    missing = [o for o in only if o not in scenes]
    if missing:
        raise SystemExit(f"not among the scenes: {', '.join(missing)}")
    return [s for s in scenes if s in only]


def compare(args, tree: Path, info: dict) -> int:
    base = Path(args.baseline_dir)
    manifest_path = base / "manifest.json"
    if not manifest_path.is_file():
        raise SystemExit(f"no baseline in {base} (write it with --write from the baseline tree)")
    manifest = json.loads(manifest_path.read_text())
    here = find_scenes(tree)
    wanted = select(manifest["scenes"], args.only)
    new_scenes = [s for s in here if s not in manifest["scenes"]]
    print(f"baseline: {base} (commit {manifest.get('commit')}, written {manifest.get('written')})")
    print(f"this tree: {tree} (commit {info['commit']}{', with uncommitted changes' if info['dirty'] else ''}); "
          f"tracer from {info['tracer']}; compiled kernels: {info['kernels'] or 'NOT LOADED'}")
    keep = Path(args.keep) if args.keep else None
    tmp = None
    if keep is None:
        tmp = tempfile.TemporaryDirectory(prefix="same-pixels-")
        work = Path(tmp.name)
    else:
        work = keep
    tasks, keys, rows = [], [], {}
    problems = 0
    for setting in args.settings:
        for scene in wanted:
            ref = base / setting / f"{scene}.exr"
            recorded = manifest.get("renders", {}).get(setting, {}).get(scene, {})
            if recorded.get("ok") is False and recorded.get("exit") == 1:
                ref = recorded                 # the baseline refused the scene: expect that
            elif not ref.is_file():
                rows[(setting, scene)] = {"error": "no baseline image"}
                continue
            if scene not in here:
                rows[(setting, scene)] = {"error": "scene missing from this tree"}
                continue
            out = work / setting / f"{scene}.exr"
            keys.append((setting, scene, ref, out))
            tasks.append(lambda s=scene, st=setting, o=out:
                         render(args.python, tree, s, st, o, args.timeout))
    header = (f"{'setting':13s} {'scene':32s} {'max 1/255':>9s} {'px 8-bit':>8s} "
              f"{'max float':>10s} {'px float':>8s} {'render s':>8s}")
    print(header)
    print("-" * len(header))
    for i, res in run_all(args.jobs, tasks):
        setting, scene, ref, out = keys[i]
        if isinstance(ref, dict):              # the baseline refused it
            if res["ok"]:
                row = {"error": f"the baseline refused it ({ref['message']}), this tree rendered it"}
            elif res.get("exit") != ref["exit"]:
                row = {"error": f"the baseline refused it ({ref['message']}), "
                                f"this tree: {res['error']}"}
            else:
                row = {"refused": res["message"],
                       "message_differs": res["message"] != ref["message"],
                       "baseline_message": ref["message"]}
        elif not res["ok"]:
            row = {"error": "render failed: " + res["error"]}
        else:
            try:
                row = difference(read_float(ref), read_float(out))
            except OSError as e:
                row = {"error": str(e)}
            row["render_s"] = res["render_s"]
        rows[(setting, scene)] = row
        print(_line(setting, scene, row, args), flush=True)
    for (setting, scene), row in rows.items():       # the ones never rendered
        if (setting, scene) not in {(k[0], k[1]) for k in keys}:
            print(_line(setting, scene, row, args), flush=True)
    errors = [k for k, r in rows.items() if "error" in r]
    refusals = [k for k, r in rows.items() if "refused" in r]
    over = [k for k, r in rows.items() if "max_8bit" in r and _over(r, args)]
    compared = [r for r in rows.values() if "max_8bit" in r]
    print()
    if compared:
        worst8 = max(compared, key=lambda r: r["max_8bit"])
        worstf = max(compared, key=lambda r: r["max_float"])
        w8 = next(k for k, r in rows.items() if r is worst8)
        wf = next(k for k, r in rows.items() if r is worstf)
        print(f"largest difference: {worst8['max_8bit']}/255 in 8-bit sRGB "
              f"({w8[1]} at {w8[0]}, {worst8['px_8bit']} px), {worstf['max_float']:.3g} "
              f"in linear float ({wf[1]} at {wf[0]}, {worstf['px_float']} px)")
        print(f"{len(compared)} images compared: {sum(r['px_8bit'] == 0 for r in compared)} "
              f"identical in 8-bit, {sum(r['px_float'] == 0 for r in compared)} identical in float; "
              f"{sum(r['px_8bit'] for r in compared)} of {sum(r['pixels'] for r in compared)} "
              f"pixels differ in 8-bit")
    if refusals:
        print(f"refused by both, as in the baseline: " + ", ".join(
            f"{sc} ({st})" + (" (message differs)" if rows[(st, sc)]["message_differs"] else "")
            for st, sc in refusals))
    if new_scenes:
        print(f"new scenes, not in the baseline (not compared): {', '.join(new_scenes)}")
    thr = f"threshold {args.threshold:g}/255" + (
        f", float {args.float_threshold:g}" if args.float_threshold is not None else "")
    if over:
        print(f"ABOVE {thr}: " + ", ".join(f"{sc} ({st})" for st, sc in over))
    if errors:
        print("FAILED: " + ", ".join(f"{sc} ({st}): {rows[(st, sc)]['error']}"
                                     for st, sc in errors))
    if not over and not errors:
        print(f"all {len(compared)} images within {thr}")
    if args.json:
        Path(args.json).write_text(json.dumps(
            {"baseline": {k: manifest.get(k) for k in ("commit", "written", "tree")},
             "tree": {"path": str(tree), **info}, "threshold": args.threshold,
             "float_threshold": args.float_threshold,
             "rows": [{"setting": st, "scene": sc, **r} for (st, sc), r in rows.items()],
             "new_scenes": new_scenes}, indent=1) + "\n")
    if tmp is not None:
        tmp.cleanup()
    return 2 if errors else (1 if over else 0)


def _over(row, args) -> bool:
    if row["max_8bit"] > args.threshold:
        return True
    return args.float_threshold is not None and row["max_float"] > args.float_threshold


def _line(setting, scene, row, args) -> str:
    if "error" in row:
        return f"{setting:13s} {scene:32s} ERROR: {row['error']}"
    if "refused" in row:
        extra = (f" (baseline: {row['baseline_message']})" if row["message_differs"] else "")
        return f"{setting:13s} {scene:32s} refused, as in the baseline: {row['refused']}{extra}"
    flag = "  <-- above threshold" if _over(row, args) else ""
    rs = "-" if row.get("render_s") is None else f"{row['render_s']:.3f}"
    return (f"{setting:13s} {scene:32s} {row['max_8bit']:9d} {row['px_8bit']:8d} "
            f"{row['max_float']:10.3g} {row['px_float']:8d} {rs:>8s}{flag}")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--tree", default=str(HERE_TREE),
                   help=f"the povc tree to render with (default: this file's, {HERE_TREE})")
    p.add_argument("--baseline-dir", default="/work/baseline_pixels",
                   help="the baseline images (default /work/baseline_pixels)")
    p.add_argument("--write", action="store_true",
                   help="write the baseline images with --tree instead of comparing")
    p.add_argument("--threshold", type=float, default=0.0,
                   help="largest allowed difference in 1/255 of the 8-bit output (default 0)")
    p.add_argument("--float-threshold", type=float, default=None,
                   help="largest allowed difference in linear float (default: not checked)")
    p.add_argument("--settings", default="160x120,320x240_a0.3",
                   help=f"comma-separated, of {', '.join(SETTINGS)} (default both)")
    p.add_argument("--only", nargs="+", metavar="SCENE",
                   help="only these scenes (names as printed: 01_sphere, stress/thin_torus)")
    p.add_argument("--jobs", type=int, default=1, help="renders at once (default 1; at most 2)")
    p.add_argument("--keep", metavar="DIR", help="keep the new renders in DIR")
    p.add_argument("--json", metavar="FILE", help="write the comparison as JSON")
    p.add_argument("--python", default=sys.executable,
                   help="the Python to run povc with (default: this one)")
    p.add_argument("--timeout", type=float, default=600.0, help="seconds per render (600)")
    args = p.parse_args(argv)
    args.settings = [s.strip() for s in args.settings.split(",") if s.strip()]
    unknown = [s for s in args.settings if s not in SETTINGS]
    if unknown:
        p.error(f"unknown settings: {unknown}; known: {list(SETTINGS)}")
    args.jobs = max(1, min(2, args.jobs))
    tree = Path(args.tree).resolve()
    info = describe_tree(args.python, tree)
    if not Path(info["tracer"]).resolve().is_relative_to(tree):
        raise SystemExit(f"tracer is imported from {info['tracer']}, not from {tree}")
    if info["kernels"] is None:
        print(f"warning: the compiled kernels do not load in {tree}: povc runs on numpy",
              file=sys.stderr)
    if args.write:
        print(f"writing the baseline from {tree} (commit {info['commit']}"
              f"{', with uncommitted changes' if info['dirty'] else ''}); tracer from "
              f"{info['tracer']}; compiled kernels: {info['kernels']}")
        return write_baseline(args, tree, info)
    return compare(args, tree, info)


if __name__ == "__main__":
    sys.exit(main())
