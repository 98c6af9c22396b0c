"""POV-Ray's photon gather walked through its kd-tree for a batch of points at once
(tracer/photons/kd_search.py), against the recursion POV-Ray runs (tests/oracles/photon_gather.py),
and the dense caustic it changes against POV-Ray (scenes/185_photons_dense_gather.pov)."""
from pathlib import Path

import numpy as np
import pytest

from compare.metrics import difference_metrics
from oracles.photon_gather import gather_one
from tracer.photons.kd_order import kd_order
from tracer.photons.kd_search import KdLayout

SCENES = Path(__file__).resolve().parent.parent / "scenes"


def _layout(rng, n):
    points = rng.random((n, 3)) * [1.0, 0.05, 1.0]
    order, info = kd_order(points)
    return points[order], info


@pytest.mark.parametrize("flatten", [False, True])
@pytest.mark.parametrize("size, k", [(0.1, 20), (0.05, 100), (10.0, 5)])
def test_the_compiled_walk_keeps_the_photons_povrays_recursion_keeps(flatten, size, k):
    """Each point's kept photons and radius equal the recursion's, with and without flattening,
    where the heap fills (and overflows) and where it does not."""
    rng = np.random.default_rng(3)
    points, info = _layout(rng, 3000)
    queries = rng.random((150, 3)) * [1.0, 0.05, 1.0]
    normals = np.tile([0.0, 1.0, 0.0], (len(queries), 1)) if flatten else None
    idx, count, radius = KdLayout(points, info).gather(queries, size, k, normals)
    for i, q in enumerate(queries):
        kept, r = gather_one(points, info, q, size, k, None if normals is None else normals[i])
        assert sorted(idx[i][idx[i] >= 0].tolist()) == kept and count[i] == len(kept)
        assert np.isclose(radius[i], r)


def test_povrays_gather_keeps_the_first_photon_past_a_full_heap():
    """Once its heap is full, the next photon within the search radius replaces the farthest kept
    even when it is farther itself.  Here one photon is kept: the root's (0.05 away) is visited
    first, then the left one (0.35 away) takes its place, and the right one lies beyond the new
    radius; the exact nearest would be the root's."""
    layout = KdLayout(np.array([[0.1, 0, 0], [0.5, 0, 0], [0.9, 0, 0]]), np.zeros(3, np.int64))
    idx, count, radius = layout.gather([(0.45, 0.0, 0.0)], 10.0, 1)
    assert count[0] == 1 and idx[0, 0] == 0 and np.isclose(radius[0], 0.35)
    idx, count, radius = layout.gather([(0.45, 0.0, 0.0)], 10.0, 3)      # room for all: the search radius
    assert count[0] == 3 and sorted(idx[0]) == [0, 1, 2] and radius[0] == 10.0


def test_a_photon_past_an_unsorted_split_is_pruned_as_povray_prunes_it():
    """A two-photon range is never sorted: its second photon may lie on the wrong side of the
    split, and the walk does not go there when the point is on the other side beyond the radius,
    though the photon is within it."""
    # the root (index 0) splits on x at 0.5; index 1 is its right child but lies at x 0.3
    layout = KdLayout(np.array([[0.5, 0, 0], [0.3, 0, 0]]), np.zeros(2, np.int64))
    idx, count, _ = layout.gather([(0.2, 0.0, 0.0)], 0.25, 5)
    assert count[0] == 0                       # the root is 0.3 away, its child never entered
    idx, count, _ = layout.gather([(0.2, 0.0, 0.0)], 0.31, 5)
    assert count[0] == 2


@pytest.mark.povray
def test_a_dense_caustic_is_gathered_as_povray_gathers_it(render_both):
    """Scene 185: a caustic dense enough that most gathers overflow their heap; measured at
    160x120: 99.95% of pixels within 2/255 (99.90% with the exact nearest photons, max 12/255 where
    now 7/255)."""
    reference, ours = render_both(SCENES / "185_photons_dense_gather.pov", 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m


@pytest.mark.povray
def test_a_light_inside_its_targets_sphere_matches_povray(render_both):
    """Scene 186: the light inside the slab's bounding sphere, its photons spread thin over the
    floor; measured at 160x120: 100% of pixels within 2/255, to the pixel (92.8% with the exact
    nearest photons)."""
    reference, ours = render_both(SCENES / "186_photons_light_inside_target.pov", 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.9, m
