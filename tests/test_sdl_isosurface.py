"""isosurface { ... } to tracer.shapes.Isosurface, global noise_generator, povc's robust extension."""
import numpy as np
import pytest

from sdl import SceneError, parse_text
from tracer.csg import Difference
from tracer.functions import Apply
from tracer.shapes.isosurface import Isosurface


def iso(src, **kw):
    scene = parse_text(src, "t.pov", **kw)
    objs = [o for o in scene.objects]
    node = objs[-1]
    return node


def test_defaults_are_povrays():
    s = iso("isosurface { function { x*x + y*y + z*z - 1 } }")
    assert isinstance(s, Isosurface)
    assert s.container == "box" and list(s.lo) == [-1, -1, -1] and list(s.hi) == [1, 1, 1]
    assert (s.threshold, s.accuracy, s.max_gradient, s.max_trace) == (0.0, 0.001, 1.1, 1)
    assert not s.open and not s.robust and s.evaluate is None and s.normal_method == "forward"
    assert s.origin == "t.pov:1:1"


def test_keywords_set_the_attributes():
    s = iso("isosurface { function { x } contained_by { sphere { <0, 1, 0>, 2 } }\n"
            "threshold 0.5 accuracy 0.01 max_gradient 4 evaluate 5, 1.2, 0.95 max_trace 3 open\n"
            "pigment { color rgb 1 } translate x }")
    assert s.container == "sphere" and list(s.center) == [0, 1, 0] and s.radius == 2
    assert (s.threshold, s.accuracy, s.max_gradient, s.max_trace) == (0.5, 0.01, 4.0, 3)
    assert s.evaluate == (5.0, 1.2, 0.95) and s.open and s.texture is not None


def test_box_container_and_all_intersections():
    s = iso("isosurface { function { x } contained_by { box { <-1, -2, -3>, <1, 2, 3> } } all_intersections }")
    assert list(s.lo) == [-1, -2, -3] and list(s.hi) == [1, 2, 3] and s.max_trace == 10


def test_function_forms():
    src = "#declare F = function(a, b, c, R) { sqrt(a*a + b*b + c*c) - R }\n"
    s = iso(src + "isosurface { function { F(x, y, z, 1.5) } }")
    assert isinstance(s.function.body, Apply)
    assert float(s.function(np.float64(2), np.float64(0), np.float64(0))) == pytest.approx(0.5)
    g = iso("#declare G = function { x - 0.25 }\nisosurface { G }")
    assert g.function.name == "G"


def test_functions_inc_isosurface_renders_a_hit():
    s = iso('#include "functions.inc"\n'
            "isosurface { function { f_torus(x, y, z, 0.8, 0.3) } contained_by { box { -1.2, 1.2 } } }")
    o, d = np.array([[0.8, 5.0, 0.0]]), np.array([[0.0, -1.0, 0.0]])
    h = s.hit(o, d, 1e-4, np.inf)
    assert 5.0 - h.t[0] == pytest.approx(0.3, abs=2e-3)


def test_isosurface_in_csg_and_declared():
    scene = parse_text("#declare I = isosurface { function { x*x + y*y + z*z - 1 } }\n"
                       "difference { object { I } box { 0, 2 } }")
    assert isinstance(scene.objects[0], Difference)


def test_transforms_apply():
    s = iso("isosurface { function { x } scale 2 translate y }")
    assert np.allclose(s.transform.point(np.array([[1.0, 0, 0]])), [[2, 1, 0]])


def test_noise_generator_setting():
    scene = parse_text("global_settings { noise_generator 1 }")
    assert scene.settings.noise_generator == 1
    with pytest.raises(SceneError, match="noise_generator must be 1, 2 or 3"):
        parse_text("global_settings { noise_generator 4 }")


# ------------------------------------------------------------- povc's extension
ROBUST = "isosurface { function { x } #ifdef (povc) robust normal_method \"central\" #end }"


def test_robust_through_ifdef_povc():
    s = iso(ROBUST)
    assert s.robust and s.normal_method == "central"


def test_ifndef_povc_branch_is_skipped():
    s = iso("isosurface { function { x } #ifndef (povc) max_gradient 5 #end #ifdef (povc) robust #end }")
    assert s.max_gradient == 1.1 and s.robust


def test_load_scene_can_force_robust():
    assert iso("isosurface { function { x } }", robust_isosurfaces=True).robust
    assert not iso("isosurface { function { x } }").robust


def test_robust_is_an_ordinary_identifier_elsewhere():
    from sdl.loader import parse_declarations
    d = parse_declarations("#declare robust = 2; #declare A = robust * 2;")
    assert d["A"] == 4.0


def test_project_scene_27_is_robust_in_povc():
    from pathlib import Path
    import sdl
    scene = sdl.load_scene(Path(__file__).resolve().parent.parent / "scenes" / "27_iso_robust.pov")
    node = [o for o in scene.objects if isinstance(o, Isosurface)][0]
    assert node.robust and node.max_gradient == 1.2


ERRORS = [
    ("isosurface { function { x } normal_method \"sideways\" }",
     't.pov:1:43: normal_method needs one of "forward", "central", "exact"'),
    ("isosurface { function { x } robust \"a\" }", "t.pov:1:36: 'robust' takes no value"),
    ("#declare F = function(a, b) { a }\nisosurface { F }",
     "t.pov:2:14: an isosurface needs a function of (x, y, z), but 'F' takes 2 parameters"),
    ("#declare F = function { internal(79) }\nisosurface { F }", "t.pov:1:34: Function 'internal(79)' does not exist."),
    ("isosurface { function { x } max_trace 0 }", "t.pov:1:39: max_trace must be at least 1"),
    ("isosurface { function { x } contained_by { sphere { 0, -1 } } }",
     "t.pov:1:57: the containing sphere's radius must be positive"),
]


@pytest.mark.parametrize("src, expected", ERRORS)
def test_error_messages(src, expected):
    with pytest.raises(SceneError) as e:
        parse_text(src, "t.pov")
    assert str(e.value) == expected
