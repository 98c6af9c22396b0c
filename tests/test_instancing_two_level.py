"""Two-level instancing in the compiled path (tracer/flat_instances.py): a declared object placed
many times is one bottom-level table, each placement one row of the top level, and the pictures
are the flattened path's.  (Not to the last bit of the float image: a ray carried by the
placement's inverse, then the row's, rounds apart from one carried by the inverse of their
product; measured here at most 4e-12, so every 8-bit pixel is the same.)"""
import numpy as np
import pytest

from sdl import load_scene
from tracer import compiled, flat_instances, render
from tracer.compiled.layout import INSTANCE
from tracer.flat import FlatPrimitives, split_flat
from tracer.forest import forest

pytestmark = pytest.mark.skipif(compiled.load() is None, reason="needs the compiled kernels")

# Placements with textures of their own over an untextured object, a textured object whose
# checker is taken in its own (placed) frame, CSG inside the object, placements inside CSG and
# clipped (flattened), nested placements, no_shadow and no_image placements.
SCENE = """#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -9> look_at <0, 0.5, 0> }
light_source { <-5, 10, -6> color rgb 1 }
plane { y, 0 pigment { color rgb 0.8 } }
#declare Tuft = union {
  #for (I, 0, 11) sphere { <cos(I) * 0.5, I * 0.08, sin(I) * 0.5>, 0.14 } #end
  difference { box { -0.25, 0.25 } sphere { 0, 0.32 } translate y * 0.5 }
}
#declare Painted = union {
  #for (I, 0, 9) sphere { <I * 0.2 - 0.9, 0.3, 0>, 0.12 } #end
  pigment { checker color rgb <1, 0.2, 0.1> color rgb 1 scale 0.15 }
}
#declare Pair = union { object { Painted } object { Painted translate z * 0.5 } }
#for (K, 0, 9)
  object { Tuft rotate y * K * 37 translate <K * 0.9 - 4, 0.15, 1 + mod(K, 3)> pigment { color rgb <K / 9, 0.5, 1 - K / 9> } }
  object { Painted scale 0.8 rotate y * K * 17 translate <K * 0.9 - 4, 0.3, -1> }
#end
object { Pair rotate y * 30 translate <2, 0.2, -2.5> }
object { Pair rotate y * -30 translate <-2, 0.2, -2.5> }
object { Tuft translate <-3, 0.15, -2> no_shadow pigment { color rgb <0, 1, 0> } }
object { Tuft translate <3, 0.15, -2> no_image pigment { color rgb <1, 1, 0> } }
difference { object { Tuft pigment { color rgb 1 } } box { <-1, 0.3, -1>, <1, 1, 0> } translate <0, 0.15, -3> }
object { Tuft translate <0, 0.15, 3.5> clipped_by { plane { y, 0.45 } } pigment { color rgb <1, 0, 1> } }
"""


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    path = tmp_path_factory.mktemp("instancing") / "tufts.pov"
    path.write_text(SCENE)
    return load_scene(str(path), width=64, height=48)


def test_the_top_level_has_one_row_per_placement(scene):
    rows, rest = split_flat(scene.objects, instancing=True)
    placements = [r for r in rows if r.table is not None]
    # 10 Tufts with their own pigments, 10 Painted, 2 Pairs, the no_shadow and no_image Tufts (the
    # ones inside the difference and the clip stay flattened: their programs hold their rows)
    assert len(placements) == 24 and not rest
    flat_rows, _ = split_flat(scene.objects)
    flat = FlatPrimitives(rows, compiled.load())
    # the rows: the top level's, each object's table once (Tuft 12 spheres + the CSG row and its 2
    # leaves, Painted 10 spheres, Pair 20), nowhere near one per placed primitive
    assert flat.count == len(rows) + 15 + 10 + 20
    assert flat.count < len(flat_rows) / 3
    assert int((flat.kind[:flat.count] == INSTANCE).sum()) == 24


def _same_picture(a, b):
    assert np.abs(a - b).max() < 1e-9
    assert np.array_equal(np.round(a * 255), np.round(b * 255))


def test_instanced_and_flattened_pictures_are_the_same(scene, monkeypatch):
    instanced, _ = render(scene, 64, 48, workers=1)
    monkeypatch.setattr(flat_instances, "MIN_PLACEMENTS", 10 ** 9)
    flattened, _ = render(scene, 64, 48, workers=1)
    _same_picture(instanced, flattened)
    # (and the picture is not empty: the tufts are drawn)
    assert np.ptp(instanced) > 0.2


def test_a_forest_of_instances_is_the_flattenedforest(monkeypatch):
    scene = forest(instances=300, spheres=40)
    rows, _ = split_flat(scene.objects, instancing=True)
    assert sum(r.table is not None for r in rows) == 300 and len(rows) == 301     # and the plane
    instanced, _ = render(scene, 48, 36, workers=1)
    monkeypatch.setattr(flat_instances, "MIN_PLACEMENTS", 10 ** 9)
    flattened, _ = render(scene, 48, 36, workers=1)
    _same_picture(instanced, flattened)
