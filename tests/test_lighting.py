"""The lighting terms, checked on scenes whose answer can be worked out by hand.

A plane z = 0 faces a camera 2 units in front of it; the centre pixel's ray
hits it head on, so N.L, R.L and N.H are known exactly.
"""
import numpy as np
import pytest

from tracer import Camera, Finish, PointLight, Scene, Settings, Solid, Texture, render
from tracer import lighting as L
from tracer.shapes import Plane, Sphere


def centre_pixel(finish, light_at=(0, 0, -2), pigment=(0.5, 0.5, 0.5), lights=1, **scene_kw):
    scene = Scene(camera=Camera(location=np.array([0.0, 0, -2])), **scene_kw)
    scene.add(Plane((0, 0, -1), 0, texture=Texture(Solid(pigment), finish)))
    for _ in range(lights):
        scene.lights.append(PointLight(light_at, (1, 1, 1)))
    image, _ = render(scene, 1, 1, workers=1)
    return image[0, 0]


def test_ambient_times_ambient_light():
    c = centre_pixel(Finish(diffuse=0.0), settings=Settings(ambient_light=np.array([0.5, 1, 2])))
    np.testing.assert_allclose(c, 0.5 * 0.1 * np.array([0.5, 1, 2]))


def test_diffuse_phong_specular_head_on():
    """POV-Ray gives 0.05 + 0.3 + 0.1 = 0.45 for rgb .5, phong .1 with the light at the eye."""
    np.testing.assert_allclose(centre_pixel(Finish(phong=0.1)), 0.45)
    np.testing.assert_allclose(centre_pixel(Finish(diffuse=0, ambient=np.zeros(3), specular=0.3)), 0.3)


def test_brilliance_uses_the_cosine_power():
    # light at 60 degrees from the normal: N.L = 0.5
    light = (0, np.sin(np.radians(60)) * 10, -np.cos(np.radians(60)) * 10)
    c = centre_pixel(Finish(ambient=np.zeros(3), diffuse=1.0, brilliance=3.0), light_at=light)
    np.testing.assert_allclose(c, 0.5 * 0.5 ** 3, rtol=1e-9)


def test_light_behind_the_surface_adds_nothing():
    c = centre_pixel(Finish(phong=1.0), light_at=(0, 0, 5))
    np.testing.assert_allclose(c, 0.05)


def test_shadow_blocks_diffuse_and_highlights():
    scene = Scene(camera=Camera(location=np.array([0.0, 0, -2])))
    scene.add(Plane((0, 0, -1), 0, texture=Texture(Solid((0.5, 0.5, 0.5)), Finish(phong=1))))
    scene.add(Sphere((0, 3, -1), 0.5, texture=Texture(Solid((1, 1, 1)))))
    scene.lights.append(PointLight((0, 6, -2), (1, 1, 1)))
    image, _ = render(scene, 1, 1, workers=1)
    np.testing.assert_allclose(image[0, 0], 0.05)


def test_reflection_is_additive_and_bounded_by_trace_level():
    """Two facing mirrors: 0.1 * (1 + .5 + .25 + .125 + .0625) with max_trace_level 5."""
    f = Finish(ambient=np.full(3, 1.0), diffuse=0.0, reflection=np.full(3, 0.5))
    scene = Scene(camera=Camera(location=np.array([0.0, 0, -1])), background=np.ones(3),
                  settings=Settings(max_trace_level=5, adc_bailout=0.0))
    scene.add(Plane((0, 0, -1), 0, texture=Texture(Solid((0.1, 0.1, 0.1)), f)))
    scene.add(Plane((0, 0, 1), -2, texture=Texture(Solid((0.1, 0.1, 0.1)), f)))
    image, _ = render(scene, 1, 1, workers=1)
    np.testing.assert_allclose(image[0, 0], 0.1 * (1 + .5 + .25 + .125 + .0625))


def test_normals_face_the_viewer():
    n = np.array([[0.0, 0, 1], [0, 0, -1]])
    d = np.array([[0.0, 0, 1], [0, 0, 1]])
    np.testing.assert_array_equal(L.face_forward(n, d), [[0, 0, -1], [0, 0, -1]])


def test_the_kernels_illumination_equals_the_numpy_oracle():
    """``illuminate`` (the only shading the tracer runs) against its numpy reading, for random
    points, normals, finishes and three lights (one shadowless), metallic highlights too."""
    from tracer import compiled

    from oracles import lighting as oracle

    rng = np.random.default_rng(11)
    n_pts, n_lights = 500, 3
    unit = lambda v: v / np.linalg.norm(v, axis=-1, keepdims=True)
    n = unit(rng.normal(size=(n_pts, 3)))
    d = unit(rng.normal(size=(n_pts, 3)))
    d = np.where((np.einsum("ij,ij->i", n, d) > 0)[:, None], -d, d)        # n faces the ray
    pigment = rng.uniform(0, 1, (n_pts, 3))
    body = pigment * rng.uniform(0.5, 1, (n_pts, 1))
    finish = [rng.uniform(0, 1, n_pts), rng.uniform(0.5, 3, n_pts), rng.uniform(0, 1, n_pts),
              rng.uniform(1, 80, n_pts), rng.uniform(0, 1, n_pts), rng.uniform(0.01, 0.2, n_pts),
              np.where(rng.random(n_pts) < 0.5, rng.uniform(0, 1, n_pts), 0.0)]
    l = unit(rng.normal(size=(n_lights, n_pts, 3)))
    reach = rng.uniform(0, 1, (n_lights, n_pts, 3))
    lit = (np.einsum("kij,ij->ki", l, n) > 1e-10).astype(np.int64)
    highlights = np.array([1, 0, 1], np.int64)
    start = rng.uniform(0, 0.2, (n_pts, 3))
    got = start.copy()
    # no iridescence nor crand here (tests/test_finishes.py checks those): zero finish rows
    from tracer import noise
    from tracer.compiled.layout import FINISH
    points = rng.normal(size=(n_pts, 3))
    values, h = noise.tables()
    compiled.get().illuminate(n, d, points, body, pigment, np.zeros((n_pts, FINISH.WIDTH)), *finish, l, reach, lit,
                              highlights, np.array([0.7, 0.52, 0.48]), 2, values, h, got)
    want = oracle.shade(n, d, body, pigment, *finish, l, reach, lit, highlights, start.copy())
    assert lit.sum() > 500 and np.abs(got - start).max() > 0.1
    np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-12)
