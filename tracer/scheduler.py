"""The parallel scheduler: an image's tiles shared among workers.

The image is traced in square tiles (``tiles``), each by the integrator's
``render_tile``.  Workers claim the next tile when they are free, so the
costly tiles spread out: threads for scenes the compiled kernel traces whole
(it lets go of the GIL while it runs), else forked processes that inherit
the prepared scene, claim tile numbers from a pipe (``TileQueue``) and send
their tiles back through another (``TileStream``).  ``render_image`` is a
whole render: the scene prepared, its tiles traced, antialiased, made linear.
"""
from __future__ import annotations

import copy
import fcntl
import os
import pickle
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from .adaptive_aa import adaptive_supersample
from .alpha import display_rgba
from .antialias import supersample
from .deep_stack import call_deep, frames_for, object_depth
from .image import display_linear
from .integrator import render_tile, trace_pixels
from .memory import keep_freed_memory
from . import photons
from .prepared_scene import PreparedScene
from .radiosity.pretrace import BLOCK as RADIOSITY_BLOCK, pretrace
from .scene import Scene

# Pixels per side of the square batches of primary rays: big batches spend
# less time per numpy call, small ones cull a crowded scene's hierarchy better.
TILE_SIZE = 128
# objects nested deeper than this are rendered in a thread with a deep stack (tracer/deep_stack.py)
SHALLOW_DEPTH = 60
CROWDED_TILE_SIZE = 64
CROWDED = 100          # top-level objects


def _place(image, tile, block) -> int:
    rows, cols = tile
    image[rows[0]:rows[-1] + 1, cols[0]:cols[-1] + 1] = block
    return block.shape[0] * block.shape[1]


class TileQueue:
    """Tile numbers in a pipe, each claimed by whichever process reads it first.

    Reads of a few bytes from a pipe are atomic, so forked workers share the
    queue without a lock, and a worker that drew cheap tiles simply takes more.
    """
    SIZE = 4

    def __init__(self, count: int):
        self.read_fd, write_fd = os.pipe()
        data = b"".join(k.to_bytes(self.SIZE, "little") for k in range(count))
        if len(data) > 65536:                  # more than a pipe holds by default
            fcntl.fcntl(write_fd, fcntl.F_SETPIPE_SZ, len(data))
        os.write(write_fd, data)               # all of it at once: no reader is waiting yet
        os.close(write_fd)

    def claimed(self):
        """The tile numbers this process claims, until none is left."""
        while True:
            data = os.read(self.read_fd, self.SIZE)
            if len(data) < self.SIZE:
                return
            yield int.from_bytes(data, "little")

    def close(self):
        os.close(self.read_fd)


class TileShare:
    """Tile numbers dealt in turn (every ``count``-th from ``first``): what each process traces
    does not depend on which one is quicker.  For scenes whose processes learn as they trace
    (radiosity's cache gains samples in each), so that the picture does not change with the load."""

    def __init__(self, tiles: int, first: int, count: int):
        self.numbers = range(first, tiles, count)

    def claimed(self):
        return iter(self.numbers)

    def close(self):
        pass


class TileStream:
    """A forked worker's finished tiles, coming back through a pipe while the parent renders.

    Each tile is a record: its number and size (two int64), then its pixels
    (rows, columns, 4 float64); a last record numbered -1 carries the
    worker's statistics (pickled).  A pipe costs a copy of the pixels, but
    memory shared with children is mapped in 4 KiB pages one fault at a time
    (shared memory gets no huge pages here), which costs more.
    """
    HEADER = 16

    def __init__(self, read_fd: int, pid: int):
        self.fd, self.pid = read_fd, pid
        os.set_blocking(read_fd, False)
        self.pending = bytearray()
        self.result = None

    def drain(self, image, jobs, block: bool = False) -> int:
        """Place the tiles that have arrived (all of them, to the end, when ``block``); pixels placed."""
        placed = 0
        if self.fd is None:                    # the stream has ended already
            return placed
        os.set_blocking(self.fd, not block)
        while True:
            try:
                data = os.read(self.fd, 1 << 20)
            except BlockingIOError:            # nothing more for now
                return placed
            if not data:                       # the end of the stream
                os.close(self.fd)
                self.fd = None
                if self.result is None:
                    os.waitpid(self.pid, 0)
                    raise RuntimeError("a render worker died")
                return placed
            self.pending += data
            placed += self._place_complete(image, jobs)

    def _place_complete(self, image, jobs) -> int:
        placed, at = 0, 0
        with memoryview(self.pending) as view:
            while len(view) - at >= self.HEADER:
                k, size = (int(v) for v in np.frombuffer(view, dtype=np.int64, count=2, offset=at))
                if len(view) - at - self.HEADER < size:
                    break
                with view[at + self.HEADER:at + self.HEADER + size] as body:
                    if k < 0:
                        self.result = pickle.loads(body)
                    else:
                        rows, cols = jobs[k]
                        tile = np.frombuffer(body, dtype=np.float64).reshape(len(rows), len(cols), 4)
                        placed += _place(image, jobs[k], tile)
                        del tile
                at += self.HEADER + size
        del self.pending[:at]
        return placed


def _widen(fd: int):
    """Let the pipe hold as much as the system allows (a few tiles), so a worker rarely waits for
    the parent to take them."""
    try:
        with open("/proc/sys/fs/pipe-max-size") as f:
            most = int(f.read())
        fcntl.fcntl(fd, fcntl.F_SETPIPE_SZ, most)
    except (OSError, ValueError):
        pass


def _send(fd: int, number: int, payload: bytes):
    record = memoryview(np.array([number, len(payload)], dtype=np.int64).tobytes() + payload)
    while len(record):
        record = record[os.write(fd, record):]


def _forked(ps: PreparedScene, width: int, height: int, jobs, queue) -> TileStream:
    """Render tiles claimed from ``queue`` in a forked child; returns the stream its tiles,
    ray count and isosurface statistics come back by.

    The child inherits the prepared scene: nothing is pickled on the way in.
    """
    read_fd, write_fd = os.pipe()
    _widen(write_fd)
    pid = os.fork()
    if pid == 0:                                   # the child
        try:
            os.close(read_fd)
            ps.rays = 0
            for k in queue.claimed():
                _send(write_fd, k, np.ascontiguousarray(render_tile(ps, width, height, jobs[k])).tobytes())
            ps.report_slopes()
            result = (ps.rays, [iso.gradient_found for iso in ps.isosurfaces])
            _send(write_fd, -1, pickle.dumps(result, protocol=pickle.HIGHEST_PROTOCOL))
            os.close(write_fd)
        finally:
            os._exit(0)
    os.close(write_fd)
    return TileStream(read_fd, pid)


def _render_threaded(ps: PreparedScene, width: int, height: int, jobs, workers: int, image, count):
    """Render the tiles in ``workers`` threads, each claiming the next tile when it is free.

    Each thread traces with its own view of the prepared scene (its own ray
    count and isosurface slopes), added up when all are done.
    """
    done = threading.Lock()
    views = _thread_views(ps, workers)

    def tile(view, k):
        pixels = _place(image, jobs[k], render_tile(view, width, height, jobs[k]))
        with done:
            count(pixels)

    with ThreadPoolExecutor(workers - 1) as pool:
        _claimed_by_threads(pool, views, range(len(jobs)), tile)
    _gather_views(ps, views)


def _claimed_by_threads(pool, views, tickets, job) -> None:
    """``job(view, ticket)`` for every ticket, each thread (this one and ``pool``'s, one view each)
    claiming the next ticket when it is free; this thread is one of them (its memory is warm)."""
    claim, tickets = threading.Lock(), iter(tickets)

    def work(view):
        while True:
            with claim:
                k = next(tickets, None)
            if k is None:
                return
            job(view, k)

    helpers = [pool.submit(work, view) for view in views[1:]]
    work(views[0])
    for future in helpers:
        future.result()


def _thread_views(ps: PreparedScene, workers: int) -> list:
    """A view of the prepared scene for each thread: its own ray count and isosurface slopes."""
    views = []
    for _ in range(workers):
        view = copy.copy(ps)
        view.rays = 0
        view.flat = copy.copy(ps.flat)
        view.flat.iso_gradient = np.zeros_like(ps.flat.iso_gradient)
        views.append(view)
    return views


def _gather_views(ps: PreparedScene, views) -> None:
    """Add the threads' ray counts and slopes to the prepared scene's."""
    for view in views:
        ps.rays += view.rays
        np.maximum(ps.flat.iso_gradient, view.flat.iso_gradient, out=ps.flat.iso_gradient)


class PointThreads:
    """``trace_pixels`` for big batches of image points, shared among threads (the compiled
    kernel lets go of the GIL): each thread claims the next slice of a batch when it is free.
    :meth:`close` adds the threads' ray counts to the prepared scene's."""

    SLICE = 4096            # points a thread claims at a time

    def __init__(self, ps: PreparedScene, workers: int):
        self.ps, self.views = ps, _thread_views(ps, workers)
        self.pool = ThreadPoolExecutor(workers - 1)

    def __call__(self, ps, width: int, height: int, px, py) -> np.ndarray:
        n = len(px)
        if n <= self.SLICE:
            return trace_pixels(self.views[0], width, height, px, py)
        out = np.empty((n, 4))

        def points(view, k):
            out[k:k + self.SLICE] = trace_pixels(view, width, height, px[k:k + self.SLICE], py[k:k + self.SLICE])

        _claimed_by_threads(self.pool, self.views, range(0, n, self.SLICE), points)
        return out

    def close(self) -> None:
        self.pool.shutdown()
        _gather_views(self.ps, self.views)


def default_workers(pixels: int) -> int:
    """Both cores for images big enough to repay starting a second process."""
    if pixels < 40000 or not hasattr(os, "fork"):
        return 1
    return max(1, min(os.cpu_count() or 1, 8))


def scene_tile_size(scene: Scene) -> int:
    """The side of a scene's tiles: smaller in crowded scenes; with radiosity or subsurface light POV-Ray's
    render blocks, traced in its order (their samples depend on it: ``tracer/radiosity/gather.py``,
    ``tracer/subsurface/samples.py``)."""
    if scene.settings.radiosity is not None or scene.settings.subsurface is not None:
        return RADIOSITY_BLOCK
    return CROWDED_TILE_SIZE if len(scene.objects) > CROWDED else TILE_SIZE


def tiles(width: int, height: int, size: int):
    """Square tiles of pixels, row by row: neighbouring rays find the same objects."""
    return [(np.arange(y, min(height, y + size)), np.arange(x, min(width, x + size)))
            for y in range(0, height, size) for x in range(0, width, size)]


def render_image(scene: Scene, width: int, height: int, *, progress=None, workers=None,
                 tile_size=None, antialias=None, area=None):
    """Render ``scene``; returns (linear image (H, W, 3), stats); with the scene's settings'
    ``output_alpha`` (+UA) the image is (H, W, 4): straight colours and alpha (``tracer/alpha.py``).

    ``area`` (first row, row past the last, first column, column past the
    last) renders only those pixels of the image, the others black, as
    POV-Ray's partial renders (``+SR +ER +SC +EC``) do.

    The image is traced in square tiles (coherent batches of rays cull the
    bounding hierarchy well).  With ``workers`` > 1 tiles are shared among
    forked processes: each inherits the prepared scene and sends its tiles
    back through a pipe (``TileStream``).  Objects nested deeper than SHALLOW_DEPTH are
    rendered in a thread deep enough for the walks over them (``tracer.deep_stack``).
    """
    depth = object_depth(scene.objects)
    if depth > SHALLOW_DEPTH:
        return call_deep(lambda: _render_image(scene, width, height, progress, workers, tile_size, antialias, area),
                         frames_for(depth), "povc-render")
    return _render_image(scene, width, height, progress, workers, tile_size, antialias, area)


def _render_image(scene, width, height, progress, workers, tile_size, antialias, area):
    start = time.perf_counter()
    keep_freed_memory()
    ps = PreparedScene(scene)
    phases = {}                             # the render statistics' photon and radiosity times
    if ps.radiosity is not None:
        began = time.perf_counter()
        pretrace(ps, width, height)         # the radiosity cache, filled before the tiles share it
        phases["radiosity_seconds"] = time.perf_counter() - began
    began = time.perf_counter()
    photons.prepare(ps)
    if ps.photon_map is not None:
        phases["photon_seconds"] = time.perf_counter() - began
    if tile_size is None:
        tile_size = scene_tile_size(scene)
    top, bottom, left, right = (0, height, 0, width) if area is None else area
    jobs = [(rows + top, cols + left) for rows, cols in tiles(right - left, bottom - top, tile_size)]
    if antialias is not None and antialias.method == 2:
        jobs = []                           # method 2 traces pixels' corners, not their centres
    workers = default_workers(width * height) if workers is None else workers
    forking = workers > 1 and len(jobs) > 1
    image = np.zeros((height, width, 4))
    done = 0

    def count(pixels):
        nonlocal done
        done += pixels
        if progress is not None:
            progress(done / max(1, (right - left) * (bottom - top)))

    if forking and ps.path_tables is not None:
        # the kernel traces whole tiles and lets go of the GIL meanwhile: threads share the work
        # without a second process (no fork, no copy-on-write faults, no pipe)
        _render_threaded(ps, width, height, jobs, workers, image, count)
    elif forking:
        # every process claims the next tile when it is free: the costly ones spread out (but where
        # processes learn as they go, each its own share, so that the picture never depends on timing)
        if ps.radiosity is not None or ps.subsurface is not None:
            shares = [TileShare(len(jobs), k, workers) for k in range(workers)]
        else:
            shares = [TileQueue(len(jobs))] * workers
        children = [_forked(ps, width, height, jobs, share) for share in shares[1:]]
        queue = shares[0]
        for k in queue.claimed():
            count(_place(image, jobs[k], render_tile(ps, width, height, jobs[k])))
            for child in children:
                count(child.drain(image, jobs))
        queue.close()
        for child in children:
            count(child.drain(image, jobs, block=True))
            os.waitpid(child.pid, 0)
            rays, gradients = child.result
            ps.rays += rays
            for iso, g in zip(ps.isosurfaces, gradients):
                iso.gradient_found = max(iso.gradient_found, g)
    else:
        for tile in jobs:
            count(_place(image, tile, render_tile(ps, width, height, tile)))
    ps.report_slopes()
    stats = {"rays": ps.rays, "width": width, "height": height, "workers": workers,
             "compiled_primitives": 0 if ps.flat is None else ps.flat.count,
             "compiled_paths": ps.path_tables is not None}
    if antialias is not None and bottom > top and right > left:
        inside = image[top:bottom, left:right]
        threads = PointThreads(ps, workers) if workers > 1 and ps.path_tables is not None else None
        try:
            if antialias.method == 2:
                inside[:], stats["supersampled_pixels"] = adaptive_supersample(
                    ps, width, height, np.arange(top, bottom), np.arange(left, right), antialias,
                    trace=threads)
                count(inside.shape[0] * inside.shape[1])
            else:
                stats["supersampled_pixels"] = supersample(ps, inside, antialias, first_row=top,
                                                           image_height=height, first_column=left,
                                                           image_width=width, area_top=top, trace=threads)
        finally:
            if threads is not None:
                threads.close()
        stats["rays"] = ps.rays
        ps.report_slopes()
    if scene.settings.output_alpha:
        linear = display_rgba(image, scene.settings)     # +UA: straight colours and their alpha
    else:
        # the colour channels in memory of their own (one copy, or none when gamma made a new array)
        linear = np.ascontiguousarray(display_linear(image[..., :3], scene.settings))
    stats["seconds"] = time.perf_counter() - start
    stats.update(phases, samples=ps.samples)
    stats["isosurfaces"] = [{"origin": iso.origin, "gradient_found": iso.gradient_found,
                             "max_gradient": iso.max_gradient} for iso in ps.isosurfaces]
    return linear, stats
