"""The quaternion julia fractal's kernels over arrays, for what the explain tools and the CSG point
tests ask of it: the fractal's own search and iteration (``tracer/shapes/julia.py``), which the
flat table's rows and the batch path's crossings run too."""

from ...shapes import julia


def julia_escape_steps(par, p, out):
    """The escape step of each object-space point ``p`` of the fractal whose row is ``par[0]``
    (max_iteration + 1: inside) into ``out``."""
    for r in range(p.shape[0]):
        out[r] = julia.escape_step(par, 0, p[r, 0], p[r, 1], p[r, 2])


def julia_search_iterations(par, o, d, out):
    """The iterations the fractal's search runs along each object-space ray into ``out``."""
    hist = julia.history(par, 0)
    for r in range(o.shape[0]):
        _, _, out[r] = julia.march(par, 0, o[r, 0], o[r, 1], o[r, 2], d[r, 0], d[r, 1], d[r, 2], hist)
