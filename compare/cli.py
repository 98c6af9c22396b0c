"""The ``povc`` command: render a scene, compare it with POV-Ray, diff images, run suites.

    povc SCENE.pov|FILE.ini[Section] ... [+W640 +H480 +FN16 Width=640 ...]   (as povray)
    povc render  SCENE.pov [-o OUT] [+W640 +H480 +Ldir ...] [--cluster ADDR|local:N]
                 [--unit-timeout S] [--resume]
    povc compare SCENE.pov [--out DIR] [--fail-pct P] [--warn-pct P] [+W...]
    povc diff    A.png B.png [--fail T] [--failpercent P] [--hardfail H]
                 [--warn T] [--warnpercent P] [--hardwarn H] [--out DIR]
    povc suite   [SCENES or FOLDERS...] [+W160 +H120] [--report DIR] [--jobs N | --cluster ADDR]
                 [--resume]
    povc suite   --povray-scenes [--limit N] [--animation-frames N] [--coverage-md FILE] [+W80 +H60]

POV-Ray switches (``+X...``, and ``-X`` with an upper-case letter), INI
options (``Width=640``) and INI files may go anywhere on the line and are
read in order (:mod:`compare.options`); without a subcommand the line is
read as ``povray`` reads it and the image is named as POV-Ray names it.  Exit status: 0 success (compare, diff, suite: pass),
1 error (compare, diff, suite: warning), 2 failure; ``diff`` also 3 (sizes
differ) and 4 (a file cannot be read), as OpenImageIO's ``idiff``.  Heavy
modules (matplotlib, scikit-image, FLIP) are never imported by ``povc render``.
"""
from __future__ import annotations

import argparse
import importlib
import json
import os
import math
import sys
import time
import warnings
from dataclasses import replace
from pathlib import Path

import sdl
from tracer.image import write_image
from tracer.refusals import Unsupported

from . import animation
from . import options as pov_options
from . import outputs
from . import povc
from . import render_stats
from .cluster import ClusterError, choose, connected
from .povray import PovrayError, render_reference
# Deferred on purpose: the modules of the other commands (.suite, .live_report, .report,
# .discover, .cluster_jobs: about 45 ms with what they import; .ray with tracer.explain, .diff,
# .metrics, .images: 10-40 ms) are imported inside the commands that use them (povc suite,
# --cluster, povc ray, povc diff, povc compare), so they stay off the start-up of povc render.

EXIT_ERROR = 1
UNIT_TIMEOUT = 3600.0     # seconds a band or frame may take on a cluster worker (--unit-timeout)


class CliError(Exception):
    """A problem to report in one line, without a traceback (exit 1)."""


class LocatedError(CliError):
    """A ``FILE:LINE:COL: message`` error, printed as is (no ``povc:`` prefix)."""


class _Parser(argparse.ArgumentParser):
    """argparse, but usage errors exit 1: 2 means a failed comparison."""

    def error(self, message):
        self.print_usage(sys.stderr)
        self.exit(EXIT_ERROR, f"{self.prog}: error: {message}\n")


# Subcommands with their own argument parsers.
DELEGATED = {"check": (".check", "main_check"), "bench": (".bench", "main_bench"),
             "explain": (".explain", "main_explain")}
SUBCOMMANDS = {"render", "ray", "compare", "diff", "suite", *DELEGATED}


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="povc", allow_abbrev=False,
                     description="A POV-Ray compatible renderer and its verifier.",
                     epilog="Rendering as povray does: povc SCENE.pov|FILE.ini[Section] "
                            "[+W<n> +H<n> +O<file> +L<dir> +A[threshold] +R<n> +J +Q<n> "
                            "+F<type>[bits] Width=<n> Declare=NAME=VALUE ...]; every POV-Ray "
                            "switch povc does not do is refused by name.")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    render = sub.add_parser("render", allow_abbrev=False, help="render a scene with povc")
    render.add_argument("scene", nargs="?", help="the .pov scene (or +I<file>)")
    render.add_argument("-o", "--output", help="image to write (.png, .exr, .tif); "
                                               "default: the scene's name with .png")
    render.add_argument("--robust-isosurfaces", action="store_true",
                        help="find isosurface roots by interval arithmetic (no holes, "
                             "whatever max_gradient says)")
    render.add_argument("--cluster", metavar="ADDRESS", default=None,
                        help="trace the image in bands of rows (an animation: a frame each) on a "
                             "Dask scheduler at ADDRESS, or on N local workers (local:N); "
                             "default $POVC_CLUSTER, else here")
    render.add_argument("--resume", action="store_true",
                        help="an animation: render only the frames whose files are not there; "
                             "a still on a cluster: trace only the bands not kept from the "
                             "interrupted run (in OUTPUT.bands/)")
    render.add_argument("--unit-timeout", type=float, default=UNIT_TIMEOUT, metavar="S",
                        help="on a cluster: a band's or frame's time limit, past which it is "
                             f"tried on another worker (default {UNIT_TIMEOUT:g}; 0: none)")

    ray = sub.add_parser("ray", allow_abbrev=False,
                         help="trace one pixel's primary ray and show every node's intervals")
    ray.add_argument("scene", help="the .pov scene")
    ray.add_argument("x", type=int, help="pixel column (0 is the left)")
    ray.add_argument("y", type=int, help="pixel row (0 is the top)")
    for name, what in (("check", "parse and compile a scene, warn about what may differ from "
                                 "POV-Ray or render badly (no render)"),
                       ("bench", "benchmark povc against POV-Ray: time against error, plots"),
                       ("explain", "one pixel as pictures: ray tree, CSG intervals, instancing, "
                                   "isosurface search (an HTML page)")):
        sub.add_parser(name, add_help=False, help=what)
    compare = sub.add_parser("compare", allow_abbrev=False,
                             help="render with POV-Ray and povc, and diff the images")
    compare.add_argument("scene", nargs="?", help="the .pov scene (or +I<file>)")
    compare.add_argument("--out", help="folder for povray.png, povc.png, diff.png (x16), "
                                       "flip.png (the FLIP error map) and "
                                       "metrics.json (default: out/compare/SCENE)")
    compare.add_argument("--fail-pct", type=float, default=99.5, metavar="P",
                         help="fail when under P%% of pixels are within 2/255 (99.5)")
    compare.add_argument("--warn-pct", type=float, default=99.9, metavar="P",
                         help="warn when under P%% of pixels are within 2/255 (99.9)")
    compare.add_argument("--flip", action="store_true", help=argparse.SUPPRESS)  # always now
    compare.add_argument("--no-cache", action="store_true",
                         help="re-run POV-Ray even when a cached reference exists")
    compare.add_argument("--frames", metavar="N,N,...",
                         help="an animation's frames to compare (default: every frame the "
                              "options render, +SF/+EF included)")

    diff = sub.add_parser("diff", allow_abbrev=False,
                          help="compare two images as OpenImageIO's idiff does")
    diff.add_argument("images", nargs=2, metavar="IMAGE", help="reference, then test image")
    for name, default, what in (
            ("fail", 1e-6, "failure threshold: a channel difference above it fails a pixel"),
            ("failpercent", 0.0, "allow this percentage of failed pixels"),
            ("hardfail", math.inf, "fail if any one channel differs by more than this"),
            ("warn", 1e-6, "warning threshold difference"),
            ("warnpercent", 0.0, "allow this percentage of pixels over --warn"),
            ("hardwarn", math.inf, "warn if any one channel differs by more than this")):
        diff.add_argument(f"--{name}", type=float, default=default, metavar="V",
                          help=f"{what} (default {default:g}); values in [0,1] units")
    diff.add_argument("--out", metavar="DIR",
                      help="write diff.png and diff_x16.png (the difference amplified 16x)")

    suite = sub.add_parser("suite", allow_abbrev=False,
                           help="render many scenes with both, write an HTML report")
    suite.add_argument("targets", nargs="*", metavar="SCENE_OR_FOLDER",
                       help=".pov files, or folders searched for them (default: scenes)")
    suite.add_argument("--report", metavar="DIR", default=None,
                       help="folder for index.html, summary.json and the images "
                            "(default: out/report, or out/povray-scenes)")
    suite.add_argument("--jobs", type=int, default=None, metavar="N",
                       help="scenes rendered at once here (default 1; POV-Ray uses both cores)")
    suite.add_argument("--cluster", metavar="ADDRESS", default=None,
                       help="render the scenes on a Dask scheduler at ADDRESS (tcp://HOST:8786), "
                            "or on N local workers (local:N); default $POVC_CLUSTER, else --jobs")
    suite.add_argument("--povray-scenes", action="store_true",
                       help="run POV-Ray's own distribution scenes")
    suite.add_argument("--limit", type=int, default=None, metavar="N",
                       help="with --povray-scenes: only N of them, spread over all folders")
    suite.add_argument("--coverage-md", metavar="FILE",
                       help="also write the coverage table as Markdown")
    suite.add_argument("--timeout", type=float, default=60.0, metavar="S",
                       help="povc's time limit per scene, parse and render each (default 60)")
    suite.add_argument("--povray-timeout", type=float, default=300.0, metavar="S",
                       help="POV-Ray's time limit per scene (default 300)")
    suite.add_argument("--no-cache", action="store_true",
                       help="re-run POV-Ray even when a cached reference exists")
    suite.add_argument("--animation-frames", type=int, default=3, metavar="N",
                       help="frames compared of each animation, spread from first to last "
                            "(default 3: first, middle, last); 0 skips animations")
    suite.add_argument("--resume", action="store_true",
                       help="keep the scenes the report folder's last run finished "
                            "(same scene and options); run the others")
    return parser


def main(argv=None) -> int:
    """Run the ``povc`` command on ``argv`` (default ``sys.argv[1:]``); returns the exit status."""
    argv = list(sys.argv[1:] if argv is None else argv)
    if not os.environ.get("POVC_DEBUG"):
        # numpy's floating-point warnings name povc's source lines, not the scene: a user
        # sees the scene's own errors and warnings only (POVC_DEBUG=1 shows them)
        warnings.simplefilter("ignore", RuntimeWarning)
    if argv and argv[0] in DELEGATED:
        module, function = DELEGATED[argv[0]]
        return getattr(importlib.import_module(module, __package__), function)(argv[1:])
    povray_style = bool(argv) and argv[0] not in SUBCOMMANDS and _povray_word(argv[0])
    if povray_style:
        pov_args, args = argv, argparse.Namespace(command="render", scene=None, output=None,
                                                  robust_isosurfaces=False, cluster=None,
                                                  unit_timeout=UNIT_TIMEOUT, resume=False,
                                                  povray_style=True)
    else:
        pov_args, rest = pov_options.split_args(argv)
        args = build_parser().parse_args(rest)
    try:
        if args.command == "diff":
            if pov_args:
                raise CliError("povc diff takes no POV-Ray options: " + " ".join(pov_args))
            return cmd_diff(args)
        opts = pov_options.parse(pov_args)
        for note in [*opts.notes, *animation.notes(opts.animation)]:
            print(f"povc: {note}", file=sys.stderr)
        if args.command == "suite":
            return cmd_suite(args, pov_args, opts)
        scene = _scene_path(args.scene, opts)
        if args.command == "ray":
            return cmd_ray(scene, opts, args)
        if args.command == "render":
            return cmd_render(scene, opts, args)
        return cmd_compare(scene, opts, args)
    except LocatedError as e:
        print(e, file=sys.stderr)
        return EXIT_ERROR
    except Unsupported as e:          # found once the scene is prepared: its place when known
        print(e if e.origin else f"povc: {e}", file=sys.stderr)
        return EXIT_ERROR
    except (CliError, pov_options.OptionsError, ClusterError) as e:
        print(f"povc: {e}", file=sys.stderr)
        return EXIT_ERROR
    except KeyboardInterrupt:
        print("povc: interrupted", file=sys.stderr)
        return 130
    except RecursionError:            # objects nested deeper than the renderer's walks go
        print("povc: the scene's objects nest too deeply to render; keep Max_Nesting at its "
              "default (256) or nest less", file=sys.stderr)
        return EXIT_ERROR
    except Exception as e:            # a bug in povc: one line, no traceback (POVC_DEBUG=1 shows it)
        if os.environ.get("POVC_DEBUG"):
            raise
        print(f"povc: internal error ({type(e).__name__}: {e}); rerun with POVC_DEBUG=1 "
              "for the traceback", file=sys.stderr)
        return EXIT_ERROR


def _povray_word(token: str) -> bool:
    """Whether a command line starting with ``token`` is POV-Ray's (``povc scene.pov +W64``)."""
    return (pov_options.is_povray_switch(token) or token.lower().endswith(".pov")
            or Path(token).is_file())


def _scene_path(given: str | None, opts) -> Path:
    name = given or opts.input
    if not name:
        raise CliError("no scene given (povc render SCENE.pov)")
    path = Path(name)
    if not path.exists() and not path.suffix and path.with_suffix(".pov").is_file():
        path = path.with_suffix(".pov")      # +Iscene reads scene.pov, as POV-Ray does
    if not path.is_file():
        raise CliError(f"scene not found: {name}" if not path.exists()
                       else f"not a file: {name}")
    return path


def _load_povc(scene: Path, opts, *, robust: bool = False, clock=None):
    """Parse the scene with povc's compiler at an animation frame's ``clock`` (a still image
    without one); SceneError -> a one-line CliError."""
    for lib in opts.library_paths:
        if not Path(lib).is_dir():
            raise CliError(f"library path not found: {lib}")
    try:
        if clock is not None:
            return povc.load(scene, opts, robust_isosurfaces=robust, clock=clock)
        return povc.load(scene, opts, robust_isosurfaces=robust)
    except sdl.SceneError as e:
        raise LocatedError(str(e)) from None
    except OSError as e:  # an unreadable scene or include sdl did not wrap
        raise CliError(f"{scene}: {e.strerror or e}") from None


def _trace(model, opts, bar=None, index: int = 0, scene=None, cluster=None, *,
           robust: bool = False, unit_timeout: float = 0, output=None, resume: bool = False):
    """Trace a compiled scene: (linear image, stats), with a progress bar on a terminal
    (``bar``: an animation's bar over all its frames, at frame ``index``); on a cluster
    (``cluster`` names it) in bands of rows, each parsed there again (``robust``:
    --robust-isosurfaces) and given ``unit_timeout`` seconds (0: no limit), kept beside
    ``output`` until the image is whole (``resume``: those kept are not traced again)."""
    if cluster:
        from .cluster_jobs import render_still   # deferred (note at the imports)
        keep = None if output is None else output.with_name(output.name + ".bands")
        with connected(cluster) as client:
            image, stats = render_still(client, scene, opts, model, progress=True,
                                        robust=robust, timeout=unit_timeout or None,
                                        keep=keep, resume=resume)
            return povc.finite_image(image), stats
    if bar is not None:
        return povc.trace(model, opts, progress=bar.at_frame(index))
    with _Progress(enabled=opts.verbose) as progress:
        return povc.trace(model, opts, progress=progress)


class _Progress:
    """A tqdm bar on stderr when it is a terminal; otherwise a no-op (None).

    ``with _Progress() as update`` gives one image's callback; ``with _Progress(frames=N) as
    bar`` one bar over an animation's N frames (``bar.at_frame(i)`` is frame i's callback)."""

    def __init__(self, frames: int | None = None, enabled: bool = True):
        self.count, self.index, self.enabled = frames, 0, enabled

    def __enter__(self):
        self.bar = None
        if not (self.enabled and hasattr(sys.stderr, "isatty") and sys.stderr.isatty()):
            return None                  # -V, or messages not going to a terminal
        from tqdm import tqdm   # deferred: ~30-50 ms, only for a bar on a terminal
        self.bar = tqdm(total=100, file=sys.stderr, leave=False, unit="%",
                        bar_format="{l_bar}{bar}| [{elapsed}<{remaining}]")
        return self.update if self.count is None else self

    def at_frame(self, index: int):
        self.index = index
        self.bar.set_description_str(f"frame {index + 1}/{self.count}", refresh=False)
        return self.update

    def update(self, fraction: float) -> None:
        count = self.count or 1
        self.bar.n = max(0.0, min(100.0, 100.0 * (self.index + float(fraction)) / count))
        self.bar.refresh()

    def __exit__(self, *exc):
        if self.bar is not None:
            self.bar.close()
        return False


def _write_linear(path: Path, image) -> None:
    try:
        write_image(path, image)
    except OSError as e:
        raise CliError(f"cannot write {path}: {e}") from None


def cmd_render(scene: Path, opts, args) -> int:
    """Render; ``-o`` names the file and its format by extension, otherwise the file is
    named and written as POV-Ray does (+O, +F; -F writes none).  An animation renders
    every frame its options ask for, each a fresh parse at its clock, into numbered files
    (on a cluster a frame per unit; ``--resume``: not the frames whose files exist, and of a
    still on a cluster not the bands an interrupted run kept)."""
    if args.unit_timeout < 0:
        raise CliError("--unit-timeout needs 0 (no limit) or more seconds")
    frame_plan = animation.plan(opts.animation)
    if frame_plan.is_animation:
        frames = [f for f in frame_plan.frames if not (
            args.resume and _frame_output(scene, opts, args, f, frame_plan, check=False)
            .is_file())]
        cluster = choose(None, args.cluster)
        if cluster:
            return _render_frames_on_cluster(scene, opts, args, frames, frame_plan, cluster)
        with _Progress(frames=len(frames), enabled=opts.verbose) as bar:
            for index, frame in enumerate(frames):
                _render_frame(scene, opts, args, frame, frame_plan, bar, index)
        return 0
    return _render_frame(scene, opts, args, frame_plan.frames[0], frame_plan)


def _frame_output(scene: Path, opts, args, frame, frame_plan, check: bool = True):
    """The file a frame (a still image is one) is written to, or None (-F); ``check``:
    refuse what cannot be written."""
    if args.output:
        output = Path(args.output)
        if args.output.endswith(("/", os.sep)) or output.is_dir():
            raise CliError(f"-o {args.output}: is a folder; name the image file, or give "
                           f"+O{args.output} to write the scene's name in it")
        return animation.numbered(output, output.suffix, frame.number, frame_plan.digits)
    if not opts.output_to_file:
        return None
    output = animation.numbered(outputs.output_path(opts, scene),
                                outputs.FILE_TYPES[opts.output_type].extension,
                                frame.number, frame_plan.digits)
    if check:
        try:
            outputs.check_writable(output)
        except OSError as e:
            raise CliError(str(e)) from None
    return output


def _frame_options(opts, frame):
    """The options of one frame of an animation alone (a still's own), for a parse elsewhere
    at its clock (compare.units.frame_clock)."""
    return opts if frame.number is None else \
        replace(opts, animation=animation.single_frame(opts.animation, frame.number))


def _render_frame(scene: Path, opts, args, frame, frame_plan, bar=None, index=0) -> int:
    """Render one frame (a still image is one) and write it under its name."""
    output = _frame_output(scene, opts, args, frame, frame_plan)
    cluster = choose(None, args.cluster)
    parse_began = time.perf_counter()
    model = _load_povc(scene, opts, robust=args.robust_isosurfaces, clock=frame.clock)
    # POV-Ray's statistics: by default where povc is run as povray is; +GS / -GS say otherwise
    show_statistics = opts.statistics if opts.statistics is not None else getattr(args, "povray_style", False)
    if show_statistics:
        print(render_stats.parser_block(time.perf_counter() - parse_began), file=sys.stderr)
    image, stats = _trace(model, _frame_options(opts, frame), bar, index, scene, cluster,
                          robust=args.robust_isosurfaces, unit_timeout=args.unit_timeout,
                          output=output, resume=args.resume)
    _write_frame(output, image, stats, opts, args, frame)
    if show_statistics:
        print(render_stats.render_block(stats, opts.width, opts.height), file=sys.stderr)
    return 0


def _write_frame(output, image, stats, opts, args, frame) -> None:
    """A rendered frame into its file (none for -F), and its line on stdout."""
    if args.output:
        _write_linear(output, image)
    elif output is not None:
        try:
            outputs.write_output(output, image, opts)
        except OSError as e:
            raise CliError(f"cannot write {output}: {e}") from None
    for warning in povc.gradient_warnings(stats):
        print(warning, file=sys.stderr)
    which = f"frame {frame.number} (clock {frame.clock.clock:g}), " \
        if frame.number is not None else ""
    print(f"{which}{opts.width}x{opts.height}, {stats['seconds']:.3f}s, "
          f"{stats['rays']} rays -> {output or 'no file (-F)'}")


def _render_frames_on_cluster(scene: Path, opts, args, frames, frame_plan, cluster) -> int:
    """An animation's frames on a cluster, a frame per unit, each written as it arrives; the
    first failed frame's error (a scene error as FILE:LINE:COL) once the others are done."""
    from .cluster_jobs import SceneErrorText, render_frames   # deferred (note at the imports)

    for lib in opts.library_paths:
        if not Path(lib).is_dir():
            raise CliError(f"library path not found: {lib}")
    outputs_ = [_frame_output(scene, opts, args, f, frame_plan) for f in frames]
    failed = []

    def arrived(k, image, stats):
        if image is None:
            failed.append(stats)
            return
        _write_frame(outputs_[k], povc.finite_image(image), stats, opts, args, frames[k])

    if frames:
        with connected(cluster) as client:
            render_frames(client, scene, [_frame_options(opts, f) for f in frames], arrived,
                          progress=True, robust=args.robust_isosurfaces,
                          timeout=args.unit_timeout or None)
    if failed:
        if isinstance(failed[0], SceneErrorText):
            raise LocatedError(str(failed[0]))
        raise CliError(f"{failed[0]} ({len(failed)} of {len(frames)} frames failed)")
    return 0


def cmd_ray(scene: Path, opts, args) -> int:
    from .ray import explain_pixel   # deferred (note at the imports)

    _load_povc(scene, opts)          # scene errors reported as for render
    try:
        print(explain_pixel(scene, args.x, args.y, opts))
    except ValueError as e:
        raise CliError(str(e)) from None
    return 0


def cmd_compare(scene: Path, opts, args) -> int:
    """Compare povc's render with POV-Ray's; an animation frame by frame (every frame, or
    ``--frames``), the worst frame deciding the exit status."""
    if not 0 <= args.fail_pct <= args.warn_pct <= 100:
        raise CliError("need 0 <= --fail-pct <= --warn-pct <= 100")
    out = Path(args.out) if args.out else Path("out", "compare", scene.stem)
    frame_plan = animation.plan(opts.animation)
    try:
        frames = animation.chosen_frames(frame_plan, args.frames)
    except ValueError as e:
        raise CliError(str(e)) from None
    if not frame_plan.is_animation:
        code, text, m, record = _compare_frame(scene, opts, args, out, frames[0], frame_plan)
        (out / "metrics.json").write_text(json.dumps(record, indent=2) + "\n")
        print(f"{scene.name} {opts.width}x{opts.height}: {text}{_perceptual_text(m)} -> {out}")
        return code
    records, worst = [], None
    with _Progress(frames=len(frames)) as bar:
        for index, frame in enumerate(frames):
            code, text, m, record = _compare_frame(scene, opts, args, out, frame, frame_plan,
                                                   bar, index)
            records.append(record)
            print(f"{scene.name} frame {frame.number} {opts.width}x{opts.height}: {text}"
                  f"{_perceptual_text(m)}")
            if worst is None or (code, -m["pct_within_2_255"]) > worst[:2]:
                worst = (code, -m["pct_within_2_255"], frame.number, text)
    summary = {"scene": str(scene), "width": opts.width, "height": opts.height,
               "animation": True, "worst_frame": worst[2],
               "verdict": {"code": worst[0], "text": f"frame {worst[2]}: {worst[3]}"},
               "frames": records}
    (out / "metrics.json").write_text(json.dumps(summary, indent=2) + "\n")
    print(f"{scene.name} {len(frames)} frames: worst frame {worst[2]}: {worst[3]} -> {out}")
    return worst[0]


def _compare_frame(scene: Path, opts, args, out: Path, frame, frame_plan, bar=None, index=0):
    """Render one frame with both renderers, write its images (numbered as POV-Ray numbers
    frames) and metrics: (exit code, verdict text, metrics, record)."""
    from . import metrics as M   # deferred (note at the imports)
    from .images import amplified_difference, read_image, write_uint8

    def name(base: str) -> Path:
        return out / animation.numbered(Path(base + ".png"), ".png", frame.number,
                                        frame_plan.digits)

    model = _load_povc(scene, opts, clock=frame.clock)  # first: povc's messages are clearer
    reference_options = opts
    if frame.number is not None:
        reference_options = replace(opts, animation=animation.single_frame(opts.animation,
                                                                           frame.number))
    try:
        ref = render_reference(scene, reference_options, use_cache=not args.no_cache)
    except PovrayError as e:
        raise CliError(str(e)) from None
    image, stats = _trace(model, opts, bar, index)
    _write_linear(name("povc"), image)
    ours = read_image(name("povc"))  # exactly what the file holds
    write_uint8(name("povray"), ref.image)
    write_uint8(name("diff"), amplified_difference(ref.image, ours))

    m = M.difference_metrics(ref.image, ours)
    perceptual, flip_map = M.perceptual_metrics(ref.image, ours)
    m.update(perceptual)
    if flip_map is not None:
        write_uint8(name("flip"), flip_map)
    code, text = M.verdict(m, fail_pct_within=args.fail_pct, warn_pct_within=args.warn_pct)
    record = {
        "scene": str(scene), "width": opts.width, "height": opts.height,
        "verdict": {"code": code, "text": text},
        "thresholds": {"fail_pct_within": args.fail_pct, "warn_pct_within": args.warn_pct},
        "metrics": {k: (None if isinstance(v, float) and not math.isfinite(v) else v)
                    for k, v in m.items()},
        "povray": {"version": ref.version, "trace_seconds": ref.trace_seconds,
                   "wall_seconds": ref.wall_seconds, "cache_hit": ref.cache_hit,
                   "warnings": ref.warnings, "command": ref.command},
        "povc": {"seconds": stats["seconds"], "rays": stats["rays"]},
    }
    if frame.number is not None:
        record.update(frame=frame.number, clock=frame.clock.clock,
                      images={k: name(k).name for k in ("povray", "povc", "diff")})
    return code, text, m, record


def _perceptual_text(m: dict) -> str:
    parts = []
    if m.get("flip_mean") is not None:
        parts.append(f"FLIP {m['flip_mean']:.4f}")
    if m.get("ssim_mean") is not None:
        parts.append(f"SSIM {m['ssim_mean']:.4f} (min 8x8 {m['ssim_min_8x8']:.4f})")
    return "".join(", " + p for p in parts)


def cmd_diff(args) -> int:
    from .diff import Thresholds, diff_files   # deferred (note at the imports)

    t = Thresholds(fail=args.fail, failpercent=args.failpercent, hardfail=args.hardfail,
                   warn=args.warn, warnpercent=args.warnpercent, hardwarn=args.hardwarn)
    return diff_files(args.images[0], args.images[1], t, out=args.out)


def cmd_suite(args, pov_args, opts) -> int:
    # deferred (note at the imports)
    from .discover import distribution_root, distribution_scenes, find_scenes
    from .live_report import LiveReport
    from .report import coverage_markdown, write_report
    from .suite import SuiteSettings, one_line, previous_rows, run_suite

    if opts.output or opts.input:
        raise CliError("povc suite names its own output files; drop +O/+I")
    cluster = choose(args.jobs, args.cluster)
    args.jobs = 1 if args.jobs is None else args.jobs
    if args.jobs < 1:
        raise CliError("--jobs needs at least 1")
    if args.animation_frames < 0:
        raise CliError("--animation-frames needs 0 or more")
    skipped = []
    if args.povray_scenes:
        root = distribution_root()
        if root is None:
            raise CliError("POV-Ray's example scenes are not installed "
                           "(Debian: apt-get install povray-examples)")
        entries, skipped = distribution_scenes(root, args.limit,
                                               animations=args.animation_frames > 0)
        entries = entries + (find_scenes(args.targets) if args.targets else [])
    else:
        if args.limit is not None:
            raise CliError("--limit goes with --povray-scenes")
        try:
            entries = find_scenes(args.targets or ["scenes"])
        except FileNotFoundError as e:
            raise CliError(str(e)) from None
    if not entries:
        raise CliError("no scenes to run")
    report = Path(args.report or ("out/povray-scenes" if args.povray_scenes else "out/report"))
    settings = SuiteSettings(report=report, pov_args=tuple(pov_args), jobs=args.jobs,
                             povc_timeout=args.timeout or None,
                             povray_timeout=args.povray_timeout or None,
                             use_cache=not args.no_cache, progress=True, cluster=cluster,
                             animation_frames=args.animation_frames or 1)
    previous = previous_rows(report) if args.resume else None
    command = ["povc", *sys.argv[1:]]
    live = LiveReport(settings, skipped=skipped, command=command)   # kept if interrupted
    try:
        if cluster:
            from .cluster_jobs import run_suite as run_on_cluster   # deferred (note at the imports)
            with connected(cluster) as client:
                summary = run_on_cluster(client, entries, settings, skipped=skipped,
                                         command=command, previous=previous, on_row=live.add)
        else:
            summary = run_suite(entries, settings, skipped=skipped, command=command,
                                previous=previous, on_row=live.add)
    except KeyboardInterrupt:
        live.flush()
        raise
    finally:
        live.close()
    page = write_report(summary, report)
    if args.coverage_md:
        Path(args.coverage_md).write_text(coverage_markdown(summary))
    print(f"suite: {one_line(summary)} -> {page}")
    return summary["exit_status"]


if __name__ == "__main__":
    sys.exit(main())
