"""Spotlights, cylinder lights, parallel lights and fading, worked out by hand.

As in test_lighting.py, a plane z = 0 faces a camera 2 units in front of it;
the centre pixel's ray hits it at the origin with N = -z, and a white
pigment with diffuse 1 and no ambient shows the light's attenuation times
N.L.  The formulas are POV-Ray 3.7's (lighting/point.cpp, render/trace.cpp).
"""
import numpy as np
import pytest

from sdl import SceneError, parse_text
from tracer import Camera, Finish, PointLight, Scene, Solid, Texture, render
from tracer import lighting as L
from tracer.shapes import Plane, Sphere


def lit(*lights, blocker=None):
    scene = Scene(camera=Camera(location=np.array([0.0, 0, -2])))
    scene.add(Plane((0, 0, -1), 0, texture=Texture(Solid((1, 1, 1)), Finish(ambient=np.zeros(3), diffuse=1.0))))
    if blocker is not None:
        scene.add(blocker)
    scene.lights.extend(lights)
    image, _ = render(scene, 1, 1, workers=1)
    return image[0, 0]


def spot_at_angle(theta, **kw):
    """A spotlight 2 units in front of the origin, its axis ``theta`` degrees off the line to it."""
    aim = (0.0, 2.0 * np.tan(np.radians(theta)), 0.0)
    return PointLight((0, 0, -2), (1, 1, 1), kind="spot", point_at=aim, **kw)


def smooth(t):
    return (3 - 2 * t) * t * t


# ---------------------------------------------------------------- spotlights
def test_spotlight_inside_radius_is_full():
    np.testing.assert_allclose(lit(spot_at_angle(5, radius=10, falloff=20)), 1.0)


def test_spotlight_between_radius_and_falloff_is_a_smooth_step_in_cosines():
    c10, c15, c20 = np.cos(np.radians([10, 15, 20]))
    expect = smooth((c15 - c20) / (c10 - c20))
    np.testing.assert_allclose(lit(spot_at_angle(15, radius=10, falloff=20)), expect, rtol=1e-9)


def test_spotlight_beyond_falloff_is_dark():
    np.testing.assert_allclose(lit(spot_at_angle(25, radius=10, falloff=20)), 0.0)


def test_spotlight_tightness_is_a_cosine_power():
    expect = np.cos(np.radians(5)) ** 10
    np.testing.assert_allclose(lit(spot_at_angle(5, radius=10, falloff=20, tightness=10)), expect, rtol=1e-9)


def test_spotlight_defaults_are_30_and_45_degrees():
    light = PointLight((0, 0, 0), kind="spot")
    assert (light.radius, light.falloff, light.tightness) == (30.0, 45.0, 0.0)
    np.testing.assert_allclose(lit(spot_at_angle(29)), 1.0)
    np.testing.assert_allclose(lit(spot_at_angle(46)), 0.0)


def test_spotlight_lights_nothing_behind_it():
    light = PointLight((0, 0, -2), kind="spot", point_at=(0, 0, -4), radius=90, falloff=90)
    np.testing.assert_allclose(lit(light), 0.0)


# ------------------------------------------------------------ cylinder lights
def test_cylinder_light_on_its_axis_is_full():
    np.testing.assert_allclose(lit(PointLight((0, 0, -2), kind="cylinder", point_at=(0, 0, 0))), 1.0)


def test_cylinder_light_off_axis():
    # 0.5 from the axis, radius 0.25, falloff 1, tightness 2: (1 - 0.5)^2 times the
    # smooth step of 1 - r/falloff = 0.5 over [0, 1 - 0.25] (t = 2/3)
    light = PointLight((0.5, 0, -2), kind="cylinder", point_at=(0.5, 0, 0), radius=0.25, falloff=1, tightness=2)
    np.testing.assert_allclose(lit(light), 0.25 * smooth(2 / 3), rtol=1e-9)
    far = PointLight((1.5, 0, -2), kind="cylinder", point_at=(1.5, 0, 0), radius=0.25, falloff=1)
    np.testing.assert_allclose(lit(far), 0.0)


def test_cylinder_light_rays_are_parallel_to_its_axis():
    # the light sits 3 to the side; its rays still arrive head on (N.L = 1)
    light = PointLight((0, 3, -2), kind="cylinder", point_at=(0, 3, 0), falloff=4, radius=3.5)
    np.testing.assert_allclose(lit(light), 1.0)


# ---------------------------------------------------------------- fading
def test_fade_distance_and_power():
    # distance 2, fade_distance 1, fade_power 2: 2 / (1 + 2^2)
    light = PointLight((0, 0, -2), fade_distance=1.0, fade_power=2.0)
    np.testing.assert_allclose(lit(light), 0.4, rtol=1e-9)
    # brighter than the light's colour nearer than fade_distance
    near = PointLight((0, 0, -0.5), fade_distance=1.0, fade_power=1.0)
    np.testing.assert_allclose(lit(near), 2 / 1.5, rtol=1e-9)


def test_fading_needs_both_settings():
    np.testing.assert_allclose(lit(PointLight((0, 0, -2), fade_distance=1.0)), 1.0)
    np.testing.assert_allclose(lit(PointLight((0, 0, -2), fade_power=2.0)), 1.0)


# ---------------------------------------------------------------- parallel lights
def test_parallel_light_direction_and_distance():
    # from <0, 10, -10> towards the origin: N.L = 1/sqrt 2, over 10 sqrt 2
    light = PointLight((0, 10, -10), parallel=True, point_at=(0, 0, 0),
                       fade_distance=5 * np.sqrt(2), fade_power=2)
    np.testing.assert_allclose(lit(light), 0.4 / np.sqrt(2), rtol=1e-9)


def test_parallel_light_is_the_same_across_the_plane():
    p = np.array([[0.0, 0, 0], [5, 3, 0], [-7, 2, 0]])
    light = PointLight((0, 10, -10), parallel=True, point_at=(0, 0, 0))
    l, depth, _ = L.lights_toward(light.location[None], L.light_specs([light]), p)
    l, depth = l[0], depth[0]
    np.testing.assert_allclose(l, np.broadcast_to([0, 1 / np.sqrt(2), -1 / np.sqrt(2)], (3, 3)))
    np.testing.assert_allclose(depth, (p - light.location) @ light.direction)


def test_nothing_shadows_points_behind_a_parallel_light():
    # light along (0, -1, 1)/sqrt 2; its plane passes behind the origin (distance -1/sqrt 2),
    # so the sphere on the way back to it casts no shadow there, as in POV-Ray
    blocker = Sphere((0, 0.5, -0.5), 0.2, texture=Texture(Solid((1, 0, 0))))
    behind = PointLight((0, 1, 2), parallel=True, point_at=(0, 0, 3))
    assert L.lights_toward(behind.location[None], L.light_specs([behind]), np.zeros((1, 3)))[1][0, 0] < 0
    np.testing.assert_allclose(lit(behind, blocker=blocker), 1 / np.sqrt(2), rtol=1e-9)
    in_front = PointLight((0, 2, 1), parallel=True, point_at=(0, 1, 2))
    np.testing.assert_allclose(lit(in_front, blocker=blocker), 0.0)


def test_smooth_step():
    """The kernels' smooth step, run as the plain Python it is written in, and the oracle's."""
    from tracer.lights.base import smooth_step

    from oracles.lighting import smooth_step as oracle_smooth_step
    x = np.array([-1, 0, 0.5, 1, 2])
    np.testing.assert_allclose([smooth_step(0.0, 1.0, v) for v in x], [0, 0, 0.5, 1, 1])
    np.testing.assert_allclose(oracle_smooth_step(0.0, 1.0, x), [0, 0, 0.5, 1, 1])


def test_the_kernels_lights_equal_the_numpy_oracle():
    """Directions, distances and attenuation of point, spot, cylinder, parallel and fading
    lights from the kernels' ``toward_light`` against the numpy oracle's reading."""
    from oracles import lighting as oracle
    rng = np.random.default_rng(5)
    p = rng.uniform(-3, 3, (400, 3))
    lights = [PointLight((1, 4, -3)), PointLight((0, 5, 0), fade_distance=2.0, fade_power=2.0),
              PointLight((2, 6, -2), parallel=True, point_at=(0, 0, 0))]
    lights += [PointLight((0, 6, 0), kind="spot", point_at=(0, 0, 0), radius=20, falloff=35, tightness=5),
               PointLight((0, 6, 0), kind="cylinder", point_at=(0.5, 0, 0), radius=1, falloff=2.5, tightness=2)]
    position = np.array([li.location for li in lights])
    l, depth, att = L.lights_toward(position, L.light_specs(lights), p)
    for k, light in enumerate(lights):
        want_l, want_depth = oracle.light_rays(light, p)
        np.testing.assert_allclose(l[k], want_l, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(depth[k], want_depth, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(att[k], oracle.light_attenuation(light, p, want_l, want_depth),
                                   rtol=1e-9, atol=1e-12)
    assert (att[3] > 0).any() and (att[3] == 0).any() and (att[4] > 0).any() and (att[4] == 0).any()


# ---------------------------------------------------------------- SDL
def light_of(text):
    scene = parse_text(f"light_source {{ <0, 5, 0>, color rgb 1 {text} }}")
    return scene.lights[0]


def test_sdl_spotlight():
    light = light_of("spotlight point_at <0, 0, 0> radius 12 falloff 20 tightness 5")
    assert light.kind == "spot" and not light.shadowless
    assert (light.radius, light.falloff, light.tightness) == (12.0, 20.0, 5.0)
    np.testing.assert_allclose(light.direction, [0, -1, 0])


def test_sdl_spotlight_resets_what_came_before():
    light = light_of("cylinder radius 0.2 spotlight")
    assert light.kind == "spot" and (light.radius, light.falloff) == (30.0, 45.0)


def test_sdl_shadowless_undoes_spotlight_as_in_povray():
    light = light_of("spotlight radius 10 shadowless")
    assert light.kind == "point" and light.shadowless
    again = light_of("shadowless spotlight")
    assert again.kind == "spot" and not again.shadowless


def test_sdl_cylinder_light_is_parallel():
    light = light_of("cylinder point_at <0, 0, 0> radius 0.5 falloff 1.5")
    assert light.kind == "cylinder" and light.parallel
    assert (light.radius, light.falloff) == (0.5, 1.5)


def test_sdl_parallel_fade():
    light = light_of("parallel point_at <1, 0, 0> fade_distance 3 fade_power 1.5")
    assert light.parallel and light.kind == "point"
    assert (light.fade_distance, light.fade_power) == (3.0, 1.5)
    np.testing.assert_allclose(light.point_at, [1, 0, 0])


def test_sdl_transforms_move_point_at_too():
    light = light_of("spotlight point_at <0, 0, 0> translate x")
    np.testing.assert_allclose(light.point_at, [1, 0, 0])
    scene = parse_text("""
        #declare L = light_source { <0, 5, 0>, 1 spotlight point_at <0, 0, 0> }
        object { L rotate z * 90 }
    """)
    np.testing.assert_allclose(scene.lights[0].direction, [1, 0, 0], atol=1e-12)


@pytest.mark.parametrize("text", ["radius 5", "falloff 5", "tightness 5", "point_at <0, 0, 0>"])
def test_sdl_spot_settings_need_a_spot_or_cylinder_light(text):
    with pytest.raises(SceneError, match="spotlight or cylinder"):
        light_of(text)


def test_sdl_orient_on_a_parallel_area_light_is_read():
    light = light_of("parallel area_light <1, 0, 0>, <0, 0, 1>, 2, 2 circular orient")
    assert light.area.orient and light.area.circular


def test_sdl_looks_like_is_placed_at_the_light_and_casts_no_shadow():
    scene = parse_text("""
        #declare L = light_source { <0, 0, 0>, 1 looks_like { sphere { 0, 0.5 } scale 2 } translate <1, 2, 3> }
        object { L translate <0, 0, 10> }
        light_source { <5, 0, 0>, 1 looks_like { box { -1, 1 } } }
    """)
    assert len(scene.objects) == 2 and all(o.no_shadow for o in scene.objects)
    np.testing.assert_allclose(scene.objects[0].bounds()[0], [0, 1, 12], atol=1e-9)
    np.testing.assert_allclose(scene.objects[1].bounds()[1], [6, 1, 1], atol=1e-9)
    with pytest.raises(SceneError, match="only one looks_like"):
        light_of("looks_like { sphere { 0, 1 } } looks_like { sphere { 0, 1 } }")
