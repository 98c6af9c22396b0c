"""prism (tracer/shapes/prism.py): POV-Ray's outline reading, crossings and normals.

A square prism is checked against a box crossing for crossing; every spline type and both
sweeps against the prism's own inside test (the crossings must bound the solid: the
midpoint between two crossings is inside exactly when an odd number lie before it), and
the normals against the ray's direction (outward: entering crossings face the ray).
"""
import numpy as np
import pytest

from sdl import load_scene
from sdl.errors import SceneError
from tracer.shapes import Box, Prism
from tracer.shapes.prism import CONIC_SWEEP, close_outline, in_curve, outline_segments
from tracer.shapes.splines import BEZIER, CUBIC, LINEAR, QUADRATIC

RNG = np.random.default_rng(11)
STAR = [(0.2, -1.0), (0.2, 0.2), (1.0, -0.2), (1.0, 0.2), (0.2, 1.0), (-0.2, 1.0), (-1.0, 0.2),
        (-1.0, -0.2), (-0.2, 0.2), (-0.2, -1.0), (0.2, -1.0)]
SQUARE = [(-1, -1), (1, -1), (1, 1), (-1, 1), (-1, -1)]
HOLE = [(-0.4, -0.4), (0.4, -0.4), (0.4, 0.4), (-0.4, 0.4), (-0.4, -0.4)]


def _bezier_square(r):
    """A square of side 2r as four straight Bezier segments."""
    corners = [(-r, -r), (r, -r), (r, r), (-r, r), (-r, -r)]
    out = []
    for a, b in zip(corners, corners[1:]):
        mid = ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2)
        out += [a, mid, mid, b]
    return out


PRISMS = {
    "linear": dict(points=STAR),
    "linear with a hole": dict(points=SQUARE + HOLE),
    "quadratic": dict(points=STAR + [(0.2, 0.2)], spline="quadratic_spline"),
    "cubic": dict(points=[(-0.2, -1.0)] + STAR + [(0.2, 0.2)], spline="cubic_spline"),
    "cubic sturm": dict(points=[(-0.2, -1.0)] + STAR + [(0.2, 0.2)], spline="cubic_spline", sturm=True),
    "bezier with a hole": dict(points=_bezier_square(1.0) + _bezier_square(0.5), spline="bezier_spline"),
    "linear conic": dict(points=STAR, sweep="conic_sweep"),
    "cubic conic": dict(points=[(-0.2, -1.0)] + STAR + [(0.2, 0.2)], spline="cubic_spline",
                        sweep="conic_sweep"),
}


def _rays(n, spread=3.0):
    o = RNG.uniform(-spread, spread, (n, 3))
    target = RNG.uniform(-1.0, 1.0, (n, 3)) * [1.0, 0.6, 1.0] + [0.0, 0.6, 0.0]
    return o, target - o


def test_outlines_are_closed_as_povray_closes_them():
    points, status = close_outline(LINEAR, SQUARE[:-1])
    assert status == "closed by povc" and points[-1] == SQUARE[0]
    assert close_outline(LINEAR, SQUARE + HOLE)[1] == "closed"
    assert close_outline(QUADRATIC, STAR)[1] == "open"              # its loop must come back to point 1
    assert close_outline(QUADRATIC, STAR + [(0.2, 0.2)])[1] == "closed"
    assert close_outline(BEZIER, _bezier_square(1.0))[1] == "closed"
    assert close_outline(BEZIER, _bezier_square(1.0)[:-1] + [(0.0, 0.0)])[1] == "open"


def test_loops_are_cut_into_segments_as_povray_cuts_them():
    # two loops of four sides: the segment from one loop's end to the next's start is skipped
    assert len(outline_segments(LINEAR, SQUARE + HOLE)) == 8
    assert len(outline_segments(QUADRATIC, STAR + [(0.2, 0.2)])) == 10
    assert len(outline_segments(CUBIC, [(-0.2, -1.0)] + STAR + [(0.2, 0.2)])) == 10
    assert len(outline_segments(BEZIER, _bezier_square(1.0))) == 4


def test_a_square_prism_is_a_box():
    prism = Prism(0.0, 1.0, SQUARE)
    box = Box((-1, 0, -1), (1, 1, 1))
    o, d = _rays(400)
    tp, sp, part = prism.crossings(o, d)
    tb, sb, _ = box.crossings(o, d)
    width = min(tp.shape[1], tb.shape[1])
    assert np.array_equal(np.isfinite(tp).sum(1), np.isfinite(tb).sum(1))
    assert np.allclose(np.where(np.isfinite(tb), tb, 0)[:, :width], np.where(np.isfinite(tp), tp, 0)[:, :width])
    assert not sp.any() and not sb.any()
    hit = np.isfinite(tp[:, 0])
    p = o[hit] + tp[hit, :1] * d[hit]
    n = prism.local_normal(p, part[hit, 0])
    expected = np.where(np.abs(p) >= 1 - 1e-9, np.sign(p), 0.0)
    expected[:, 1] = np.where(p[:, 1] > 1 - 1e-9, 1.0, np.where(p[:, 1] < 1e-9, -1.0, 0.0))
    assert np.allclose(n / np.linalg.norm(n, axis=1)[:, None], expected)


def _inside(prism, p):
    """The solid at points p: between the heights and inside the outline (divided by y, conic)."""
    row, c, roots = prism.parameter_row(), np.empty(4), np.empty(4)
    out = []
    for x, y, z in p:
        if not prism.height1 <= y < prism.height2:
            out.append(False)
            continue
        if prism.sweep == CONIC_SWEEP:
            x, z = x / y, z / y
        out.append(bool(in_curve(row, 0, x, z, c, roots)))
    return np.array(out)


@pytest.mark.parametrize("name", sorted(PRISMS))
def test_crossings_bound_the_solid_and_normals_point_out(name):
    prism = Prism(0.3 if "conic" in name else -0.2, 1.0, **PRISMS[name])
    o, d = _rays(300)
    t, start, part = prism.crossings(o, d)
    assert not start.any()
    checked = 0
    for r in range(len(o)):
        ts = t[r][np.isfinite(t[r])]
        assert np.all(np.diff(ts) >= 0)
        if len(ts) < 2:
            continue
        mids = (ts[:-1] + ts[1:]) / 2
        gaps = np.diff(ts) > 1e-6
        inside = _inside(prism, o[r] + mids[:, None] * d[r])
        odd = np.arange(1, len(ts)) % 2 == 1
        assert np.array_equal(inside[gaps], odd[gaps]), (name, r)
        p = o[r] + ts[:, None] * d[r]
        n = prism.local_normal(p, part[r, :len(ts)])
        facing = np.einsum("ij,j->i", n, d[r])
        entering = np.arange(len(ts)) % 2 == 0
        assert np.all((facing < 0)[entering]) and np.all((facing > 0)[~entering]), (name, r)
        checked += 1
    assert checked > 50


def test_open_prism_has_no_caps():
    closed, opened = Prism(0.0, 1.0, SQUARE), Prism(0.0, 1.0, SQUARE, open=True)
    o = np.array([[0.0, 3.0, 0.0], [-3.0, 0.5, 0.1]])
    d = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0]])
    assert np.isfinite(closed.crossings(o, d)[0][0]).sum() == 2
    t = opened.crossings(o, d)[0]
    assert np.isfinite(t[0]).sum() == 0 and np.isfinite(t[1]).sum() == 2


def _scene(tmp_path, body):
    f = tmp_path / "t.pov"
    f.write_text("camera { location <0, 2, -5> look_at 0 }\n" + body + "\n")
    return load_scene(f)


def test_sdl_reads_spline_sweep_points_open_and_sturm(tmp_path, capsys):
    scene = _scene(tmp_path, "prism { cubic_spline conic_sweep 1, 0.2, 13 <-0.2, -1.0>, "
                   + ", ".join(f"<{x}, {z}>" for x, z in STAR) + " <0.2, 0.2> open sturm }")
    prism = scene.objects[0]
    assert (prism.spline, prism.sweep, prism.height1, prism.height2) == (CUBIC, CONIC_SWEEP, 0.2, 1.0)
    assert prism.open and prism.sturm and len(prism.segments) == 10
    _scene(tmp_path, "prism { 0, 1, 3, <0, 0>, <1, 0>, <0, 1> }")
    assert "linear prism not closed" in capsys.readouterr().err


@pytest.mark.parametrize("body, message", [
    ("prism { 0, 1, 5, <0, 0>, <1, 0>, <0, 1>, <0, 0> }", "t.pov:2:19: the prism has 5 points but 4 are given"),
    ("prism { 0, 1, 2, <0, 0>, <1, 0> }", "t.pov:2:15: a prism with linear_spline needs at least 3 points"),
    ("prism { bezier_spline 0, 1, 6, 0, 0, 0, 0, 0, 0 }", "four points per segment"),
    ("difference { prism { 0, 1, 4, <0, 0>, <1, 0>, <0, 1>, <0, 0> open } sphere { 0, 1 } }",
     "an open prism inside difference is not supported yet"),
])
def test_sdl_errors(tmp_path, body, message):
    with pytest.raises(SceneError, match=message):
        _scene(tmp_path, body)
