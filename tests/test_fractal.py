"""julia_fractal against POV-Ray: quaternion sqr (scene 30), quaternion cube, hypercomplex sqr."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from compare.metrics import difference_metrics

SCENES = Path(__file__).resolve().parent.parent / "scenes"
JULIA = SCENES / "30_julia.pov"
FLAKE = SCENES / "31_sphereflake.pov"


def _variant(tmp_path, name, replacements):
    text = JULIA.read_text()
    for old, new in replacements:
        assert old in text
        text = text.replace(old, new)
    path = tmp_path / f"{name}.pov"
    path.write_text(text)
    return path


def test_quaternion_sqr_matches_povray(render_both):
    reference, ours = render_both(JULIA, 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
    assert reference.std() > 10


def test_quaternion_cube_matches_povray(render_both, tmp_path):
    scene = _variant(tmp_path, "cube", [("quaternion sqr", "quaternion cube"),
                                        ("<-0.083, 0.0, -0.83, -0.025>", "<-0.15, 0.5, 0.0, 0.0>")])
    reference, ours = render_both(scene, 160, 120)
    assert difference_metrics(reference, ours)["pct_within_2_255"] >= 99.5


def test_hypercomplex_sqr_with_slice_matches_povray(render_both, tmp_path):
    scene = _variant(tmp_path, "hyper", [("quaternion sqr", "hypercomplex sqr slice <0, 0, 0.3, 1>, 0.1"),
                                         ("<-0.083, 0.0, -0.83, -0.025>", "<-0.2, 0.6, 0.2, 0.0>")])
    reference, ours = render_both(scene, 160, 120)
    assert difference_metrics(reference, ours)["pct_within_2_255"] >= 99.5


def test_unsupported_function_is_reported_at_its_keyword(tmp_path):
    from sdl.errors import SceneError
    from sdl.loader import load_scene
    scene = _variant(tmp_path, "bad", [("quaternion sqr", "hypercomplex\n  sin")])
    with pytest.raises(SceneError) as e:
        load_scene(str(scene), width=16, height=12)
    assert "sin" in str(e.value) and ":11:3" in str(e.value)


def test_quaternion_rejects_other_functions(tmp_path):
    from sdl.errors import SceneError
    from sdl.loader import load_scene
    scene = _variant(tmp_path, "bad2", [("quaternion sqr", "quaternion exp")])
    with pytest.raises(SceneError, match="quaternion supports only sqr and cube"):
        load_scene(str(scene), width=16, height=12)


def test_points_inside_and_outside():
    from tracer.shapes.julia import JuliaFractal
    j = JuliaFractal((-0.083, 0.0, -0.83, -0.025), max_iteration=8)
    o = np.array([[0.0, 0.0, -3.0], [0.0, 3.0, -3.0]])
    d = np.array([[0.0, 0.0, 1.0], [0.0, 0.0, 1.0]])
    t, start, _ = j.crossings(o, d)
    assert np.isfinite(t[0, 0]) and 1.0 < t[0, 0] < 3.0     # the set is near the origin
    assert not np.isfinite(t[1, 0])                          # far above it: outside the bounding sphere


def test_sphereflake_parses_and_matches(render_both):
    from sdl.loader import load_scene
    scene = load_scene(str(FLAKE), width=160, height=120)
    count = sum(1 for _ in _leaves(scene.objects))
    assert count > 2000, count
    reference, ours = render_both(FLAKE, 160, 120)
    assert difference_metrics(reference, ours)["pct_within_2_255"] >= 99


def _leaves(nodes):
    for n in nodes:
        kids = n.children()
        if kids:
            yield from _leaves(kids)
        else:
            yield n
