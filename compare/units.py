"""The units of work a cluster worker runs, each on a scene that travelled as a bundle.

Every unit is a module-level function (the cluster engine sends it by
name), takes a :class:`~compare.bundle.SceneBundle` first, and returns a
dict of plain data and bytes: nothing is left on the worker.  An error in
the scene is a result (``{"error": "FILE:LINE:COL: ..."}``, named as on
the submitting machine), not a failure to retry.

* :func:`suite_scene`: a suite's scene, POV-Ray's reference and povc's render
  and the metrics (:func:`compare.suite.scene_row`); the report's images and
  the reference's cache entry come back as bytes.
* :func:`band`: rows of a still (:func:`tracer.bands.render_band`).
* :func:`frame`: a whole image at given options -- an animation's frame k is
  ``frame(bundle, options_of_frame_k)`` (:func:`compare.cluster_jobs.render_frames`).
"""
from __future__ import annotations

import re
import tempfile
import threading
from pathlib import Path

import sdl
from sdl.clock import STILL
from tracer.bands import render_band
from tracer.scheduler import render_image

from . import animation, povc
from .bundle import SceneBundle, Unpacked, unpacked
from .cluster import worker_name
from .discover import SceneEntry
from .options import RenderOptions
from .suite import SuiteSettings, scene_row
from .worker import Worker

# A reference cache entry's file name (compare.povray.cache_entry).
CACHE_NAME = re.compile(r"^[0-9a-f]{32}\.(png|json)$")


_THREAD = threading.local()


def _povc_worker() -> Worker:
    """This thread's povc child process, kept from unit to unit as a local suite keeps it
    (it starts again by itself after a timeout or a crash; it ends when its parent does)."""
    if not hasattr(_THREAD, "worker"):
        _THREAD.worker = Worker()
    return _THREAD.worker


def _restored(value, where: Unpacked):
    """``value`` (a row: dicts, lists, strings) with the worker's paths named as the submitter's."""
    if isinstance(value, str):
        return where.restore(value)
    if isinstance(value, dict):
        return {k: _restored(v, where) for k, v in value.items()}
    if isinstance(value, list):
        return [_restored(v, where) for v in value]
    return value


def suite_scene(bundle: SceneBundle, name: str, slug: str, settings: SuiteSettings,
                options: RenderOptions | None, cached: dict) -> dict:
    """One suite scene: ``{"row", "images": {report path: bytes}, "cache": {file: bytes}, "worker"}``.

    ``cached`` is the submitter's cache entry of the reference (file name ->
    bytes; empty when it has none); a fresh reference comes back in ``cache``.
    """
    with unpacked(bundle) as here, tempfile.TemporaryDirectory(prefix="povc-unit-") as work:
        work = Path(work)
        cache = work / "cache"
        cache.mkdir()
        for file, data in cached.items():
            if CACHE_NAME.match(file):
                (cache / file).write_bytes(data)
        local = SuiteSettings(report=work / "report", pov_args=settings.pov_args,
                              povc_timeout=settings.povc_timeout,
                              povray_timeout=settings.povray_timeout,
                              use_cache=settings.use_cache, cache_dir=cache)
        row = scene_row(SceneEntry(here.scene, name), slug, local, _povc_worker(),
                        options=None if options is None else here.options(options))
        images = {rel: (local.report / rel).read_bytes() for rel in row.get("images", {}).values()}
        fresh = {p.name: p.read_bytes() for p in cache.iterdir()
                 if CACHE_NAME.match(p.name) and p.name not in cached}
        fresh = {k: here.restore(v.decode()).encode() if k.endswith(".json") else v
                 for k, v in fresh.items()}
        return {"row": _restored(row, here), "images": images, "cache": fresh,
                "worker": worker_name()}


def frame_clock(options: RenderOptions):
    """The clock values a parse at ``options`` reads: an animation's first frame (a unit is
    handed one frame's options, ``animation.single_frame``), else a still's."""
    frame_plan = animation.plan(options.animation)
    return frame_plan.frames[0].clock if frame_plan.is_animation else STILL


def band(bundle: SceneBundle, options: RenderOptions, first_row: int, last_row: int,
         robust: bool = False) -> dict:
    """Rows ``first_row:last_row`` of the scene's still: ``{"band": (rows, W, 4) float64,
    "stats", "worker"}`` (``robust``: ``--robust-isosurfaces``)."""
    def render(model):
        pixels, stats = render_band(model, options.width, options.height, first_row, last_row,
                                    antialias=options.antialias_settings())
        return {"band": pixels, "stats": stats}
    return _rendered(bundle, options, render, robust)


def frame(bundle: SceneBundle, options: RenderOptions, robust: bool = False) -> dict:
    """The scene's whole image at ``options``, in one process: ``{"image": linear (H, W, 3),
    "stats", "worker"}`` (``robust``: ``--robust-isosurfaces``)."""
    def render(model):
        area = options.render_area()
        image, stats = render_image(model, options.width, options.height, workers=1,
                                    antialias=options.antialias_settings(),
                                    area=None if area is None else area.as_tuple())
        return {"image": image, "stats": stats}
    return _rendered(bundle, options, render, robust)


def _rendered(bundle: SceneBundle, options: RenderOptions, render, robust: bool) -> dict:
    """``render(model)``'s answer for the bundle's scene parsed at ``options`` (at its frame's
    clock), naming this worker; a scene error as ``{"error": FILE:LINE:COL message}``."""
    with unpacked(bundle) as here:
        try:
            model = povc.load(here.scene, here.options(options), robust_isosurfaces=robust,
                              clock=frame_clock(options))
        except sdl.SceneError as e:
            return {"error": here.restore(str(e)), "worker": worker_name()}
        return {**render(model), "worker": worker_name()}
