"""material_map: an image's palette index (or red * 255) picks whole textures, as POV-Ray 3.7's
material_map() does (against POV-Ray: scenes/93_material_map.pov; textures/pigments/matmap.pov
matches too)."""
from pathlib import Path

import numpy as np
import pytest

from sdl import SceneError, parse_text
from tracer.patterns.image_map import BILINEAR, ImageMap
from tracer.patterns.material_map import MaterialIndex
from tracer.textures import TextureMap

SCENES = Path(__file__).resolve().parent.parent / "scenes"


def image_of(index_rows, red_rows=None, **kw):
    """An ImageMap as the SDL builds one: red as stored, the palette index (or -1) as filter."""
    index = np.asarray(index_rows, dtype=np.float64)
    pixels = np.zeros(index.shape + (5,))
    pixels[..., 3] = index
    if red_rows is not None:
        pixels[..., 0] = np.asarray(red_rows, dtype=np.float64) / 255.0
    return ImageMap(pixels, **kw)


def centre(col, row, width, height):
    """The planar map point at the centre of pixel (col, row), row 0 at the top."""
    return [(col + 0.5) / width, 1.0 - (row + 0.5) / height, 0.0]


def test_palette_index_picks_the_texture_the_count_the_last_and_beyond_it_wraps():
    pattern = MaterialIndex(image_of([[0, 1, 2, 3, 4, 5, 6, 9]]), 4)
    got = pattern.numbers(np.array([centre(c, 0, 8, 1) for c in range(8)]))
    # 4 (the count) gives the last texture, 5 and above wrap by the count
    assert got.tolist() == [0, 1, 2, 3, 3, 1, 2, 1]


def test_an_image_without_a_palette_gives_red_times_255_truncated():
    pattern = MaterialIndex(image_of([[-1, -1, -1]], [[0, 2, 255]]), 3)
    got = pattern.numbers(np.array([centre(c, 0, 3, 1) for c in range(3)]))
    assert got.tolist() == [0, 2, 0]        # 255 wraps: 255 mod 3


def test_off_a_once_image_is_texture_zero():
    pattern = MaterialIndex(image_of([[2, 2], [2, 2]], once=True), 3)
    got = pattern.numbers(np.array([[0.5, 0.5, 0.0], [1.5, 0.5, 0.0], [-0.2, 0.3, 0.0]]))
    assert got.tolist() == [2, 0, 0]


def test_interpolated_image_without_palette_picks_texture_zero_where_the_blended_minus_one_rounds_up():
    """POV-Ray blends the index -1 of each corner too: where the four weights add up to just
    above -1 the truncated index is 0, and texture 0 wins over the red channel."""
    pattern = MaterialIndex(image_of([[-1] * 4] * 4, [[3] * 4] * 4, interpolate=BILINEAR), 4)
    rng = np.random.default_rng(1)
    q = np.column_stack([rng.uniform(0.2, 0.8, 4000), rng.uniform(0.2, 0.8, 4000), np.zeros(4000)])
    u, v, _ = pattern.image.image_coordinates(q)
    p, s = (u + 0.5) % 1.0, (v + 0.5) % 1.0
    total = 0.0 - p * s - (1 - p) * s - p * (1 - s) - (1 - p) * (1 - s)
    got = pattern.numbers(q)
    assert np.array_equal(got == 0, np.trunc(total) == 0) and 0 < np.sum(got == 0) < len(q)
    assert np.all(got[np.trunc(total) == -1] == 3)


def parse(body, path="t.pov"):
    return parse_text("#version 3.7;\nsphere { 0, 1 texture { material_map { " + body + " } } }",
                      str(SCENES / path))


def test_sdl_builds_a_texture_map_of_the_textures_in_order():
    scene = parse('png "matmap_index.png" map_type 1 once repeat <2, 3> offset <0.5, 0> texture { pigment { rgb 1 } } '
                  'texture { pigment { rgb <1, 0, 0> } }')
    texture = scene.objects[0].texture
    assert isinstance(texture, TextureMap) and isinstance(texture.pattern, MaterialIndex)
    assert texture.values.tolist() == [0.0, 1.0] and texture.pattern.count == 2
    assert texture.pattern.image.map_type == 1 and texture.pattern.image.once
    assert texture.pattern.image.repeat == (2, 3) and texture.pattern.image.offset == (0.5, 0)
    np.testing.assert_allclose(texture.textures[1].pigment.color[:3], [1, 0, 0])


@pytest.mark.parametrize("body, message", [
    ('png "matmap_index.png" gamma 2.2 texture { }', "t.pov:2:69: 'gamma' is not an option of a material_map"),
    ('png "matmap_index.png" use_alpha texture { }', "t.pov:2:63: 'use_alpha' is not an option of a material_map"),
    ('png "missing.png" texture { }', "t.pov:2:44: cannot find image 'missing.png'"),
    ('png "matmap_index.png" }', "t.pov:2:63: expected"),
])
def test_bad_material_maps_are_errors_at_their_place(body, message):
    with pytest.raises(SceneError) as e:
        parse(body)
    assert str(e.value).startswith(str(SCENES / message)), str(e.value)
