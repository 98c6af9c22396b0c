"""Method 1's scan by wavefronts (tracer/antialias.py) against the plain raster scan
(tests/oracles/antialias_scan.py): the same pixels refined to the same colours, the same
supersamples traced, on fields whose supersamples differ from their centres (so refinements
set off others along the scan)."""
from types import SimpleNamespace

import numpy as np
import pytest

from tests.oracles import antialias_scan
from tracer import antialias
from tracer.antialias import Antialias


def _field(px, py):
    """Colours (N, 4) of image points: rings and stripes sharp enough that a pixel's supersamples
    are not its centre's colour."""
    px, py = np.asarray(px, float), np.asarray(py, float)
    r = np.hypot(px - 23.3, py - 17.9)
    out = np.zeros((len(px), 4))
    out[:, 0] = (np.floor(r / 3.7) % 2) * 0.9
    out[:, 1] = (np.floor((px + 0.6 * py) / 5.3) % 2) * 0.6
    out[:, 2] = np.sin(px * 0.9) ** 2 * (py > 20)
    out[:, 3] = 0.3 * (np.floor(px / 11.0) % 2)
    return out


def _trace(ps, width, height, px, py):
    ps.points += len(px)
    return _field(px, py)


def _scene(assumed_gamma=1.0):
    return SimpleNamespace(settings=SimpleNamespace(assumed_gamma=assumed_gamma, gamma_correction=True),
                           samples=0, points=0)


@pytest.mark.parametrize("width, height, first_row, first_column, aa", [
    (75, 50, 0, 0, Antialias(0.3, 3)),
    (40, 70, 32, 5, Antialias(0.1, 2)),
    (33, 33, 0, 0, Antialias(0.2, 3, jitter=0.0)),
    (64, 40, 0, 0, Antialias(0.3, 4, gamma=0.0)),
])
def test_wavefront_scan_refines_as_the_raster_scan(width, height, first_row, first_column, aa):
    results = []
    for module in (antialias, antialias_scan):
        ps = _scene(2.2)
        yy, xx = np.mgrid[first_row:first_row + height, first_column:first_column + width]
        image = _field(xx.ravel(), yy.ravel()).reshape(height, width, 4)
        count = module.supersample(ps, image, aa, first_row=first_row, image_height=first_row + height + 7,
                                   first_column=first_column, image_width=first_column + width + 3,
                                   area_top=0, trace=_trace)
        results.append((image, count, ps.points))
    (ours, count, points), (oracle, oracle_count, oracle_points) = results
    assert count == oracle_count and points == oracle_points
    assert count > 0.1 * width * height                      # the field makes it refine a lot
    np.testing.assert_array_equal(ours, oracle)
