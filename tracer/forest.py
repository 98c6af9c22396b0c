"""The instancing example, built from Python: one union of spheres placed many times.

A forest of ``instances`` placements of one textured union of ``spheres`` small spheres, each
placement turned and moved at random, over a white plane.  Flattened it would be
``instances * spheres`` spheres; instanced, the union is stored once and rays enter it by each
placement's inverse transform.  The instancing benchmark and its tests build it.
"""
import numpy as np

from tracer.camera import Camera
from tracer.csg import Union
from tracer.instance import Instance
from tracer.patterns import Solid
from tracer.scene import PointLight, Scene, Texture
from tracer.shapes import Plane, Sphere
from tracer.transform import Transform


def forest(instances: int = 4000, spheres: int = 250, seed: int = 0) -> Scene:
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
