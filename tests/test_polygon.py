"""polygon (tracer/shapes/polygon.py): POV-Ray's frame, loops and even-odd inside test.

A tilted polygon with a hole and an island is crossed by random rays; a ray hits it exactly
where an even-odd oracle written here (a half-line count over the loops' edges, in the
plane's own 2-d coordinates) says its crossing point is inside.
"""
import numpy as np
import pytest

from sdl import load_scene
from sdl.errors import SceneError
from tracer.shapes import Polygon
from tracer.shapes.polygon import closed_outline
from tracer.transform import Transform

RNG = np.random.default_rng(8)
OUTER = [(-2, -2), (2, -2), (2, 2), (-2, 2), (-2, -2)]
HOLE = [(-1, -1), (1, -1), (1, 1), (-1, 1), (-1, -1)]
ISLAND = [(-0.4, -0.4), (0.4, -0.4), (0, 0.5), (-0.4, -0.4)]


def _oracle_inside(loops, u, v):
    """Even-odd: the number of edges a half-line from (u, v) towards +u crosses, over every loop."""
    inside = np.zeros(len(u), bool)
    for loop in loops:
        for (x0, y0), (x1, y1) in zip(loop, loop[1:]):
            straddles = (y0 > v) != (y1 > v)
            with np.errstate(divide="ignore", invalid="ignore"):
                x = x0 + (v - y0) * (x1 - x0) / (y1 - y0)
            inside ^= straddles & (x > u)
    return inside


def test_rays_hit_the_polygon_where_the_even_odd_rule_says_it_is():
    frame = Transform.rotate((30, 20, 10)).then(Transform.translate((0.3, 0.1, -0.2)))
    loops = [OUTER, HOLE, ISLAND]
    points = [(x, y, 0.0) for loop in loops for x, y in loop]
    shape = Polygon(points).transformed(frame)
    u, v = RNG.uniform(-2.5, 2.5, (2, 6000))
    target = np.c_[u, v, np.zeros_like(u), np.ones_like(u)] @ frame.matrix.T
    o = RNG.normal(0, 4, (6000, 3))
    d = target[:, :3] - o
    hit = shape.hit(o, d, 1e-6, 1e7)
    want = _oracle_inside(loops, u, v)
    edge = np.min([np.abs(np.abs(u) - 2), np.abs(np.abs(v) - 2), np.abs(np.abs(u) - 1), np.abs(np.abs(v) - 1)],
                  axis=0) < 1e-6
    assert want.sum() > 1000 and (~want).sum() > 1000
    assert np.array_equal(hit.found[~edge], want[~edge])
    assert np.allclose(hit.t[want & ~edge], 1.0, rtol=1e-9)
    n = hit.normal[want] / np.linalg.norm(hit.normal[want], axis=1)[:, None]
    assert np.allclose(np.abs(n @ (frame.matrix[:3, :3] @ [0, 0, 1])), 1.0)


def test_an_open_polygon_is_closed_as_povray_closes_it():
    points, closed_by_povc = closed_outline([(0, 0, 0), (1, 0, 0), (0, 1, 0)])
    assert closed_by_povc and len(points) == 4 and (points[-1] == points[0]).all()
    points, closed_by_povc = closed_outline([(0, 0, 0), (1, 0, 0), (0, 1, 0), (1e-12, 0, 0)])
    assert not closed_by_povc and (points[-1] == 0).all()        # within 1e-10: made the first point


def test_polygon_syntax(tmp_path, capsys):
    path = tmp_path / "p.pov"
    path.write_text("polygon { 4, <0,0>, <1,0>, <0,1>, <0,0> }\npolygon { 3, <0,0,0>, x, y }\n")
    scene = load_scene(str(path), width=8, height=6)
    assert [type(o) for o in scene.objects] == [Polygon, Polygon]
    assert "Polygon not closed. Closing it." in capsys.readouterr().err
    path.write_text("polygon { 2, <0,0>, <1,0> }")
    with pytest.raises(SceneError, match="at least three points"):
        load_scene(str(path), width=8, height=6)
