"""uv_mapping on layered and patterned textures (tracer/uv_textures.py): POV-Ray evaluates a
``texture { uv_mapping ... }`` (its UV_MAP_PATTERN texture), or every texture of an object with
the uv_mapping flag, from the surface's <u, v, 0>: a texture_map's pattern there through its own
transforms, its entries at the point the pattern saw; a layered texture's layers each at the uv
point; a second texture after the flag is uv-mapped too and layered on the first."""
import shutil
from pathlib import Path

import pytest

from compare.metrics import difference_metrics
from sdl import load_scene
from tracer.textures import Layered
from tracer.uv_mapping import UVMappedPigment
from tracer.uv_textures import UVMappedComposite

SCENES = Path(__file__).resolve().parent.parent / "scenes"

COMPOSITES = """#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1.5, -5> look_at <0, 0.3, 0> angle 50 }
light_source { <-3, 6, -6> rgb 1 }
background { rgb 0.1 }
#declare TM = texture { checker texture { pigment { rgb <1, 0.2, 0.1> } finish { phong 0.5 } }
                        texture { pigment { gradient x color_map { [0 rgb 1] [1 rgb <0, 0, 1>] } scale 0.1 } }
                        scale <0.125, 0.25, 1> }
#declare STONE = texture { pigment { bozo color_map { [0 rgb <0.3, 0.2, 0.1>] [1 rgb <0.9, 0.8, 0.6>] } scale 0.1 } }
                 texture { pigment { gradient y color_map { [0 rgbt <0, 0, 1, 0.3>] [0.5 rgbt 1] [1 rgbt <0, 0, 1, 0.3>] } scale 0.2 } }
sphere { <-1.6, 0.6, 0>, 0.8 texture { uv_mapping TM } }
sphere { <1.6, 0.6, 0>, 0.8 uv_mapping texture { bozo texture_map { [0.3 pigment { rgb <1, 1, 0> }]
    [0.6 uv_mapping gradient y texture_map { [0 pigment { rgb <0, 0.5, 1> }] [1 pigment { rgb 1 }] } scale 0.5] } scale 0.05 }
  rotate 30 * y }
torus { 0.5, 0.18 rotate -70 * x translate <0, 0.1, -1.6>
  texture { uv_mapping average texture_map { [1 pigment { checker rgb 1 rgb 0 scale <0.05, 0.1, 1> }]
    [1 pigment { radial frequency 8 color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 1, 0>] } rotate 90 * x }] } } }
sphere { <0, 1.2, 1>, 0.6 uv_mapping texture { STONE } }
box { <-2.5, -0.5, -1>, <2.5, -0.4, 3> uv_mapping texture { pigment { rgb 0.9 } }
  texture { pigment { checker rgbt <1, 0, 0, 0.5> rgbt <0, 1, 0, 1> scale 0.1 } } }
sphere { <1.05, -0.15, -2.1>, 0.3 texture { uv_mapping material_map { png "MATMAP" texture { pigment { rgb <1, 0, 0> } }
  texture { pigment { rgb <0, 1, 0> } } texture { pigment { rgb <0, 0, 1> } } texture { pigment { rgb 1 } } } } }
"""


@pytest.fixture
def scene_path(tmp_path):
    shutil.copy(SCENES / "matmap_index.png", tmp_path / "matmap_index.png")
    path = tmp_path / "uv_composites.pov"
    path.write_text(COMPOSITES.replace("MATMAP", "matmap_index.png"))
    return path


def test_what_each_form_builds(scene_path):
    scene = load_scene(scene_path, width=16, height=12)
    textures = [o.texture for o in scene.objects]
    assert isinstance(textures[0], UVMappedComposite) and isinstance(textures[1], UVMappedComposite)
    assert isinstance(textures[2], UVMappedComposite)
    stone = textures[3]
    assert isinstance(stone, Layered) and all(isinstance(t.pigment, UVMappedPigment) for t in stone.layers)
    floor = textures[4]
    assert isinstance(floor, Layered) and isinstance(floor.layers[0].pigment, UVMappedPigment)


def test_uv_mapped_composites_match_povray(render_both, scene_path):
    reference, ours = render_both(scene_path, 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m


INSIDE = """#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2, -4> look_at 0 }
light_source { <-3, 6, -6> rgb 1 }
sphere { 0, 1 clipped_by { plane { y, 0.3 } }
  pigment { rgb <0.8, 0.8, 0.2> }
  interior_texture { uv_mapping gradient x texture_map { [0.5 pigment { rgb <1, 0, 0> }] [0.5 pigment { rgb <0, 0, 1> }] } scale 0.1 } }
"""


def test_a_uv_mapped_patterned_interior_texture_matches_povray(render_both, tmp_path):
    path = tmp_path / "uv_interior_texture.pov"
    path.write_text(INSIDE)
    assert isinstance(load_scene(path, width=16, height=12).objects[0].interior_texture, UVMappedComposite)
    reference, ours = render_both(path, 80, 60)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
