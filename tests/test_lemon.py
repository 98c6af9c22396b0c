"""lemon (tracer/shapes/lemon.py) against the oracle of its revolved arc (tests/oracles/lemon.py).

No POV-Ray here has the lemon (it came with 3.8), so its crossings, normals and inside test are
checked along random rays against an independent reading of the geometry, alone, transformed,
with sturm and in CSG; the parser's checks and warning are POV-Ray's; the scene under
scenes/extra renders (no NaN) as POV-Ray 3.7 renders its twin built of CSG.
"""
from pathlib import Path

import numpy as np
import pytest

from compare.metrics import difference_metrics
from compare.options import RenderOptions
from compare.povc import encode_uint8, load, trace
from compare.povray import render_reference
from oracles.lemon import LemonOracle
from sdl import load_scene
from sdl.errors import SceneError
from tracer.csg import Difference, Intersection
from tracer.inside import inside
from tracer.shape_inside import own_inside
from tracer.shapes import Box
from tracer.shapes.lemon import Lemon
from tracer.transform import Transform

SCENE = Path(__file__).resolve().parent.parent / "scenes" / "extra" / "lemon.pov"

# (apex, apex radius, base, base radius, inner radius): a plain one, pointed ends, a sphere's
# (raised), a centre below the base, a tilted long one
CASES = [
    ((0, 1, 0), 0.3, (0, -1, 0), 0.5, 1.4),
    ((0, 0, 1), 0.0, (0, 0, -1), 0.0, 1.5),
    ((0, 0, 1), 0.5, (0, 0, 0), 0.1, 0.2),
    ((1, 0, 0), 0.2, (0, 0, 0), 1.2, 2.0),
    ((0.5, 2, -0.3), 0.4, (-0.4, -1, 0.6), 0.25, 3.0),
]


def _rays(lemon: LemonOracle, seed, n=600):
    """Rays from around the lemon towards points near it (some from inside)."""
    rng = np.random.default_rng(seed)
    middle = lemon.base + 0.5 * lemon.length * lemon.axis
    size = max(lemon.length, lemon.widest)
    o = middle + rng.normal(0, 2 * size, (n, 3))
    o[: n // 6] = middle + rng.normal(0, 0.2 * size, (n // 6, 3))
    along = rng.uniform(-0.55, 0.55, (n, 1)) * lemon.length * lemon.axis
    d = middle + along + rng.uniform(-0.8, 0.8, (n, 3)) * lemon.widest - o
    return o, d, size


def _compare(node, oracle, o, d, size):
    """The node's crossings (world space) against the oracle's: the share of rays that agree,
    and the checks on those."""
    iv = node.intervals(o, d)
    want = oracle.crossings(o, d)
    agree = 0
    for k in range(len(o)):
        ts = iv.t[k][np.isfinite(iv.t[k])]
        if len(ts) != len(want[k]):
            continue
        agree += 1
        assert not iv.inside_at_start[k] and len(ts) <= 2       # a lemon is convex: in once, out once
        scale = np.linalg.norm(d[k])
        assert np.allclose(ts, want[k], atol=2e-6 * size / scale), (k, ts, want[k])
        if len(ts):
            p = o[k] + ts[:, None] * d[k]
            normals = iv.normal[k][: len(ts)]
            normals = normals / np.linalg.norm(normals, axis=1)[:, None]
            assert np.all(np.einsum("ij,ij->i", normals, oracle.outward(p)) > 1 - 1e-6), k
    return agree / len(o)


@pytest.mark.parametrize("case", range(len(CASES)))
@pytest.mark.parametrize("sturm", [False, True])
def test_crossings_and_normals_match_the_oracle(case, sturm):
    apex, ra, base, rb, inner = CASES[case]
    node = Lemon(apex, ra, base, rb, inner)
    node.sturm = sturm
    oracle = LemonOracle(apex, ra, base, rb, inner)
    o, d, size = _rays(oracle, 16 + case)
    hits = sum(np.isfinite(t).any() for t in node.intervals(o, d).t)
    assert hits > len(o) // 3
    # a ray the march misses (a chord shorter than its step) may disagree: very few
    assert _compare(node, oracle, o, d, size) > 0.99


def test_a_transformed_lemon_matches_the_oracle_of_its_transformed_ends():
    apex, base = np.array([0.0, 1.0, 0.0]), np.array([0.0, -1.0, 0.0])
    move = Transform.scale(1.5).then(Transform.rotate((30, 0, 40))).then(Transform.translate((1, -0.5, 2)))
    node = Lemon(apex, 0.3, base, 0.5, 1.4)
    node.transformed(move)
    oracle = LemonOracle(move.point(apex), 0.45, move.point(base), 0.75, 2.1)
    o, d, size = _rays(oracle, 5)
    assert _compare(node, oracle, o, d, size) > 0.99


def _points(oracle, seed, n=3000):
    rng = np.random.default_rng(seed)
    middle = oracle.base + 0.5 * oracle.length * oracle.axis
    p = (middle + rng.uniform(-0.6, 0.6, (n, 1)) * oracle.length * oracle.axis
         + rng.uniform(-1.2, 1.2, (n, 3)) * oracle.widest)
    return p[oracle.surface_distance(p) > 1e-6]


@pytest.mark.parametrize("case", [0, 3, 4])
def test_inside_matches_the_oracle_closed_and_open(case):
    apex, ra, base, rb, inner = CASES[case]
    oracle = LemonOracle(apex, ra, base, rb, inner)
    p = _points(oracle, case)
    want = oracle.inside(p)
    assert 0.05 < want.mean() < 0.95
    probe = np.tile([0.3, 0.7, 0.2], (len(p), 1))
    for is_open in (False, True):
        node = Lemon(apex, ra, base, rb, inner, open=is_open)
        assert np.array_equal(inside(node, p, probe, own_inside), want)
    node = Lemon(apex, ra, base, rb, inner)
    node.inverse = True
    assert np.array_equal(inside(node, p, probe, own_inside), ~want)


@pytest.mark.parametrize("is_open", [False, True])
@pytest.mark.parametrize("kind", [Difference, Intersection])
def test_in_csg_every_crossing_bounds_the_solid(kind, is_open):
    """The CSG's interval lists hold exactly the points the oracle's lemon and the box hold (an open
    lemon's solid is the closed one's, as POV-Ray's inside test has it)."""
    apex, ra, base, rb, inner = CASES[0]
    oracle = LemonOracle(apex, ra, base, rb, inner)
    box = Box((-2, 0, -2), (0, 2, 0))
    node = kind([Lemon(apex, ra, base, rb, inner, open=is_open), box])
    o, d, size = _rays(oracle, 9)
    iv = node.intervals(o, d)
    rng = np.random.default_rng(3)
    held_lemon, held_box, held_csg = [], [], []
    for k in range(len(o)):
        t = rng.uniform(-3, 3, 40)
        p = o[k] + t[:, None] * d[k]
        held_csg.append(iv.inside_at_start[k] ^ (np.sum(iv.t[k][None, :] < t[:, None], axis=1) % 2 == 1))
        held_lemon.append(oracle.inside(p))
        held_box.append(np.all((p > box.lo) & (p < box.hi), axis=1) if hasattr(box, "lo")
                        else np.all((p > [-2, 0, -2]) & (p < [0, 2, 0]), axis=1))
    held_lemon, held_box, held_csg = map(np.concatenate, (held_lemon, held_box, held_csg))
    want = held_lemon & ~held_box if kind is Difference else held_lemon & held_box
    assert want.any()
    assert np.mean(held_csg == want) > 0.999


@pytest.mark.parametrize("kind", [Difference, Intersection])
def test_an_open_lemon_in_csg_is_not_hit_on_its_caps(kind):
    """Its caps bound the solid (the ray goes in and out there) but have no surface: what a ray hits
    is the side or the box, never a cap's plane, and the closed lemon's hits off the caps agree."""
    apex, ra, base, rb, inner = CASES[0]
    oracle = LemonOracle(apex, ra, base, rb, inner)
    box = Box((-2, 0, -2), (0, 2, 0))
    o, d, _ = _rays(oracle, 11)
    hit_open = kind([Lemon(apex, ra, base, rb, inner, open=True), box]).hit(o, d, 1e-6, np.inf)
    hit_closed = kind([Lemon(apex, ra, base, rb, inner), box]).hit(o, d, 1e-6, np.inf)
    y_open = (o + hit_open.t[:, None] * d)[:, 1]
    y_closed = (o + hit_closed.t[:, None] * d)[:, 1]
    on_cap = lambda y: np.isclose(np.abs(y), 1.0, atol=1e-7)      # the caps' planes y = -1, 1
    assert on_cap(y_closed[np.isfinite(hit_closed.t)]).any()
    assert not on_cap(y_open[np.isfinite(hit_open.t)]).any()
    same = np.isfinite(hit_closed.t) & ~on_cap(y_closed)
    assert np.allclose(hit_open.t[same], hit_closed.t[same])


def _load(tmp_path, text):
    path = tmp_path / "scene.pov"
    path.write_text("camera { location <0, 0, -5> look_at 0 }\n" + text)
    return load_scene(str(path), width=32, height=24)


def test_parser_reads_the_apex_first_and_raises_a_small_inner_radius_with_povrays_warning(tmp_path, capsys):
    (shape,) = _load(tmp_path, "lemon { <0, 2, 0>, 0.5, <0, 0, 0>, 0.1, 0.2 sturm }").objects
    assert isinstance(shape, Lemon) and shape.sturm and not shape.open
    assert np.isclose(shape.apex_radius * shape.length, 0.5) and np.isclose(shape.base_radius * shape.length, 0.1)
    # the apex end is the lemon's z = 1
    assert np.allclose(shape.transform.point(np.array([[0.0, 0.0, 1.0]])), [[0, 2, 0]])
    err = capsys.readouterr().err
    minimal = np.hypot(0.1, (0.25 + 4 - 0.01) / 4)
    assert "scene.pov:2:1: warning: Inner (last) radius of lemon is too small. " \
           f"Minimal would be {minimal:g}. Value has been adjusted." in err
    (shape,) = _load(tmp_path, "lemon { <0, 2, 0>, 0.5, <0, 0, 0>, 0.1, 3 open }").objects
    assert shape.open and "too small" not in capsys.readouterr().err


@pytest.mark.parametrize("text, message", [
    ("lemon { <0, 1, 0>, -0.5, <0, 0, 0>, 0.1, 2 }", "scene.pov:2:42: All radii must be positive"),
    ("lemon { <0, 1, 0>, 0.5, <0, 1, 0>, 0.1, 2 }", "scene.pov:2:41: Degenerate lemon."),
])
def test_bad_lemons_are_refused_as_povray_refuses_them(tmp_path, text, message):
    with pytest.raises(SceneError) as e:
        _load(tmp_path, text)
    assert message in str(e.value)


def test_the_lemon_scene_matches_povray_rendering_its_twin_built_of_csg(povray):
    """scenes/extra/lemon.pov in povc against lemon_as_csg.pov (each lemon as an intersection of a
    torus, its quartic and a cylinder) in POV-Ray 3.7: the same picture."""
    opts = RenderOptions(width=160, height=120)
    image, _ = trace(load(SCENE, opts), opts)
    assert np.isfinite(image).all()
    ours = encode_uint8(image[..., :3])
    assert ours.std() > 10
    reference = render_reference(SCENE.with_name("lemon_as_csg.pov"), opts).image
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
