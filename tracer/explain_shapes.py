"""What one ray met inside an isosurface, a julia fractal or a height field, from the shapes' own code.

Each function takes the shape and the ray in the shape's own space (as
``tracer/explain.py`` reports it: the inverse transform applied, not
renormalised, so t is the world ray's parameter) and asks the shape itself:

* isosurface: its function along the ray, every evaluation its root search made
  (in order), every piece of the span it halved or dropped and why
  (``tracer/explain_search.py``), the max_gradient it used and the largest slope
  it met, and its normal at the hit by each of its three methods;
* julia fractal: the escape step of its own iteration at points along the ray;
* height field: the cells its walk tested, in order (recorded by the walk's kernel).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .explain_search import Listener, searching
from .ray_tags import plain, tagged
from .shapes.isosurface import Isosurface

NORMAL_METHODS = ("forward", "central", "exact")
SAMPLES = 400


@dataclass
class IsosurfaceView:
    t: np.ndarray              # dense samples along the ray, inside the container
    value: np.ndarray          # f - threshold there (the solid is where it is negative)
    steps_t: np.ndarray        # every t the search evaluated, in order
    steps_value: np.ndarray    # f - threshold there
    pieces: np.ndarray         # (K, 5) every piece the root search popped, in order: t_a, h_a, t_b, h_b, length
    fates: np.ndarray          # (K,) each piece's fate (tracer.explain_search.FATES)
    searches: np.ndarray       # (K,) which root search it belongs to (0: the first root looked for)
    roots: list                # the crossings the search reported (t)
    max_gradient: float        # the bound the search used
    gradient_found: float      # the largest slope it measured on this ray
    direction_length: float    # |D| of the object-space ray: the bound is max_gradient * |D| per unit t
    robust: bool               # the search tested pieces by interval arithmetic, not max_gradient
    normals: dict              # method -> unit object-space normal at the first root
    angles: dict               # (method, method) -> degrees between them


class _OneRay(Listener):
    def __init__(self):
        self.points, self.values_seen, self.popped = [], [], []

    def values(self, ray, points, value):
        self.points.append(points)
        self.values_seen.append(value)

    def pieces(self, ray, search, piece, fate, length):
        self.popped.append((search, piece, fate))


def _along(o, d, t):
    return o[None, :] + t[:, None] * d[None, :]


def isosurface_view(iso: Isosurface, o, d) -> IsosurfaceView:
    """The isosurface's search along the object-space ray o + t d, recorded."""
    o, d = np.asarray(o, float), np.asarray(d, float)
    heard = _OneRay()
    with searching(iso, heard) as search:
        t_roots, _, part = iso.crossings(tagged(o[None, :]), tagged(d[None, :]))
    found = search.gradient_found
    length2 = float(d @ d)
    steps_p = np.concatenate(heard.points) if heard.points else np.zeros((0, 3))
    steps_t = (steps_p - o) @ d / length2
    steps_value = (np.concatenate(heard.values_seen) if heard.values_seen else np.zeros(0)) - iso.threshold
    if heard.popped:
        searches = np.concatenate([s for s, _, _ in heard.popped])
        pieces = np.concatenate([p for _, p, _ in heard.popped])
        fates = np.concatenate([f for _, _, f in heard.popped])
    else:
        searches, pieces, fates = np.zeros(0, np.int64), np.zeros((0, 5)), np.zeros(0, np.int64)
    t1, t2, _, _ = iso.container_span(o[None, :], d[None, :])
    lo, hi = float(t1[0]), float(t2[0])
    t = np.linspace(lo, hi, SAMPLES) if np.isfinite(lo) and np.isfinite(hi) else np.zeros(0)
    value = iso.f(_along(o, d, t)) - iso.threshold if len(t) else np.zeros(0)
    roots = [float(x) for x, k in zip(plain(t_roots)[0], plain(part)[0]) if np.isfinite(x) and k == 0]
    normals, angles = {}, {}
    if roots:
        p = _along(o, d, np.array(roots[:1]))
        method = iso.normal_method
        try:
            for m in NORMAL_METHODS:
                iso.normal_method = m
                g = iso.gradient(p)[0]
                normals[m] = g / np.linalg.norm(g) if np.linalg.norm(g) > 0 else g
        finally:
            iso.normal_method = method
        for i, a in enumerate(NORMAL_METHODS):
            for b in NORMAL_METHODS[i + 1:]:
                c = float(np.clip(normals[a] @ normals[b], -1.0, 1.0))
                angles[(a, b)] = float(np.degrees(np.arccos(c)))
    return IsosurfaceView(t, value, steps_t, steps_value, pieces, fates, searches, roots, iso.max_gradient,
                          found, float(np.sqrt(length2)), iso.robust, normals, angles)


@dataclass
class JuliaView:
    t: np.ndarray              # samples along the ray, inside the bounding sphere
    steps: np.ndarray          # the iteration's escape step there (max_iteration + 1: never escaped)
    max_iteration: int
    hit_t: float               # the crossing the search found (inf: none)


def julia_view(julia, o, d) -> JuliaView:
    """Escape steps of the fractal's own iteration along the object-space ray o + t d."""
    o, d = np.asarray(o, float), np.asarray(d, float)
    length = float(np.linalg.norm(d))
    u = d / length
    # the bounding sphere, centre 0, in the unit direction's parameter
    b = float(o @ u)
    disc = b * b - (float(o @ o) - julia.radius_squared)
    t_hit = julia.crossings(o[None, :], d[None, :])[0][0, 0]
    if disc <= 0:
        return JuliaView(np.zeros(0), np.zeros(0, int), julia.iterations, float(t_hit))
    near, far = max(-b - np.sqrt(disc), 0.0), -b + np.sqrt(disc)
    s = np.linspace(near, far, SAMPLES)
    return JuliaView(s / length, julia.escape_steps(_along(o, u, s)), julia.iterations, float(t_hit))


@dataclass
class HeightFieldView:
    heights: np.ndarray        # the grid's heights (rows z, columns x), as the shape holds them
    cells: list                # (column, row) of every cell the walk tested, in order
    hit_t: float               # the walk's first crossing (inf: none), in the ray's parameter
    compiled_t: float          # the compiled walk's answer for the same ray


def height_field_view(field, o, d) -> HeightFieldView:
    """The cells a height field's walk tests along the object-space ray o + t d (the walk's own
    kernel records them), and its crossing with and without recording (the same walk)."""
    o, d = np.asarray(o, float)[None, :], np.asarray(d, float)[None, :]
    compiled_t = float(field.crossings(o, d)[0][0, 0])
    cells, walked = field.walked_cells(o, d)
    return HeightFieldView(np.asarray(field.h), cells, walked, compiled_t)
