"""parametric (tracer/shapes/parametric.py, its search in tracer/compiled/kernels/parametric.py).

The root search is run by the compiled kernels on surfaces whose crossings are known (a plane and a
sphere written in u and v): it must land within its slack of the true surface, miss outside the
(u, v) rectangle and the container, report a crossing behind the origin where POV-Ray does (a
sphere container around the origin), and name the piece it found so that the normal is the
surface's.  The precompute tables must bound their pieces as the search's own bounds do.  A CSG
scene is compared with POV-Ray here; scene 109 is compared by tests/test_scenes.py.
"""
from pathlib import Path

import numpy as np
import pytest

from compare.metrics import difference_metrics
from sdl import load_scene
from sdl.errors import SceneError
from tracer import compiled
from tracer.compiled.kernels import parametric as kernels
from tracer.compiled.layout import PARAMETRIC_RECORD as REC, SCRATCH
from tracer.functions import Function
from tracer.functions.internal import formula
from tracer.parametric_table import _joined, _record, kernel_table, programs
from tracer import noise
from tracer.shapes.base import MORE, PARAMETERS
from tracer.shapes.parametric import Parametric

CSG_SCENE = Path(__file__).resolve().parent / "data" / "parametric_csg.pov"


def _surface(x, y, z, low, high, **kw):
    fns = [Function(("x", "y", "z"), formula(text)) for text in (x, y, z)]
    return Parametric(fns, low, high, table=kernel_table, **kw)


def _table(shape):
    """The shape's record and programs, built without the compiled kernels (no precompute)."""
    code, constants = _joined(programs(shape, 2))
    record = _record(shape, [len(c) for c in code])
    par = np.zeros((1 + -(-len(record) // PARAMETERS), PARAMETERS))
    par[0, MORE] = 1
    par[1:].reshape(-1)[:len(record)] = record
    return par, np.concatenate(code), np.concatenate(constants)


def _search(shape, o, d):
    """The search and normal of one ray, through the compiled kernels' exports for arrays of rays."""
    par, code, constants = _table(shape)
    values, hashes = noise.tables()
    k = compiled.get()
    t, path = np.zeros(1), np.zeros(1, np.int64)
    k.parametric_hits(par, code, constants, values, hashes, np.array([o], np.float64), np.array([d], np.float64),
                      t, path)
    normal = None
    if t[0] < np.inf:
        out = np.zeros((1, 3))
        k.parametric_normals(par, code, constants, values, hashes, path, out)
        normal = tuple(out[0])
    return float(t[0]), int(path[0]), normal, par


# a plane z = 0.25 over u, v in [-0.5, 0.5], inside the default box; a unit sphere in a larger box
PLANE = dict(x="x", y="y", z="0.25", low=(-0.5, -0.5), high=(0.5, 0.5))
SPHERE = dict(x="cos(x)*sin(y)", y="cos(y)", z="sin(x)*sin(y)", low=(0, 0), high=(2 * np.pi, np.pi),
              corner1=(-1.5, -1.5, -1.5), corner2=(1.5, 1.5, 1.5))


@pytest.mark.parametrize("o, d, expected", [
    ((0.2, 0.1, -5.0), (0, 0, 1), 5.25),
    ((-0.3, 0.4, 5.0), (0, 0, -1), 4.75),
    ((0.1, -3.5, -5.0), (0.0, 0.6, 0.8), 5.25 / 0.8),
])
def test_a_plane_is_hit_where_it_lies_with_its_normal(o, d, expected):
    t, path, normal, par = _search(_surface(**PLANE), o, d)
    # the hit is a slab entry of a piece within the accuracy, less the accuracy POV-Ray subtracts
    assert t == pytest.approx(expected, abs=4e-3)
    n = np.array(normal) / np.linalg.norm(normal)
    assert abs(n[2]) == pytest.approx(1.0, abs=1e-9)
    u0, u1, v0, v1 = kernels.path_piece(par, 0, path)
    p = np.array(o) + t * np.array(d)
    assert u0 - 2e-3 <= p[0] <= u1 + 2e-3 and v0 - 2e-3 <= p[1] <= v1 + 2e-3
    assert max(u1 - u0, v1 - v0) < 4e-3


@pytest.mark.parametrize("o", [(0.7, 0.0, -5.0), (0.0, -0.8, -5.0)])
def test_a_plane_is_missed_outside_its_rectangle(o):
    assert np.isinf(_search(_surface(**PLANE), o, (0, 0, 1))[0])


def test_a_plane_beyond_its_container_is_missed():
    shape = _surface(**{**PLANE, "z": "1.5"})
    assert np.isinf(_search(shape, (0.1, 0.1, -5.0), (0, 0, 1))[0])


@pytest.mark.parametrize("x, y", [(0.0, 0.0), (0.6, 0.0), (0.3, -0.5)])
def test_a_sphere_is_hit_at_its_near_side_with_a_radial_normal(x, y):
    t, path, normal, _ = _search(_surface(**SPHERE, max_gradient=2.0), (x, y, -5.0), (0, 0, 1))
    expected = 5.0 - np.sqrt(1.0 - x * x - y * y)
    assert t == pytest.approx(expected, abs=1e-2)
    p = np.array([x, y, -5.0 + t])
    n = np.array(normal) / np.linalg.norm(normal)
    assert abs(np.dot(n, p / np.linalg.norm(p))) > 0.99


def test_a_sphere_container_around_the_origin_reports_the_crossing_behind_it():
    """POV-Ray's sphere container gives a negative entry depth when the ray starts inside it: the
    search then finds the surface behind the origin first, and the ray sees nothing ahead."""
    shape = _surface(**PLANE, container="sphere", center=(0, 0, 0), radius=0.9)
    t_behind = _search(shape, (0.1, 0.1, 0.5), (0, 0, 1))[0]
    assert t_behind == pytest.approx(-0.25, abs=4e-3)
    # with a box container the search starts at the origin and finds nothing ahead
    assert np.isinf(_search(_surface(**PLANE), (0.1, 0.1, 0.5), (0, 0, 1))[0])


def test_precompute_tables_bound_each_piece_as_the_search_does():
    shape = _surface(**SPHERE, precompute=(4, "xz"))
    par, code, constants = _table(shape)
    values, hashes = noise.tables()
    scratch = np.empty(SCRATCH)
    compiled.get().parametric_precompute(par, code, constants, values, hashes)
    record = par[1:].reshape(-1)
    sectors = int(record[REC.SECTORS])
    assert sectors == 16 and record[REC.PRECOMPUTED + 1] == -1
    for axis in (0, 2):
        start = int(record[REC.PRECOMPUTED + axis])
        low, high = record[start:start + sectors], record[start + sectors:start + 2 * sectors]
        for node in range(1, sectors):
            u0, u1, v0, v1 = kernels.path_piece(par, 0, node)
            if node >= sectors // 2:
                assert (low[node], high[node]) == kernels._bounds(par, 0, axis, code, constants, u0, v0, u1, v1,
                                                                  shape.accuracy, shape.max_gradient, scratch,
                                                                  values, hashes)
            else:
                assert low[node] == min(low[2 * node], low[2 * node + 1])
                assert high[node] == max(high[2 * node], high[2 * node + 1])


def test_placements_of_one_surface_share_its_record():
    """The flat table shares overflow rows handed out as the same array: a declared surface placed
    many times keeps one copy of its record and precompute tables."""
    shape = _surface(**PLANE)
    rows = shape.overflow_rows()
    assert rows is shape.overflow_rows() and rows.shape[1] == PARAMETERS
    assert rows.reshape(-1)[REC.ACCURACY] == shape.accuracy


def _load(tmp_path, text):
    path = tmp_path / "scene.pov"
    path.write_text("camera { location <0, 0, -5> look_at 0 }\n" + text)
    return load_scene(str(path), width=32, height=24)


def test_the_parser_reads_povray_items_and_refuses_bad_ones(tmp_path):
    (shape,) = _load(tmp_path, "parametric { function { u } function { v }, function { 0 } <1, 1>, <0, -1>\n"
                               " contained_by { sphere { <0, 1, 0>, 2 } } accuracy 0.01 max_gradient 3"
                               " precompute 10, x, z inverse }").objects
    assert isinstance(shape, Parametric) and shape.container == "sphere" and shape.radius == 2.0
    assert shape.u_range == (0.0, 1.0) and shape.v_range == (-1.0, 1.0)
    assert (shape.accuracy, shape.max_gradient, shape.precompute) == (0.01, 3.0, (10, "xz"))
    assert not shape.inverse
    for text, message in [("precompute 0 x", "Precompute: invalid depth"),
                          ("precompute 5 z, x", "precompute names its axes in the order x, y, z")]:
        with pytest.raises(SceneError) as e:
            _load(tmp_path, f"parametric {{ function {{ u }} function {{ v }} function {{ 0 }} <0, 0>, <1, 1>\n"
                            f" {text} }}")
        assert message in str(e.value) and "scene.pov:" in str(e.value)


def test_csg_keeps_what_povray_keeps(render_both):
    """intersection, difference and merge keep a parametric's crossing by the other members' inside
    (a parametric itself is never inside, inverted or not), clipped_by keeps it inside the clip."""
    reference, ours = render_both(CSG_SCENE, 96, 72)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m


UV_SCENE = Path(__file__).resolve().parent / "data" / "parametric_uv.pov"


def test_uv_mapping_follows_the_surfaces_own_parameters(render_both):
    """POV-Ray's uv on a parametric is the (u, v) its search ended on: a checker in uv on a torus and
    a gradient across a saddle's rectangle (povc: the low corner of the piece the hit's part names)."""
    reference, ours = render_both(UV_SCENE, 96, 72)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
    assert reference.std() > 10
