"""sor (tracer/shapes/sor.py): POV-Ray's cubic of the squared radius, crossings, caps, inside.

A sor of constant radius is a closed cylinder; every sor's crossings ahead bound its solid from
the state it reports at the start (POV-Ray's inside test), and its normals point out.
"""
import numpy as np
import pytest

from sdl import load_scene
from sdl.errors import SceneError
from tracer.shapes import Cylinder, Sor
from tracer.shapes.sor import inside

RNG = np.random.default_rng(9)
VASE = [(0, -0.5), (0.6, 0), (1, 0.6), (0.5, 1.6), (0.4, 2), (0.7, 2.6), (0.6, 3), (0.4, 3.4)]
SORS = {"vase": dict(points=VASE), "vase sturm": dict(points=VASE, sturm=True),
        "bulb": dict(points=[(0, -1), (0.2, 0), (1, 0.5), (0.9, 1.2), (0.1, 2), (0, 2.5)])}


def _rays(n, spread=4.0):
    o = RNG.uniform(-spread, spread, (n, 3)) * [1, 1, 1] + [0, 1, 0]
    target = RNG.uniform(-1.0, 1.0, (n, 3)) * [1.0, 1.5, 1.0] + [0.0, 1.2, 0.0]
    return o, target - o


def test_a_sor_of_one_radius_is_a_cylinder():
    sor = Sor([(1, -1), (1, 0), (1, 1), (1, 2)])
    assert sor.segments[0][:4] == (0.0, 0.0, 0.0, 1.0)
    cylinder = Cylinder((0, 0, 0), (0, 1, 0), 1.0)
    o, d = _rays(400)
    ts, start, _ = sor.crossings(o, d)
    every, _, _ = cylinder.crossings(*cylinder.to_local(o, d))
    behind = (every <= 1e-4).sum(1)                 # the cylinder's whole-line crossings behind the start
    tc = np.sort(np.where(every > 1e-4, every, np.inf), axis=1)
    assert np.array_equal(start, behind % 2 == 1)
    assert np.array_equal(np.isfinite(ts).sum(1), np.isfinite(tc).sum(1))
    assert np.allclose(np.where(np.isfinite(tc), tc, 0)[:, :2], np.where(np.isfinite(ts), ts, 0)[:, :2])


@pytest.mark.parametrize("name", sorted(SORS))
def test_crossings_bound_the_solid_and_normals_point_out(name):
    sor = Sor(**SORS[name])
    row = sor.parameter_row()
    o, d = _rays(300)
    t, start, part = sor.crossings(o, d)
    checked = 0
    for r in range(len(o)):
        ts = t[r][np.isfinite(t[r])]
        if len(ts) < 1:
            continue
        edges = np.concatenate([[0.0], ts])
        mids = o[r] + ((edges[:-1] + edges[1:]) / 2)[:, None] * d[r]
        gaps = np.diff(edges) > 1e-6
        got = np.array([inside(row, 0, *p) for p in mids])
        expected = (np.arange(len(ts)) % 2 == 1) ^ bool(start[r])
        assert np.array_equal(got[gaps], expected[gaps]), (name, r)
        n = sor.local_normal(o[r] + ts[:, None] * d[r], part[r, :len(ts)])
        facing = n @ d[r]
        entering = ~expected            # outside before the crossing: it enters
        assert np.all((facing < 0)[entering]) and np.all((facing > 0)[~entering]), (name, r)
        checked += 1
    assert checked > 50


def test_open_sor_has_no_caps():
    points = [(1, -1), (1, 0), (1, 1), (1, 2)]
    o, d = np.array([[0.0, 3.0, 0.0]]), np.array([[0.0, -1.0, 0.0]])
    assert np.isfinite(Sor(points).crossings(o, d)[0]).sum() == 2
    assert np.isfinite(Sor(points, open=True).crossings(o, d)[0]).sum() == 0


def _scene(tmp_path, body):
    f = tmp_path / "t.pov"
    f.write_text("camera { location <0, 2, -5> look_at 0 }\n" + body + "\n")
    return load_scene(f)


def test_sdl_reads_points_open_and_sturm(tmp_path):
    sor = _scene(tmp_path, "sor { 5, <1, -1>, <1, 0>, <1.2, 1>, <0.4, 2>, <0.2, 3> open sturm }").objects[0]
    assert isinstance(sor, Sor) and sor.open and sor.sturm and len(sor.segments) == 2


@pytest.mark.parametrize("body, message", [
    ("sor { 3, <1, 0>, <1, 1>, <1, 2> }", "t.pov:2:7: a surface of revolution needs at least four points"),
    ("sor { 4, <1, 0>, <1, 1>, <1, 0.5>, <1, 2> }", "t.pov:2:27: incorrect point in surface of revolution"),
    ("difference { sor { 4, <1, 0>, <1, 1>, <1, 2>, <1, 3> open } sphere { 0, 1 } }",
     "an open sor inside difference is not supported yet"),
])
def test_sdl_errors(tmp_path, body, message):
    with pytest.raises(SceneError, match=message):
        _scene(tmp_path, body)
