"""``povc suite``: every scene rendered by POV-Ray and by povc, judged, one row each.

A run has two phases.  First every scene is parsed by povc alone (cheap):
a scene ``sdl`` rejects is a row with verdict ``unsupported`` and the
feature that stopped it.  Then the scenes that parse are rendered by both:
POV-Ray through the cached runner (:mod:`compare.povray`), povc in a child
process with a time limit (:mod:`compare.worker`).  ``jobs`` scenes are in
flight at once.

Verdicts: ``pass``, ``warning``, ``fail`` (the metrics against the scene's
:mod:`expectations <compare.expectations>`), ``unsupported`` (povc cannot
parse it), ``error`` (povc crashed, or the scene's header is malformed),
``reference-error`` (POV-Ray failed), ``timeout`` (povc ran past its limit).
All but pass and warning count as failures.

An animation (options or its ``.ini`` asking for frames, :mod:`compare.animation`)
is compared at a few of its frames (``animation_frames``: first, middle and
last for 3), each parsed afresh at its clock; its row carries every frame's
metrics (``frames``) and the worst frame's images, metrics and verdict.

The result is a summary dict (see :func:`run_suite`), the data both
``summary.json`` and ``index.html`` are written from (:mod:`compare.report`).
"""
from __future__ import annotations

import json
import math
import re
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor, as_completed
from dataclasses import dataclass, field, replace
from datetime import datetime, timezone
from pathlib import Path

from . import animation
from . import metrics as M
from . import options as pov_options
from .discover import SceneEntry, Skipped, animation_settings
from .ini import IniError
from .expectations import ExpectationError, Expectations, read_expectations
from .images import amplified_difference, read_image, write_uint8
from .povray import PovrayError, render_reference
from .worker import Worker, WorkerCrash, WorkerTimeout

VERDICTS = ("pass", "warning", "fail", "unsupported", "error", "reference-error", "timeout")
PASSING = ("pass", "warning")
SCHEMA = 1

# The metrics every rendered row carries, in report order.
METRICS = ("pct_within_2_255", "max_abs", "mean_abs", "rmse", "psnr", "flip_mean",
           "ssim_mean", "ssim_min_8x8")

_KEYWORD = re.compile(r"'([^']+)' is a POV-Ray keyword povc does not support")
_LOCATION = re.compile(r"^.*?:\d+:\d+: ")


@dataclass(frozen=True)
class SuiteSettings:
    """How a suite runs."""

    report: Path
    pov_args: tuple[str, ...] = ()  # command-line POV-Ray switches; they win over headers
    jobs: int = 1
    povc_timeout: float | None = 60.0  # seconds, per scene and phase
    povray_timeout: float | None = 300.0
    use_cache: bool = True
    cache_dir: Path | None = None
    progress: bool = False  # a tqdm bar on stderr
    animation_frames: int = 3  # frames compared of each animation, spread first to last
    cluster: str | None = None  # where the scenes ran when not here (compare.cluster)


@dataclass
class _Scene:
    """One scene on its way through the suite."""

    entry: SceneEntry
    slug: str
    expectations: Expectations = field(default_factory=Expectations)
    options: pov_options.RenderOptions | None = None
    row: dict = field(default_factory=dict)
    frames: list = field(default_factory=list)   # compare.animation.Frame, one for a still
    digits: int = 0                              # of the frames' file names


def blocking_feature(message: str) -> tuple[str, str]:
    """The feature a SceneError message says stopped the parse, and its kind.

    Kinds: ``keyword`` (the message names an unsupported POV-Ray keyword),
    ``unsupported`` (another construct povc says it does not support) and
    ``parse error`` (anything else; the feature is the message without its
    location).
    """
    m = _KEYWORD.search(message)
    if m:
        return m.group(1), "keyword"
    text = _LOCATION.sub("", message.strip().splitlines()[0] if message.strip() else "", 1)
    return text, "unsupported" if "support" in text else "parse error"


def coverage(rows: list[dict]) -> list[dict]:
    """What blocks the unsupported scenes: one entry per feature, most scenes first."""
    table: dict[tuple, list] = {}
    for row in rows:
        if row["verdict"] == "unsupported":
            table.setdefault((row["feature"], row["feature_kind"]), []).append(row["scene"])
    entries = [{"feature": f, "kind": k, "scenes": len(names), "examples": names[:5]}
               for (f, k), names in table.items()]
    return sorted(entries, key=lambda e: (-e["scenes"], e["feature"]))


def exit_status(rows: list[dict]) -> int:
    """2 when any scene failed, 1 when any passed only with a warning, else 0."""
    if any(r["verdict"] not in PASSING for r in rows):
        return 2
    return 1 if any(r["verdict"] == "warning" for r in rows) else 0


def _slug(name: str, taken: set) -> str:
    base = re.sub(r"[^\w.-]+", "_", name.removesuffix(".pov")).strip("_.") or "scene"
    slug, n = base, 2
    while slug in taken:
        slug, n = f"{base}-{n}", n + 1
    taken.add(slug)
    return slug


def _absolute_libs(switches, folder: Path) -> list[str]:
    """Header switches with ``+L`` folders made absolute against the scene's folder."""
    out = []
    for s in switches:
        if s[:2].upper() == "+L" and len(s) > 2 and not Path(s[2:]).is_absolute():
            s = "+L" + str((folder / s[2:]).resolve())
        out.append(s)
    return out


def _plan(scene: _Scene, settings: SuiteSettings) -> None:
    """Read the header and settle the options; a problem makes the row an error."""
    path = scene.entry.path
    scene.row = {"scene": scene.entry.name, "path": str(path), "slug": scene.slug,
                 "verdict": None, "message": "", "reason": "", "feature": None,
                 "feature_kind": None, "width": None, "height": None, "options": [],
                 "thresholds": {}, "metrics": {}, "times": {}, "povray_warnings": [],
                 "povc_log": "", "images": {}}
    try:
        scene.expectations = read_expectations(path)
        folder = path.parent.resolve()
        base = pov_options.RenderOptions(library_paths=(str(folder),))
        if scene.entry.ini is not None:
            base = pov_options.parse(animation_settings(scene.entry.ini), defaults=base)
        header = pov_options.parse(_absolute_libs(scene.expectations.options, folder),
                                   defaults=base)
        scene.options = pov_options.parse(settings.pov_args, defaults=header)
    except (ExpectationError, pov_options.OptionsError, IniError, OSError) as e:
        scene.row.update(verdict="error", message=str(e))
        return
    opts = scene.options
    frame_plan = animation.plan(opts.animation)
    scene.frames = animation.chosen_frames(frame_plan, None, spread=settings.animation_frames)
    scene.digits = frame_plan.digits
    scene.row["animation"] = frame_plan.is_animation
    scene.row.update(reason=scene.expectations.reason, width=opts.width, height=opts.height,
                     options=opts.povray_args() + opts.animation.ini_lines(),
                     thresholds=scene.expectations.thresholds())


def _request(scene: _Scene, output: Path | None, frame) -> dict:
    opts = scene.options
    # povc renders with every option POV-Ray gets (antialiasing, quality, declares), not the size alone
    return {"scene": str(scene.entry.path.resolve()), "args": opts.povray_args() + opts.declare_lines(),
            "output": str(output) if output else None, "clock": vars(frame.clock)}


def _povc_side(scene: _Scene, worker: Worker, timeout, output: Path | None,
               frame=None) -> bool:
    """Run povc (parse, or parse and render) at a frame (the first when not given); False
    when that already decided the row."""
    row = scene.row
    try:
        answer = worker.request(_request(scene, output, frame or scene.frames[0]), timeout)
    except WorkerTimeout as e:
        what = "render" if output else "parse"
        row.update(verdict="timeout", message=f"{e} to {what} the scene; skipped")
        return False
    except WorkerCrash as e:
        row.update(verdict="error", message=str(e))
        return False
    row["povc_log"] = answer.get("log", "")
    row["times"]["povc_parse_s"] = answer.get("parse_seconds")
    if output:
        row["times"]["povc_render_s"] = answer.get("render_seconds")
    if answer["status"] == "unsupported":
        feature, kind = blocking_feature(answer["message"])
        row.update(verdict="unsupported", message=answer["message"], feature=feature,
                   feature_kind=kind)
        return False
    if answer["status"] == "error":
        row.update(verdict="error", message=answer["message"],
                   traceback=answer.get("traceback", ""))
        return False
    return True


def _finite(value):
    return None if isinstance(value, float) and not math.isfinite(value) else value


def _render_and_judge(scene: _Scene, worker: Worker, settings: SuiteSettings) -> None:
    """Render with both, write the images, compute the metrics and the verdict (of every
    chosen frame of an animation: the worst decides)."""
    row = scene.row
    folder = settings.report / "scenes" / scene.slug
    folder.mkdir(parents=True, exist_ok=True)
    if scene.frames[0].number is None:
        _judge_frame(scene, worker, settings, folder, scene.frames[0])
        return
    results = []
    for frame in scene.frames:
        row.update(verdict=None, message="", images={}, metrics={})
        _judge_frame(scene, worker, settings, folder, frame)
        results.append({"frame": frame.number, "clock": _finite(frame.clock.clock),
                        "verdict": row["verdict"], "message": row["message"],
                        "images": dict(row["images"]), "metrics": dict(row["metrics"]),
                        "times": dict(row["times"])})
        if row["verdict"] not in ("pass", "warning", "fail"):
            break                  # a frame not drawn by both: the others would say the same
    worst = max(results, key=lambda r: (VERDICTS.index(r["verdict"]),
                                        -(r["metrics"].get("pct_within_2_255") or 0.0)))
    row.update(verdict=worst["verdict"], images=worst["images"], metrics=worst["metrics"],
               times=worst["times"], frames=results,
               message=f"frame {worst['frame']} (worst of {len(results)}): {worst['message']}")


def _judge_frame(scene: _Scene, worker: Worker, settings: SuiteSettings, folder: Path,
                 frame) -> None:
    """One frame (a still image is one): both renders, images, metrics, the row's verdict."""
    row, exp = scene.row, scene.expectations

    def image(base: str) -> tuple[Path, str]:
        name = animation.numbered(Path(base + ".png"), ".png", frame.number, scene.digits).name
        return folder / name, f"scenes/{scene.slug}/{name}"

    options = scene.options
    if frame.number is not None:
        options = replace(options, animation=animation.single_frame(options.animation,
                                                                    frame.number))
    try:
        ref = render_reference(scene.entry.path, options, cache_dir=settings.cache_dir,
                               use_cache=settings.use_cache, timeout=settings.povray_timeout)
    except (PovrayError, OSError) as e:
        row.update(verdict="reference-error", message=str(e))
        return
    row["povray_warnings"] = list(ref.warnings)
    row["times"].update(povray_trace_s=ref.trace_seconds, povray_wall_s=ref.wall_seconds,
                        povray_cached=ref.cache_hit)
    row["povray_version"] = ref.version
    write_uint8(image("povray")[0], ref.image)
    row["images"]["povray"] = image("povray")[1]
    if not _povc_side(scene, worker, settings.povc_timeout, image("povc")[0], frame):
        return
    ours = read_image(image("povc")[0])
    row["images"]["povc"] = image("povc")[1]
    write_uint8(image("diff")[0], amplified_difference(ref.image, ours))
    row["images"]["diff"] = image("diff")[1]
    m = M.difference_metrics(ref.image, ours)
    perceptual, flip_map = M.perceptual_metrics(ref.image, ours)
    if flip_map is not None:
        write_uint8(image("flip")[0], flip_map)
        row["images"]["flip"] = image("flip")[1]
    code, text = M.verdict(m, fail_pct_within=exp.fail_pct, warn_pct_within=exp.warn_pct,
                           fail_max_abs=exp.max_diff)
    all_metrics = {**m, **perceptual}
    row["metrics"] = {k: _finite(all_metrics.get(k)) for k in METRICS}
    row["metrics"]["pct_over_1_255"] = m["pct_over_1_255"]
    row["reference_flat"] = bool((ref.image == ref.image[:1, :1]).all())
    if row["reference_flat"]:
        text += " (POV-Ray's image is one flat colour: a weak test)"
    row.update(verdict=("pass", "warning", "fail")[code], message=text)


class _Bar:
    """A tqdm bar on stderr when asked for and stderr is a terminal; else nothing."""

    def __init__(self, enabled: bool, total: int, desc: str):
        self.bar = None
        if enabled and total and hasattr(sys.stderr, "isatty") and sys.stderr.isatty():
            from tqdm import tqdm   # deferred: ~30-50 ms, only for a bar on a terminal
            self.bar = tqdm(total=total, desc=desc, file=sys.stderr, unit="scene", leave=False)

    def step(self, note: str = "") -> None:
        if self.bar is not None:
            self.bar.set_postfix_str(note, refresh=False)
            self.bar.update(1)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def _in_parallel(scenes: list[_Scene], work, jobs: int, bar: _Bar, done=None) -> None:
    """``work(scene, worker)`` for every scene, ``jobs`` at a time, one worker per thread;
    ``done(scene)`` as each ends.  An interrupt (Ctrl-C) drops the scenes not started and
    stops the running ones' povc children, then goes on up."""
    local, workers, lock = threading.local(), [], threading.Lock()

    def run(scene):
        if not hasattr(local, "worker"):
            local.worker = Worker()
            with lock:
                workers.append(local.worker)
        try:
            work(scene, local.worker)
        except Exception as e:  # a bug in the suite itself must not lose the other rows
            scene.row.update(verdict="error", message=f"suite: {type(e).__name__}: {e}")
        return scene

    try:
        with ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
            try:
                for finished in as_completed([pool.submit(run, s) for s in scenes]):
                    s = finished.result()
                    bar.step(f"{s.entry.name}: {s.row['verdict'] or 'parsed'}")
                    if done is not None:
                        done(s)
            except BaseException:
                pool.shutdown(wait=False, cancel_futures=True)
                with lock:
                    for w in workers:
                        w.interrupt()
                raise
    finally:
        for w in workers:
            w.close()


def scene_row(entry: SceneEntry, slug: str, settings: SuiteSettings, worker: Worker, *,
              options: pov_options.RenderOptions | None = None) -> dict:
    """One scene through both phases, parse then render and judge: its row (a cluster's unit).

    ``options`` replace those the scene's header and ``settings`` give (a
    worker's copy of the scene has its +L folders elsewhere).
    """
    scene = _Scene(entry, slug)
    _plan(scene, settings)
    if options is not None and scene.row["verdict"] is None:
        scene.options = options
        scene.row.update(width=options.width, height=options.height, options=options.povray_args())
    try:
        if scene.row["verdict"] is None and _povc_side(scene, worker, settings.povc_timeout, None):
            _render_and_judge(scene, worker, settings)
    except Exception as e:  # as in a local run: a bug in the suite is the scene's error row
        scene.row.update(verdict="error", message=f"suite: {type(e).__name__}: {e}")
    return scene.row


# Verdicts a resumed run keeps (a crash, a timeout or a lost unit is tried again).
FINISHED = ("pass", "warning", "fail", "unsupported", "reference-error")


def previous_rows(report: Path) -> dict:
    """The finished rows of an earlier run into ``report`` (its summary.json), by scene path;
    none when there is no readable summary."""
    try:
        summary = json.loads((Path(report) / "summary.json").read_text())
    except (OSError, ValueError):
        return {}
    if summary.get("schema") != SCHEMA:
        return {}
    return {r["path"]: r for r in summary.get("scenes", []) if r.get("verdict") in FINISHED}


def _resume(scene: _Scene, previous: dict | None) -> None:
    """Take the earlier run's row when it was this scene at these options, and finished."""
    old = (previous or {}).get(scene.row["path"])
    if (old is not None and scene.row["verdict"] is None and old.get("slug") == scene.slug
            and old.get("options") == scene.row["options"]):
        scene.row = dict(old, resumed=True)


def planned(entries: list[SceneEntry], settings: SuiteSettings, previous: dict | None = None
            ) -> list[tuple[SceneEntry, str, dict, object]]:
    """Every scene's name in the report (slug), first row and options, as a run plans them:
    ``(entry, slug, row, options)``; a row with a verdict already is decided (``previous``:
    an earlier run's rows, see :func:`previous_rows`)."""
    taken: set = set()
    out = []
    for e in entries:
        scene = _Scene(e, _slug(e.name, taken))
        _plan(scene, settings)
        _resume(scene, previous)
        out.append((e, scene.slug, scene.row, scene.options))
    return out


def run_suite(entries: list[SceneEntry], settings: SuiteSettings, *,
              skipped: list[Skipped] = (), command: list[str] | None = None,
              previous: dict | None = None, on_row=None) -> dict:
    """Run every scene; returns the summary (also what the report is made from).

    The summary holds ``scenes`` (one row per scene, in the given order:
    name, verdict, message, metrics, times, thresholds, warnings, images),
    ``counts`` per verdict, ``coverage`` (see :func:`coverage`), ``skipped``,
    ``exit_status`` and the run's settings.  ``previous`` rows (an earlier
    run's, :func:`previous_rows`) are kept for the scenes they finished.
    ``on_row(index, row)`` is called as each scene's row is final
    (:class:`compare.live_report.LiveReport` writes the report from them).
    """
    start = time.perf_counter()
    settings = replace(settings, report=Path(settings.report))
    taken: set = set()
    scenes = [_Scene(e, _slug(e.name, taken)) for e in entries]
    index = {id(s): k for k, s in enumerate(scenes)}

    def final(scene):
        if on_row is not None and scene.row["verdict"] is not None:
            on_row(index[id(scene)], scene.row)

    for s in scenes:
        _plan(s, settings)
        _resume(s, previous)
        final(s)

    todo = [s for s in scenes if s.row["verdict"] is None]
    bar = _Bar(settings.progress, len(todo), "parse")
    try:
        _in_parallel(todo, lambda s, w: _povc_side(s, w, settings.povc_timeout, None),
                     settings.jobs, bar, final)
    finally:
        bar.close()

    todo = [s for s in scenes if s.row["verdict"] is None]
    bar = _Bar(settings.progress, len(todo), "render")
    try:
        _in_parallel(todo, lambda s, w: _render_and_judge(s, w, settings), settings.jobs, bar,
                     final)
    finally:
        bar.close()

    return summarize([s.row for s in scenes], settings, start=start, skipped=skipped,
                     command=command)


def summarize(rows: list[dict], settings: SuiteSettings, *, start: float,
              skipped: list[Skipped] = (), command: list[str] | None = None) -> dict:
    """The summary of a run's rows (see :func:`run_suite`); ``start`` is its perf_counter."""
    counts = {v: sum(r["verdict"] == v for r in rows) for v in VERDICTS}
    versions = {r.get("povray_version") for r in rows} - {None}
    return {
        "schema": SCHEMA,
        "tool": "povc suite",
        "created": datetime.now(timezone.utc).isoformat(timespec="seconds"),
        "command": list(command or []),
        "povray_version": sorted(versions)[0] if versions else None,
        "settings": {"pov_args": list(settings.pov_args), "jobs": settings.jobs,
                     "animation_frames": settings.animation_frames,
                     "cluster": settings.cluster, "povc_timeout_s": settings.povc_timeout,
                     "povray_timeout_s": settings.povray_timeout},
        "total": len(rows),
        "counts": counts,
        "exit_status": exit_status(rows),
        "seconds": time.perf_counter() - start,
        "metrics": list(METRICS),
        "scenes": rows,
        "coverage": coverage(rows),
        "skipped": [{"scene": s.name, "why": s.why} for s in skipped],
    }


def one_line(summary: dict) -> str:
    """The run in one line: how many scenes had each verdict, and how long it took."""
    parts = [f"{n} {v}" for v, n in summary["counts"].items() if n]
    skipped = f", {len(summary['skipped'])} skipped" if summary["skipped"] else ""
    return (f"{summary['total']} scenes: " + (", ".join(parts) or "none") + skipped
            + f" in {summary['seconds']:.1f}s")
