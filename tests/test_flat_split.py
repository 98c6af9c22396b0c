"""A plain union the kernels cannot flatten as a whole: its flat members become rows of the flat table
and only the others stay a numpy node (scenes/134_julia_union_split.pov)."""
from pathlib import Path

import numpy as np

from compare.options import parse
from compare.povc import load
from tracer import compiled
from tracer.csg import Union
from tracer.flat import FlatPrimitives, split_flat
from tracer.shapes.julia import JuliaFractal
from tracer.shapes.sphere import Sphere

SCENE = Path(__file__).resolve().parent.parent / "scenes" / "134_julia_union_split.pov"


def _model():
    return load(SCENE, parse(["+W40", "+H30"]))


def test_union_keeps_only_its_point_tested_member_as_a_numpy_node():
    """The julia fractal and the sphere are rows; the kept union (a copy, the union's own transform)
    holds the height field's intersection alone, and the scene's union is left as it was."""
    model = _model()
    (union,) = model.objects
    rows, rest = split_flat(model.objects)
    assert sorted(type(r.shape).__name__ for r in rows) == ["JuliaFractal", "Sphere"]
    (kept,) = rest
    assert type(kept) is Union and kept is not union and kept.transform is union.transform
    assert [type(m).__name__ for m in kept.items] == [type(union.items[2]).__name__]
    assert len(union.items) == 3 and isinstance(union.items[0], JuliaFractal) and isinstance(union.items[1], Sphere)


def test_split_union_hits_what_the_whole_union_hits():
    """The nearer of the rows' hit and the kept union's is the whole union's hit, ray for ray."""
    model = _model()
    (union,) = model.objects
    rows, rest = split_flat(model.objects)
    o, d, _ = model.camera.primary_rays(40, 30)
    tmin, tmax = np.full(len(o), 1e-6), np.full(len(o), np.inf)
    whole = union.hit(o, d, tmin, tmax)
    flat = FlatPrimitives(rows, compiled.get()).hit(o, d, tmin, tmax)
    numpy_part = rest[0].hit(o, d, tmin, tmax)
    nearer = np.minimum(flat.t, numpy_part.t)
    assert whole.found.sum() > 300 and np.isfinite(numpy_part.t).sum() > 100
    assert np.allclose(np.where(whole.found, whole.t, np.inf), np.where(np.isfinite(nearer), nearer, np.inf),
                       rtol=1e-9)
