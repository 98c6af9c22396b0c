"""k-d trees of points, for the photon map and the radiosity cache's nearest-sample searches.

scipy's ``cKDTree`` does the work; importing scipy.spatial costs a povc process about 0.4 s, so
it is imported when a scene first builds a tree (one with photons or radiosity), not at start-up.
"""
from __future__ import annotations


def kd_tree(points):
    """A ``scipy.spatial.cKDTree`` of ``points`` (N, 3)."""
    from scipy.spatial import cKDTree   # keeps scipy (0.4 s) off the start-up of other scenes
    return cKDTree(points)
