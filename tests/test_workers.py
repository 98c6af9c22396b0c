"""Workers claiming tiles from a shared queue render what one process renders: threads for
scenes the kernel traces whole, forked processes for scenes with numpy nodes."""
import numpy as np
import pytest

from tracer import Camera, Checker, Finish, PointLight, Scene, Solid, Texture, render
from tracer.functions import Function
from tracer.functions.internal import formula
from tracer.shapes import Isosurface, Plane, Sphere
from tracer.transform import Transform
from tracer.scheduler import TileQueue


def _scene(numpy_node=False):
    scene = Scene(camera=Camera.look_at(location=(0, 2, -5), look_at=(0, 0.5, 0), angle=50))
    scene.add(Plane((0, 1, 0), 0, texture=Texture(Checker((1, 1, 1), (0.2, 0.2, 0.2)))))
    scene.add(Sphere((1.5, 1, 0), 0.7, texture=Texture(Solid((0.9, 0.3, 0.2)), Finish(reflection=np.full(3, 0.3)))))
    bumps = Function(("x", "y", "z"), formula("sqrt(x*x + y*y + z*z) - 0.8 + 0.1 * sin(9*x) * sin(9*y)"))
    scene.add(Isosurface(bumps, max_gradient=3.0, texture=Texture(Solid((0.3, 0.6, 1.0))))
              .transformed(Transform.translate((-1, 1, 0))))
    scene.lights.append(PointLight((4, 6, -5), (1, 1, 1)))
    if numpy_node:
        glow = Sphere((0, 2.5, 1), 0.4, texture=Texture(Solid((1, 1, 0.5))))
        glow.inverse = True               # an inverse primitive alone stays a numpy node
        scene.add(glow)
    return scene


@pytest.mark.parametrize("numpy_node", [False, True], ids=["threads", "processes"])
def test_workers_share_the_tiles_and_render_the_same_image(numpy_node):
    alone, alone_stats = render(_scene(numpy_node), 90, 60, workers=1, tile_size=16)
    shared, shared_stats = render(_scene(numpy_node), 90, 60, workers=3, tile_size=16)
    assert shared_stats["workers"] == 3
    assert shared_stats["compiled_paths"] is not numpy_node
    assert np.array_equal(shared, alone)
    assert shared_stats["rays"] == alone_stats["rays"]
    # the steepest slope the isosurface searches met, gathered from every worker
    assert shared_stats["isosurfaces"][0]["gradient_found"] == alone_stats["isosurfaces"][0]["gradient_found"] > 0


def test_each_tile_is_claimed_once():
    queue = TileQueue(20000)            # more than a pipe holds by default
    claimed = list(queue.claimed())
    queue.close()
    assert claimed == list(range(20000))


def test_a_worker_that_dies_is_reported(monkeypatch):
    """A forked worker that fails before sending its statistics makes the render fail loudly."""
    import os

    import tracer.scheduler as scheduler
    parent, real = os.getpid(), scheduler.render_tile

    def failing_in_children(ps, width, height, tile):
        if os.getpid() != parent:
            raise MemoryError("a worker gave out")
        return real(ps, width, height, tile)

    monkeypatch.setattr(scheduler, "render_tile", failing_in_children)
    with pytest.raises(RuntimeError, match="worker died"):
        render(_scene(numpy_node=True), 90, 60, workers=2, tile_size=16)
