"""Degenerate sizes POV-Ray parses and renders (radius-0 spheres, ovus and blob components,
matrices with a zero column) and objects nested deeper than Max_Nesting's default."""
from __future__ import annotations

import numpy as np
import pytest

from compare.cli import main
from compare.images import read_image
from compare.metrics import difference_metrics
from sdl import load_scene
from sdl.limits import Limits
from tracer.deep_stack import object_depth

HEADER = ("#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n"
          "camera { location <0, 1.5, -4> look_at <0, 0.3, 0> }\n"
          "light_source { <3, 5, -4> rgb 1 }\n"
          "plane { y, -1 pigment { checker rgb 1 rgb <0.2, 0.3, 0.5> } }\n")

# (case, objects): each must render as POV-Ray renders it
DEGENERATE = [
    ("radius-0 sphere", "sphere { <0.5, 0, 0>, 0 pigment { rgb <1, 0, 0> } }\n"
                        "sphere { <-0.8, 0, 0>, 0.5 pigment { rgb <0, 1, 0> } }"),
    ("bounded by a radius-0 sphere", "sphere { 0, 0.8 bounded_by { sphere { 0, 0 } } pigment { rgb 1 } }\n"
                                     "sphere { <1, 0, 0>, 0.4 pigment { rgb <0, 0, 1> } }"),
    ("difference by a radius-0 sphere", "difference { box { -0.7, 0.7 } sphere { 0, 0 } pigment { rgb <1, 0.5, 0> } }"),
    ("intersection with a radius-0 sphere", "intersection { box { -0.7, 0.7 } sphere { 0, 0 } pigment { rgb 1 } }\n"
                                            "sphere { <1, 0, 0>, 0.4 pigment { rgb <0, 0, 1> } }"),
    ("difference by an inverse radius-0 sphere",
     "difference { box { -0.7, 0.7 } sphere { 0, 0 inverse } pigment { rgb 1 } }\n"
     "sphere { <1, 0, 0>, 0.4 pigment { rgb <0, 0, 1> } }"),
    ("ovus of radii 0", "ovus { 0, 0 pigment { rgb 1 } }\nsphere { <1, 0, 0>, 0.4 pigment { rgb <0, 0, 1> } }"),
    ("blob with a radius-0 component", "blob { threshold 0.5 sphere { 0, 0, 1 } sphere { <0.3, 0, 0>, 0.8, 1 }"
                                       " cylinder { <-1, 0, 0>, <-1, 1, 0>, 0, 1 } pigment { rgb <1, 0.8, 0.2> } }"),
    ("matrix with a zero column", "box { -0.5, 0.5 matrix <1, 0, 0, 0.5, 0, 0, 0, 0, 1, 0, 0, 0> pigment { rgb 1 } }"),
]


def _scene(tmp_path, name, objects):
    path = tmp_path / f"{name.replace(' ', '_')}.pov"
    path.write_text(HEADER + objects + "\n")
    return path


@pytest.mark.parametrize("case, objects", DEGENERATE, ids=[c for c, _ in DEGENERATE])
def test_degenerate_sizes_render_as_povray_renders_them(case, objects, render_both, tmp_path):
    reference, ours = render_both(_scene(tmp_path, case, objects), 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
    assert reference.std() > 10


def test_radius_0_sphere_is_an_empty_solid(tmp_path):
    """Never hit, holding no point: alone it adds nothing, subtracted it cuts nothing."""
    alone = load_scene(_scene(tmp_path, "alone", "sphere { <1, 2, 3>, 0 }"), width=8, height=6)
    node = alone.objects[-1]
    lo, hi = node.bounds()
    assert not list(node.children()) and np.array_equal(lo, [1, 2, 3]) and np.array_equal(hi, [1, 2, 3])
    o, d = np.array([[1.0, 2.0, -5.0]]), np.array([[0.0, 0.0, 1.0]])     # straight through its centre
    assert not node.hit(o, d, 1e-9, np.inf).found[0]
    assert node.intervals(o, d).count == 0


def test_zero_radius_blob_component_and_zero_matrix_column_warn_as_povray(tmp_path, capsys):
    load_scene(_scene(tmp_path, "blob", "blob { sphere { 0, 0, 1 } }"), width=8, height=6)
    load_scene(_scene(tmp_path, "matrix", "box { 0, 1 matrix <0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0> }"), width=8, height=6)
    err = capsys.readouterr().err
    assert "matrix.pov:6:" in err and "warning: Illegal matrix column: Scale by 0.0. Changed to 1.0." in err
    assert "blob.pov" not in err            # POV-Ray says nothing of a radius-0 component


def nested(depth, keyword, inner):
    return f"{keyword} {{ " * depth + inner + " }" * depth


# (keyword, braces deep, the object tree's depth: nested objects of one shape become the shape)
NESTS = [("union", 3000, 3001), ("object", 2000, 1), ("merge", 300, 301)]


@pytest.mark.parametrize("keyword, depth, tree_depth", NESTS)
def test_objects_nested_as_deep_as_a_raised_max_nesting_render(keyword, depth, tree_depth, tmp_path, capsys):
    """Max_Nesting raised past its default lets a scene nest that deep and render (the walks over
    its objects run in a deep-stack thread), the same as the same sphere unnested."""
    sphere = "sphere { 0, 0.8 pigment { rgb <1, 0.4, 0.1> } }"
    deep = _scene(tmp_path, "deep", nested(depth, keyword, sphere))
    flat = _scene(tmp_path, "flat", sphere)
    assert object_depth(load_scene(deep, width=8, height=6, limits=Limits(nesting=depth + 10)).objects) == tree_depth
    for path in (deep, flat):
        code = main(["render", str(path), "+W32", "+H24", f"Max_Nesting={depth + 10}",
                     "-o", str(path.with_suffix(".png"))])
        err = capsys.readouterr().err
        assert code == 0, err
    assert np.array_equal(read_image(deep.with_suffix(".png")), read_image(flat.with_suffix(".png")))


def test_objects_nested_deeper_than_the_renderer_walks_are_refused_at_their_place(tmp_path, capsys):
    """Declared objects placed in one another nest past any brace limit: refused, located, exit 1
    (20,000 levels overflowed the walks' stack: a segmentation fault before)."""
    path = _scene(tmp_path, "chain", "#declare A = sphere { 0, 1 }\n"
                                     "#for (I, 1, 6000) #declare A = union { object { A } } #end\n"
                                     "object { A pigment { rgb 1 } }")
    code = main(["render", str(path), "+W16", "+H12", "-o", str(tmp_path / "chain.png")])
    err = capsys.readouterr().err
    assert code == 1 and "chain.pov:8:" in err and "nests 12002 levels deep" in err and "at most 10000" in err, err


def test_thousands_of_overlapping_objects_keep_the_hierarchy_within_the_walk_stack(tmp_path, capsys):
    """4096 overlapping spheres (a declared union doubled 12 times): the surface area heuristic
    peeled them into a hierarchy deeper than the kernels' walk stack (memory corruption, an abort);
    median splits keep it shallow, and the picture is drawn."""
    from tracer.compiled.layout import HIERARCHY_DEPTH
    from tracer.box_hierarchy import levels as hierarchy_depth
    from tracer.prepared_scene import PreparedScene
    path = _scene(tmp_path, "doubled", "#declare A = sphere { 0, 0.1 }\n"
                                       "#for (I, 1, 12) #declare A = union { object { A } object { A translate 0.001*x } } #end\n"
                                       "object { A pigment { rgb 1 } }")
    ps = PreparedScene(load_scene(path, width=16, height=12))
    flat = ps.flat
    assert hierarchy_depth(flat.node_left, flat.node_right, len(flat.node_left)) < HIERARCHY_DEPTH
    code = main(["render", str(path), "+W16", "+H12", "-o", str(tmp_path / "doubled.png")])
    assert code == 0, capsys.readouterr().err
    assert read_image(tmp_path / "doubled.png").max() > 0.5

