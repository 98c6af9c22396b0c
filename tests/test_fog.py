"""Fog, worked out by hand (POV-Ray 3.7's ComputeFog and its constant and ground fogs).

A camera 2 units in front of a plane z = 0 sees it head on in the centre
pixel; the plane glows with colour 1 (ambient 1, no diffuse), so what the
pixel shows is the fog's mix: (1 - a) * fog + a * tint * 1.
"""
import numpy as np
import pytest

from sdl import SceneError, parse_text
from tracer import Camera, Finish, PointLight, Scene, Solid, Texture, render
from tracer.fog import BOUND_HUGE, Fog, apply
from tracer.shapes import Plane, Sphere

GLOW = Finish(ambient=np.ones(3), diffuse=0.0)


def centre(*fogs, camera_y=0.0, objects=(), lights=(), finish=GLOW, plane=True):
    scene = Scene(camera=Camera(location=np.array([0.0, camera_y, -2])))
    if plane:
        scene.add(Plane((0, 0, -1), 0, texture=Texture(Solid((1, 1, 1)), finish)))
    for o in objects:
        scene.add(o)
    scene.lights.extend(lights)
    scene.fogs.extend(fogs)
    image, _ = render(scene, 1, 1, workers=1)
    return image[0, 0]


def test_constant_fog():
    a = np.exp(-2 / 2)
    fog = Fog(distance=2, color=(0.5, 0.2, 0.1))
    np.testing.assert_allclose(centre(fog), (1 - a) * np.array([0.5, 0.2, 0.1]) + a, rtol=1e-9)


def test_fog_filter_tints_what_passes():
    a = np.exp(-1)
    rgb = np.array([0.5, 0.2, 0.1])
    fog = Fog(distance=2, color=(0.5, 0.2, 0.1, 0.6, 0))
    np.testing.assert_allclose(centre(fog), (1 - a) * rgb + a * (0.4 + 0.6 * rgb), rtol=1e-9)


def test_fog_transmit_is_the_least_that_passes():
    fog = Fog(distance=0.1, color=(0.5, 0.2, 0.1, 0, 0.8))        # exp(-20) < 0.8
    np.testing.assert_allclose(centre(fog), 0.2 * np.array([0.5, 0.2, 0.1]) + 0.8, rtol=1e-9)


def test_rays_that_escape_see_the_fog_colour():
    fog = Fog(distance=1000, color=(0.3, 0.6, 0.9))
    np.testing.assert_allclose(centre(fog, plane=False), [0.3, 0.6, 0.9], rtol=1e-9)
    # ...but its transmit lets the background through
    out = apply([Fog(distance=1000, color=(0.3, 0.6, 0.9, 0, 0.25))], np.zeros((1, 3)),
                np.array([[0.0, 0, 1]]), np.array([np.inf]), np.array([[1.0, 1, 1]]))
    np.testing.assert_allclose(out, [[0.75 * 0.3 + 0.25, 0.75 * 0.6 + 0.25, 0.75 * 0.9 + 0.25]])


def test_zero_distance_fog_does_nothing():
    np.testing.assert_allclose(centre(Fog(distance=0, color=(1, 0, 0))), 1.0)


def test_fogs_multiply_attenuation_and_add_colour():
    f1, f2 = Fog(distance=2, color=(0.5, 0, 0)), Fog(distance=4, color=(0, 0.5, 0))
    a1, a2 = np.exp(-1), np.exp(-0.5)
    expect = (1 - a1) * np.array([0.5, 0, 0]) + (1 - a2) * np.array([0, 0.5, 0]) + a1 * a2
    np.testing.assert_allclose(centre(f1, f2), expect, rtol=1e-9)


@pytest.mark.parametrize("y, density", [(1.0, 0.5), (-1.0, 1.0), (3.0, 0.1)])
def test_ground_fog_on_level_rays(y, density):
    # a level ray at height y: the density is 1 / (1 + h^2), h = (y - offset) / alt (1 below ground)
    fog = Fog(distance=2, color=(0, 0, 0), type=2, offset=0.0, alt=1.0)
    np.testing.assert_allclose(centre(fog, camera_y=y), np.exp(-2 * density / 2), rtol=1e-9)


def test_ground_fog_density_is_the_mean_along_the_ray():
    # from h = 0 up to h = 1: mean of 1 / (1 + h^2) is atan(1) / 1
    fog = Fog(distance=1, type=2, offset=0.0, alt=1.0)
    a = fog.kept(np.array([[0.0, 0, 0]]), np.array([[0.0, 1, 0]]), np.array([1.0]))
    np.testing.assert_allclose(a, np.exp(-np.arctan(1.0)), rtol=1e-12)
    # from below the ground (h = -1) to h = 1: (atan(1) - (-1)) / 2
    a = fog.kept(np.array([[0.0, -1, 0]]), np.array([[0.0, 1, 0]]), np.array([2.0]))
    np.testing.assert_allclose(a, np.exp(-2 * (np.arctan(1.0) + 1) / 2), rtol=1e-12)


def test_turbulence_thins_near_fog_only():
    fog = Fog(distance=2, turbulence=np.array([1.0, 1, 1]), turb_depth=0.5)
    o, d = np.zeros((2, 3)), np.array([[0.3, 0.2, 1.0], [0.3, 0.2, 1.0]]) / np.sqrt(1.13)
    a = fog.kept(o, d, np.array([1.0, BOUND_HUGE]))
    assert a[0] > np.exp(-0.5)             # thinned
    assert a[1] == 0.0                     # far away: untouched


def test_light_is_not_fogged_on_its_way_to_the_surface():
    # a light at the camera: diffuse 1 * N.L = 1 reaches the plane unfogged; only the eye ray is fogged
    finish = Finish(ambient=np.zeros(3), diffuse=1.0)
    a = np.exp(-1)
    fog = Fog(distance=2, color=(0.5, 0.5, 0.5))
    c = centre(fog, lights=[PointLight((0, 0, -2))], finish=finish)
    np.testing.assert_allclose(c, (1 - a) * 0.5 + a, rtol=1e-9)


def test_no_fog_inside_a_solid_object():
    # the camera inside a (transparent) solid sphere: POV-Ray fogs nothing
    fog = Fog(distance=2, color=(1, 0, 0))
    shell = Sphere((0, 0, 0), 10, texture=Texture(Solid((1, 1, 1, 0, 1)), Finish(ambient=np.zeros(3), diffuse=0)))
    np.testing.assert_allclose(centre(fog, objects=[shell]), 1.0, rtol=1e-9)
    shell.hollow = True
    a = np.exp(-1)
    np.testing.assert_allclose(centre(fog, objects=[shell]), (1 - a) * np.array([1, 0, 0]) + a, rtol=1e-9)


def test_reflected_rays_are_fogged():
    # a black mirror plane seen head on reflects the camera's way back: the reflected ray escapes
    # and sees the fog colour, then the eye ray's fog mixes it with the same colour
    mirror = Finish(ambient=np.zeros(3), diffuse=0.0, reflection=np.ones(3))
    fog = Fog(distance=2, color=(0.2, 0.4, 0.6))
    scene_plane = Plane((0, 0, -1), 0, texture=Texture(Solid((0, 0, 0)), mirror))
    np.testing.assert_allclose(centre(fog, objects=[scene_plane], plane=False), [0.2, 0.4, 0.6], rtol=1e-9)


# ---------------------------------------------------------------- SDL
def test_sdl_fog():
    scene = parse_text("fog { distance 5 color rgbf <0.5, 0.6, 0.7, 0.2> }")
    (fog,) = scene.fogs
    assert fog.distance == 5 and fog.type == 1
    np.testing.assert_allclose(fog.color, [0.5, 0.6, 0.7, 0.2, 0])


def test_sdl_ground_fog_and_up():
    scene = parse_text("fog { fog_type 2 distance 3 color rgb 1 fog_offset 0.5 fog_alt 2 up <0, 2, 0> rotate z * 90 }")
    fog = scene.fogs[0]
    assert (fog.type, fog.offset, fog.alt) == (2, 0.5, 2.0)
    np.testing.assert_allclose(fog.up, [-1, 0, 0], atol=1e-12)


def test_sdl_fog_bare_float_is_the_distance():
    assert parse_text("fog { 7 color rgb 1 }").fogs[0].distance == 7.0


def test_sdl_declared_fog_and_several_fogs():
    scene = parse_text("""
        #declare F = fog { distance 4 color rgb <1, 0, 0> }
        fog { F }
        fog { F distance 8 turbulence 0.5 octaves 3 }
    """)
    a, b = scene.fogs
    assert a.distance == 4 and a.turbulence is None
    assert b.distance == 8 and b.octaves == 3
    np.testing.assert_allclose(b.turbulence, [0.5, 0.5, 0.5])
    np.testing.assert_allclose(b.color[:3], [1, 0, 0])


def test_sdl_fog_octaves_alone_make_a_turbulence():
    fog = parse_text("fog { distance 4 octaves 20 }").fogs[0]
    np.testing.assert_allclose(fog.turbulence, 0.0)
    assert fog.octaves == 10


def test_sdl_unknown_fog_type():
    with pytest.raises(SceneError, match="fog_type"):
        parse_text("fog { fog_type 3 distance 4 }")


def test_sdl_hollow_reaches_the_tracer():
    scene = parse_text("sphere { 0, 1 hollow } sphere { 0, 1 hollow off } sphere { 0, 1 }")
    assert [getattr(o, "hollow", None) for o in scene.objects] == [True, False, None]
