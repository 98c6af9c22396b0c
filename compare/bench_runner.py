"""``povc bench``'s side of running the renderers: one fresh, timed process per render.

Both renderers run through the same small wrapper (:func:`make_wrapper`):
``/usr/bin/time -f %M`` (else a Python parent reading ``ru_maxrss``) and
``timeout``, so each run reports its peak resident set.  :class:`Runner`
renders one scene with either renderer and reads from its output the times,
threads and ray counts (:func:`parse_povray_log`, :func:`parse_povc_output`,
:func:`parse_povc_statistics`); :func:`rays_per_core_second` turns a run's
record into rays per second per thread.
"""
from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from . import povray as P
from .images import read_image
from .options import RenderOptions, parse
from .povray import PovrayError, find_povray, include_dir, povray_version, render_reference, trace_seconds

REFERENCE_AA = 0.1
_RSS_MARK = "@@povc-bench peak_rss_kb="
_RSS = re.compile(re.escape(_RSS_MARK) + r"(\d+)@@")
_POVC_LINE = re.compile(r"(\d+)x(\d+),\s*([\d.]+)s,\s*(\d+)\s+rays")
_PARSE_TIME = r"Parse Time:.*?\(\s*([\d.]+)\s*seconds\)"
_TRACE_THREADS = r"Trace Time:.*\n\s*using\s+(\d+)\s+thread"


def _which(name: str, *fallbacks: str) -> str | None:
    found = shutil.which(name)
    if found:
        return found
    return next((f for f in fallbacks if os.access(f, os.X_OK)), None)


def povc_command() -> list[str]:
    """How a user runs povc: the ``povc`` script next to this Python, else ``-m compare.cli``."""
    script = Path(sys.executable).parent / "povc"
    if script.is_file() and os.access(script, os.X_OK):
        return [str(script)]
    return [sys.executable, "-m", "compare.cli"]


def make_wrapper(folder: Path, name: str, target: list[str], timeout: float) -> Path:
    """An executable that runs ``target "$@"`` under a timeout and reports its peak RSS.

    The report is one line on stderr, ``@@povc-bench peak_rss_kb=N@@``.
    """
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / name
    gnu_time = "/usr/bin/time" if os.access("/usr/bin/time", os.X_OK) else None
    limiter = _which("timeout", "/usr/bin/timeout")
    if gnu_time:
        limit = f"{limiter} -k 5 {timeout:g} " if limiter else ""
        quoted = " ".join(_sh_quote(t) for t in target)
        path.write_text("#!/bin/sh\n"
                        f"exec {gnu_time} -f '\\n{_RSS_MARK}%M@@' {limit}{quoted} \"$@\"\n")
    else:
        path.write_text(f"""#!{sys.executable}
import resource, subprocess, sys
proc = subprocess.Popen({target!r} + sys.argv[1:])
try:
    code = proc.wait(timeout={timeout!r})
except subprocess.TimeoutExpired:
    proc.kill()
    proc.wait()
    code = 124
sys.stdout.flush()
sys.stderr.write("\\n{_RSS_MARK}%d@@\\n" % resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)
sys.exit(code)
""")
    path.chmod(0o755)
    return path


def _sh_quote(s: str) -> str:
    return "'" + s.replace("'", "'\"'\"'") + "'"


def peak_rss_kb(log: str) -> int | None:
    found = _RSS.findall(log)
    return int(found[-1]) if found else None


def _last_number(pattern: str, log: str) -> float | None:
    found = re.findall(pattern, log, re.MULTILINE)
    return float(found[-1]) if found else None


def parse_povray_log(log: str) -> dict:
    """Trace, parse and bounding seconds, threads and ray counts from POV-Ray's statistics."""

    rays = _last_number(r"^\s*Rays:\s+(\d+)", log)
    shadow = _last_number(r"Shadow Ray Tests:\s+(\d+)", log)
    total = None if rays is None else int(rays) + int(shadow or 0)
    threads = _last_number(_TRACE_THREADS, log)
    return {"render_s": trace_seconds(log),
            "parse_s": _last_number(_PARSE_TIME, log),
            "bounding_s": _last_number(r"Bounding Time:.*?\(\s*([\d.]+)\s*seconds\)", log),
            "threads": None if threads is None else int(threads),
            "rays": total, "primary_and_secondary_rays": None if rays is None else int(rays),
            "shadow_rays": None if shadow is None else int(shadow),
            "peak_rss_kb": peak_rss_kb(log)}


def parse_povc_statistics(log: str) -> dict:
    """Parse seconds and trace threads from the POV-Ray-style statistics ``povc render +GS``
    prints (compare/render_stats.py)."""
    threads = _last_number(_TRACE_THREADS, log)
    return {"parse_s": _last_number(_PARSE_TIME, log),
            "threads": None if threads is None else int(threads)}


def rays_per_core_second(record: dict) -> float | None:
    """Rays traced per second of render time per thread (a core each here)."""
    rays, seconds, threads = record.get("rays"), record.get("render_s"), record.get("threads")
    if not rays or not seconds or seconds <= 0 or not threads:
        return None
    return rays / seconds / threads


def parse_povc_output(text: str) -> dict:
    """povc render's ``WxH, S.SSSs, N rays -> OUT`` line: render seconds and rays."""
    m = None
    for m in _POVC_LINE.finditer(text):
        pass
    if m is None:
        return {"render_s": None, "rays": None}
    return {"render_s": float(m.group(3)), "rays": int(m.group(4))}


class Runner:
    """Runs single renders of either renderer through the measuring wrappers."""

    def __init__(self, work: Path, timeout: float):

        self.work = work
        self.timeout = timeout
        self.povray_exe = find_povray()
        self.povray_version = povray_version(self.povray_exe)
        self.include_dir = include_dir(self.povray_exe)
        wrappers = work / "wrappers"
        self.povray_wrapper = make_wrapper(wrappers, "povray", [self.povray_exe], timeout)
        self.povc_wrapper = make_wrapper(wrappers, "povc", povc_command(), timeout)
        root = Path(__file__).resolve().parent.parent
        self.env = dict(os.environ)
        self.env["PYTHONPATH"] = os.pathsep.join(
            filter(None, [str(root), os.environ.get("PYTHONPATH")]))

    def povray(self, scene: Path, width: int, height: int, libs=(), switches=()) -> dict:
        """One POV-Ray render (-A, or ``switches``), timed; the record and the image (or None)."""

        opts = parse(list(switches), defaults=RenderOptions(
            width=width, height=height, library_paths=tuple(str(p) for p in libs)))
        with tempfile.TemporaryDirectory(prefix="run-", dir=self.work) as work:
            try:
                res = P._run(str(self.povray_wrapper), scene, opts,
                             [Path(p).resolve() for p in libs], self.include_dir,
                             self.timeout + 30, Path(work))
            except PovrayError as e:
                return {"ok": False, "error": _short(str(e)), "wall_s": None}, None
        record = {"ok": True, "wall_s": res.wall_seconds, **parse_povray_log(res.log),
                  "warnings": len(res.warnings)}
        return record, res.image

    def povc(self, scene: Path, width: int, height: int, libs=(), switches=()) -> dict:
        """One ``povc render`` (-A, or ``switches``), timed; the record and the image (or None)."""

        with tempfile.TemporaryDirectory(prefix="run-", dir=self.work) as work:
            out = Path(work) / "povc.png"
            command = [str(self.povc_wrapper), "render", str(scene), "-o", str(out),
                       f"+W{width}", f"+H{height}", "-A", "+GS", *[f"+L{p}" for p in libs],
                       *switches]
            start = time.perf_counter()
            try:
                proc = subprocess.run(command, cwd=scene.parent, capture_output=True, text=True,
                                      errors="replace", timeout=self.timeout + 30, env=self.env)
            except subprocess.TimeoutExpired:
                return {"ok": False, "error": f"timed out after {self.timeout:g}s",
                        "wall_s": None}, None
            wall = time.perf_counter() - start
            log = (proc.stdout or "") + (proc.stderr or "")
            if proc.returncode != 0 or not out.is_file():
                reason = ("timed out" if proc.returncode in (124, 137)
                          else f"exit {proc.returncode}")
                text = _RSS.sub("", log).strip()
                return {"ok": False, "error": _short(f"povc failed ({reason}): {text}"),
                        "wall_s": wall}, None
            image = read_image(out)
        record = {"ok": True, "wall_s": wall, **parse_povc_output(proc.stdout or ""),
                  **parse_povc_statistics(proc.stderr or ""), "peak_rss_kb": peak_rss_kb(log)}
        return record, image

    def reference(self, scene: Path, width: int, height: int, libs, use_cache: bool):
        """POV-Ray's +A0.1 render (untimed; cached unless ``use_cache`` is False)."""

        opts = RenderOptions(width=width, height=height, antialias=REFERENCE_AA,
                             library_paths=tuple(str(p) for p in libs))
        try:
            res = render_reference(scene, opts, use_cache=use_cache, timeout=self.timeout)
        except PovrayError as e:
            return None, _short(str(e))
        return res, None


def _short(text: str, limit: int = 1500) -> str:
    text = text.strip()
    return text if len(text) <= limit else text[:limit] + " ..."
