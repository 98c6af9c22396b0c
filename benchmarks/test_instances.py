"""The instancing benchmark of issue 3: 4000 instances of a declared union of 250 spheres.

A million spheres if flattened; povc stores 250 and transforms rays.  Run with
``.venv/bin/python -m pytest benchmarks/test_instances.py --benchmark-only``;
the render time is pytest-benchmark's, the peak memory (this process and its
render workers) goes into the benchmark's ``extra_info``.
"""
import resource

import numpy as np

from tracer import render
from tracer.forest import forest


def test_4000_instances_of_250_spheres(benchmark):
    scene = forest()
    image, stats = benchmark.pedantic(render, args=(scene, 320, 240), rounds=1, iterations=1)
    own = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    workers = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
    benchmark.extra_info.update(peak_mb=own, worker_peak_mb=workers, rays=stats["rays"])
    assert image.shape == (240, 320, 3) and np.isfinite(image).all()
