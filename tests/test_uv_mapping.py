"""uv_mapping: each shape's uv against POV-Ray's formulas (tests/oracles/uv.py), how the SDL
builds uv-mapped pigments, normals and textures, what is refused; images against POV-Ray
(scenes/88_uv_mapping.pov in tests/test_scenes.py, and the cases below)."""
import numpy as np
import pytest

from sdl import SceneError, parse_text
from tracer.paths import supports
from tracer.prepared_scene import PreparedScene
from tracer.uv_coords import box_uv, default_uv, lathe_uv, patch_uv, sor_uv, sphere_uv, torus_uv, triangle_uv
from tracer.uv_mapping import UVMappedNormal, UVMappedPigment

from tests.oracles import uv as oracle
from compare.metrics import difference_metrics

RNG = np.random.default_rng(17)
CAMERA = "camera { location <0, 0, -5> look_at 0 }\nlight_source { <0, 5, -5> rgb 1 }\n"


def test_sphere_uv_is_povrays_longitude_and_latitude():
    p = RNG.normal(size=(200, 3)) * RNG.uniform(0.2, 3, size=(200, 1))
    expected = np.array([oracle.sphere(q) for q in p])
    np.testing.assert_allclose(sphere_uv(p), expected, atol=1e-12)
    # the seams and poles as POV-Ray sets them
    np.testing.assert_allclose(sphere_uv(np.array([[1.0, 0, 0], [-1, 0, 0], [0, 0, 1], [0, 0, -1], [0, 2, 0]])),
                               [[0, 0.5], [0.5, 0.5], [0.25, 0.5], [0.75, 0.5], [0, 1]], atol=1e-12)


@pytest.mark.parametrize("side, axis, value", [("x0", 0, 0), ("x1", 0, 1), ("y0", 1, 0), ("y1", 1, 1),
                                                ("z0", 2, 0), ("z1", 2, 1)])
def test_box_uv_is_povrays_cube_map_by_face(side, axis, value):
    lo, hi = np.array([-1.0, -0.5, 0.2]), np.array([2.0, 1.5, 0.7])
    p = lo + RNG.uniform(0.02, 0.98, size=(50, 3)) * (hi - lo)
    p[:, axis] = (lo if value == 0 else hi)[axis]
    expected = np.array([oracle.box(q, lo, hi, side) for q in p])
    np.testing.assert_allclose(box_uv(p, lo, hi), expected, atol=1e-12)


def test_torus_uv_goes_around_y_and_around_the_tube():
    angle, around = RNG.uniform(0, 2 * np.pi, 100), RNG.uniform(0, 2 * np.pi, 100)
    major, minor = 1.5, 0.4
    r = major + minor * np.cos(around)
    p = np.column_stack([r * np.cos(angle), minor * np.sin(around), r * np.sin(angle)])
    np.testing.assert_allclose(torus_uv(p, major), [oracle.torus(q, major) for q in p], atol=1e-12)


def test_triangle_uv_weighs_the_corners_uv_by_the_points_barycentric_weights():
    corners = RNG.normal(size=(40, 3, 3))
    uv = RNG.uniform(-1, 2, size=(40, 3, 2))
    w = RNG.dirichlet((1, 1, 1), size=40)
    p = np.einsum("nk,nki->ni", w, corners)
    expected = [oracle.triangle(q, *c, *t) for q, c, t in zip(p, corners, uv)]
    np.testing.assert_allclose(triangle_uv(p, corners, uv), expected, atol=1e-9)
    np.testing.assert_allclose(triangle_uv(corners[:, 1], corners, uv), uv[:, 1], atol=1e-9)


def test_sor_and_lathe_v_runs_up_the_segments_and_across_base_and_cap():
    p = np.array([[0.5, 1.5, 0.0], [0.0, 0.0, 0.25], [0.0, 3.0, -0.5], [0.7, 2.9, 0.0]])
    # segments 0..1 and 1..3: the first point half way up the second; the base radius 0.5, the cap's 1
    uv = sor_uv(p, np.array([3, 0, 1, 3]), [(0, 1), (1, 3)], 0.25, 1.0)
    np.testing.assert_allclose(uv[:, 1], [(0.25 + 1) / 2, 0.25 / 0.5 - 1, 2 - 0.5, (0.95 + 1) / 2])
    np.testing.assert_allclose(uv[:, 0], [0, 0.25, 0.75, 0])
    np.testing.assert_allclose(lathe_uv(p[:2], np.array([1, 2]), np.array([0.5, 0.9]), 3)[:, 1], [0.5, 2.9 / 3])


def test_a_patchs_parameters_go_across_its_uv_vectors_as_povray_takes_them():
    corners = ((0, 0), (2, 0), (2, 1), (0, 1.5))
    # POV-Ray's Compute_Texture_UV of (v, u): v runs from the first corner to the second
    np.testing.assert_allclose(patch_uv(np.array([[0.0, 0.0], [0.0, 1.0], [1.0, 0.0], [1.0, 1.0], [0.5, 0.5]]),
                                        corners), [[0, 0], [2, 0], [0, 1.5], [2, 1], [1, 0.625]])
    np.testing.assert_allclose(patch_uv(np.array([[0.25, 0.75]])), [[0.75, 0.25]])


def test_shapes_without_uv_of_their_own_take_the_world_x_and_y():
    np.testing.assert_array_equal(default_uv(np.array([[1.0, 2, 3], [-4, 5, 6]])), [[1, 2], [-4, 5]])


def test_the_uv_pigment_takes_all_the_modifiers_and_ignores_the_objects_transforms():
    scene = parse_text(CAMERA + "sphere { 0, 1 pigment { uv_mapping checker rgb 1 rgb 0 scale 0.25 } "
                       "scale 2 translate x }")
    pigment = scene.objects[0].texture.pigment
    assert isinstance(pigment, UVMappedPigment)
    np.testing.assert_allclose(pigment.inner.transform.matrix[:3, :3], np.eye(3) * 0.25)
    assert pigment.transformed is not None and pigment.transformed(object()) is pigment
    assert not supports(PreparedScene(scene))       # the numpy path finds the uv


def test_texture_and_object_uv_mapping_wrap_pigment_and_normal():
    scene = parse_text(CAMERA + "sphere { 0, 1 texture { uv_mapping pigment { bozo } normal { bumps 1 } scale 2 } }\n"
                       "sphere { 0, 1 uv_mapping pigment { bozo } normal { bumps 1 } rotate y * 30 }")
    framed, flagged = (o.texture for o in scene.objects)
    assert isinstance(framed.pigment, UVMappedPigment) and isinstance(framed.normal, UVMappedNormal)
    assert framed.normal.framed and not flagged.normal.framed
    np.testing.assert_allclose(framed.pigment.inner.transform.matrix[:3, :3], np.eye(3) * 2)
    np.testing.assert_allclose(flagged.pigment.inner.transform.matrix, np.eye(4))


def test_a_pigment_map_entry_may_be_uv_mapped():
    scene = parse_text(CAMERA + "sphere { 0, 1 pigment { gradient x pigment_map { [0 uv_mapping checker scale 0.1] "
                       "[1 rgb 1] } } }")
    entries = scene.objects[0].texture.pigment.color_map.pigments
    assert isinstance(entries[0], UVMappedPigment) and not isinstance(entries[1], UVMappedPigment)


def test_an_interior_texture_may_be_uv_mapped():
    scene = parse_text(CAMERA + "sphere { 0, 1 pigment { rgb 1 } interior_texture { uv_mapping pigment { bozo } } }")
    assert isinstance(scene.objects[0].interior_texture.pigment, UVMappedPigment)


@pytest.mark.parametrize("body, message", [
    ("sphere { 0, 1 pigment { rgb 1 } uv_mapping }", "t.pov:4:33: uv_mapping must be specified before texture."),
    ("sky_sphere { pigment { uv_mapping checker } }",
     "The 'uv_mapping' pattern cannot be used as part of a pigment function!"),
    ("difference { sphere { 0, 1 } isosurface { function { x * x + y * y + z * z - 0.25 } } "
     "uv_mapping pigment { bozo } }", "uv_mapping on difference with a isosurface in it is not supported yet"),
])
def test_what_povc_has_no_uv_for_is_refused_by_name(body, message):
    with pytest.raises(SceneError, match=message):
        parse_text(CAMERA + "\n" + body, "t.pov")


def test_normals_in_a_uv_mapped_map_turn_by_the_transforms_povray_turns_them_by():
    """The entries' normals: through the map's own transforms to uv space, then by the transforms after
    a texture { uv_mapping } (scenes/127_uv_map_normals.pov against POV-Ray); under an object's
    uv_mapping flag uv space is world space."""
    entries = "texture_map { [0 pigment { rgb 0 } normal { bumps }] [1 pigment { rgb 1 }] } scale 2 }"
    scene = parse_text(CAMERA + "sphere { 0, 1 texture { uv_mapping bozo " + entries + " rotate 90 * z }\n"
                       "sphere { 0, 1 uv_mapping texture { bozo " + entries + " rotate 90 * z }")
    ps = PreparedScene(scene)
    bumps = [tid for tid, t in enumerate(ps.table.textures) if t.normal is not None]
    assert len(bumps) == 2
    turned, plain = (ps.normal_frames[tid].matrix[:3, :3] for tid in bumps)
    # the map's scale 2, then the object's rotate (only where the texture is the uv wrapper)
    np.testing.assert_allclose(turned @ [1, 0, 0], [0, 2, 0], atol=1e-12)
    np.testing.assert_allclose(plain @ [1, 0, 0], [2, 0, 0], atol=1e-12)


def test_a_pigment_function_of_a_uv_pigment_is_refused_as_povray_does():
    with pytest.raises(SceneError, match="'uv_mapping' pattern cannot be used as part of a pigment function"):
        parse_text(CAMERA + "#declare F = function { pigment { uv_mapping checker } }\n"
                   "#declare V = F(0, 0, 0).red;", "t.pov")


PLACED_TWICE = CAMERA + """
#declare M = mesh2 {
  vertex_vectors { 4, <-1, -1, 0>, <1, -1, 0>, <1, 1, 0>, <-1, 1, 0> }
  uv_vectors { 4, <0, 0>, <1, 0>, <1, 1>, <0, 1> }
  face_indices { 2, <0, 1, 2>, <0, 2, 3> }
}
object { M uv_mapping texture { pigment { checker rgb <1, 0.2, 0> rgb 1 scale 0.2 } normal { uv_mapping bumps 1 scale 0.05 } }
         rotate y * 30 translate -1.2 * x }
object { M texture { uv_mapping pigment { checker rgb <0, 0.2, 1> rgb 1 scale 0.25 } normal { bumps 1 scale 0.05 } }
         rotate y * -30 scale 0.8 translate 1.2 * x }
torus { 1, 0.3 pigment { uv_mapping checker rgbf <0, 1, 0, 0.7> rgb 0 scale <0.05, 0.25, 1> }
        rotate x * -70 translate <0, -1, -1.5> }
"""


def test_a_mesh_placed_twice_and_uv_normals_match_povray(render_both, tmp_path):
    """A declared mesh2 placed twice (each hit found in its placement), the object's flag and a
    texture's uv_mapping on it with normals, and a filtering torus's uv checker in its shadow."""
    path = tmp_path / "uv_placed_twice.pov"
    path.write_text(PLACED_TWICE)
    reference, ours = render_both(path, 320, 240)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
    assert reference.std() > 10


REVOLVED = CAMERA + """
sor { 7, <0, 0>, <0.8, 0>, <1.0, 0.4>, <0.5, 1.0>, <0.7, 1.6>, <0.6, 2.0>, <0, 2.2>
  pigment { uv_mapping checker rgb <1, 0.2, 0.1> rgb 1 scale <0.0625, 0.1, 1> }
  rotate <-30, 20, 0> translate <-1.2, -1, 0> }
lathe { cubic_spline 6, <0, -0.2>, <0, 0>, <1, 0.5>, <0.4, 1.2>, <0.8, 2>, <1, 2.5>
  texture { uv_mapping pigment { checker rgb <0.1, 0.8, 0.2> rgb 1 scale <0.0625, 0.1, 1> } }
  scale 0.6 rotate x * -30 translate <0, 0.2, 0> }
bicubic_patch { type 1 flatness 0.01 u_steps 3 v_steps 2 uv_vectors <0, 0>, <2, 0>, <2, 1>, <0, 1.5>
  <0, 0, 0>, <1, 1, 0>, <2, -1, 0>, <3, 0, 0>, <0, 1, 1>, <1, 2, 1>, <2, 0, 1>, <3, 1, 1>,
  <0, 0, 2>, <1, 1, 2>, <2, -1, 2>, <3, 0, 2>, <0, 1, 3>, <1, 2, 3>, <2, 0, 3>, <3, 1, 3>
  uv_mapping pigment { checker rgb <1, 0.9, 0.1> rgb 0.2 scale <0.125, 0.25, 1> }
  scale 0.5 rotate <-60, 20, 0> translate <-1.5, 0.5, 0> }
ovus { 1, 0.6 uv_mapping pigment { checker rgb <0.1, 0.2, 1> rgb 1 scale <0.0625, 0.125, 1> }
  rotate <20, 30, 10> translate <1.2, -0.5, 0> }
"""


def test_sor_lathe_patch_and_ovus_uv_match_povray(render_both, tmp_path):
    """A sor's uv on its segments, base and cap, a lathe's by segment and spline parameter, a
    bicubic_patch's through its uv_vectors, and an ovus's (a sphere's about its middle)."""
    path = tmp_path / "uv_revolved.pov"
    path.write_text(REVOLVED)
    reference, ours = render_both(path, 320, 240)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
    assert reference.std() > 10


CSG = CAMERA + """
intersection { sphere { 0, 1 } box { -0.8, 0.8 rotate y * 20 }
  pigment { uv_mapping checker rgb <1, 0.2, 0.1> rgb 1 scale <0.0625, 0.125, 1> } rotate <-20, 30, 0> translate <-2, 0.8, 0> }
difference { box { -0.8, 0.8 } cylinder { -2 * z, 2 * z, 0.4 }
  uv_mapping pigment { checker rgb <0.1, 0.2, 1> rgb 1 scale 0.05 } rotate <20, 30, 0> translate <0, 0.8, 0> }
merge { torus { 0.6, 0.25 } sphere { <0.6, 0, 0>, 0.4 }
  texture { uv_mapping pigment { checker rgb <0.1, 0.8, 0.2> rgb 1 scale <0.05, 0.2, 1> } } rotate x * -50 translate <2, 0.8, 0> }
sphere { 0, 0.8 clipped_by { plane { z, 0.3 } } pigment { uv_mapping checker rgb <1, 1, 0.2> rgb 0.2 scale <0.0625, 0.125, 1> }
  rotate y * -140 translate <0, -1, -1> }
#declare D = difference { box { -0.5, 0.5 } sphere { <0.5, 0.5, -0.5>, 0.4 } rotate y * 10 translate x * 0.1 }
object { D uv_mapping pigment { checker rgb <0.1, 0.2, 1> rgb 1 scale 0.05 } rotate <20, 30, 0> translate <-2, -1, 0> }
object { D uv_mapping pigment { checker rgb <1, 0.2, 0.1> rgb 1 scale 0.05 } rotate <-10, -50, 0> translate <2, -1, 0> }
"""


def test_uv_of_the_shapes_inside_csg_match_povray(render_both, tmp_path):
    """The shape hit inside an intersection, difference, merge and clipped object (which the kernels
    report as one) gives its own uv, a declared difference placed twice too; the cylinder cut out
    of the box the world x and y."""
    path = tmp_path / "uv_csg.pov"
    path.write_text(CSG)
    reference, ours = render_both(path, 320, 240)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
    assert reference.std() > 10


MAP_ENTRIES = """#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1.5, -5> look_at <0, 0.3, 0> angle 50 }
light_source { <-5, 8, -6> rgb 1 }
background { rgb 0.2 }
sphere { <-1.3, 0.6, 0>, 1
  texture { gradient x texture_map { [0.5 uv_mapping pigment { checker rgb <1, 0, 0> rgb 1 scale <0.1, 0.2, 1> }
                                                    finish { phong 0.5 }]
                                     [0.5 pigment { rgb <0, 0.5, 1> }] } scale 2 translate -x } }
torus { 0.8, 0.3 rotate -70 * x translate <1.2, 0.6, 0>
  normal { gradient y normal_map { [0.5 uv_mapping bumps 0.8 scale <0.05, 0.3, 1>] [0.5 uv_mapping wood 1 scale 0.2] } }
  pigment { rgb <0.9, 0.8, 0.4> } }
"""


def test_texture_map_and_normal_map_entries_may_be_uv_mapped():
    scene = parse_text(MAP_ENTRIES)
    sphere, torus = scene.objects
    entries = [texture for _, texture in sphere.texture.entries]
    assert isinstance(entries[0].pigment, UVMappedPigment) and not isinstance(entries[1].pigment, UVMappedPigment)
    normals = [entry for _, entry in torus.texture.normal.normal_map]
    assert all(isinstance(n, UVMappedNormal) for n in normals) and normals[0].uv_inner.kind == "bumps"
    assert PreparedScene(scene).uv is not None         # the hits' uv are found for the entries


def test_uv_mapped_map_entries_match_povray(render_both, tmp_path):
    """A texture_map entry's pigment and a normal_map's entries at <u, v, 0> (each uv entry's normal
    made unit in the map's space, as POV-Ray's Perturb_Normal does)."""
    path = tmp_path / "uv_map_entries.pov"
    path.write_text(MAP_ENTRIES)
    reference, ours = render_both(path, 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
