"""Statements to tracer nodes: shapes, CSG, instances, transforms, textures, camera."""
import numpy as np
import pytest

from sdl import load_scene, parse_text
from tracer import Checker, Solid, Transform
from tracer.csg import Difference, Union
from tracer.instance import Instance
from tracer.shapes import Box, Cone, Cylinder, Disc, Plane, Sphere, Torus


def objects(src):
    return parse_text(src, "s.pov").objects


def test_shapes_and_origins():
    obs = objects("""sphere { <1, 2, 3>, 0.5 }
box { <-1, -1, -1>, 1 } plane { y, -1 } cylinder { 0, y, 0.5 open } cone { 0, 1, y, 0 }
disc { 0, y, 2, 1 } torus { 1, 0.25 }""")
    kinds = [type(o) for o in obs]
    assert kinds == [Sphere, Box, Plane, Cylinder, Cone, Disc, Torus]
    assert obs[0].radius == 0.5 and list(obs[0].center) == [1, 2, 3]
    assert list(obs[1].lo) == [-1, -1, -1] and list(obs[1].hi) == [1, 1, 1]
    assert obs[3].open and not obs[4].open
    assert obs[5].hole == 1
    assert obs[0].origin == "s.pov:1:1" and obs[2].origin == "s.pov:2:25"


def test_transforms_compose_in_order():
    (o,) = objects("sphere { 0, 1 scale 2 translate x rotate z * 90 }")
    expected = Transform.scale(2).then(Transform.translate((1, 0, 0))).then(Transform.rotate((0, 0, 90)))
    p = np.array([[0.5, 0, 0]])
    assert np.allclose(o.transform.point(p), expected.point(p))
    assert np.allclose(o.transform.point(p), [[0, 2, 0]])


def test_matrix_and_declared_transform_with_inverse():
    (a, b) = objects("""#declare T = transform { translate <1, 2, 3> }
box { 0, 1 matrix <1,0,0, 0,1,0, 0,0,1, 1,2,3> }
box { 0, 1 transform T transform { T inverse } }""")
    assert np.allclose(a.transform.point(np.zeros((1, 3))), [[1, 2, 3]])
    assert np.allclose(b.transform.point(np.zeros((1, 3))), [[0, 0, 0]])


def test_csg_children_and_modifiers():
    (u, d) = objects("""union { sphere { 0, 1 } box { 0, 1 } pigment { rgb x } translate y }
difference { box { -1, 1 } sphere { 0, 1.2 } inverse }""")
    assert isinstance(u, Union) and len(u.items) == 2
    assert np.allclose(u.transform.point(np.zeros((1, 3))), [[0, 1, 0]])
    assert u.items[0].texture is None and isinstance(u.texture.pigment, Solid)
    assert isinstance(d, Difference) and d.inverse


def test_object_instances_do_not_copy_or_leak():
    (a, b) = objects("""#declare S = sphere { 0, 1 }
object { S translate x }
object { S no_shadow }""")
    assert isinstance(a, Instance) and a.target is b.target
    assert not a.no_shadow and b.no_shadow
    assert a.target.transform is not a.transform and not b.target.no_shadow


def test_pigment_on_an_instance_of_a_textured_object_copies_its_texture():
    (plain, tinted) = objects("""#declare S = sphere { 0, 1 pigment { rgb x } finish { phong 0.7 } }
object { S }
object { S pigment { rgb y } }""")
    assert plain.texture is None and plain.target.texture is not None
    assert tinted.target is not plain.target and tinted.target.texture is None
    assert tinted.texture.finish.phong == 0.7
    assert list(tinted.texture.pigment.color[:3]) == [0, 1, 0]
    assert list(plain.target.texture.pigment.color[:3]) == [1, 0, 0]


def test_textures_finishes_and_default():
    scene = parse_text("""#default { finish { ambient 0.3 } }
#declare F = finish { phong 1 }
sphere { 0, 1 }
sphere { 0, 1 pigment { checker rgb 1, rgb 0 scale 2 } finish { F diffuse 0.5 } }
sphere { 0, 1 texture { pigment { checker } finish { specular 0.4 } } }
sphere { 0, 1 pigment { rgb 1 } translate x pigment { checker } }""")
    plain, a, b, moved = scene.objects
    assert plain.texture is None and np.allclose(scene.default_texture.finish.ambient, 0.3)
    assert isinstance(a.texture.pigment, Checker) and a.texture.finish.phong == 1
    assert a.texture.finish.diffuse == 0.5 and np.allclose(a.texture.finish.ambient, 0.3)
    assert np.allclose(a.texture.pigment.transform.matrix, Transform.scale(2).matrix)
    assert list(b.texture.pigment.color1[:3]) == [0, 0, 1] and b.texture.finish.specular == 0.4
    assert np.allclose(b.texture.finish.ambient, 0.3)
    # a pigment given after a transform is not moved by it
    assert np.allclose(moved.texture.pigment.transform.matrix, np.eye(4))


def test_texture_moves_with_later_transforms():
    (o,) = objects("sphere { 0, 1 pigment { checker } translate <5, 0, 0> }")
    total = o.texture.pigment.transform.then(o.texture.transform)
    assert np.allclose(total.point(np.zeros((1, 3))), [[5, 0, 0]])


def test_lights_background_settings():
    scene = parse_text("""light_source { <1, 2, 3>, color rgb <1, 0.5, 0> shadowless translate x }
light_source { 0 rgb 1 }
background { color rgb <0.1, 0.2, 0.3> }
global_settings { assumed_gamma 1.0 max_trace_level 7 adc_bailout 0.01 ambient_light rgb 0.5 }""")
    l1, l2 = scene.lights
    assert list(l1.location) == [2, 2, 3] and l1.shadowless and list(l1.color) == [1, 0.5, 0]
    assert not l2.shadowless
    assert np.allclose(scene.background, [0.1, 0.2, 0.3, 0, 0])  # rgbft, nothing transmitted
    s = scene.settings
    assert (s.assumed_gamma, s.max_trace_level, s.adc_bailout) == (1.0, 7, 0.01)
    assert np.allclose(s.ambient_light, 0.5)


def camera(src, **kw):
    return parse_text(src, **kw).camera


def test_camera_defaults():
    c = camera("camera { }")
    assert list(c.location) == [0, 0, 0] and list(c.direction) == [0, 0, 1]
    assert list(c.up) == [0, 1, 0] and list(c.right) == [1.33, 0, 0]


def test_camera_look_at_keeps_lengths():
    c = camera("camera { location <0, 0, -5> look_at <0, 0, 0> right x * 2 up y * 1.5 direction z * 3 }")
    assert np.allclose(c.direction, [0, 0, 3]) and np.allclose(c.right, [2, 0, 0])
    assert np.allclose(c.up, [0, 1.5, 0])


def test_camera_angle_is_applied_before_look_at_whatever_the_order():
    a = camera("camera { look_at <1, 0, 1> angle 90 right x * image_width / image_height }",
               width=200, height=100)
    b = camera("camera { right x * image_width / image_height angle 90 look_at <1, 0, 1> }",
               width=200, height=100)
    for v in ("direction", "up", "right"):
        assert np.allclose(getattr(a, v), getattr(b, v))
    assert np.linalg.norm(a.direction) == pytest.approx(0.5 * 2 / np.tan(np.radians(45)))
    assert np.allclose(a.direction / np.linalg.norm(a.direction), np.array([1, 0, 1]) / np.sqrt(2))


def test_camera_sky_and_transforms():
    c = camera("camera { location <0, 0, -1> sky x look_at 0 translate <0, 0, -1> }")
    assert np.allclose(c.location, [0, 0, -2])
    assert np.allclose(c.up / np.linalg.norm(c.up), [1, 0, 0])
    # left-handed: right = sky x direction, scaled to |right|
    assert np.allclose(c.right, 1.33 * np.cross([1, 0, 0], [0, 0, 1]))


def test_declared_camera():
    c = camera("#declare C = camera { location <0, 0, -3> look_at 0 }\ncamera { C translate y }")
    assert np.allclose(c.location, [0, 1, -3])


def test_a_top_level_union_of_no_shadow_members_casts_no_shadow(tmp_path):
    """POV-Ray's union ignores its members' no_shadow for shadow rays, but a top-level union
    whose members all have it gets it (incdemo/woods/woods1.pov: 75.8% -> 99.8%)."""
    scene = tmp_path / "u.pov"
    scene.write_text("""#declare Thing = box { -1, 1 no_shadow }
        union { object { Thing } sphere { 0, 1 no_shadow } }
        union { object { Thing } sphere { 0, 1 } }""")
    quiet, casting = load_scene(str(scene)).objects
    assert quiet.no_shadow and not casting.no_shadow


@pytest.mark.parametrize("shape", [
    "julia_fractal { <0.02, -0.02, 0.8, 0> max_iteration 6",
    "isosurface { function { x*x + y*y + z*z - 1 } contained_by { box { -2, 2 } }",
    "height_field { function 8, 8 { x }",
    "blob { threshold 0.5 sphere { 0, 1, 1 }",
    "mesh { triangle { 0, x, y }",
])
def test_an_interior_before_the_texture_stays_the_objects(shape):
    """A shape whose own items sit among its modifiers keeps an interior written before its texture
    (scene 150; objects/fractal2's glass julia fractals lost theirs), and a second texture layers."""
    (o,) = objects(shape + " interior { ior 1.5 } texture { pigment { rgbf <1, 1, 1, 0.9> } }"
                           " scale 2 }")
    assert o.texture.interior is not None and o.texture.interior.ior == 1.5
    (two,) = objects(shape + " texture { pigment { rgb x } } texture { pigment { rgbt <0, 1, 0, 0.5> } } }")
    assert type(two.texture).__name__ == "Layered"
