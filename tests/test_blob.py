"""blob (tracer/shapes/blob.py): crossings where the summed field crosses the threshold.

The compiled crossings are checked against the field itself, sampled densely along each
ray (the field function is the module's own, run as plain Python); normals against the
field's gradient by finite differences.  The picture is compared with POV-Ray's by the
scene 52_blob.
"""
import numpy as np
import pytest

from sdl import load_scene
from sdl.errors import SceneError
from tracer.shapes.blob import CYLINDER_COMPONENT, ELLIPSOID_COMPONENT, SPHERE_COMPONENT, Blob, BlobComponent, field

RNG = np.random.default_rng(11)


def _blob():
    return Blob([BlobComponent(SPHERE_COMPONENT, 1.0, 1.0, centre=(0, 0, 0)),
                 BlobComponent(SPHERE_COMPONENT, 1.0, 1.0, centre=(0.8, 0, 0)),
                 BlobComponent(CYLINDER_COMPONENT, 1.0, 0.5, base=(-1, -1, 0), apex=(1, 1, 0.5)).transformed(
                     np.diag([1.0, 2.0, 1.0, 1.0])),
                 BlobComponent(SPHERE_COMPONENT, -0.5, 0.6, centre=(0.3, 0.2, -0.6))], threshold=0.6)


def test_crossings_are_where_the_field_crosses_the_threshold():
    blob = _blob()
    par = blob.parameter_row()
    o = RNG.normal(0, 0.6, (30, 3)) + np.array([0, 0, -6.0])        # the field sampled in Python: 30 rays
    d = np.array([0, 0, 6.0]) + RNG.normal(0, 0.8, (30, 3)) - o * [1, 1, 0]
    t, start, _ = blob.crossings(o, d)
    hits = 0
    for r in range(len(o)):
        ts = np.linspace(0.002, 2.5, 2501)
        f = np.array([field(par, 0, *(o[r] + s * d[r])) for s in ts]) - 0.6
        want = ts[np.nonzero(np.sign(f[1:]) != np.sign(f[:-1]))[0]]
        got = t[r][np.isfinite(t[r])]
        assert len(got) == len(want)
        assert np.allclose(got, want, atol=2e-3)
        assert not start[r]
        hits += len(want) > 0
    assert hits > 10


def test_normal_is_the_outward_gradient():
    blob = _blob()
    par = blob.parameter_row()
    o = np.array([[0.4, 0.1, -5.0]])
    d = np.array([[0.0, 0.0, 1.0]])
    t, _, part = blob.crossings(o, d)
    p = o + t[:, :1] * d
    n = blob.local_normal(p, part[:, 0])[0]
    h = 1e-6
    g = np.array([(field(par, 0, *(p[0] + h * e)) - field(par, 0, *(p[0] - h * e))) / (2 * h) for e in np.eye(3)])
    assert np.allclose(n / np.linalg.norm(n), -g / np.linalg.norm(g), atol=1e-6)


def test_a_sphere_component_stays_a_sphere_under_moves_and_uniform_scaling():
    c = BlobComponent(SPHERE_COMPONENT, 1.0, 2.0, centre=(1, 0, 0))
    c.transformed(np.diag([3.0, 3.0, 3.0, 1.0]))
    assert c.kind == SPHERE_COMPONENT and np.allclose(c.centre, (3, 0, 0)) and c.radius2 == pytest.approx(36)
    c.transformed(np.diag([1.0, 2.0, 1.0, 1.0]))
    assert c.kind == ELLIPSOID_COMPONENT


def _scene(tmp_path, text):
    path = tmp_path / "b.pov"
    path.write_text("\n" + text)
    return load_scene(str(path))


def test_sdl_blob(tmp_path):
    blob, = _scene(tmp_path, """blob { threshold 0.5 sphere { 0, 1, 1 } component 2, 0.5, <1, 0, 0>
                                      cylinder { 0, y, 0.3, strength -1 } sturm }""").objects
    assert isinstance(blob, Blob) and blob.threshold == 0.5 and blob.sturm
    # POV-Ray keeps the components in the reverse of the order written
    assert [c.strength for c in blob.components] == [-1, 2, 1]
    assert blob.parameters()[1] == 5          # a cylinder brings its two hemispheres


@pytest.mark.parametrize("text, message", [
    ("blob { threshold 1 }", "a blob needs at least one component"),
    ("blob { cylinder { 0, 0, 1, 1 } }", "degenerate cylindrical component"),
])
def test_sdl_blob_errors(tmp_path, text, message):
    with pytest.raises(SceneError) as e:
        _scene(tmp_path, text)
    assert message in str(e.value) and "b.pov:2:" in str(e.value)
