"""Preparing a scene before the first ray (tracer/prepared_scene.py): equal plain textures share one
id (tracer/texture_keys.py) and the picture is the one every object's own id gives, to the bit;
the census (tracer/scene_census.py) says which feature walks have work; the batched pieces
(node.bounds_of, flat._parameter_table, prepared_scene.finish_rows) give what their one-at-a-time
forms give; the garbage collector is left as it was."""
import gc

import numpy as np
import pytest

from sdl import parse_text
from tracer import render, texture_keys
from tracer.compiled.layout import FINISH, PARAMETERS, table_row
from tracer.flat import _parameter_table
from tracer.memory import fewer_collections
from tracer.node import bounds_of
from tracer.prepared_scene import PreparedScene, finish_rows
from tracer.scene import Finish, Interior, Texture
from tracer.scene_census import Census
from tracer.patterns import Checker, Solid

HEAD = """#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -9> look_at 0 }
light_source { <-5, 8, -6> rgb 1 }
#declare T = texture { pigment { rgb <0.9, 0.4, 0.2> } finish { phong 0.5 reflection 0.2 } }
plane { y, -1.5 pigment { checker rgb 1 rgb 0.2 } }
"""
# 24 spheres wearing one declared texture (each a copy, some moved after it), 6 of one colour
# given inline, 4 of colours of their own
SPHERES = "\n".join(
    [f"sphere {{ <{x % 6 - 2.5}, {x // 6 - 1}, 0>, 0.4 texture {{ T }} {'translate z' if x % 2 else ''} }}"
     for x in range(24)]
    + [f"sphere {{ <{x - 2.5}, 2.5, 1>, 0.4 pigment {{ rgb <0.2, 0.5, 0.9> }} }}" for x in range(6)]
    + [f"sphere {{ <{x - 1.5}, -1.2, -1>, 0.3 pigment {{ rgb <{x / 4}, 0.8, 0.3> }} }}" for x in range(4)])


def prepared(text):
    return PreparedScene(parse_text(text, width=40, height=30))


def test_equal_plain_textures_share_one_id():
    ps = prepared(HEAD + SPHERES)
    # the default texture, the plane's, T, the inline blue, the four colours of their own
    assert len(ps.table.textures) == 1 + 1 + 1 + 1 + 4
    ids = [o.texture_id for o in ps.scene.objects[1:]]
    assert len(set(ids[:24])) == 1 and len(set(ids[24:30])) == 1 and len(set(ids[30:])) == 4


def test_shared_ids_draw_the_picture_of_ids_of_their_own(monkeypatch):
    """To the bit: a texture's look does not depend on which object wears it."""
    shared, _ = render(parse_text(HEAD + SPHERES, width=40, height=30), 40, 30, workers=1)
    monkeypatch.setattr(texture_keys, "_is_plain", lambda texture: False)
    ps = prepared(HEAD + SPHERES)
    assert len(ps.table.textures) == 2 + 34
    alone, _ = render(parse_text(HEAD + SPHERES, width=40, height=30), 40, 30, workers=1)
    assert np.array_equal(shared, alone)


@pytest.mark.parametrize("extra", [
    "sphere { <0, 0, -3>, 0.5 pigment { rgbf <1, 1, 1, 0.8> } }",      # interior lists: per object
    "fog { distance 20 rgb 0.5 }",                                       # solid objects: per object
    "light_group { sphere { <0, 0, -3>, 0.5 texture { T } } light_source { <0, 5, -5> rgb 1 } }",
])
def test_no_sharing_where_an_id_also_names_its_object(extra):
    ps = prepared(HEAD + SPHERES + extra)
    assert len(ps.table.textures) >= 2 + 34


def test_what_keeps_an_id_of_its_own():
    base = Texture(Solid((0.5, 0.5, 0.5)), Finish(phong=0.3))
    same = Texture(Solid((0.5, 0.5, 0.5)), Finish(phong=0.3))
    assert texture_keys.plain_key(base) == texture_keys.plain_key(same) is not None
    assert texture_keys.plain_key(Texture(Solid((0.5, 0.5, 0.6)), Finish(phong=0.3))) != texture_keys.plain_key(base)
    assert texture_keys.plain_key(Texture(Solid((0.5, 0.5, 0.5)), Finish(phong=0.4))) != texture_keys.plain_key(base)
    assert texture_keys.plain_key(Texture(Solid((0.5, 0.5, 0.5, 0.2, 0)), Finish())) is None     # filter
    assert texture_keys.plain_key(Texture(Solid((0.5, 0.5, 0.5)), Finish(), interior=Interior())) is None
    assert texture_keys.plain_key(Texture(Checker((1, 1, 1), (0, 0, 0)), Finish())) is None
    odd = Texture(Solid((0.5, 0.5, 0.5)), Finish())
    odd.finish.note = "an attribute the key does not know"
    assert texture_keys.plain_key(odd) is None


def test_the_census_finds_each_feature():
    plain = Census.of(parse_text(HEAD + SPHERES, width=8, height=6).objects)
    assert not (plain.normal_patterns or plain.textured_blobs or plain.double_illuminate or plain.light_groups
                or plain.hidden)
    assert plain.nodes == 35
    cases = {
        "normal_patterns": "sphere { 0, 1 pigment { rgb 1 } normal { bumps 0.5 } }",
        "textured_blobs": "blob { sphere { 0, 1, 1 } sphere { x, 1, 1 pigment { rgb x } } }",
        "double_illuminate": "union { sphere { 0, 1 } sphere { x, 1 } double_illuminate pigment { rgb 1 } }",
        "light_groups": "light_group { sphere { 0, 1 } light_source { <0, 5, -5> rgb 1 } }",
        "hidden": "union { sphere { 0, 1 } sphere { x, 1 no_image } pigment { rgb 1 } }",
    }
    for flag, text in cases.items():
        census = Census.of(parse_text(HEAD + text, width=8, height=6).objects)
        assert getattr(census, flag), flag
        assert not any(getattr(census, other) for other in cases if other != flag), flag


def test_bounds_of_gives_each_nodes_own_bounds_exactly():
    text = HEAD + """
#declare U = union { sphere { 0, 1 } box { <-1, -2, -0.5>, <1, 0.5, 2> rotate <10, 20, 30> } }
object { U rotate <33, 47, 12> translate <1, 2, 3> }
object { U scale <1, 2, 0.5> rotate y * 71 }
intersection { sphere { 0, 1 } box { 0, 2 } rotate x * 40 }
sphere { 0, 1 clipped_by { plane { y, 0 } } rotate z * 25 }
sphere { 0, 1 inverse }
torus { 1, 0.25 rotate <40, 0, 15> translate x }
"""
    objects = parse_text(text, width=8, height=6).objects
    got = bounds_of(objects)
    for node, box in zip(objects, got):
        want = node.bounds()
        assert (box is None) == (want is None), node
        if want is not None:
            assert np.array_equal(box[0], want[0]) and np.array_equal(box[1], want[1]), node


def test_the_parameter_table_is_the_rows_filled_one_at_a_time():
    params = [[], [1.0, 2.0, 3.0], [4.0], [5.0, 6.0, 7.0], list(np.arange(PARAMETERS) + 0.5), [np.float64(8.0)]]
    want = np.zeros((len(params), PARAMETERS))
    for i, p in enumerate(params):
        want[i, :len(p)] = p
    assert np.array_equal(_parameter_table(params), want)


def test_finish_rows_are_the_layouts_rows():
    finishes = [Finish(), Finish(reflection=np.array([0.3, 0.2, 0.1]), reflection_min=np.array([0.05, 0.0, 0.1]),
                               reflection_falloff=2.0, fresnel=True, reflection_exponent=0.7, reflection_metallic=0.4,
                               conserve_energy=True, crand=0.1, irid=0.3, irid_thickness=0.2, irid_turbulence=0.05)]
    want = [table_row(FINISH, REFLECTION_MIN=f.reflection_low, FALLOFF=f.reflection_falloff, FRESNEL=float(f.fresnel),
                      EXPONENT=1.0 / f.reflection_exponent, METALLIC_REFLECTION=f.reflection_metallic,
                      CONSERVE_ENERGY=float(f.conserve_energy), CRAND=f.crand, IRID=f.irid,
                      IRID_THICKNESS=f.irid_thickness, IRID_TURBULENCE=f.irid_turbulence) for f in finishes]
    assert np.array_equal(finish_rows(finishes), np.array(want))


def test_fewer_collections_leaves_the_collector_as_it_was():
    before = gc.get_threshold()
    with fewer_collections():
        assert not gc.isenabled()
    assert gc.isenabled() and gc.get_threshold() == before and gc.get_freeze_count() == 0
    gc.disable()
    try:
        with fewer_collections():
            pass
        assert not gc.isenabled()           # off before: off after
    finally:
        gc.enable()


def test_fewer_collections_keeps_a_callers_frozen_objects_frozen():
    held = [[] for _ in range(10_000)]       # frozen with the rest: thawing would take them all out
    gc.freeze()
    try:
        frozen = gc.get_freeze_count()
        with fewer_collections():
            pass
        # (a frozen object another thread drops meanwhile leaves the count: an xdist worker's do)
        assert gc.get_freeze_count() > frozen - len(held)
    finally:
        gc.unfreeze()
