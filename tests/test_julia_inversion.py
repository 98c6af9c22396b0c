"""A julia fractal's inversion as POV-Ray 3.7 keeps it (sdl/compiler/julia_inversion.py): every
transform reaching it clears it, and so does the end of its own block; its box bounds CSG even
subtracted.  The rules on POV-Ray's inside test of the parsed scenes, then a render beside
POV-Ray's (scene 181 is checked by tests/test_suite.py too)."""
from pathlib import Path

import numpy as np

from compare.metrics import difference_metrics
from sdl import load_scene
from tracer.point_csg import inside

ROOT = Path(__file__).resolve().parents[1]
JULIA = "julia_fractal { <-0.083, 0.0, -0.83, -0.025> quaternion sqr max_iteration 6 precision 15 }"
# a point inside the slab and the fractal, one inside the slab and outside the fractal
IN_BOTH, SLAB_ONLY = np.array([[0.0, 0.0, 0.0]]), np.array([[1.0, 0.0, 1.0]])


def _objects(tmp_path, body):
    scene = tmp_path / "j.pov"
    scene.write_text(f"#version 3.7;\ncamera {{ location <0, 0, -5> look_at 0 }}\n#declare J = {JULIA}\n{body}\n")
    return load_scene(str(scene), width=16, height=12).objects


def _holds(node):
    """Whether the object holds the point inside slab and fractal, and the point in the slab only."""
    return bool(inside(node, IN_BOTH)[0]), bool(inside(node, SLAB_ONLY)[0])


SLAB = "box { <-1.2, -0.3, -1.2>, <1.2, 0.3, 1.2> }"


def test_a_difference_carves_the_fractal_until_a_transform_reaches_it(tmp_path):
    carved, moved, inner = _objects(tmp_path, f"difference {{ {SLAB} object {{ J }} }}\n"
                                              f"difference {{ {SLAB} object {{ J }} rotate 0 }}\n"
                                              f"difference {{ {SLAB} object {{ J translate 0 }} }}")
    assert _holds(carved) == (False, True)
    assert _holds(moved) == (True, False)           # POV-Ray: the slab and the fractal intersected
    assert _holds(inner) == (False, True)           # transformed before it was inverted: carved


def test_an_inverse_inside_the_fractal_s_block_is_lost_one_on_a_placement_kept(tmp_path):
    own, placed, placed_moved = _objects(tmp_path, f"intersection {{ {SLAB} {JULIA[:-1]} inverse }} }}\n"
                                                   f"intersection {{ {SLAB} object {{ J inverse }} }}\n"
                                                   f"intersection {{ {SLAB} object {{ J inverse scale 1 }} }}")
    assert _holds(own) == (True, False)
    assert _holds(placed) == (False, True)
    assert _holds(placed_moved) == (True, False)


def test_a_declared_difference_placed_twice_keeps_each_placement_s_own(tmp_path):
    """Transforming one placement clears the inversion of its own copy only."""
    plain, moved = _objects(tmp_path, f"#declare D = difference {{ {SLAB} object {{ J }} }}\n"
                                      "object { D }\nobject { D rotate 0 }")
    assert _holds(plain) == (False, True)
    assert _holds(moved) == (True, False)


def test_a_subtracted_fractal_s_box_bounds_the_difference(tmp_path):
    """POV-Ray's fractal never carries the inverted flag its CSG box reads: a wide slab minus the
    fractal is cut to the fractal's box (radius 1 + |c|, at most 2)."""
    (node,) = _objects(tmp_path, f"difference {{ box {{ <-3, -0.3, -3>, <3, 0.3, 3> }} object {{ J }} }}")
    lo, hi = node.bounds()
    radius = 1 + np.linalg.norm([-0.083, 0.0, -0.83, -0.025])
    assert np.allclose(hi[[0, 2]], radius, atol=1e-4) and np.allclose(lo[[0, 2]], -radius, atol=1e-4)


def test_inverted_and_transformed_julias_render_as_povray(render_both):
    reference, ours = render_both(ROOT / "scenes" / "181_julia_inverse_transformed.pov", 160, 120)
    m = difference_metrics(reference, ours)
    # the fractal's crevices, where the march meets the surface within its precision (as in scenes 103
    # and 161): 99.865% measured at 160x120
    assert m["pct_within_2_255"] >= 99.8, m
