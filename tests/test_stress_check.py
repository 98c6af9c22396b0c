"""``povc check``'s logic (compare.check): warnings found by compiling a scene, not rendering it."""
from __future__ import annotations

import numpy as np
import pytest

from compare import check as C
from compare.options import RenderOptions

HEAD = "#version 3.7;\ncamera { location <0, 2, -6> look_at 0 }\nlight_source { <3, 5, -4> color rgb 1 }\n"


def scene(tmp_path, body, name="s.pov"):
    p = tmp_path / name
    p.write_text(HEAD + body)
    return p


def warnings(tmp_path, body):
    return C.check_scene(scene(tmp_path, body), RenderOptions(width=80, height=60))


def at(path, line, col):
    return f"{path}:{line}:{col}"


def test_clean_scene_has_no_warnings(tmp_path):
    body = ("difference { box { -1, 1 } cylinder { -1.1*z, 1.1*z, 0.5 } }\n"
            "merge { sphere { 0, 1 } sphere { x, 1 } }\n"
            "intersection { box { -1, 1 } sphere { 0, 1.3 } }\n")
    assert warnings(tmp_path, body) == []


def test_coincident_caps_in_difference_name_both_objects(tmp_path):
    p = scene(tmp_path, "difference {\n  box { -1, 1 }\n  cylinder { -z, z, 0.5 }\n}\n")
    found = C.check_scene(p, RenderOptions(width=80, height=60))
    assert len(found) == 1
    w = found[0]
    assert w.location == at(p, 6, 3)                      # the cylinder, the later object
    assert "coincident faces in difference" in w.message
    assert f"box ({at(p, 5, 3)})" in w.message and f"cylinder ({at(p, 6, 3)})" in w.message
    assert "z = -1" in w.message and "z = 1" in w.message
    assert str(w) == f"{w.location}: warning: {w.message}"


def test_two_boxes_sharing_a_face(tmp_path):
    body = "merge { box { <-1, -1, -1>, <0, 1, 1> } box { <0, -0.5, -0.5>, <1, 0.5, 0.5> } }\n"
    found = warnings(tmp_path, body)
    assert len(found) == 1 and "x = 0" in found[0].message and "merge" in found[0].message


def test_faces_that_only_touch_along_an_edge_are_not_coincident(tmp_path):
    body = "merge { box { <-1, -1, -1>, <0, 0, 1> } box { <0, 0, -1>, <1, 1, 1> } }\n"
    # the z = -1 and z = 1 faces are coplanar but meet only along the edge x = y = 0
    assert warnings(tmp_path, body) == []


def test_nearly_coincident_faces_within_the_relative_tolerance(tmp_path):
    near = warnings(tmp_path, "intersection { box { -1, 1 } box { <-2, -2, -1.0000001>, <2, 2, 0> } }\n")
    assert len(near) == 1 and "nearly coincident faces (gap 1e-07)" in near[0].message
    far = warnings(tmp_path, "intersection { box { -1, 1 } box { <-2, -2, -1.001>, <2, 2, 0> } }\n")
    assert far == []


def test_coincidence_survives_transforms_and_nesting(tmp_path):
    body = ("#declare Cut = union { box { <-0.5, -0.5, -2>, <0.5, 0.5, 0> } }\n"
            "difference { box { -1, 1 } object { Cut translate z } rotate <20, 30, 40> translate 1e3 }\n")
    found = warnings(tmp_path, body)
    assert len(found) == 1 and "the plane <" in found[0].message   # z = 1 rotated: a general plane


def test_plane_against_box_face(tmp_path):
    found = warnings(tmp_path, "intersection { box { -1, 1 } plane { y, 1 } }\n")
    assert len(found) == 1 and "y = 1" in found[0].message and "plane" in found[0].message


def test_union_is_not_checked(tmp_path):
    assert warnings(tmp_path, "union { box { -1, 1 } box { -1, <1, 1, 0> } }\n") == []


def test_beyond_the_far_limit_and_below_tolerances(tmp_path):
    p = scene(tmp_path, "sphere { <0, 0, 2e7>, 1 }\nsphere { <1, 0, 0>, 0.00002 }\nsphere { 0, 1 }\n")
    found = C.check_scene(p, RenderOptions(width=80, height=60))
    assert [w.location for w in found] == [at(p, 4, 1), at(p, 5, 1)]
    assert "beyond POV-Ray's 1e+07 limit" in found[0].message and "all of it" in found[0].message
    assert "only 4e-05 across" in found[1].message


def test_degenerate_transforms(tmp_path):
    p = scene(tmp_path, "box { -1, 1 matrix <1, 0, 0,  1, 0.000000001, 0,  0, 0, 1,  0, 0, 0> }\n"
                        "sphere { 0, 1 scale <1000, 0.001, 1> }\n"
                        "sphere { 0, 1 scale <2, 1, 1> rotate 30 }\n")
    found = C.check_scene(p, RenderOptions(width=80, height=60))
    assert [w.location.rsplit(":", 2)[1] for w in found] == ["4", "5"]
    assert all("nearly singular" in w.message for w in found)


def test_isosurface_gradient_above_max_gradient():
    from tracer import Camera, Scene
    from tracer.shapes import Isosurface

    s = Scene(camera=Camera.look_at((0, 0, -5), (0, 0, 0)))
    steep = lambda x, y, z: 20.0 * x + y                      # gradient ~20
    gentle = lambda x, y, z: np.sqrt(x * x + y * y + z * z) - 0.8
    s.add(Isosurface(steep, max_gradient=4, origin="a.pov:3:1"))
    s.add(Isosurface(gentle, max_gradient=1.1, origin="a.pov:9:1"))
    found = C.check_model(s)
    assert [w.location for w in found] == ["a.pov:3:1"]
    assert "gradient reaches 20" in found[0].message and "max_gradient is 4" in found[0].message


def test_warnings_are_sorted_by_location_numerically():
    ws = [C.Warning("b.pov:2:1", "x"), C.Warning("a.pov:10:1", "y"), C.Warning("a.pov:9:5", "z")]
    assert [w.location for w in sorted(ws, key=lambda w: C.location_key(w.location))] == \
        ["a.pov:9:5", "a.pov:10:1", "b.pov:2:1"]


def test_main_check_prints_warnings_and_exits_0(tmp_path, capsys):
    p = scene(tmp_path, "difference { box { -1, 1 } cylinder { -z, z, 0.5 } }\n")
    assert C.main_check([str(p), "+W80", "+H60"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert len(out) == 1 and out[0].startswith(f"{p}:4:") and ": warning: coincident faces" in out[0]


def test_main_check_scene_error_exits_1(tmp_path, capsys):
    p = scene(tmp_path, "box { -1, 1 matrix <1, 1, 0,  0, 0, 0,  0, 0, 1,  0, 0, 0> }\n")
    assert C.main_check([str(p)]) == 1
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"{p}:4:") and "singular" in err


def test_main_check_missing_scene_exits_1(tmp_path, capsys):
    assert C.main_check([str(tmp_path / "nope.pov")]) == 1
    assert C.main_check([]) == 1


@pytest.mark.parametrize("name", ["coincident_difference", "coincident_boxes"])
def test_the_coincident_stress_scenes_are_flagged(name):
    from compare.stress import scene_path

    found = C.check_scene(scene_path(name), RenderOptions(width=80, height=60))
    assert len(found) == 2 and all("coincident faces" in w.message for w in found)


def test_the_isosurface_stress_scene_flags_only_the_discontinuity():
    from compare.stress import scene_path

    path = scene_path("iso_shells_creases")
    found = C.check_scene(path, RenderOptions(width=80, height=60))
    line = next(i for i, t in enumerate(path.read_text().splitlines(), 1) if "select(x" in t) - 1
    assert [w.location.rsplit(":", 2)[1] for w in found] == [str(line)]
    assert "max_gradient is 1.1" in found[0].message
