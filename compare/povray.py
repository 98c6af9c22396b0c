"""The reference renderer: real POV-Ray 3.7, run in a controlled way and cached.

POV-Ray reads configuration from several places (``./povray.ini`` in the
working folder, ``~/.povray/3.7/``, ``/etc/povray/3.7/``, ``$POVINI``).  To
make a reference render depend only on the scene and the options, each run
gets an empty temporary ``HOME`` holding a neutral ``povray.conf`` (I/O
restricted to the scene's folder, the library paths and the run's own temp
folder), and ``$POVINI`` pointing at a neutral ini that only sets the
library path to POV-Ray's include folder; so no ``povray.ini`` anywhere is
read.  POV-Ray runs in the scene's folder, because it resolves relative
``#include`` names against its working folder (then the library paths).

Reference images are cached under ``.cache/povray/`` in the repository (or
``$POVC_CACHE``), keyed by a hash of the scene, every file it references,
the options and the POV-Ray version (see :mod:`compare.depends`).
"""
from __future__ import annotations

import functools
import hashlib
import json
import os
import re
import shutil
import subprocess
import tempfile
import time
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from .depends import scene_files
from .images import read_image
from .options import RenderOptions

# Bump when the way references are made changes, to retire old cache entries.
CACHE_SCHEMA = 1
REQUIRED_VERSION = "3.7"


class PovrayError(RuntimeError):
    """POV-Ray is missing, the wrong version, or failed to render."""


class PovrayNotFound(PovrayError):
    """No usable ``povray`` executable."""


@dataclass
class PovrayResult:
    """One reference render (fresh or from the cache)."""

    image_path: Path
    image: np.ndarray  # uint8 (H, W, 3), sRGB-encoded as POV-Ray wrote it
    warnings: list[str]
    trace_seconds: float | None  # POV-Ray's own "Trace Time"
    wall_seconds: float  # the whole povray process, as first run
    version: str
    cache_hit: bool = False
    command: list[str] = field(default_factory=list)
    log: str = ""  # POV-Ray's console output (empty on a cache hit)


def find_povray() -> str:
    """The ``povray`` executable: ``$POVRAY`` or the first on ``PATH``."""
    exe = os.environ.get("POVRAY") or shutil.which("povray")
    if not exe or not os.access(exe, os.X_OK):
        where = f"$POVRAY={os.environ['POVRAY']!r}" if os.environ.get("POVRAY") else "PATH"
        raise PovrayNotFound(
            f"POV-Ray not found ({where}); install POV-Ray {REQUIRED_VERSION} "
            "(Debian: apt-get install povray povray-includes) or run 'make test' as root")
    return exe


@functools.lru_cache(maxsize=None)
def povray_version(exe: str) -> str:
    """The version POV-Ray reports (e.g. ``3.7.0.10.unofficial``); must be 3.7."""
    try:
        with tempfile.TemporaryDirectory(prefix="povc-povray-") as home:
            proc = subprocess.run([exe, "--version"], capture_output=True, text=True,
                                  errors="replace", timeout=60, env=_clean_env(Path(home)))
    except (OSError, subprocess.TimeoutExpired) as e:
        raise PovrayNotFound(f"cannot run {exe}: {e}") from e
    m = re.search(r"POV-Ray\s+(\d+\.\d+[\w.\-]*)", proc.stdout + proc.stderr)
    if not m:
        raise PovrayError(f"{exe} --version did not report a POV-Ray version")
    version = m.group(1)
    if not (version == REQUIRED_VERSION or version.startswith(REQUIRED_VERSION + ".")):
        raise PovrayError(f"{exe} is POV-Ray {version}; povc compares against "
                          f"POV-Ray {REQUIRED_VERSION}")
    return version


def include_dir(exe: str | None = None) -> Path | None:
    """POV-Ray's standard include folder (``colors.inc``...), or None if not found.

    ``$POVRAY_INCLUDE`` wins; otherwise ``share/povray-3.7/include`` next to
    the executable's prefix, then the usual system places.
    """
    if os.environ.get("POVRAY_INCLUDE"):
        return Path(os.environ["POVRAY_INCLUDE"])
    sub = Path("share", f"povray-{REQUIRED_VERSION}", "include")
    candidates = []
    if exe:
        candidates.append(Path(os.path.realpath(exe)).parent.parent / sub)
    candidates += [Path("/usr") / sub, Path("/usr/local") / sub]
    return next((c for c in candidates if (c / "colors.inc").is_file()), None)


def default_cache_dir() -> Path:
    """``$POVC_CACHE``, else ``.cache/povray`` in the repository (or the working folder)."""
    if os.environ.get("POVC_CACHE"):
        return Path(os.environ["POVC_CACHE"])
    root = Path(__file__).resolve().parent.parent
    if not (root / "pyproject.toml").is_file():
        root = Path.cwd()
    return root / ".cache" / "povray"


def cache_key(scene: Path, options: RenderOptions, version: str,
              search_dirs: list[Path], *, system: bool = False) -> tuple[str, list]:
    """The cache key of a render, and the files that went into it.

    ``search_dirs`` are the scene's folder, the ``+L`` paths and, when
    ``system`` is set, POV-Ray's include folder last.  Folders are not part
    of the key, only what was found in them: a moved checkout still hits.
    """
    files = scene_files(scene, search_dirs, system_dirs=search_dirs[-1:] if system else ())
    payload = {
        "schema": CACHE_SCHEMA,
        "version": version,
        "width": options.width,
        "height": options.height,
        "antialias": options.antialias,
        "extra": list(options.extra),
        "files": files,
    }
    if options.declares:
        payload["declares"] = [list(d) for d in options.declares]
    if options.read_paths or options.write_paths:        # they decide which #fopen succeeds
        payload["file_paths"] = [list(options.read_paths), list(options.write_paths)]
    if options.animation.ini_lines():
        payload["animation"] = options.animation.ini_lines()
    blob = json.dumps(payload, sort_keys=True).encode()
    return hashlib.sha256(blob).hexdigest()[:32], files


def cache_entry(scene, options: RenderOptions, cache_dir=None) -> tuple[Path, Path, list]:
    """Where the reference of ``scene`` at ``options`` is cached: (image, record, the files
    that went into its key); raises :class:`PovrayNotFound` without POV-Ray."""
    scene = Path(scene).resolve()
    exe = find_povray()
    incdir = include_dir(exe)
    search = [scene.parent, *(Path(p).resolve() for p in options.library_paths)]
    search += [incdir] if incdir else []
    key, files = cache_key(scene, options, povray_version(exe), search, system=incdir is not None)
    cache = Path(cache_dir) if cache_dir is not None else default_cache_dir()
    return cache / f"{key}.png", cache / f"{key}.json", files


def render_reference(scene, options: RenderOptions | None = None, *, cache_dir=None,
                     use_cache: bool = True, timeout: float | None = None) -> PovrayResult:
    """Render ``scene`` with POV-Ray at ``options`` (size, +L paths, antialiasing).

    A cached render with the same key is returned without running POV-Ray
    (``cache_hit`` set) unless ``use_cache`` is False; every fresh render is
    stored.  Raises :class:`PovrayError` (with POV-Ray's own error text)
    when POV-Ray fails, and :class:`FileNotFoundError` for a missing scene.
    """
    scene = Path(scene).resolve()
    if not scene.is_file():
        raise FileNotFoundError(f"scene not found: {scene}")
    options = options or RenderOptions()
    exe = find_povray()
    version = povray_version(exe)
    libs = [Path(p).resolve() for p in options.library_paths]
    incdir = include_dir(exe)
    png, meta, files = cache_entry(scene, options, cache_dir)
    cache = png.parent
    if use_cache and png.is_file() and meta.is_file():
        info = json.loads(meta.read_text())
        return PovrayResult(png, read_image(png), info["warnings"], info["trace_seconds"],
                            info["wall_seconds"], info["version"], True, info["command"])

    with tempfile.TemporaryDirectory(prefix="povc-povray-") as work:
        result = _run(exe, scene, options, libs, incdir, timeout, Path(work))
        cache.mkdir(parents=True, exist_ok=True)
        _atomic_copy(result.image_path, png)
    result.image_path, result.version = png, version
    record = {"warnings": result.warnings, "trace_seconds": result.trace_seconds,
              "wall_seconds": result.wall_seconds, "version": version,
              "command": result.command, "scene": str(scene), "files": files}
    _atomic_write(meta, json.dumps(record, indent=1))
    return result


def _run(exe, scene: Path, options: RenderOptions, libs, incdir, timeout,
         work: Path) -> PovrayResult:
    """Run POV-Ray once with its configuration, home and output in ``work``."""
    home, out_dir = work / "home", work / "out"
    (home / ".povray" / REQUIRED_VERSION).mkdir(parents=True)
    out_dir.mkdir()
    readable = [scene.parent, *libs] + ([incdir] if incdir else [])
    conf = ["[File I/O Security]", "restricted", "[Shellout Security]", "forbidden",
            "[Permitted Paths]"]
    # as povc permits (sdl/file_access.py): the scene may write below its own folder too
    conf += [f'read+write* = "{scene.parent}"'] + [f'read* = "{d}"' for d in readable[1:]]
    conf += [f'read* = "{Path(d).resolve()}"' for d in options.read_paths]
    conf += [f'read+write* = "{Path(d).resolve()}"' for d in options.write_paths]
    conf += [f'read+write* = "{out_dir}"']
    (home / ".povray" / REQUIRED_VERSION / "povray.conf").write_text("\n".join(conf) + "\n")
    ini = work / "povc.ini"
    lines = ([f'Library_Path="{incdir}"'] if incdir else []) + options.declare_lines()
    lines += options.animation.ini_lines()       # one frame of an animation: see compare.animation
    ini.write_text("\n".join(lines) + "\n")

    out_png = out_dir / "povray.png"
    absolute = replace(options, library_paths=tuple(str(p) for p in libs))
    command = [exe, f"+I{scene}", f"+O{out_png}", "+FN8", "-D", "-P",
               *absolute.povray_args()]
    start = time.perf_counter()
    try:
        proc = subprocess.run(command, cwd=scene.parent, capture_output=True, text=True,
                              errors="replace", timeout=timeout, env=_clean_env(home, ini))
    except subprocess.TimeoutExpired as e:
        raise PovrayError(f"POV-Ray took longer than {timeout}s on {scene}") from e
    wall = time.perf_counter() - start
    log = (proc.stdout or "") + (proc.stderr or "")
    if not out_png.is_file():            # an animation's frame: POV-Ray numbers the name
        written = sorted(out_dir.glob("povray*.png"))
        out_png = written[-1] if written else out_png
    if proc.returncode != 0 or not out_png.is_file():
        raise PovrayError(f"POV-Ray failed on {scene} (exit {proc.returncode}):\n"
                          + error_text(log))
    image = read_image(out_png)
    if image.shape[:2] != (options.height, options.width):
        raise PovrayError(f"POV-Ray wrote a {image.shape[1]}x{image.shape[0]} image, "
                          f"asked for {options.width}x{options.height}")
    return PovrayResult(out_png, image, warnings(log), trace_seconds(log), wall, "",
                        False, command, log)


def _clean_env(home: Path, ini: Path | None = None) -> dict:
    """The environment, without POV-Ray's variables, with ``home`` as HOME."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("POV")}
    env["HOME"] = str(home)
    if ini:
        env["POVINI"] = str(ini)
    return env


# ---- reading POV-Ray's console output ------------------------------------

def _is_banner(line: str) -> bool:
    return line.startswith("====") and "Pars" in line


def _body(log: str) -> list[str]:
    """The lines after the banner and option listing (from "[Parsing...]" on, and a message about
    the scene's file printed just before it: POV-Ray's threads sometimes print a parse error first)."""
    lines = log.replace("\r", "\n").split("\n")
    for i, line in enumerate(lines):
        if _is_banner(line):
            start = i
            while True:     # messages (their wrapped lines start with one space, the options' with two)
                k = start
                while k > 0 and lines[k - 1].startswith(" ") and not lines[k - 1].startswith("  "):
                    k -= 1
                if k > 0 and (lines[k - 1].startswith("File '") or _WARNING.search(lines[k - 1])
                              or _ERROR.search(lines[k - 1])) and not lines[k - 1].startswith(" ") \
                        and "..." not in lines[k - 1]:          # not an option ("Warning Stream....On")
                    start = k - 1
                else:
                    break
            return [line for line in lines[start:] if not _is_banner(line)]
    return lines


# POV-Ray wraps console messages at this width: at a space when it can (the
# next line then starts with one space), otherwise mid-word.
_WRAP = 80


def _messages(log: str, pattern: re.Pattern) -> list[str]:
    """The messages (lines rejoined across POV-Ray's wrapping) that match ``pattern``."""
    messages, previous = [], ""
    for line in _body(log):
        wrapped_word = len(previous) >= _WRAP and line and not line.startswith(" ")
        if messages and previous and (re.match(r"^ \S", line) or wrapped_word):
            messages[-1] += line if wrapped_word else " " + line.strip()
        elif line.strip():
            messages.append(line.strip())
        previous = line
    return [m for m in messages if pattern.search(m)]


_WARNING = re.compile(r"Warning|Possible Parse Error|max_gradient", re.IGNORECASE)
_ERROR = re.compile(r"(?<!Possible )Parse Error|\bError\b|Fatal error|Render failed",
                    re.IGNORECASE)


def warnings(log: str) -> list[str]:
    """POV-Ray's warnings (including "Possible Parse Error"s), one string each."""
    return _messages(log, _WARNING)


def error_text(log: str) -> str:
    """POV-Ray's error messages, or the end of its output when none is recognisable."""
    errors = [m for m in _messages(log, _ERROR) if "Possible Parse Error" not in m]
    if errors:
        return "\n".join(errors)
    tail = [line for line in log.replace("\r", "\n").split("\n") if line.strip()]
    return "\n".join(tail[-15:])


def trace_seconds(log: str) -> float | None:
    """The "Trace Time" POV-Ray reports, in seconds (None when absent)."""
    found = re.findall(r"Trace Time:.*?\(\s*([\d.]+)\s*seconds\)", log)
    return float(found[-1]) if found else None


# ---- files ----------------------------------------------------------------

def _atomic_write(path: Path, text: str) -> None:
    fd, tmp = tempfile.mkstemp(prefix=".tmp-", dir=path.parent)
    with os.fdopen(fd, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def _atomic_copy(src: Path, dst: Path) -> None:
    fd, tmp = tempfile.mkstemp(prefix=".tmp-", suffix=dst.suffix, dir=dst.parent)
    os.close(fd)
    shutil.copyfile(src, tmp)
    os.replace(tmp, dst)
