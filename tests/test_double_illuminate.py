"""double_illuminate (tracer/double_illuminate.py): lights behind a surface light it too, by |cos|.

The flag reaches every shape of a flagged CSG or object and only those (each gets a texture id
of its own, a declared object placed with and without the flag a copy); a light behind gives its
diffuse light by |cos|.  The picture: scene
103_shapes_more (tests/test_scenes.py).
"""
import numpy as np

from sdl import parse_text
from tracer.light_reaching import shade
from tracer.prepared_scene import PreparedScene


def test_the_flag_reaches_the_shapes_under_it_only():
    scene = parse_text("""#version 3.7;
#declare Two = union { sphere { 0, 1 } sphere { x, 1 } }
union { object { Two } box { -1, 1 } double_illuminate pigment { rgb 1 } }
object { Two translate 5 * x pigment { rgb x } }
sphere { -3 * x, 1 }
""", "t.pov")
    ps = PreparedScene(scene)
    flagged = {n.texture_id for n in ps.nodes if getattr(n, "lit_both_sides", False)}
    shapes = [n for n in ps.nodes if not n.children()]
    assert len(flagged) == 3                              # the two spheres of Two and the box
    assert all(ps.both_sides[n.texture_id] == (n.texture_id in flagged) for n in shapes if n.texture_id >= 0)
    assert sum(1 for n in shapes if n.texture_id < 0) == 3   # the unflagged copy and the plain sphere inherit
    first, second = scene.objects[0].items[0].target, scene.objects[1].target
    assert first is not second                             # the flagged placement has its own copy


def test_a_light_behind_lights_by_the_absolute_cosine():
    out = {}
    for flag in ("", "double_illuminate"):
        scene = parse_text(f"""#version 3.7;
light_source {{ <0, 3, 4> rgb 1 }}
disc {{ 0, z, 1 pigment {{ rgb <0.5, 0.6, 0.7> }} finish {{ ambient 0 diffuse 0.6 phong 0.5 }} {flag} }}
""", "t.pov")
        ps = PreparedScene(scene)
        tex = np.array([scene.objects[0].texture_id])
        p, n, d = np.zeros((1, 3)), np.array([[0.0, 0.0, -1.0]]), np.array([[0.0, 0.0, 1.0]])
        out[flag] = shade(ps, p, n, d, tex, np.array([[0.5, 0.6, 0.7]]), np.ones(1))[0]
    assert np.allclose(out[""], 0.0)                       # the light is behind the surface
    # its diffuse light by |cos| = 0.8; no phong (the mirrored ray points away from the light)
    assert np.allclose(out["double_illuminate"], 0.6 * 0.8 * np.array([0.5, 0.6, 0.7]))
