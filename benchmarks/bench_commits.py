#!/usr/bin/env python3
"""Two povc trees side by side, in one run: is the new one slower?  (issue 14)

Times ``povc render`` of an *old* tree (the baseline commit, e.g. a git
worktree) against a *new* tree (the change) on the settings ``povc bench
scenes --quick`` times, without POV-Ray: the two povc trees take the places
of POV-Ray and povc.

What is timed, as ``compare/bench.py`` times povc:

* the scenes: ``scenes/*.pov`` of the old tree (the same files for both trees;
  a scene only the new tree has cannot be run by the old one), plus the
  bench's generated ``gen_mirrors`` and ``gen_isosurface``;
* the settings: 160x120 and 640x480 with ``-A`` (``--quick``'s resolutions),
  the ``--quick`` declares (``Accuracy`` 0.01, 0.001; ``Max_Trace_Level`` 1, 3,
  10) at 160x120 for the scenes that mention them (through the bench's
  two-line wrapper scene), and the size sweeps at 160x120 (``spheres_10`` ...
  ``spheres_1000``, ``instances_1`` ... ``instances_100``).  The scene list,
  the settings and the generated scenes come from the *old* tree's
  ``compare/bench.py`` and ``compare/bench_scenes.py``, so both trees render
  exactly the same files;
* each run a fresh process: ``PYTHON -m compare.cli render SCENE -o OUT.png
  +Wn +Hn -A [+Ldir]`` with the tree first on ``PYTHONPATH`` and the scene's
  folder as working directory; ``render s`` is the time povc prints (its
  ``WxH, S.SSSs, N rays`` line: tracing, after parsing), ``wall s`` the whole
  process measured around it;
* ``--reps`` repetitions (3) of each setting, the two trees alternating in
  ABBA order (old, new; new, old; old, new; ...) so that neither always runs
  second; medians reported.

Before timing, each tree is checked (``tracer`` must import from that tree;
its compiled kernels must load, else the run stops unless
``--allow-numpy``), its modules are byte-compiled (``python -m compileall``:
this environment sets ``PYTHONDONTWRITEBYTECODE``, so an uncompiled tree
would pay ~0.1 s a run for it; ``--no-compileall`` skips this), and one
untimed warm-up render per tree builds its caches (the grammar's parse
table, a JIT cache if the tree has one), as ``povc bench`` assumes.

The table (also written to ``--out``/bench_commits.md, with every run in
``bench_commits.json`` and ``bench_commits_runs.csv``): scene, setting, old
render s, new render s, new/old, old wall s, new wall s, new/old, and a note;
then the median and geometric mean of each ratio column.  The note
``slower`` marks a row whose render or wall ratio is above 1 + ``--tolerance``
(0.10: the README gives run-to-run noise of these 0.05-0.3 s renders as
+-5-10 %) *and* whose new runs were all slower than every old run (the
ranges do not overlap); ``faster`` likewise.  To see this machine's noise,
run the script with the same tree as old and new (an A/A run).  Exit
status 0, or 1 with ``--fail-on-slower`` when some row is marked ``slower``
(2 on a failed render).

Usage (from anywhere; the venv's python, which both trees share)::

    /work/main/.venv/bin/python /work/main/benchmarks/bench_commits.py \\
        --old /work/baseline --new /work/main [--reps 3] [--out out/bench_commits]

    # quicker looks
    ... --only 01_sphere 13_merge        # some scenes (names as in the table)
    ... --headline                       # 640x480 of the scenes only (the README's table)
    ... --no-sweeps --no-generated       # leave out the size sweeps / gen_* scenes
    ... --resolutions 160x120            # other resolutions

``--python`` (default: this one) runs both trees; ``--old-python`` and
``--new-python`` give each its own.  The full run (103 settings x 3 reps x 2
trees, about 620 renders) takes 10-15 minutes on the 2-core machine; nothing
else should be running.
"""
from __future__ import annotations

import argparse
import csv
import datetime
import json
import math
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from trees import describe_tree, tree_env

_POVC_LINE = re.compile(r"(\d+)x(\d+),\s*([\d.]+)s,\s*(\d+)\s+rays")
SIDES = ("old", "new")


# ---- the trees -----------------------------------------------------------------

def bench_env(tree: Path) -> dict:
    """``tree_env`` without ``POVC_KERNELS``: both trees as a user runs them."""
    env = tree_env(tree)
    env.pop("POVC_KERNELS", None)
    return env


def check_tree(python: str, tree: Path, allow_numpy: bool, compileall: bool) -> dict:
    """Where tracer comes from in ``tree``, whether its compiled kernels load, its commit."""
    info = describe_tree(python, tree)
    if not Path(info["tracer"]).resolve().is_relative_to(tree):
        raise SystemExit(f"{tree}: tracer is imported from {info['tracer']}, not from the tree")
    if info["kernels"] is None and not allow_numpy:
        raise SystemExit(f"{tree}: the compiled kernels do not load (povc would run on numpy, "
                         "several times slower); build them or pass --allow-numpy")
    info["python"] = python
    if compileall:
        folders = [f for f in ("tracer", "sdl", "compare") if (tree / f).is_dir()]
        subprocess.run([python, "-m", "compileall", "-q", *folders], cwd=tree,
                       env=bench_env(tree), stdout=subprocess.DEVNULL)
    return info


def load_bench_module(old: Path):
    """The old tree's ``compare.bench`` and ``compare.bench_scenes`` (the settings' definition)."""
    sys.path.insert(0, str(old))
    for name in [m for m in sys.modules if m == "compare" or m.startswith("compare.")]:
        del sys.modules[name]
    from compare import bench as B
    from compare import bench_scenes as G
    if not Path(B.__file__).resolve().is_relative_to(old):
        raise SystemExit(f"compare.bench imported from {B.__file__}, not from {old}")
    return B, G


# ---- the settings ---------------------------------------------------------------

def settings(args, B, G, folder: Path) -> list[dict]:
    """[{name, group, path, width, height, label, libs}] as ``povc bench scenes --quick`` has them."""
    out = []
    resolutions = args.resolutions or list(B.QUICK_RESOLUTIONS)
    if args.headline:
        resolutions = [B.HEADLINE_RESOLUTION]
    scenes = [(p.stem, p.resolve()) for p in sorted((args.old / "scenes").glob("*.pov"))]
    if not args.no_generated:                   # the headline table has them at 640x480 too
        scenes.append(("gen_mirrors", G.write(folder, "gen_mirrors", G.mirrors_scene())))
        scenes.append(("gen_isosurface", G.write(folder, "gen_isosurface", G.isosurface_scene())))
    if args.only:
        known = {n for n, _ in scenes} | {f"spheres_{n}" for n in B.QUICK_SPHERES} \
            | {f"instances_{k}" for k in B.QUICK_INSTANCES}
        missing = [o for o in args.only if o not in known]
        if missing:
            raise SystemExit(f"unknown scenes: {', '.join(missing)}")
        scenes = [(n, p) for n, p in scenes if n in args.only]
    for name, path in scenes:
        for w, h in resolutions:
            out.append({"name": name, "group": "scenes", "path": path, "width": w,
                        "height": h, "label": f"{w}x{h}", "libs": []})
        if args.headline:
            continue
        w, h = resolutions[0]
        for ident in B.scene_identifiers_used(path, list(B.QUICK_DECLARES)):
            for v in B.QUICK_DECLARES[ident]:
                wrapper = B.declare_wrapper(folder / "declares", path, {ident: v})
                out.append({"name": name, "group": "scenes", "path": wrapper, "width": w,
                            "height": h, "label": f"{w}x{h} {ident}={v}",
                            "libs": [path.parent]})
    if not args.no_sweeps and not args.headline:
        w, h = B.SCALING_RESOLUTION
        sweeps = [("spheres", n, G.spheres_scene) for n in B.QUICK_SPHERES]
        sweeps += [("instances", k, G.instances_scene) for k in B.QUICK_INSTANCES]
        for group, n, make in sweeps:
            name = f"{group}_{n}"
            if args.only and name not in args.only:
                continue
            out.append({"name": name, "group": group, "path": G.write(folder, name, make(n)),
                        "width": w, "height": h, "label": f"{w}x{h}", "libs": []})
    return out


# ---- one run ----------------------------------------------------------------------

def run_once(python: str, tree: Path, s: dict, work: Path, timeout: float) -> dict:
    """One fresh ``povc render`` of setting ``s`` with ``tree``: wall and render seconds."""
    with tempfile.TemporaryDirectory(prefix="run-", dir=work) as tmp:
        out = Path(tmp) / "povc.png"
        cmd = [python, "-m", "compare.cli", "render", str(s["path"]), "-o", str(out),
               f"+W{s['width']}", f"+H{s['height']}", "-A", *[f"+L{p}" for p in s["libs"]]]
        load = _load1()
        start = time.perf_counter()
        try:
            proc = subprocess.run(cmd, cwd=Path(s["path"]).parent, env=bench_env(tree),
                                  capture_output=True, text=True, errors="replace",
                                  timeout=timeout)
        except subprocess.TimeoutExpired:
            return {"ok": False, "error": f"timed out after {timeout:g}s", "load1_before": load}
        wall = time.perf_counter() - start
        if proc.returncode != 0 or not out.is_file():
            lines = (proc.stdout + proc.stderr).strip().splitlines()
            return {"ok": False, "error": f"exit {proc.returncode}: " + " | ".join(lines[-3:]),
                    "wall_s": wall, "load1_before": load}
    m = None
    for m in _POVC_LINE.finditer(proc.stdout):
        pass
    return {"ok": True, "wall_s": wall, "render_s": float(m.group(3)) if m else None,
            "rays": int(m.group(4)) if m else None, "load1_before": load}


def _load1():
    try:
        return round(os.getloadavg()[0], 2)
    except OSError:
        return None


# ---- statistics and the table ---------------------------------------------------

def _median(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def _ratio(new, old):
    return new / old if new is not None and old else None


def _geomean(values):
    values = [v for v in values if v is not None and v > 0]
    return math.exp(sum(map(math.log, values)) / len(values)) if values else None


def summarize(row: dict, tolerance: float) -> None:
    for side in SIDES:
        ok = [r for r in row["runs"][side] if r["ok"]]
        row[side] = {"render_s": _median([r["render_s"] for r in ok]),
                     "wall_s": _median([r["wall_s"] for r in ok]),
                     "render_range": _range([r["render_s"] for r in ok]),
                     "wall_range": _range([r["wall_s"] for r in ok]),
                     "ok_runs": len(ok), "runs": len(row["runs"][side]),
                     "error": next((r["error"] for r in row["runs"][side] if not r["ok"]), None)}
    row["ratio_render"] = _ratio(row["new"]["render_s"], row["old"]["render_s"])
    row["ratio_wall"] = _ratio(row["new"]["wall_s"], row["old"]["wall_s"])
    notes = []
    for key, what in (("render", "render"), ("wall", "wall")):
        ratio = row[f"ratio_{key}"]
        lo_old, hi_old = row["old"][f"{key}_range"] or (None, None)
        lo_new, hi_new = row["new"][f"{key}_range"] or (None, None)
        if ratio is None or lo_old is None or lo_new is None:
            continue
        if ratio > 1 + tolerance and lo_new > hi_old:
            notes.append(f"slower ({what})")
        elif ratio < 1 / (1 + tolerance) and hi_new < lo_old:
            notes.append(f"faster ({what})")
    for side in SIDES:
        if row[side]["error"]:
            notes.append(f"{side} failed")
    row["note"] = ", ".join(notes)


def _range(values):
    values = [v for v in values if v is not None]
    return (min(values), max(values)) if values else None


def _n(v, digits=3):
    return "–" if v is None else f"{v:.{digits}f}"


def _x(v):
    return "–" if v is None else f"{v:.2f}×"


def table(rows) -> list[str]:
    lines = ["| scene | setting | old render s | new render s | new/old | old wall s "
             "| new wall s | new/old | note |",
             "|---|---|---:|---:|---:|---:|---:|---:|---|"]
    for r in rows:
        lines.append(f"| {r['name']} | {r['label']} | {_n(r['old']['render_s'])} | "
                     f"{_n(r['new']['render_s'])} | {_x(r['ratio_render'])} | "
                     f"{_n(r['old']['wall_s'], 2)} | {_n(r['new']['wall_s'], 2)} | "
                     f"{_x(r['ratio_wall'])} | {r['note']} |")
    renders = [r["ratio_render"] for r in rows if r["ratio_render"]]
    walls = [r["ratio_wall"] for r in rows if r["ratio_wall"]]
    if renders and walls:
        lines.append(f"| **median** | | | | **{statistics.median(renders):.3f}×** | | | "
                     f"**{statistics.median(walls):.3f}×** | |")
        lines.append(f"| **geometric mean** | | | | **{_geomean(renders):.3f}×** | | | "
                     f"**{_geomean(walls):.3f}×** | |")
        lines.append(f"| **worst** | | | | **{max(renders):.2f}×** | | | "
                     f"**{max(walls):.2f}×** | |")
    return lines


# ---- the run ------------------------------------------------------------------------

def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter,
                                epilog="See the module docstring for what is timed and how.")
    p.add_argument("--old", required=True, type=Path, help="the baseline povc tree")
    p.add_argument("--new", required=True, type=Path, help="the changed povc tree")
    p.add_argument("--reps", type=int, default=3, help="runs of each setting per tree (3)")
    p.add_argument("--out", type=Path, default=Path("out/bench_commits"),
                   help="folder for bench_commits.{md,json} and _runs.csv (out/bench_commits)")
    p.add_argument("--only", nargs="+", metavar="SCENE", help="only these scenes")
    p.add_argument("--headline", action="store_true",
                   help="only 640x480 of the scenes (the README's headline table)")
    p.add_argument("--resolutions", type=lambda t: [tuple(int(x) for x in r.lower().split("x"))
                                                    for r in t.split(",")],
                   help="WxH,WxH (default: --quick's 160x120,640x480)")
    p.add_argument("--no-generated", action="store_true", help="leave out gen_mirrors, gen_isosurface")
    p.add_argument("--no-sweeps", action="store_true", help="leave out the size sweeps")
    p.add_argument("--tolerance", type=float, default=0.10,
                   help="ratio above 1+T (with non-overlapping runs) marks a row slower (0.10)")
    p.add_argument("--fail-on-slower", action="store_true",
                   help="exit 1 when some row is marked slower")
    p.add_argument("--python", default=sys.executable, help="Python for both trees (this one)")
    p.add_argument("--old-python", help="Python for the old tree (default --python)")
    p.add_argument("--new-python", help="Python for the new tree (default --python)")
    p.add_argument("--allow-numpy", action="store_true",
                   help="go on when a tree's compiled kernels do not load")
    p.add_argument("--no-compileall", action="store_true", help="do not byte-compile the trees")
    p.add_argument("--no-warmup", action="store_true", help="no untimed first render per tree")
    p.add_argument("--timeout", type=float, default=600.0, help="seconds per render (600)")
    args = p.parse_args(argv)
    if args.reps < 1:
        p.error("--reps must be at least 1")
    trees = {"old": args.old.resolve(), "new": args.new.resolve()}
    args.old = trees["old"]
    pythons = {"old": args.old_python or args.python, "new": args.new_python or args.python}

    info = {side: check_tree(pythons[side], trees[side], args.allow_numpy,
                             not args.no_compileall) for side in SIDES}
    for side in SIDES:
        i = info[side]
        print(f"{side}: {trees[side]} commit {i['commit']}"
              f"{' + uncommitted changes' if i['dirty'] else ''}; tracer {i['tracer']}; "
              f"kernels {i['kernels'] or 'NOT LOADED (numpy)'}", file=sys.stderr)
    B, G = load_bench_module(trees["old"])

    args.out.mkdir(parents=True, exist_ok=True)
    started = datetime.datetime.now().isoformat(timespec="seconds")
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="bench-commits-") as tmp:
        tmp = Path(tmp)
        todo = settings(args, B, G, tmp / "generated")
        print(f"{len(todo)} settings x {args.reps} reps x 2 trees = "
              f"{len(todo) * args.reps * 2} renders", file=sys.stderr)
        if not args.no_warmup and todo:
            for side in SIDES:
                r = run_once(pythons[side], trees[side], todo[0], tmp, args.timeout)
                if not r["ok"]:
                    raise SystemExit(f"warm-up render with the {side} tree failed: {r['error']}")
        rows, runs = [], []
        load_start = _load1()
        for s in todo:
            row = {"name": s["name"], "group": s["group"], "label": s["label"],
                   "width": s["width"], "height": s["height"], "runs": {"old": [], "new": []}}
            for rep in range(args.reps):
                order = SIDES if rep % 2 == 0 else SIDES[::-1]      # ABBA
                for side in order:
                    r = run_once(pythons[side], trees[side], s, tmp, args.timeout)
                    r.update(scene=s["name"], setting=s["label"], side=side, rep=rep)
                    row["runs"][side].append(r)
                    runs.append(r)
            summarize(row, args.tolerance)
            rows.append(row)
            print(f"{s['name']} {s['label']}: render {_n(row['old']['render_s'])} -> "
                  f"{_n(row['new']['render_s'])} s ({_x(row['ratio_render'])}), wall "
                  f"{_n(row['old']['wall_s'], 2)} -> {_n(row['new']['wall_s'], 2)} s "
                  f"({_x(row['ratio_wall'])}) {row['note']}", file=sys.stderr, flush=True)
    seconds = time.perf_counter() - t0
    lines = table(rows)
    head = (f"old {trees['old']} ({(info['old']['commit'] or '?')[:12]}"
            f"{'+dirty' if info['old']['dirty'] else ''}) vs new {trees['new']} "
            f"({(info['new']['commit'] or '?')[:12]}{'+dirty' if info['new']['dirty'] else ''}); "
            f"{args.reps} reps each, alternating ABBA, medians, fresh processes; "
            f"started {started}, {seconds:.0f} s; 1-minute load {load_start} at the start, "
            f"{_load1()} at the end; {os.cpu_count()} CPUs")
    md = "\n".join([head, "", *lines, ""])
    print(md)
    slower = [r for r in rows if "slower" in r["note"]]
    failed = [r for r in rows if "failed" in r["note"]]
    print(f"{len(rows)} settings; {len(slower)} marked slower (ratio > {1 + args.tolerance:.2f}× "
          f"and no overlap of the runs){': ' + ', '.join(r['name'] + ' ' + r['label'] for r in slower) if slower else ''}"
          f"; {len(failed)} with a failed render")
    (args.out / "bench_commits.md").write_text(md)
    result = {"started": started, "seconds": seconds, "trees": {s: str(trees[s]) for s in SIDES},
              "info": info, "reps": args.reps, "tolerance": args.tolerance,
              "rows": [{k: v for k, v in r.items() if k != "runs"} for r in rows], "runs": runs}
    (args.out / "bench_commits.json").write_text(json.dumps(result, indent=1) + "\n")
    fields = ["scene", "setting", "side", "rep", "ok", "wall_s", "render_s", "rays",
              "load1_before", "error"]
    with open(args.out / "bench_commits_runs.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields, extrasaction="ignore")
        w.writeheader()
        for r in runs:
            w.writerow(r)
    print(f"-> {args.out}/bench_commits.md, bench_commits.json, bench_commits_runs.csv")
    if failed:
        return 2
    return 1 if (slower and args.fail_on_slower) else 0


if __name__ == "__main__":
    sys.exit(main())
