"""Suites, stills and frames run as units on a cluster (:mod:`compare.cluster`).

* :func:`run_suite`: one unit per scene (:func:`compare.units.suite_scene`);
  each row, its images and its reference's cache entry land in the
  submitting machine's report folder and cache as they arrive, and each
  row goes to ``on_row`` (:class:`compare.live_report.LiveReport`), so an
  interrupted run keeps what finished.  The summary is the one
  :func:`compare.suite.run_suite` makes.
* :func:`render_still`: a still in bands of rows (:mod:`tracer.bands`),
  assembled bit for bit as a single-process render; the bands that came
  back can be kept on disk for ``--resume`` (:mod:`compare.band_store`).
* :func:`render_frames`: whole images at a list of options, one unit each:
  an animation's frames (``povc render`` of an animation on a cluster),
  frame k the scene at frame k's options.
"""
from __future__ import annotations

import os
import time
from pathlib import Path

from tracer.bands import assemble, band_rows, splittable

from . import units
from .band_store import BandStore, fingerprint
from .bundle import BundleError, pack
from .cluster import ClusterError, Unit, run_units
from .povray import PovrayError, cache_entry, default_cache_dir
from .suite import SuiteSettings, planned, summarize
from .units import CACHE_NAME


def _cached(scene: Path, options, settings: SuiteSettings) -> dict:
    """The submitter's cache entry of a scene's reference, as file name -> bytes (or none)."""
    if not settings.use_cache:
        return {}
    try:
        png, meta, _ = cache_entry(scene, options, settings.cache_dir)
    except (PovrayError, OSError):
        return {}
    if png.is_file() and meta.is_file():
        return {png.name: png.read_bytes(), meta.name: meta.read_bytes()}
    return {}


def _keep(result: dict, report: Path, cache_dir: Path | None) -> None:
    """A scene's images into the report folder, its fresh reference into the cache."""
    for rel, data in result["images"].items():
        target = (report / rel).resolve()
        if not target.is_relative_to(report.resolve()):
            raise ClusterError(f"a worker sent an image outside the report: {rel}")
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_bytes(data)
    if result["cache"]:
        cache = Path(cache_dir) if cache_dir is not None else default_cache_dir()
        cache.mkdir(parents=True, exist_ok=True)
        # the image before its record: an entry is used only when both are there
        for name in sorted(result["cache"], key=lambda n: n.endswith(".json")):
            if CACHE_NAME.match(name):
                part = cache / f".{name}.{os.getpid()}"
                part.write_bytes(result["cache"][name])
                os.replace(part, cache / name)


def run_suite(client, entries, settings: SuiteSettings, *, skipped=(), command=None,
              previous=None, on_row=None) -> dict:
    """``compare.suite.run_suite`` on the cluster: one unit per scene, same summary;
    ``on_row(index, row)`` as each row is final, as there."""
    start = time.perf_counter()
    report = Path(settings.report)
    plan = planned(entries, settings, previous)
    rows = [row for _, _, row, _ in plan]
    todo, work = [], []

    def final(k):
        if on_row is not None:
            on_row(k, rows[k])

    for k, (entry, slug, row, options) in enumerate(plan):
        if row["verdict"] is not None:
            final(k)
            continue
        try:
            bundle = pack(entry.path, options)
        except (BundleError, OSError) as e:
            row.update(verdict="error", message=str(e))
            final(k)
            continue
        todo.append(k)
        work.append(Unit(entry.name, units.suite_scene,
                         (bundle, entry.name, slug, settings, options,
                          _cached(entry.path, options, settings))))
    def arrived(i, result, error):
        k = todo[i]
        if error is not None:
            rows[k].update(verdict="error", message=f"cluster: {error}")
        else:
            _keep(result, report, settings.cache_dir)
            rows[k] = result["row"]
            rows[k]["worker"] = result.get("worker")
        final(k)

    run_units(client, work, arrived, progress=settings.progress, desc="scenes")
    return summarize(rows, settings, start=start, skipped=skipped, command=command)


def render_still(client, scene, options, model, *, progress: bool = False,
                 robust: bool = False, timeout: float | None = None,
                 keep: Path | None = None, resume: bool = False):
    """The still ``scene`` (compiled here as ``model``) traced in bands on the cluster:
    (linear image (H, W, 3), stats), equal to the single-process render.

    ``robust``: ``--robust-isosurfaces``; ``timeout``: each band's time limit in seconds;
    ``keep``: a folder the bands are kept in as they come (:mod:`compare.band_store`) until
    the image is whole; ``resume``: the bands kept there by the same job are not traced again."""
    if options.render_area() is not None:
        raise ClusterError("partial renders (+SC +EC +SR +ER) are not implemented on the "
                           "cluster; render them on one machine")
    rows = band_rows(options.height) if splittable(model) else [(0, options.height)]
    bands, problems, stats = [None] * len(rows), [], {"rays": 0, "supersampled_pixels": 0}
    bundle = pack(scene, options)
    store = None if keep is None else BandStore(keep, fingerprint(bundle, options, robust))

    def add(k, band, band_stats):
        bands[k] = band
        for key in stats:
            stats[key] += int(band_stats[key])

    if store is not None:
        for k, (band, band_stats) in store.finished(rows, resume).items():
            add(k, band, band_stats)
    todo = [k for k in range(len(rows)) if bands[k] is None]

    def arrived(i, result, error):
        if error is None and "error" in result:
            error = result["error"]
        if error is not None:
            problems.append(error)
            return
        k = todo[i]
        add(k, result["band"], result["stats"])
        if store is not None:
            store.keep(*rows[k], result["band"], {key: int(result["stats"][key]) for key in stats})

    start = time.perf_counter()
    work = [Unit(f"rows {rows[k][0]}-{rows[k][1] - 1}", units.band,
                 (options, *rows[k], robust), timeout) for k in todo]
    if work:
        run_units(client, work, arrived, shared=bundle, progress=progress, desc="bands")
    if problems:
        raise ClusterError(problems[0])
    stats.update(width=options.width, height=options.height, bands=len(rows),
                 bands_kept=len(rows) - len(todo), seconds=time.perf_counter() - start)
    image = assemble(model, bands)
    if store is not None:
        store.remove()
    return image, stats


class SceneErrorText(str):
    """A unit's answer that the scene itself is in error (``FILE:LINE:COL: message``, the
    submitter's paths), as opposed to the cluster failing to run it."""


def render_frames(client, scene, frame_options: list, on_frame, *, progress: bool = False,
                  robust: bool = False, timeout: float | None = None) -> None:
    """Scene ``scene`` rendered at each of ``frame_options``, one unit per frame;
    ``on_frame(k, linear image or None, stats or the error in one line)`` as each arrives
    (a :class:`SceneErrorText` when the scene is in error).

    The scene's files travel once for all the frames.  An animation gives
    the options of its frame k (its clock, its size) and writes what comes back.
    ``robust`` and ``timeout`` as for :func:`render_still`.
    """
    def arrived(k, result, error):
        if error is None and "error" in result:
            error = SceneErrorText(result["error"])
        if error is not None:
            on_frame(k, None, error)
        else:
            on_frame(k, result["image"], result["stats"])

    work = [Unit(f"frame {k}", units.frame, (o, robust), timeout)
            for k, o in enumerate(frame_options)]
    run_units(client, work, arrived, shared=pack(scene, frame_options[0]), progress=progress,
              desc="frames")
