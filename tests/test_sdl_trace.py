"""trace(), inside(), min_extent()/max_extent() and material { }.

The values of the queries are compared with POV-Ray's own: the same scene is parsed by
POV-Ray in the test run and its #debug lines are read (as tests/conftest.py's
povray_pattern_values does for patterns).
"""
import subprocess

import numpy as np
import pytest

from sdl import SceneError, parse_text
from sdl.loader import parse_declarations as declared

# (name, object, whether min_extent/max_extent are POV-Ray's): the objects whose extents
# povc does not report as POV-Ray does are still traced and tested for inside
QUERIED = [
    ("sphere", "sphere { <0.2, 0, 0.1>, 1 scale <1, 1.5, 1> rotate <20, 30, 0> }", True),
    ("box", "box { <-1, -1, -1>, <1, 0.5, 1> rotate y * 20 }", True),
    ("cylinder", "cylinder { <-1, -0.5, 0>, <1, 1, 0.3>, 0.6 }", False),
    ("cone", "cone { <0, -1, 0>, 1, <0.3, 1, 0>, 0.2 }", False),
    ("torus", "torus { 1, 0.4 rotate x * 30 }", True),
    ("plane", "plane { <0.1, 1, 0>, 0.2 }", True),
    ("difference", "difference { box { -1, 1 } sphere { <0, 1, 0>, 0.8 } }", True),
    ("intersection", "intersection { box { -1, 1 } cylinder { -2 * x, 2 * x, 0.7 } }", True),
    ("halfspace", "intersection { sphere { 0, 1.2 } plane { y, 0.4 } }", True),
    ("halfspace2", "intersection { box { -1, 1 } plane { -x, 0.2 rotate y * 180 translate x * 0.3 } }", True),
    ("union", "union { sphere { 0, 0.5 } box { <0.5, -1, -1>, <1.5, 0.2, 1> } }", True),
    ("unionplane", "union { sphere { 0, 0.5 } plane { y, -1 } }", True),
    ("merge", "merge { sphere { 0, 0.7 } sphere { x, 0.7 } }", True),
    ("inverse", "sphere { 0, 1 inverse scale 2 }", True),
    ("superellipsoid", "superellipsoid { <0.5, 0.5> scale 1.2 }", True),
    ("clipped", "sphere { 0, 1 clipped_by { plane { y, 0.3 } } }", True),
    ("object", "object { difference { sphere { 0, 1.1 } sphere { <0, 1, -1>, 0.9 } } translate x * 0.1 }", True),
    ("missed", "sphere { <5, 0, 0>, 0.5 }", True),
    ("inverse_union", "union { sphere { 0, 0.8 } box { <0.5, -1, -1>, <1.5, 0.2, 1> } inverse }", False),
    ("nested_difference", "difference { box { -1.5, 1.5 } difference { sphere { 0, 4 } box { -0.5, 0.5 } } }", True),
    ("start_inside", "sphere { <0.3, 4, -3.3>, 0.5 }", True),
    ("solid_mesh", "mesh { triangle { <-2, -1, -2>, <2, -1, -2>, <0, -1, 2> } triangle { <-2, -1, -2>, <2, -1, -2>, <0, 2, 0> } "
     "triangle { <2, -1, -2>, <0, -1, 2>, <0, 2, 0> } triangle { <0, -1, 2>, <-2, -1, -2>, <0, 2, 0> } inside_vector y }", True),
    ("solid_isosurface", "isosurface { function { x * x + y * y + z * z - 1 } contained_by { box { -2, 2 } } }", True),
    ("solid_blob", "blob { threshold 0.5 sphere { 0, 1, 1 } sphere { <0.5, 0.3, 0>, 1, 1 } }", True),
    ("solid_lathe", "lathe { linear_spline 3, <0, -1>, <1.2, 0.3>, <0.2, 1> }", True),
    ("solid_sor", "sor { 4, <0, -1>, <1, -0.8>, <0.6, 0.5>, <0.2, 1.5> }", True),
    ("solid_prism", "prism { linear_sweep linear_spline -1, 0.5, 4, <-1, -1>, <1.5, -1>, <0.5, 1>, <-1, -1> }", True),
    ("solid_text", 'text { ttf "timrom.ttf" "W" 0.5, 0 scale 3 translate <-1, -1, -0.2> }', True),
    ("inverse_in_difference", "difference { sphere { 0, 1.1 } sphere { <0, 1, -1>, 0.9 inverse } }", True),
]

# more shapes whose boxes are POV-Ray's (povc's disc and polygon boxes are not: POV-Ray gives them a
# thickness of 0.002, and povc's polygon box is padded; a tilted cylinder's or cone's box is turned
# about its axis otherwise than POV-Ray's)
EXTENTS = [
    ("cylinder_y", "cylinder { <0, -1, 0>, <0, 1, 0>, 0.5 }"),
    ("cylinder_x", "cylinder { <-1, 0.2, 0>, <2, 0.2, 0>, 0.5 }"),
    ("cone_y", "cone { <0, -1, 0>, 1, <0, 1, 0>, 0.3 }"),
    ("triangle", "triangle { <0, 0, 0>, <1, 0.5, 0>, <0.3, 1, 2> }"),
    ("lathe", "lathe { linear_spline 3, <0, 0>, <1, 1>, <0.5, 2> }"),
    ("sor", "sor { 4, <0, 0>, <1, 0.2>, <0.6, 1>, <0.2, 1.5> }"),
    ("prism", "prism { linear_sweep linear_spline 0, 1, 4, <0, 0>, <1, 0>, <0.5, 1>, <0, 0> }"),
    ("blob", "blob { threshold 0.5 sphere { 0, 1, 1 } sphere { x, 1, 1 } }"),
    ("mesh", "mesh { triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 1> } triangle { <0, 0, 0>, <-1, 0, 0>, <0, 2, 0> } }"),
    ("isosurface", "isosurface { function { x * x + y * y + z * z - 1 } contained_by { box { -2, 2 } } }"),
    ("text", 'text { ttf "timrom.ttf" "Hi" 0.5, 0 }'),
    ("bounded_by", "sphere { 0, 1 bounded_by { box { -0.5, 0.5 } } }"),
    ("clipped_by", "sphere { 0, 1 clipped_by { box { -0.5, 0.5 } } }"),
    ("torus_scaled", "torus { 1, 0.2 scale <1, 2, 1> rotate z * 45 }"),
    ("union_rotated", "union { box { -1, 1 } sphere { 2 * x, 0.5 } rotate y * 45 }"),
    ("difference_rotated", "difference { box { -1, 1 } sphere { x, 0.5 } rotate z * 30 }"),
]

INSIDE_POINTS = ["<0.1, 0.2, 0.05>", "<0.6, -0.3, 0.2>", "<2.5, 0.3, 0>"]


def _probe_scene() -> str:
    """Each object traced, bounded and asked about points, one short #debug line per answer
    (POV-Ray wraps longer console lines)."""
    lines = ["#version 3.7;", "#macro Q(Name, O)", "  #local N = <7, 7, 7>;",
             "  #local P = trace(O, <0.31, 4.1, -3.3>, <-0.05, -1, 0.8>, N);",
             '  #debug concat("T ", Name, " ", vstr(3, P, " ", 0, 5), " ", vstr(3, N, " ", 0, 5), "\\n")',
             '  #debug concat("L ", Name, " ", vstr(3, min_extent(O), " ", 0, 4), "\\n")',
             '  #debug concat("H ", Name, " ", vstr(3, max_extent(O), " ", 0, 4), "\\n")',
             '  #debug concat("I ", Name' + "".join(f', " ", str(inside(O, {p}), 0, 0)' for p in INSIDE_POINTS)
             + ', "\\n")', "#end", "#macro E(Name, O)",
             '  #debug concat("L ", Name, " ", vstr(3, min_extent(O), " ", 0, 4), "\\n")',
             '  #debug concat("H ", Name, " ", vstr(3, max_extent(O), " ", 0, 4), "\\n")', "#end"]
    lines += [f'Q("{name}", {obj})' for name, obj, _ in QUERIED]
    lines += [f'E("{name}", {obj})' for name, obj in EXTENTS]
    lines.append("camera { location -5 look_at 0 }")
    return "\n".join(lines) + "\n"


def _answers(text: str) -> dict:
    """{(kind, name): numbers} from the probe's #debug lines."""
    out = {}
    for line in text.splitlines():
        parts = line.split()
        if len(parts) > 2 and parts[0] in ("T", "L", "H", "I"):
            out[parts[0], parts[1]] = np.array([float(v) for v in parts[2:]])
    return out


@pytest.fixture(scope="module")
def povray_answers(povray, tmp_path_factory):
    folder = tmp_path_factory.mktemp("trace")
    scene = folder / "probe.pov"
    scene.write_text(_probe_scene())
    proc = subprocess.run([povray.exe, "-D", "+W8", "+H8", "-GR", "-GS", f"+O{folder / 'x.png'}", str(scene)],
                          cwd=folder, capture_output=True, text=True, timeout=120)
    answers = _answers(proc.stdout + proc.stderr)
    assert len(answers) == 4 * len(QUERIED) + 2 * len(EXTENTS), proc.stdout + proc.stderr
    return answers


@pytest.fixture(scope="module")
def povc_answers(tmp_path_factory):
    import contextlib
    import io
    stderr = io.StringIO()
    with contextlib.redirect_stderr(stderr):
        parse_text(_probe_scene(), "probe.pov")
    return _answers(stderr.getvalue())


@pytest.mark.parametrize("name", [q[0] for q in QUERIED])
def test_trace_point_and_normal_are_povrays(name, povray_answers, povc_answers):
    """The first hit and its normal (flipped for subtracted and inverse shapes), <0,0,0> on a miss."""
    assert np.allclose(povc_answers["T", name], povray_answers["T", name], atol=2e-5)


@pytest.mark.parametrize("name", [q[0] for q in QUERIED])
def test_inside_is_povrays(name, povray_answers, povc_answers):
    assert np.array_equal(povc_answers["I", name], povray_answers["I", name])


@pytest.mark.parametrize("name", [q[0] for q in QUERIED if q[2]] + [e[0] for e in EXTENTS])
def test_extents_are_povrays(name, povray_answers, povc_answers):
    for corner in ("L", "H"):
        assert np.allclose(povc_answers[corner, name], povray_answers[corner, name], atol=2e-4)


# ------------------------------------------------------------------ unit tests
def test_trace_misses_give_zero_point_and_normal():
    d = declared("#declare S = sphere { 0, 1 }\n#declare N = <1, 2, 3>;\n#declare P = trace(S, <5, 5, 5>, x, N);")
    assert np.allclose(d["P"], 0) and np.allclose(d["N"], 0)


def test_trace_normalises_the_direction_and_sees_transforms():
    d = declared("#declare S = sphere { 0, 1 scale 2 translate <0, 1, 0> }\n#declare N = y;\n"
                 "#declare P = trace(S, <0, 1, -10>, <0, 0, 5>, N);")
    assert np.allclose(d["P"], (0, 1, -2)) and np.allclose(d["N"], (0, 0, -1))


def test_trace_normal_of_a_subtracted_shape_points_out_of_the_solid():
    d = declared("#declare D = difference { box { -2, 2 } sphere { <0, 2, 0>, 1 } }\n#declare N = y;\n"
                 "#declare P = trace(D, <0, 5, 0>, -y, N);")
    assert np.allclose(d["P"], (0, 1, 0)) and np.allclose(d["N"], (0, 1, 0))


def test_trace_without_normal_and_in_a_macro_by_reference():
    d = declared("#declare S = box { -1, 1 }\n#macro Hit(O, N) trace(O, <0, 0, -5>, z, N) #end\n"
                 "#declare M = x;\n#declare P = Hit(S, M);\n#declare Q = trace(S, <3, 0, 0>, -x);")
    assert np.allclose(d["P"], (0, 0, -1)) and np.allclose(d["M"], (0, 0, -1))
    assert np.allclose(d["Q"], (1, 0, 0))


def test_inside_of_solids():
    d = declared("#declare S = sphere { 0, 1 }\n#declare I = sphere { 0, 1 inverse }\n#declare H = plane { y, 0 }\n"
                 "#declare A = inside(S, <0.5, 0, 0>);\n"
                 "#declare B = inside(I, <0.5, 0, 0>);\n#declare C = inside(H, <3, -1, 7>);")
    assert (d["A"], d["B"], d["C"]) == (1.0, 0.0, 1.0)


@pytest.mark.parametrize("src, expected", [
    ("#declare V = 1;\n#declare P = trace(V, 0, y);", "t.pov:2:20: trace() needs an object identifier but found a float"),
    ("#declare P = inside(<1, 2, 3>, 0);", "t.pov:1:22: inside() needs an object identifier but found a vector"),
    ("#declare S = sphere { 0, 1 }\n#declare F = 2;\n#declare P = trace(S, -5 * z, z, F);",
     "t.pov:3:34: trace()'s fourth argument must be a declared vector identifier, not a float 'F'"),
    ("#declare D = disc { 0, y, 1 }\n#if (inside(D, 0)) #end",
     "t.pov:2:13: inside() of an object with a disc is not supported yet"),
    ("#declare T = union { sphere { 0, 1 } triangle { 0, x, y } }\n#if (inside(T, 0)) #end",
     "t.pov:2:13: inside() needs a solid object: a triangle, or a mesh without inside_vector, has no inside"),
    ("#declare P = trace(sphere { 0, 1 }, 0, y);", "t.pov:1:20: expected an expression but found 'sphere'"),
    ("sphere { 0, 1 cutaway_textures pigment { rgb 1 } }",
     "t.pov:1:15: cutaway_textures can only be used with intersection and difference."),
])
def test_bad_queries_are_errors_at_their_place(src, expected):
    with pytest.raises(SceneError) as e:
        parse_text(src, "t.pov")
    assert str(e.value) == expected


# -------------------------------------------------------------------- material
def test_material_gives_texture_and_interior():
    scene = parse_text("#declare M = material { texture { pigment { rgbf <1, 1, 1, 0.9> } } interior { ior 1.5 } }\n"
                       "sphere { 0, 1 material { M } }\nsphere { 0, 1 material { interior { ior 1.2 } "
                       "texture { pigment { rgb x } } } }")
    first, second = scene.objects
    assert first.texture.interior.ior == 1.5 and np.allclose(first.texture.pigment.color[:4], (1, 1, 1, 0.9))
    assert second.texture.interior.ior == 1.2       # the interior before the texture stays the object's


def test_a_declared_materials_transform_moves_its_own_texture_only():
    scene = parse_text("#declare M = material { texture { pigment { checker } } scale 2 }\n"
                       "sphere { 0, 1 texture { pigment { checker } } material { M } }\n"
                       "sphere { 0, 1 texture { pigment { checker } } material { scale 3 } }")
    layered, moved = scene.objects
    top, bottom = layered.texture.plain()
    scale = lambda texture: texture.transform.then(texture.pigment.transform).matrix[0, 0]
    assert (scale(top), scale(bottom)) == (2.0, 1.0)
    assert scale(moved.texture) == 3.0              # an object's own material { transform } moves its texture


def test_material_does_not_move_the_object():
    scene = parse_text("sphere { 0, 1 material { texture { pigment { rgb 1 } } translate 5 * x } }")
    assert np.allclose(scene.objects[0].bounds()[0], (-1, -1, -1))


def test_an_array_of_materials_and_one_of_what_povc_cannot_build_is_refused_by_name():
    d = declared("#declare M = material { texture { pigment { rgb 1 } } }\n#declare A = array[2] { M, M }")
    assert len(d["A"].items) == 2
    with pytest.raises(SceneError, match="'composite' is a POV-Ray keyword povc does not support yet"):
        parse_text("#declare W = composite { sphere { 0, 1 } }\n"
                   "#declare A = array[2] { W, W }")


def test_trace_normal_into_an_array_element():
    # POV-Ray 3.7 prints 0.00,1.00,0.00 for A[1]
    d = declared("#declare S = sphere { 0, 1 }\n#declare A = array[2] { x, x }\n"
                 "#declare P = trace(S, <0, 5, 0>, -y, A[1]);")
    assert list(d["A"].items[0]) == [1.0, 0.0, 0.0] and np.allclose(d["A"].items[1], (0, 1, 0))
