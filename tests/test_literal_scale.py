"""Shapes whose own numbers are small keep their tolerances in proportion (``size_factor``).

POV-Ray's tolerances are lengths made for shapes of a unit or more; povc keeps
them there and shrinks them with a smaller shape's size, so a polygon, a sor's
cap or a blob written 1000 times smaller is the same shape.  The image-level
check is ``tests/test_stress.py`` (``literal_scale`` and its twins).
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from tracer.shapes import Polygon, Sor
from tracer.shapes.base import size_factor
from tracer.shapes.blob import SIZE_FACTOR, SPHERE_COMPONENT, Blob, BlobComponent
from tracer.shapes.polygon import polygon_frame
from tracer.shapes import sor


def test_the_size_factor_is_one_from_a_unit_up_and_the_size_below():
    assert size_factor(1.0) == 1.0 and size_factor(250.0) == 1.0
    assert size_factor(1e-3) == 1e-3
    assert size_factor(0.0) == 1.0 and size_factor(math.nan) == 1.0      # no size: POV-Ray's numbers


@pytest.mark.parametrize("scale", [1e-3, 1e-5])
def test_a_small_polygon_is_not_degenerate(scale):
    """POV-Ray's squared-length tests (1e-10) called a 1e-3 square degenerate; scaled, it is a square."""
    square = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 0]], float)
    _, uv, degenerate = polygon_frame(square * scale)
    _, unit_uv, _ = polygon_frame(square)
    assert not degenerate
    np.testing.assert_allclose(uv, unit_uv * scale, atol=1e-15)
    assert not Polygon(list(square * scale)).degenerate


def test_a_polygon_off_its_plane_is_still_degenerate_at_any_size():
    bent = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0.01], [0, 1, 0], [0, 0, 0]], float)
    for scale in (1.0, 1e-3):
        assert polygon_frame(bent * scale)[2]


def _sor_points(scale):
    return [(p[0] * scale, p[1] * scale) for p in [(0, 0), (0.5, 0), (0.3, 0.6), (0.45, 1.2), (0.6, 1.4)]]


def test_a_small_sor_keeps_its_segments_and_its_cap():
    """Its coefficients are those of the unit sor, rescaled (none zeroed by POV-Ray's 1e-10), and a
    ray straight down meets its cap first, as it meets the unit sor's."""
    unit, small = Sor(_sor_points(1.0)), Sor(_sor_points(1e-3))
    for (a, b, c, d, *_), (sa, sb, sc, sd, *_) in zip(unit.segments, small.segments):
        np.testing.assert_allclose([sa * 1e-3, sb, sc / 1e-3, sd / 1e-6], [a, b, c, d], rtol=1e-9, atol=1e-12)
    assert small.parameters()[sor.SIZE_FACTOR] == pytest.approx(1.4e-3)
    for shape, s in ((unit, 1.0), (small, 1e-3)):
        t, _, part = shape.crossings(np.array([[0.1 * s, 3.0 * s, 0.0]]), np.array([[0.0, -1.0, 0.0]]))
        assert part[0, 0] == sor.CAP
        assert t[0, 0] == pytest.approx(1.8 * s)


def test_a_small_blob_keeps_its_surface():
    """A blob 1000 times smaller, seen from 1000 times nearer, is crossed where the unit one is,
    1000 times nearer (POV-Ray's depth tolerance of 1e-2 dropped every crossing)."""
    def blob(s):
        return Blob([BlobComponent(SPHERE_COMPONENT, 1.0, 0.5 * s, (0.1 * s, 0.0, 0.0)),
                     BlobComponent(SPHERE_COMPONENT, 1.0, 0.5 * s, (-0.1 * s, 0.0, 0.0))], threshold=0.6)
    unit, small = blob(1.0), blob(1e-3)
    assert unit.parameters()[SIZE_FACTOR] == 1.0 and small.parameters()[SIZE_FACTOR] == pytest.approx(1.2e-3)
    d = np.array([[0.0, 0.0, 1.0]])
    t1, _, _ = unit.crossings(np.array([[0.0, 0.05, -5.0]]), d)
    t2, _, _ = small.crossings(np.array([[0.0, 0.05e-3, -5e-3]]), d)
    assert np.isfinite(t1[0]).sum() == 2
    np.testing.assert_allclose(t2[0, :2], t1[0, :2] * 1e-3, rtol=1e-6)


def test_a_blob_scaled_down_as_a_whole_keeps_its_surface():
    """A blob scaled by 1e-3 keeps unit numbers and a ray 1000 times longer in its own space; its depth
    tolerance is measured along the unit ray there, as POV-Ray measures it (it was compared with the
    ray's own parameter, so every crossing nearer than 1e-2 of it was dropped)."""
    from sdl import parse_text
    from tracer.shapes.blob import blob_crossings
    crossings = []
    for s in (1.0, 1e-3):
        text = ("#version 3.7;\nblob { threshold 0.6 sphere { <-0.4, 0.5, -0.6>, 0.5, 1 } "
                f"cylinder {{ <-0.1, 0.5, -0.6>, <0.5, 0.9, -0.6>, 0.3, 1 }} scale {s} }}")
        blob = next(o for o in parse_text(text, "b.pov").objects if isinstance(o, Blob))
        (o,), (d,) = blob.to_local(np.array([[0.2 * s, 0.7 * s, -5 * s]]), np.array([[0.0, 0.0, 1.0]]))
        out = np.full(8, np.inf)
        n = blob_crossings(blob.parameter_row(), 0, *o, *d, out, False)
        crossings.append(out[:n])
    assert len(crossings[0]) == 2
    np.testing.assert_allclose(crossings[1], crossings[0] * 1e-3, rtol=1e-9)
