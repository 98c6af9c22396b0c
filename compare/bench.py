"""``povc bench``: time povc against POV-Ray on the same machine, in the same run.

    povc bench [SCENES or FOLDERS ...] [--out DIR] [--quick] [--reps N]
               [--declare NAME=v1,v2,...] [--timeout S] [--no-cache] [--no-flip]
    povc bench --scaling | --parsing [--out DIR] [--reps N] ...

Each scene is rendered by POV-Ray and by povc, alternately (POV-Ray, povc,
POV-Ray, povc, ...) ``--reps`` times (3; ``--quick``: 1) at every setting,
and the medians are reported.  A *setting* is

* a resolution: 160x120, 320x240, 640x480, 1280x960 (``--quick``: 160x120
  and 640x480), with the scene as written;
* one value of a declared identifier, at the first resolution: for each
  ``--declare NAME=v1,v2,...`` that the scene mentions (a scene opts in by
  writing ``#ifndef (NAME) #declare NAME = default; #end`` and using NAME),
  the scene is rendered through a two-line wrapper (``#declare NAME = v;``
  then ``#include`` the scene), the same file for both renderers.  Without
  ``--declare`` the defaults vary ``Accuracy`` (isosurface accuracy) and
  ``Max_Trace_Level``.  List the values from cheapest to best: the *last*
  value is the quality the reference is rendered at;
* antialiasing switches, at the first resolution: each ``--antialias
  SWITCHES`` (default: method 1, ``+A0.3``, and method 2, ``+A0.3 +AM2``),
  given to both renderers alike.

Every run is a fresh process (:mod:`compare.bench_runner`), cold, as a user runs it: ``povray`` with the
neutral configuration :mod:`compare.povray` uses for references (its own
command building, ``compare.povray._run``), and ``povc render`` (the
``povc`` script next to this Python).  Nothing is cached between timed
runs.  Each process is started through ``/usr/bin/time -f %M`` (else a tiny
Python wrapper reading its one child's ``ru_maxrss``) and ``timeout``, for
both renderers alike; per run we record

* ``wall_s``: the whole process, as measured around it here (the wrapper's
  few milliseconds included, the same for both);
* ``render_s``: POV-Ray's own "Trace Time" / povc's own render seconds (the
  ``WxH, S.SSSs, N rays`` line of ``povc render``: tracing, after parsing);
* ``rays``: POV-Ray's "Rays:" plus its "Shadow Ray Tests:" (``rays_total``;
  both kept) / povc's ray count (every ray it traced, shadow rays included);
* ``peak_rss_kb``: the largest resident set of any one process of the run
  (POV-Ray is one process with threads; povc forks workers for big images,
  and the figure is the largest of them, not their sum).

The error of each setting is measured on the first repetition's images:

* ``povc_vs_povray``: povc against POV-Ray's own timed -A image (what
  ``povc compare`` checks);
* ``povc_vs_reference`` and ``povray_vs_reference``: both renderers against a
  high-quality reference, POV-Ray with ``+A0.1`` at the same resolution
  (and the best value of a varied identifier).  References are not timed
  and come from POV-Ray's cache when unchanged (``--no-cache`` re-renders).

Each comparison gives the percentage of pixels off by more than 2/255, the
mean absolute difference (in 1/255) and the mean FLIP error.

Without ``--quick`` the settings also include 1280x960 with ``+A0.3`` (the
speed target's large antialiased image).

Scene size sweeps, at 160x120: N random spheres (N = 10 ... 100000;
``--quick``: to 1000) and K uses of a declared union of 250 spheres (K = 1
... 10000; ``--quick``: to 100), generated in a temporary folder.
``--scaling`` runs the sweeps alone, at their full range even with
``--quick``.

The parsing set, at 160x120 (``--parsing`` runs it alone): sphereflakes of
depth 4 and 5 built by a recursive macro (``--quick``: depth 3), a ``#while``
of 100,000 iterations declaring an object each (``--quick``: 10,000), and
scenes including textures.inc, woods.inc, stones.inc and skies.inc.

povc runs with ``+GS``, so it prints POV-Ray's statistics blocks; from them
come its parse time (``Parse Time``: reading and compiling the scene) and its
trace threads.  From POV-Ray's log: its Parse Time, Bounding Time and trace
threads.  ``rays_per_core_s``: rays (shadow rays included, for both) per
render second per thread used, per run; its median per setting.

Output in ``--out`` (``out/bench``): ``bench.json`` (the machine, every run,
every setting's medians and errors), ``bench.csv`` (one row per setting),
``bench_runs.csv`` (one row per process run), ``bench.md`` (the summary
table, also printed; written by :mod:`compare.bench_report`) and plots
(:mod:`compare.bench_plots`): ``pareto.png`` (time against error per scene,
with each renderer's Pareto front), ``ratio.png`` (povc/POV-Ray time
ratio per scene, wall and render), ``resolution.png`` (time against pixel
count), ``scaling.png`` (time, memory and the povc/POV-Ray ratio against
scene size).

:func:`main_bench` is the entry point (``povc bench`` is wired to it).
"""
from __future__ import annotations

import argparse
import datetime
import math
import os
import platform
import re
import statistics
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy

from . import bench_report as R
from . import metrics as M
from . import bench_scenes as G
from .bench_plots import write_plots
from .bench_report import RENDERERS
from .depends import resolve, strip_comments
from .povray import PovrayError
from .bench_runner import REFERENCE_AA, Runner, povc_command, rays_per_core_second

RESOLUTIONS = [(160, 120), (320, 240), (640, 480), (1280, 960)]
QUICK_RESOLUTIONS = [(160, 120), (640, 480)]
DECLARES = {"Accuracy": ["0.01", "0.003", "0.001", "0.0003"],
            "Max_Trace_Level": ["1", "2", "3", "5", "10"]}
QUICK_DECLARES = {"Accuracy": ["0.01", "0.001"], "Max_Trace_Level": ["1", "3", "10"]}
SPHERES = [10, 100, 1000, 10000, 100000]
QUICK_SPHERES = [10, 100, 1000]
INSTANCES = [1, 10, 100, 1000, 10000]
QUICK_INSTANCES = [1, 10, 100]
# Antialiasing settings (both renderers get the switches): methods 1 and 2 at POV-Ray's threshold.
ANTIALIAS = [("+A0.3",), ("+A0.3", "+AM2")]
# The full bench's large antialiased setting (issue 15's target: 1280x960 +A0.3).
LARGE_ANTIALIAS = [((1280, 960), ("+A0.3",))]
SCALING_RESOLUTION = (160, 120)
# The parsing set: sphereflake depths, #while iterations, the include files read.
FLAKE_DEPTHS = [4, 5]
QUICK_FLAKE_DEPTHS = [3]
WHILE_ITERATIONS = [100000]
QUICK_WHILE_ITERATIONS = [10000]
PARSING_RESOLUTION = (160, 120)
HEADLINE_RESOLUTION = (640, 480)

_IDENT = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")


class BenchError(Exception):
    """A problem with the command line or the machine (exit 1)."""


# ---- the command line -------------------------------------------------------

def _resolution(text: str) -> tuple[int, int]:
    m = re.fullmatch(r"\s*(\d+)\s*[xX]\s*(\d+)\s*", text)
    if not m or int(m.group(1)) <= 0 or int(m.group(2)) <= 0:
        raise argparse.ArgumentTypeError(f"not a WIDTHxHEIGHT size: {text!r}")
    return int(m.group(1)), int(m.group(2))


def _resolutions(text: str) -> list[tuple[int, int]]:
    return [_resolution(t) for t in text.split(",") if t.strip()]


def _counts(text: str) -> list[int]:
    try:
        values = [int(t) for t in text.split(",") if t.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a list of whole numbers: {text!r}") from None
    if any(v <= 0 for v in values):
        raise argparse.ArgumentTypeError(f"counts must be positive: {text!r}")
    return values


def _declare(text: str) -> tuple[str, list[str]]:
    name, eq, values = text.partition("=")
    name = name.strip()
    if not eq or not _IDENT.match(name):
        raise argparse.ArgumentTypeError(f"expected NAME=v1,v2,...: {text!r}")
    out = []
    for v in values.split(","):
        v = v.strip()
        try:
            float(v)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name}: not a number: {v!r}") from None
        out.append(v)
    if not out:
        raise argparse.ArgumentTypeError(f"{name}: no values")
    return name, out


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        self.print_usage(sys.stderr)
        raise BenchError(message)


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(prog="povc bench", allow_abbrev=False,
                description="Time povc against POV-Ray (alternating runs, medians) at "
                            "several settings, with the error of each against a "
                            "high-quality POV-Ray reference.")
    p.add_argument("scenes", nargs="*", metavar="SCENE_OR_FOLDER",
                   help=".pov files, or folders whose .pov files are taken")
    p.add_argument("--out", default="out/bench", metavar="DIR",
                   help="output folder (out/bench)")
    p.add_argument("--quick", action="store_true",
                   help="1 repetition, 160x120 and 640x480, smaller size sweeps")
    p.add_argument("--reps", type=int, metavar="N",
                   help="repetitions of each run (3; --quick: 1)")
    p.add_argument("--declare", action="append", type=_declare, metavar="NAME=v1,v2,...",
                   help="vary a declared identifier in the scenes that use it (repeatable; "
                        "last value = reference quality); default: Accuracy and "
                        "Max_Trace_Level")
    p.add_argument("--antialias", action="append", type=lambda t: tuple(t.split()),
                   metavar="SWITCHES", help="antialiasing switches to time at the first "
                   "resolution (repeatable; default: '+A0.3' and '+A0.3 +AM2'; 'none': none)")
    p.add_argument("--scaling", action="store_true",
                   help="only the scene-size sweeps, at their full range (10 to 100,000 "
                        "spheres, 1 to 10,000 uses of a 250-sphere union), even with --quick")
    p.add_argument("--parsing", action="store_true",
                   help="only the parsing set (sphereflakes by a recursive macro, a #while "
                        "declaring objects, scenes including textures.inc, woods.inc, "
                        "stones.inc, skies.inc); with --scaling: both")
    p.add_argument("--timeout", type=float, default=600.0, metavar="S",
                   help="give up on one render after S seconds (600)")
    p.add_argument("--no-cache", action="store_true",
                   help="re-render the (untimed) +A references instead of using POV-Ray's cache")
    p.add_argument("--no-flip", action="store_true", help="skip the FLIP metric")
    # hidden knobs, for tests and quick looks
    p.add_argument("--resolutions", type=_resolutions, help=argparse.SUPPRESS)
    p.add_argument("--spheres", type=_counts, help=argparse.SUPPRESS)
    p.add_argument("--instances", type=_counts, help=argparse.SUPPRESS)
    p.add_argument("--scaling-resolution", type=_resolution, help=argparse.SUPPRESS)
    p.add_argument("--flake-depths", type=_counts, help=argparse.SUPPRESS)
    p.add_argument("--while-iterations", type=_counts, help=argparse.SUPPRESS)
    p.add_argument("--includes", type=lambda t: [i for i in t.split(",") if i],
                   help=argparse.SUPPRESS)
    p.add_argument("--no-parsing", action="store_true", help=argparse.SUPPRESS)
    p.add_argument("--no-generated", action="store_true", help=argparse.SUPPRESS)
    p.add_argument("--no-scaling", action="store_true", help=argparse.SUPPRESS)
    p.add_argument("--no-plots", action="store_true", help=argparse.SUPPRESS)
    return p


@dataclass
class Config:
    scenes: list  # [(name, Path)]
    out: Path
    reps: int
    resolutions: list
    declares: dict
    spheres: list
    instances: list
    scaling_resolution: tuple
    timeout: float
    use_cache: bool
    flip: bool
    generated: bool
    plots: bool
    quick: bool
    antialias: list = field(default_factory=lambda: list(ANTIALIAS))
    large_antialias: list = field(default_factory=list)   # [((w, h), switches)]
    flake_depths: list = field(default_factory=list)
    while_iterations: list = field(default_factory=list)
    includes: list = field(default_factory=list)


def _config(args) -> Config:
    quick = args.quick
    reps = args.reps if args.reps is not None else (1 if quick else 3)
    if reps < 1:
        raise BenchError("--reps must be at least 1")
    if args.declare:
        declares = {}
        for name, values in args.declare:
            declares[name] = values
    else:
        declares = dict(QUICK_DECLARES if quick else DECLARES)
    alone = args.scaling or args.parsing        # only the parts named
    if alone and args.scenes:
        raise BenchError("--scaling and --parsing time generated scenes alone: name no scenes")
    scenes = _find_scenes(args.scenes)
    small = quick and not args.scaling
    spheres = args.spheres if args.spheres is not None else (QUICK_SPHERES if small else SPHERES)
    instances = (args.instances if args.instances is not None
                 else (QUICK_INSTANCES if small else INSTANCES))
    if args.no_scaling or (alone and not args.scaling):
        spheres, instances = [], []
    depths = args.flake_depths if args.flake_depths is not None else (
        QUICK_FLAKE_DEPTHS if quick else FLAKE_DEPTHS)
    loops = args.while_iterations if args.while_iterations is not None else (
        QUICK_WHILE_ITERATIONS if quick else WHILE_ITERATIONS)
    includes = args.includes if args.includes is not None else list(G.INCLUDE_USES)
    unknown = [i for i in includes if i not in G.INCLUDE_USES]
    if unknown:
        raise BenchError(f"--includes: no parsing scene for {', '.join(unknown)} "
                         f"(known: {', '.join(G.INCLUDE_USES)})")
    if args.no_parsing or (alone and not args.parsing):
        depths, loops, includes = [], [], []
    generated = not args.no_generated and not alone
    if not scenes and not spheres and not instances and not (depths or loops or includes) \
            and not generated:
        raise BenchError("nothing to benchmark (no scenes given or found)")
    return Config(scenes=scenes, out=Path(args.out), reps=reps,
                  resolutions=args.resolutions or (QUICK_RESOLUTIONS if quick else RESOLUTIONS),
                  declares=declares, spheres=spheres, instances=instances,
                  scaling_resolution=args.scaling_resolution or SCALING_RESOLUTION,
                  timeout=args.timeout, use_cache=not args.no_cache, flip=not args.no_flip,
                  generated=generated, plots=not args.no_plots, quick=quick,
                  antialias=[a for a in (args.antialias or ANTIALIAS) if a != ("none",)],
                  large_antialias=[] if quick else list(LARGE_ANTIALIAS),
                  flake_depths=depths, while_iterations=loops, includes=includes)


def _find_scenes(given) -> list:
    """(name, path) for each .pov named or found directly in a named folder."""
    out, seen = [], set()
    for item in given:
        path = Path(item)
        if path.is_dir():
            found = sorted(p for p in path.glob("*.pov") if p.is_file())
            if not found:
                raise BenchError(f"no .pov scenes in {item}")
        elif path.is_file():
            found = [path]
        else:
            raise BenchError(f"scene not found: {item}")
        for p in found:
            r = p.resolve()
            if r not in seen:
                seen.add(r)
                out.append((p.stem, r))
    names = [n for n, _ in out]
    if len(set(names)) != len(names):  # same stem in two folders: qualify by folder
        out = [(f"{p.parent.name}/{p.stem}", p) for _, p in out]
    return out


# ---- error metrics ----------------------------------------------------------

def image_error(reference, image, *, flip: bool = True) -> dict | None:
    """% pixels beyond 2/255, mean absolute difference (1/255) and mean FLIP of ``image``."""

    if reference is None or image is None:
        return None
    if reference.shape != image.shape:
        return {"error": f"sizes differ: {reference.shape} vs {image.shape}"}
    m = M.difference_metrics(reference, image)
    out = {"pct_over_2_255": m["pct_over_2_255"], "mean_abs": m["mean_abs"],
           "max_abs": m["max_abs"], "psnr": None if math.isinf(m["psnr"]) else m["psnr"],
           "flip_mean": None}
    if flip:
        try:
            out["flip_mean"] = M.flip_error(reference, image)
        except (M.MetricError, SystemExit, Exception):  # FLIP may sys.exit on odd input
            out["flip_mean"] = None
    return out


# ---- settings -----------------------------------------------------------------

@dataclass
class Setting:
    width: int
    height: int
    varied: str = "resolution"               # or the declared identifier varied
    declares: dict = field(default_factory=dict)
    reference_declares: dict = field(default_factory=dict)
    switches: tuple = ()                     # antialiasing switches ("antialias" varied)

    @property
    def label(self) -> str:
        size = f"{self.width}x{self.height}"
        if self.varied == "resolution":
            return size
        if self.varied == "antialias":
            return f"{size} " + " ".join(self.switches)
        return f"{size} " + " ".join(f"{k}={v}" for k, v in self.declares.items())


def scene_identifiers_used(scene: Path, names) -> list[str]:
    """Which of ``names`` the scene's text (or a local include's) mentions."""

    texts, todo, seen = [], [scene], set()
    while todo:
        path = todo.pop()
        if path in seen or len(seen) > 50:
            continue
        seen.add(path)
        try:
            text = strip_comments(path.read_text(encoding="latin-1"))
        except OSError:
            continue
        texts.append(text)
        for m in re.finditer(r'#\s*include\s*"([^"]+)"', text):
            target = resolve(m.group(1), [scene.parent], ("", ".inc"))
            if target is not None:
                todo.append(Path(target))
    joined = "\n".join(texts)
    return [n for n in names if re.search(rf"\b{re.escape(n)}\b", joined)]


def settings_for(scene: Path, cfg: Config) -> list[Setting]:
    out = [Setting(w, h) for w, h in cfg.resolutions]
    w, h = cfg.resolutions[0]
    for name in scene_identifiers_used(scene, list(cfg.declares)):
        values = cfg.declares[name]
        for v in values:
            out.append(Setting(w, h, name, {name: v}, {name: values[-1]}))
    out += [Setting(w, h, "antialias", switches=tuple(sw)) for sw in cfg.antialias]
    out += [Setting(lw, lh, "antialias", switches=tuple(sw))
            for (lw, lh), sw in cfg.large_antialias]
    return out


def declare_wrapper(folder: Path, scene: Path, declares: dict) -> Path:
    """A scene that declares ``declares`` and then includes ``scene`` (by absolute path)."""
    folder.mkdir(parents=True, exist_ok=True)
    tag = "-".join(f"{k}_{v}" for k, v in declares.items())
    tag = re.sub(r"[^\w.-]", "_", tag)
    path = folder / f"{scene.stem}--{tag}.pov"
    lines = [f"// povc bench: {scene.name} with " + ", ".join(f"{k} = {v}"
                                                               for k, v in declares.items())]
    lines += [f"#declare {k} = {v};" for k, v in declares.items()]
    lines.append(f'#include "{scene}"')
    path.write_text("\n".join(lines) + "\n")
    return path


# ---- the benchmark ----------------------------------------------------------

def _median(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def _ratio(a, b):
    return a / b if a is not None and b and b > 0 else None


def summarize(records: list[dict]) -> dict:
    ok = [r for r in records if r.get("ok")]
    out = {"runs": len(records), "ok_runs": len(ok),
           "error": next((r["error"] for r in records if not r.get("ok")), None)}
    for key in ("wall_s", "render_s", "rays", "peak_rss_kb", "parse_s", "bounding_s",
                "threads", "rays_per_core_s"):
        if any(key in r for r in ok):
            out[key] = _median([r.get(key) for r in ok])
    if ok:
        out["wall_s_min"] = min(r["wall_s"] for r in ok)
        out["wall_s_max"] = max(r["wall_s"] for r in ok)
    return out


def measure(runner: Runner, cfg: Config, name: str, scene: Path, setting: Setting,
            group: str, size: int | None, folder: Path, runs_log: list,
            reference: bool = True) -> dict:
    """Alternate POV-Ray and povc ``cfg.reps`` times at one setting; medians and errors."""
    libs: list = []
    target = scene
    if setting.declares:
        target = declare_wrapper(folder, scene, setting.declares)
        libs = [scene.parent]
    records = {r: [] for r in RENDERERS}
    images = {}
    for rep in range(cfg.reps):
        for renderer in RENDERERS:
            run = getattr(runner, renderer)
            load = _load1()
            record, image = run(target, setting.width, setting.height, libs, setting.switches)
            record["load1_before"] = load
            record["rays_per_core_s"] = rays_per_core_second(record)
            if rep == 0:
                images[renderer] = image
            record.update(scene=name, setting=setting.label, renderer=renderer, rep=rep,
                          width=setting.width, height=setting.height)
            records[renderer].append(record)
            runs_log.append(record)
    row = {"scene": name, "path": str(scene), "group": group, "size": size,
           "setting": setting.label, "width": setting.width, "height": setting.height,
           "pixels": setting.width * setting.height, "varied": setting.varied,
           "declares": setting.declares, "switches": list(setting.switches)}
    for r in RENDERERS:
        row[r] = summarize(records[r])
    row["ratio_wall"] = _ratio(row["povc"].get("wall_s"), row["povray"].get("wall_s"))
    row["ratio_render"] = _ratio(row["povc"].get("render_s"), row["povray"].get("render_s"))
    row["ratio_parse"] = _ratio(row["povc"].get("parse_s"), row["povray"].get("parse_s"))
    errors = {"povc_vs_povray": image_error(images.get("povray"), images.get("povc"),
                                            flip=cfg.flip),
              "povc_vs_reference": None, "povray_vs_reference": None}
    row["reference"] = None
    if reference:
        ref_scene = scene
        if setting.reference_declares:
            ref_scene = declare_wrapper(folder, scene, setting.reference_declares)
        ref, problem = runner.reference(ref_scene, setting.width, setting.height, libs,
                                        cfg.use_cache)
        row["reference"] = {"antialias": REFERENCE_AA, "declares": setting.reference_declares,
                            "error": problem,
                            "trace_s": ref.trace_seconds if ref else None,
                            "cache_hit": ref.cache_hit if ref else None}
        if ref is not None:
            errors["povc_vs_reference"] = image_error(ref.image, images.get("povc"),
                                                      flip=cfg.flip)
            errors["povray_vs_reference"] = image_error(ref.image, images.get("povray"),
                                                        flip=cfg.flip)
    row["errors"] = errors
    return row


def machine_info(runner: Runner | None = None) -> dict:
    cpu = None
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.lower().startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    ram = None
    try:
        m = re.search(r"MemTotal:\s+(\d+)\s+kB", Path("/proc/meminfo").read_text())
        ram = int(m.group(1)) * 1024 if m else None
    except OSError:
        pass
    try:
        usable = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        usable = os.cpu_count()
    info = {"cpu": cpu or platform.processor() or platform.machine(),
            "cores": os.cpu_count(), "usable_cores": usable,
            "ram_bytes": ram, "ram_gib": round(ram / 2 ** 30, 1) if ram else None,
            "platform": platform.platform(), "python": platform.python_version(),
            "numpy": numpy.__version__, "hostname": platform.node()}
    if runner is not None:
        info["povray"] = runner.povray_exe
        info["povray_version"] = runner.povray_version
        info["povc"] = povc_command()
    return info


def _load1() -> float | None:
    """The 1-minute load average (other work on the machine skews timings)."""
    try:
        return round(os.getloadavg()[0], 2)
    except (AttributeError, OSError):
        return None


def _progress(text: str) -> None:
    print(text, file=sys.stderr, flush=True)


def _fmt_s(v) -> str:
    return "-" if v is None else f"{v:.3f}"


def run_benchmark(cfg: Config) -> dict:
    cfg.out.mkdir(parents=True, exist_ok=True)
    started = time.perf_counter()
    result = {"schema": 1, "started": datetime.datetime.now().isoformat(timespec="seconds"),
              "complete": False}
    with tempfile.TemporaryDirectory(prefix="povc-bench-") as tmp:
        tmp = Path(tmp)
        runner = Runner(tmp, cfg.timeout)
        result["machine"] = machine_info(runner)
        result["machine"]["load1_start"] = _load1()
        result["config"] = {"reps": cfg.reps, "quick": cfg.quick,
                            "resolutions": [f"{w}x{h}" for w, h in cfg.resolutions],
                            "declares": cfg.declares, "spheres": cfg.spheres,
                            "instances": cfg.instances,
                            "scaling_resolution": "%dx%d" % cfg.scaling_resolution,
                            "reference_antialias": REFERENCE_AA, "timeout_s": cfg.timeout,
                            "antialias": [" ".join(a) for a in cfg.antialias],
                            "large_antialias": ["%dx%d %s" % (w, h, " ".join(sw))
                                                for (w, h), sw in cfg.large_antialias],
                            "flake_depths": cfg.flake_depths,
                            "while_iterations": cfg.while_iterations,
                            "includes": cfg.includes,
                            "parsing_resolution": "%dx%d" % PARSING_RESOLUTION,
                            "order": "alternating povray, povc per repetition"}
        rows, runs = [], []
        result["rows"], result["runs"] = rows, runs

        scenes = list(cfg.scenes)
        generated = tmp / "generated"
        if cfg.generated:
            scenes.append(("gen_mirrors", G.write(generated, "gen_mirrors", G.mirrors_scene())))
            scenes.append(("gen_isosurface",
                           G.write(generated, "gen_isosurface", G.isosurface_scene())))
        for name, scene in scenes:
            for setting in settings_for(scene, cfg):
                row = measure(runner, cfg, name, scene, setting, "scenes", None,
                              tmp / "declares", runs)
                rows.append(row)
                _progress(_row_line(row))
            R.write_json(cfg.out / "bench.json", result)

        w, h = PARSING_RESOLUTION
        for name, size, scene in G.parsing_set(generated, cfg.flake_depths,
                                               cfg.while_iterations, cfg.includes):
            row = measure(runner, cfg, name, scene, Setting(w, h), "parsing", size,
                          tmp / "declares", runs, reference=False)
            rows.append(row)
            _progress(_row_line(row))
            R.write_json(cfg.out / "bench.json", result)

        w, h = cfg.scaling_resolution
        sweeps = [("spheres", n, G.spheres_scene) for n in cfg.spheres]
        sweeps += [("instances", k, G.instances_scene) for k in cfg.instances]
        for group, n, make in sweeps:
            name = f"{group}_{n}"
            scene = G.write(generated, name, make(n))
            row = measure(runner, cfg, name, scene, Setting(w, h), group, n,
                          tmp / "declares", runs, reference=False)
            row["objects"] = n * (G.CLUSTER_SPHERES if group == "instances" else 1)
            rows.append(row)
            _progress(_row_line(row))
            R.write_json(cfg.out / "bench.json", result)

    result["seconds"] = time.perf_counter() - started
    result["machine"]["load1_end"] = _load1()
    result["complete"] = True
    return result


def _row_line(row) -> str:
    pe = (row["errors"].get("povc_vs_povray") or {}).get("pct_over_2_255")
    line = (f"{row['scene']} {row['setting']}: POV-Ray {_fmt_s(row['povray'].get('wall_s'))}s "
            f"(trace {_fmt_s(row['povray'].get('render_s'))}s), povc "
            f"{_fmt_s(row['povc'].get('wall_s'))}s (render {_fmt_s(row['povc'].get('render_s'))}s); "
            f"parse POV-Ray {_fmt_s(row['povray'].get('parse_s'))}s, "
            f"povc {_fmt_s(row['povc'].get('parse_s'))}s"
            + ("" if pe is None else f", {pe:.2f}% px > 2/255"))
    for r in RENDERERS:
        if row[r].get("error"):
            line += f"\n  {r} failed: {row[r]['error'].splitlines()[0][:200]}"
    return line


# ---- writing the results ----------------------------------------------------------

def write_outputs(result: dict, cfg: Config) -> str:
    out = cfg.out
    R.write_json(out / "bench.json", result)
    R.write_csv(out / "bench.csv", [R.csv_row(r) for r in result["rows"]], R.CSV_FIELDS)
    R.write_csv(out / "bench_runs.csv", result["runs"], R.RUN_FIELDS)
    table, md = R.markdown(result, HEADLINE_RESOLUTION)
    (out / "bench.md").write_text(md)
    if cfg.plots:
        result["plots"] = write_plots(result, out)
        R.write_json(out / "bench.json", result)
    return table


def main_bench(argv=None) -> int:
    """``povc bench``: returns the exit status (0 done, 1 error)."""
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        cfg = _config(build_parser().parse_args(argv))
        result = run_benchmark(cfg)
        table = write_outputs(result, cfg)
    except BenchError as e:
        print(f"povc bench: {e}", file=sys.stderr)
        return 1
    except PovrayError as e:
        print(f"povc bench: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("povc bench: interrupted", file=sys.stderr)
        return 130
    print(table)
    print(f"\n{len(result['rows'])} settings, {len(result['runs'])} runs in "
          f"{result['seconds']:.0f}s -> {cfg.out}")
    ok = sum(1 for r in result["runs"] if r.get("ok"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main_bench())
