"""image options of POV-Ray 3.7: filter and transmit of one palette entry (in order with ``all``),
``repeat`` and ``offset`` (image_map, bump_map, image_pattern, material_map), ``use_index``
accepted and without effect in an image_map (as 3.7 parses it)."""
from pathlib import Path

import numpy as np
import pytest

from sdl import SceneError
from sdl.loader import load_scene
from tracer.patterns.image_map import ImageMap, image_pixels, palette_indices

INCLUDE = Path("/usr/share/povray-3.7/include")
TEST_PNG = INCLUDE / "test.png"          # a 16-colour palette PNG

SCENE = """#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -6> look_at 0 angle 50 }
light_source { <-5, 8, -10> color rgb 1 }
background { rgb <0.2, 0.3, 0.2> }
box { <0, 0, 0>, <1, 1, 0.1> pigment { image_map { png "test.png" repeat <2, 3> offset <0.25, 0.1> interpolate 2 } }
      scale 2 translate <-2.2, -1, 0> }
box { <0, 0, 0>, <1, 1, 0.1>
      pigment { image_map { png "test.png" offset <0.3, -0.2> filter 3, 0.8 transmit all 0.2 transmit 5, 1 use_index } }
      scale 2 translate <0.2, -1, 0> }
sphere { <0, 1.8, 0>, 0.6 pigment { image_map { png "test.png" map_type 1 repeat <3, 1> once } }
         normal { bump_map { png "test.png" repeat <2, 2> offset <0.5, 0> bump_size 2 } } }
sphere { <-1.8, 1.8, 0>, 0.6 pigment { image_pattern { png "test.png" map_type 1 repeat <2, 1> offset <0.1, 0.3> } } }
sphere { <1.8, 1.8, 0>, 0.6
  texture { material_map { png "test.png" map_type 1 repeat <1.5, 1> offset <0.2, 0> texture { pigment { rgb <1, 0, 0> } }
                           texture { pigment { rgb <0, 0, 1> } } texture { pigment { rgb 1 } } } } }
"""


def _pigment(tmp_path, body):
    path = tmp_path / "s.pov"
    path.write_text('#version 3.7;\nplane { z, 0 pigment { image_map { png "test.png" ' + body + " } } }")
    return load_scene(str(path)).objects[0].texture.pigment


def test_one_palette_entry_takes_its_filter_and_transmit_in_order_with_all(tmp_path):
    pigment = _pigment(tmp_path, "filter 3, 0.8 transmit 5, 1 transmit all 0.2 transmit 6.995, 0.7")
    index = palette_indices(TEST_PNG)
    ft = pigment.pixels[..., 3:]
    assert np.all(ft[index == 3, 0] == 0.8) and np.all(ft[index != 3, 0] == 0.0)
    # transmit all came after entry 5's: it replaced it; entry 6 (6.995 + 0.01 rounded down) after it
    assert np.all(ft[index == 6, 1] == 0.7) and np.all(ft[(index != 6), 1] == 0.2)
    np.testing.assert_allclose(pigment.pixels[..., :3], image_pixels(TEST_PNG, "srgb")[..., :3])


@pytest.mark.parametrize("body, message", [
    ("filter 16, 0.5", "FILTER color register value out of range."),
    ("transmit -1.5, 0.5", "TRANSMIT color register value out of range."),
    ("repeat <0, 1>", "Zero or Negative Image Repeat Vector."),
])
def test_bad_image_options_are_errors_at_their_place(tmp_path, body, message):
    with pytest.raises(SceneError) as e:
        _pigment(tmp_path, body)
    assert str(e.value).startswith(str(tmp_path / "s.pov") + ":2:") and message in str(e.value), str(e.value)


def test_one_entry_of_an_image_without_palette_is_refused_as_povray_does(tmp_path):
    path = tmp_path / "s.pov"
    (tmp_path / "rgb.png").write_bytes((Path(__file__).resolve().parent.parent / "scenes" / "matmap_red.png").read_bytes())
    path.write_text('#version 3.7;\nplane { z, 0 pigment { image_map { png "rgb.png" transmit 2, 1 } } }')
    with pytest.raises(SceneError, match="Keyword 'transmit' cannot be used with non color-mapped image."):
        load_scene(str(path))


def test_repeat_spreads_the_image_and_offset_moves_it_by_its_size():
    pixels = np.random.default_rng(3).uniform(size=(4, 6, 5))
    plain = ImageMap(pixels)
    moved = ImageMap(pixels, repeat=(2.0, 3.0), offset=(0.25, 0.5))
    p = np.random.default_rng(4).uniform(0.0, 1.0, (50, 3))
    q = np.column_stack([p[:, 0] * 2.0 - 0.25, p[:, 1] * 3.0 - 0.5, p[:, 2]])
    np.testing.assert_allclose(moved.pattern_colors(p), plain.pattern_colors(q))


def test_the_options_match_povray(render_both, tmp_path):
    path = tmp_path / "image_options.pov"
    path.write_text(SCENE)
    reference, ours = render_both(path, 160, 120)
    within = np.mean(np.all(np.abs(reference.astype(int) - ours.astype(int)) <= 2, axis=-1)) * 100
    assert within >= 99.5, within
