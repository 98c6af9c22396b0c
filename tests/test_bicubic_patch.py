"""bicubic_patch (tracer/shapes/bicubic_patch.py): POV-Ray's subdivision, its normals, its reading.

The pieces' corners are checked against the Bezier surface written here (Bernstein sums), the
normals against finite differences of it; the counts of pieces follow from u_steps, v_steps and
flatness as bezier.cpp cuts; the scene and the teapot are compared with POV-Ray.
"""
from math import comb
from pathlib import Path

import numpy as np
import pytest

from compare.metrics import difference_metrics
from sdl import load_scene
from sdl.errors import SceneError
from tracer.shapes import BicubicPatch
from tracer.shapes.bicubic_patch import patch_normals, pieces, triangles
from tracer.transform import Transform

RNG = np.random.default_rng(16)
SCENE = Path(__file__).resolve().parent.parent / "scenes" / "66_bicubic_patch.pov"
TEAPOT = Path("/usr/share/povray-3.7/scenes/advanced/teapot/teapot.pov")
SADDLE = np.array([[[0, 0, 2], [1, 0, 0], [2, 0, 0], [3, 0, -2]], [[0, 1, 0], [1, 1, 0], [2, 1, 0], [3, 1, 0]],
                   [[0, 2, 0], [1, 2, 0], [2, 2, 0], [3, 2, 0]], [[0, 3, 2], [1, 3, 0], [2, 3, 0], [3, 3, -2]]], float)


def _surface(points, u, v):
    """The Bezier surface at (u, v) (the oracle): sum of B_i(u) B_j(v) P_ij."""
    bu = np.array([comb(3, i) * u ** i * (1 - u) ** (3 - i) for i in range(4)])
    bv = np.array([comb(3, j) * v ** j * (1 - v) ** (3 - j) for j in range(4)])
    return np.einsum("i...,j...,ijk->...k", bu, bv, points)


def test_pieces_are_counted_as_the_steps_cut_them():
    """With no flatness, a piece is halved across u and v until each depth reaches its steps."""
    for u_steps, v_steps in ((0, 0), (2, 2), (3, 5), (4, 1)):
        corners, bounds = pieces(SADDLE, u_steps, v_steps, 0.0)
        assert len(corners) == 2 ** (u_steps + v_steps)
        widths = bounds[:, 1] - bounds[:, 0], bounds[:, 3] - bounds[:, 2]
        assert np.allclose(widths[0], 0.5 ** u_steps) and np.allclose(widths[1], 0.5 ** v_steps)


def test_a_flat_patch_is_one_piece_and_flatness_stops_the_cutting():
    flat = SADDLE.copy()
    flat[..., 2] = 0.0
    assert len(pieces(flat, 6, 6, 1e-6)[0]) == 1
    coarse, fine = len(pieces(SADDLE, 8, 8, 0.5)[0]), len(pieces(SADDLE, 8, 8, 0.01)[0])
    assert 1 < coarse < fine < 4 ** 8


def test_the_pieces_corners_lie_on_the_surface_at_their_parameters():
    points = RNG.normal(size=(4, 4, 3))
    corners, bounds = pieces(points, 3, 2, 0.0)
    u0, u1, v0, v1 = bounds.T
    for (a, b), u, v in (((0, 0), u0, v0), ((0, 3), u0, v1), ((3, 3), u1, v1), ((3, 0), u1, v0)):
        assert np.allclose(corners[:, a, b], _surface(points, u, v), atol=1e-12)


def test_the_normals_are_the_cross_product_of_the_tangents():
    points = RNG.normal(size=(4, 4, 3))
    u, v = RNG.uniform(0.05, 0.95, (2, 50))
    h = 1e-6
    du = (_surface(points, u + h, v) - _surface(points, u - h, v)) / (2 * h)
    dv = (_surface(points, u, v + h) - _surface(points, u, v - h)) / (2 * h)
    want = np.cross(du, dv)
    want /= np.linalg.norm(want, axis=1)[:, None]
    assert np.allclose(patch_normals(points, u, v), want, atol=1e-6)
    collapsed = np.zeros((4, 4, 3))            # no tangents: POV-Ray's <1, 0, 0>
    assert np.array_equal(patch_normals(collapsed, [0.5], [0.5]), [[1.0, 0.0, 0.0]])


def test_a_moved_patch_is_cut_where_its_points_land():
    """POV-Ray moves the control points, so flatness is measured after a scale."""
    squash = Transform.scale((1.0, 1.0, 0.05))
    moved = BicubicPatch(SADDLE, u_steps=6, v_steps=6, flatness=0.05).transformed(squash)
    direct = BicubicPatch(squash.point(SADDLE.reshape(-1, 3)), u_steps=6, v_steps=6, flatness=0.05)
    unmoved = BicubicPatch(SADDLE, u_steps=6, v_steps=6, flatness=0.05)
    assert moved.count == direct.count < unmoved.count
    assert np.array_equal(moved.vertices, direct.vertices) and moved.transform.is_identity


def test_rays_hit_the_nearest_triangle_and_no_inside():
    tri, _ = triangles(SADDLE, 4, 4, 0.0)
    shape = BicubicPatch(SADDLE, u_steps=4, v_steps=4)
    centre = tri.mean(axis=1)[::7]
    o = centre + np.array([0.3, -0.2, -6.0])
    hit = shape.hit(o, centre - o, 1e-6, 1e7)
    assert hit.found.all() and (hit.t <= 1.0 + 1e-9).all()
    t, start, _ = shape.crossings(o, centre - o)
    assert not start.any()


def _load(tmp_path, text):
    path = tmp_path / "scene.pov"
    path.write_text("camera { location <0, 0, -5> look_at 0 }\n" + text)
    return load_scene(str(path), width=32, height=24)


POINTS15 = " ".join(f"<{i % 4}, {i // 4}, 0>" for i in range(15))


@pytest.mark.parametrize("text, message, place", [
    (f"bicubic_patch {{ type 1 {POINTS15} }}", "needs 16 control points, 15 are given", "scene.pov:2:"),
    (f"bicubic_patch {{ u_steps 2 {POINTS15} <3, 3, 0> }}", "Undefined bicubic patch type", "scene.pov:2:1"),
    (f"bicubic_patch {{ 1 2 2 {POINTS15} <3, 3, 0> }}", "old form of bicubic_patch", "scene.pov:2:"),
])
def test_bad_patches_are_reported_at_their_place(tmp_path, text, message, place):
    with pytest.raises(SceneError) as e:
        _load(tmp_path, text)
    assert message in str(e.value) and place in str(e.value)


def test_the_settings_are_read_with_or_without_commas(tmp_path):
    points = ", ".join(f"<{i % 4}, {i // 4}, {(i * 7) % 3}>" for i in range(16))
    scene = _load(tmp_path, f"bicubic_patch {{ type 0 flatness 0.1 u_steps 3 v_steps 2, {points} scale 2 }}")
    (patch,) = scene.objects
    assert isinstance(patch, BicubicPatch) and (patch.u_steps, patch.v_steps, patch.flat) == (3, 2, 0.1)
    assert np.allclose(patch.points[3, 3], [6, 6, 0])


def test_scene_matches_povray_at_320x240(render_both):
    reference, ours = render_both(SCENE, 320, 240)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
    assert reference.std() > 10


@pytest.mark.skipif(not TEAPOT.exists(), reason="POV-Ray's distribution scenes are not installed")
def test_the_teapot_matches_povray(render_both):
    reference, ours = render_both(TEAPOT, 80, 60)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
