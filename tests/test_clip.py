"""clipped_by keeps only the crossings inside the clipping solid, and adds none."""
import numpy as np

from tracer.clip import Clipped
from tracer.shapes import Box, Sphere


def test_sphere_clipped_by_a_half_space_box_is_open():
    """A ray through the kept half sees both walls; one through the cut half sees the far wall only."""
    clipped = Clipped(Sphere((0, 0, 0), 1), [Box((-2, -2, -2), (2, 0, 2))])
    o = np.array([[0.0, -0.5, -5], [0.0, 0.5, -5]])
    d = np.array([[0.0, 0, 1], [0.0, -0.1, 1]])
    iv = clipped.intervals(o, d)
    kept = [row[np.isfinite(row)] for row in iv.t]
    assert len(kept[0]) == 2
    # the second ray enters the sphere above y = 0 (cut away) and leaves it below (kept)
    assert len(kept[1]) == 1
    p = o[1] + kept[1][0] * d[1]
    assert p[1] < 0 and abs(np.linalg.norm(p) - 1) < 1e-9
    hit = clipped.hit(o, d, 1e-6, np.inf)
    np.testing.assert_allclose(hit.t[1], kept[1][0])
