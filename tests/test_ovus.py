"""ovus (tracer/shapes/ovus.py): POV-Ray's egg of two spheres and a spindle torus.

The parser's spindle is checked to be tangent to both spheres; crossings found along random rays
lie on the surface and alternate the inside test written here (the whole line's, for CSG); the
scenes, alone and in CSG, are compared with POV-Ray.
"""
from pathlib import Path

import numpy as np
import pytest

from compare.metrics import difference_metrics
from sdl import load_scene
from sdl.errors import SceneError
from tracer.paths import supports
from tracer.prepared_scene import PreparedScene
from tracer.shapes import Ovus, Sphere

RNG = np.random.default_rng(68)
SCENE = Path(__file__).resolve().parent.parent / "scenes" / "73_ovus.pov"
CSG_SCENE = SCENE.parent / "124_ovus_csg.pov"


def _inside(o, p):
    """The oracle: in a sphere, or in the spindle's tube between the two heights."""
    x, y, z = p.T
    h = np.hypot(x, z)
    return ((x * x + y * y + z * z < o.bottom ** 2) | (x * x + (y - o.bottom) ** 2 + z * z < o.top ** 2)
            | ((y > o.low) & (y < o.high) & ((h + o.tube_x) ** 2 + (y - o.tube_y) ** 2 < o.tube ** 2)))


@pytest.mark.parametrize("bottom, top", [(1.0, 0.6), (0.5, 0.9), (1.0, 1.0)])
def test_the_spindle_touches_both_spheres(bottom, top):
    o = Ovus(bottom, top)
    centre = np.array([-o.tube_x, o.tube_y])
    assert np.isclose(np.linalg.norm(centre - [0, 0]), o.tube - bottom)
    assert np.isclose(np.linalg.norm(centre - [0, bottom]), o.tube - top)
    assert o.low < o.high


@pytest.mark.parametrize("bottom, top", [(1.0, 0.6), (0.5, 0.9)])
def test_crossings_lie_on_the_surface_and_alternate_inside(bottom, top):
    o = Ovus(bottom, top)
    origins = RNG.normal(0, 3, (400, 3))
    targets = RNG.uniform(-0.5, 0.5, (400, 3)) + [0, bottom * 0.8, 0]
    t, start, part = o.crossings(origins, targets - origins)
    finite = np.isfinite(t)
    assert finite.any(axis=1).sum() > 250
    # the whole line's crossings (for CSG): outside at t = -inf, so the origin is inside after an odd number
    assert not start.any()
    assert np.array_equal(np.sum(t < 0, axis=1) % 2 == 1, _inside(o, origins))
    for k in range(len(origins)):
        ts = t[k][finite[k]]
        if not len(ts):
            continue
        p = origins[k] + ts[:, None] * (targets[k] - origins[k])
        eps = 1e-6 * np.linalg.norm(targets[k] - origins[k])
        before = _inside(o, origins[k] + (ts - eps)[:, None] * (targets[k] - origins[k]))
        after = _inside(o, origins[k] + (ts + eps)[:, None] * (targets[k] - origins[k]))
        assert (before != after).all(), (k, ts)
        n = o.local_normal(p, part[k][finite[k]])
        outward = _inside(o, p - 1e-6 * n / np.linalg.norm(n, axis=1)[:, None])
        assert outward.all()


def _load(tmp_path, text):
    path = tmp_path / "scene.pov"
    path.write_text("camera { location <0, 0, -5> look_at 0 }\n" + text)
    return load_scene(str(path), width=32, height=24)


def test_a_top_radius_of_twice_the_bottom_is_a_sphere(tmp_path, capsys):
    (shape,) = _load(tmp_path, "ovus { 0.5, 1 }").objects
    assert isinstance(shape, Sphere) and "substituting a sphere" in capsys.readouterr().err


def test_sturm_and_errors(tmp_path):
    (shape,) = _load(tmp_path, "ovus { 1, 0.5 sturm }").objects
    assert isinstance(shape, Ovus) and shape.sturm
    with pytest.raises(SceneError) as e:
        _load(tmp_path, "ovus { -1, 0.5 }")
    assert "Both Ovus radii must be positive" in str(e.value) and "scene.pov:2:" in str(e.value)


def test_scene_matches_povray_at_320x240(render_both):
    reference, ours = render_both(SCENE, 320, 240)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
    assert reference.std() > 10


@pytest.mark.parametrize("text", ["difference { ovus { 1, 0.5 } box { 0, 1 } }",
                                  "intersection { ovus { 1, 0.5 } sphere { 0, 1 } }",
                                  "ovus { 1, 0.5 clipped_by { plane { y, 0 } } }",
                                  "sphere { 0, 1 clipped_by { ovus { 1, 0.5 } } }",
                                  "ovus { 1, 0.5 bounded_by { box { -1, 2 } } }"])
def test_an_ovus_is_taken_in_csg_and_clipping(tmp_path, text):
    assert len(_load(tmp_path, text).objects) == 1


def test_the_csg_scene_is_traced_by_the_compiled_kernels():
    ps = PreparedScene(load_scene(str(CSG_SCENE), width=16, height=12))
    assert supports(ps) and ps.flat is not None and not ps.general_root.items     # every object flattened


def test_csg_scene_matches_povray_at_320x240(render_both):
    """A box bitten out of an egg, an egg cut by a sphere, a transparent merge of two, clipped_by and
    bounded_by: POV-Ray's CSG keeps the crossings its inside tests allow, povc combines the whole line's."""
    reference, ours = render_both(CSG_SCENE, 320, 240)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
    assert reference.std() > 10
