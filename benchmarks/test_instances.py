"""The instancing benchmark of issue 3: 4000 instances of a declared union of 250 spheres.

A million spheres if flattened; povc stores 250 and transforms rays.  Run with
``.venv/bin/python -m pytest benchmarks/test_instances.py --benchmark-only``;
the render time is pytest-benchmark's, the peak memory (this process and its
render workers) goes into the benchmark's ``extra_info``.
"""
import resource

import numpy as np

from tracer import Camera, PointLight, Scene, Solid, Texture, Transform, render
from tracer.csg import Union
from tracer.instance import Instance
from tracer.shapes import Plane, Sphere


def forest(instances=4000, spheres=250, seed=0):
    rng = np.random.default_rng(seed)
    cluster = Union([Sphere(rng.uniform(-1, 1, 3), 0.08) for _ in range(spheres)],
                    texture=Texture(Solid((0.8, 0.5, 0.2))))
    scene = Scene(camera=Camera.look_at((0, 40, -90), (0, 0, 0)))
    for _ in range(instances):
        p = rng.uniform(-60, 60, 3)
        p[1] = rng.uniform(0, 5)
        placement = Transform.rotate(rng.uniform(0, 360, 3)).then(Transform.translate(p))
        scene.add(Instance(cluster).transformed(placement))
    scene.add(Plane((0, 1, 0), -1, texture=Texture(Solid((1, 1, 1)))))
    scene.lights.append(PointLight((50, 100, -50), (1, 1, 1)))
    return scene


def test_4000_instances_of_250_spheres(benchmark):
    scene = forest()
    image, stats = benchmark.pedantic(render, args=(scene, 320, 240), rounds=1, iterations=1)
    own = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    workers = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
    benchmark.extra_info.update(peak_mb=own, worker_peak_mb=workers, rays=stats["rays"])
    assert image.shape == (240, 320, 3) and np.isfinite(image).all()
