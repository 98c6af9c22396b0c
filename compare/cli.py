"""The ``povc`` command: render a scene with povc, or compare povc with POV-Ray.

    povc render  SCENE.pov [-o OUT] [+W640 +H480 +Ldir ...]
    povc compare SCENE.pov [--out DIR] [--fail-pct P] [--warn-pct P] [+W...]

POV-Ray switches (``+X...``, and ``-X`` with an upper-case letter) may go
anywhere on the line.  Exit status: 0 success (compare: pass), 1 error
(compare: warning), 2 compare failure.  Heavy modules (matplotlib,
scikit-image, FLIP) are never imported by ``povc render``.
"""
from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

from . import options as pov_options
from . import povc

EXIT_ERROR = 1


class CliError(Exception):
    """A problem to report in one line, without a traceback (exit 1)."""


class LocatedError(CliError):
    """A ``FILE:LINE:COL: message`` error, printed as is (no ``povc:`` prefix)."""


class _Parser(argparse.ArgumentParser):
    """argparse, but usage errors exit 1: 2 means a failed comparison."""

    def error(self, message):
        self.print_usage(sys.stderr)
        self.exit(EXIT_ERROR, f"{self.prog}: error: {message}\n")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="povc", allow_abbrev=False,
                     description="A POV-Ray compatible renderer and its verifier.",
                     epilog="POV-Ray switches: +W<n> +H<n> +O<file> +L<dir> (repeatable) "
                            "+A[threshold]/-A +D/-D +I<file>")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    render = sub.add_parser("render", allow_abbrev=False, help="render a scene with povc")
    render.add_argument("scene", nargs="?", help="the .pov scene (or +I<file>)")
    render.add_argument("-o", "--output", help="image to write (.png, .exr, .tif); "
                                               "default: the scene's name with .png")
    compare = sub.add_parser("compare", allow_abbrev=False,
                             help="render with POV-Ray and povc, and diff the images")
    compare.add_argument("scene", nargs="?", help="the .pov scene (or +I<file>)")
    compare.add_argument("--out", help="folder for povray.png, povc.png, diff.png and "
                                       "metrics.json (default: out/compare/SCENE)")
    compare.add_argument("--fail-pct", type=float, default=99.5, metavar="P",
                         help="fail when under P%% of pixels are within 2/255 (99.5)")
    compare.add_argument("--warn-pct", type=float, default=99.9, metavar="P",
                         help="warn when under P%% of pixels are within 2/255 (99.9)")
    compare.add_argument("--flip", action="store_true",
                         help="also compute the mean FLIP error (slower)")
    compare.add_argument("--no-cache", action="store_true",
                         help="re-run POV-Ray even when a cached reference exists")
    return parser


def main(argv=None) -> int:
    """Run the ``povc`` command on ``argv`` (default ``sys.argv[1:]``); returns the exit status."""
    argv = list(sys.argv[1:] if argv is None else argv)
    pov_args, rest = pov_options.split_args(argv)
    args = build_parser().parse_args(rest)
    try:
        opts = pov_options.parse(pov_args)
        scene = _scene_path(args.scene, opts)
        if opts.antialias is not None:
            raise CliError("antialiasing (+A) is not supported by povc yet; use -A")
        if args.command == "render":
            return cmd_render(scene, opts, args)
        return cmd_compare(scene, opts, args)
    except LocatedError as e:
        print(e, file=sys.stderr)
        return EXIT_ERROR
    except (CliError, pov_options.OptionsError) as e:
        print(f"povc: {e}", file=sys.stderr)
        return EXIT_ERROR
    except KeyboardInterrupt:
        print("povc: interrupted", file=sys.stderr)
        return 130


def _scene_path(given: str | None, opts) -> Path:
    name = given or opts.input
    if not name:
        raise CliError("no scene given (povc render SCENE.pov)")
    path = Path(name)
    if not path.is_file():
        raise CliError(f"scene not found: {name}" if not path.exists()
                       else f"not a file: {name}")
    return path


def _load_povc(scene: Path, opts):
    """Parse the scene with povc's compiler (SceneError -> a one-line CliError)."""
    import sdl

    for lib in opts.library_paths:
        if not Path(lib).is_dir():
            raise CliError(f"library path not found: {lib}")
    try:
        return povc.load(scene, opts)
    except sdl.SceneError as e:
        raise LocatedError(str(e)) from None
    except OSError as e:  # an unreadable scene or include sdl did not wrap
        raise CliError(f"{scene}: {e.strerror or e}") from None


def _trace(model, opts):
    """Trace a compiled scene: (linear image, stats), with a progress bar on a terminal."""
    with _Progress() as progress:
        return povc.trace(model, opts, progress=progress)


class _Progress:
    """A tqdm bar on stderr when it is a terminal; otherwise a no-op (None callback)."""

    def __enter__(self):
        self.bar = None
        if not (hasattr(sys.stderr, "isatty") and sys.stderr.isatty()):
            return None
        from tqdm import tqdm
        self.bar = tqdm(total=100, file=sys.stderr, leave=False, unit="%",
                        bar_format="{l_bar}{bar}| [{elapsed}<{remaining}]")
        return self.update

    def update(self, fraction: float) -> None:
        self.bar.n = max(0.0, min(100.0, 100.0 * float(fraction)))
        self.bar.refresh()

    def __exit__(self, *exc):
        if self.bar is not None:
            self.bar.close()
        return False


def _write_linear(path: Path, image) -> None:
    from tracer.image import write_image
    try:
        write_image(path, image)
    except OSError as e:
        raise CliError(f"cannot write {path}: {e}") from None


def cmd_render(scene: Path, opts, args) -> int:
    output = Path(args.output or opts.output or scene.with_suffix(".png"))
    image, stats = _trace(_load_povc(scene, opts), opts)
    _write_linear(output, image)
    print(f"{opts.width}x{opts.height}, {stats['seconds']:.2f}s, "
          f"{stats['rays']} rays -> {output}")
    return 0


def cmd_compare(scene: Path, opts, args) -> int:
    from . import metrics as M
    from .images import amplified_difference, read_image, write_uint8
    from .povray import PovrayError, render_reference

    if not 0 <= args.fail_pct <= args.warn_pct <= 100:
        raise CliError("need 0 <= --fail-pct <= --warn-pct <= 100")
    out = Path(args.out) if args.out else Path("out", "compare", scene.stem)
    model = _load_povc(scene, opts)  # first: povc's own error messages are the clearer
    try:
        ref = render_reference(scene, opts, use_cache=not args.no_cache)
    except PovrayError as e:
        raise CliError(str(e)) from None
    image, stats = _trace(model, opts)
    _write_linear(out / "povc.png", image)
    ours = read_image(out / "povc.png")  # exactly what the file holds
    write_uint8(out / "povray.png", ref.image)
    write_uint8(out / "diff.png", amplified_difference(ref.image, ours))

    m = M.difference_metrics(ref.image, ours)
    if args.flip:
        m["flip_mean"] = M.flip_error(ref.image, ours)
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
    (out / "metrics.json").write_text(json.dumps(record, indent=2) + "\n")
    print(f"{scene.name} {opts.width}x{opts.height}: {text} -> {out}")
    return code


if __name__ == "__main__":
    sys.exit(main())
