"""image_map (tracer/patterns/image_map.py): the mappings, the blends and the file decoding.

The pictures themselves are compared with POV-Ray's by the scene 49_image_map and by
POV-Ray's own interp.pov and mapper.pov in the conformance run.
"""
import numpy as np
import pytest

from sdl import load_scene
from sdl.errors import SceneError
from tracer.patterns.image_map import (BICUBIC, BILINEAR, CYLINDRICAL, NORMALIZED_DISTANCE, SPHERICAL, ImageMap,
                                       _cubic_weights, image_pixels, png_gamma, wrap)

TEST_PNG = "/usr/share/povray-3.7/include/test.png"


def _gradient_image(width=4, height=2):
    """Pixel (row j, column i) has red i / width, green j / height."""
    pixels = np.zeros((height, width, 5))
    pixels[..., 0] = np.arange(width)[None, :] / width
    pixels[..., 1] = np.arange(height)[:, None] / height
    return pixels


def test_wrap_keeps_values_in_range():
    v = wrap(np.array([-0.5, 0.0, 3.9, 4.0, 7.5, -4.0]), 4.0)
    assert np.allclose(v, [3.5, 0.0, 3.9, 0.0, 3.5, 0.0]) and (v < 4).all() and (v >= 0).all()


def test_planar_map_puts_the_top_row_at_y_1():
    image = ImageMap(_gradient_image())
    # x across, y up: just below y = 1 is the top row, just above y = 0 the bottom row
    c = image.pattern_colors(np.array([[0.1, 0.95, 0.0], [0.9, 0.05, 0.0], [1.1, 0.95, 0.0]]))
    assert np.allclose(c[:, 0], [0.0, 0.75, 0.0])       # columns 0, 3, and 0 again (repeated)
    assert np.allclose(c[:, 1], [0.0, 0.5, 0.0])        # rows 0 (top), 1 (bottom), 0


def test_once_is_clear_outside_the_unit_square():
    image = ImageMap(_gradient_image(), once=True)
    c = image.pattern_colors(np.array([[1.5, 0.5, 0.0], [0.5, -0.1, 0.0], [0.5, 0.5, 0.0]]))
    assert np.allclose(c[:2], [1, 1, 1, 0, 1]) and c[2, 4] == 0.0


def test_spherical_and_cylindrical_angles():
    image = ImageMap(_gradient_image(8, 4), map_type=SPHERICAL)
    # +x is longitude 0, +z a quarter turn; the equator is half way up
    c = image.pattern_colors(np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]))
    assert np.allclose(c[:, 0], [0.0, 2 / 8])
    cyl = ImageMap(_gradient_image(8, 4), map_type=CYLINDRICAL)
    assert np.allclose(cyl.pattern_colors(np.array([[-1.0, 0.1, 0.0]]))[:, 0], [4 / 8])


@pytest.mark.parametrize("kind", [BILINEAR, NORMALIZED_DISTANCE, BICUBIC])
def test_blends_are_weighted_means(kind):
    # a constant image stays constant, whatever the weights
    pixels = np.full((6, 6, 5), 0.4)
    image = ImageMap(pixels, interpolate=kind)
    p = np.random.default_rng(1).uniform(0, 1, (200, 3))
    assert np.allclose(image.pattern_colors(p), 0.4)


def test_bilinear_halfway_between_two_columns():
    image = ImageMap(_gradient_image(4, 1), interpolate=BILINEAR)
    # u = 2 pixels (plus the nudge) is the edge between columns 1 and 2 (red 0.25 and 0.5):
    # half of each (pixel k covers u in [k, k + 1))
    c = image.pattern_colors(np.array([[2 / 4, 0.5, 0.0]]))
    assert c[0, 0] == pytest.approx(0.375, abs=1e-6)
    assert np.allclose(np.sum(_cubic_weights(np.array([0.3])), axis=0), 1.0)


def test_file_decoding():
    raw = image_pixels(TEST_PNG)
    srgb = image_pixels(TEST_PNG, "srgb")
    power = image_pixels(TEST_PNG, 2.2)
    assert png_gamma(TEST_PNG) is None                       # no sRGB or gAMA chunk
    v = raw[..., :3]
    assert np.allclose(power[..., :3], v ** 2.2)
    assert np.allclose(srgb[..., :3], np.where(v <= 0.04045, v / 12.92, ((v + 0.055) / 1.055) ** 2.4))
    assert (raw[..., 3:] == 0).all()
    assert (image_pixels(TEST_PNG, transmit_all=0.25)[..., 4] == 0.25).all()


def _scene(tmp_path, text):
    path = tmp_path / "s.pov"
    path.write_text("#version 3.7;\n" + text)
    return load_scene(str(path))


def test_sdl_image_map(tmp_path):
    scene = _scene(tmp_path, 'plane { z, 0 pigment { image_map { png "test.png" map_type 1 interpolate 2 once } } }')
    pigment = scene.objects[0].texture.pigment
    assert isinstance(pigment, ImageMap) and pigment.map_type == SPHERICAL and pigment.interpolate == BILINEAR
    assert pigment.once and pigment.size == (320, 200)
    # 3.7 decodes a file that says nothing of its gamma as sRGB
    assert np.allclose(pigment.pixels, image_pixels(TEST_PNG, "srgb"))


@pytest.mark.parametrize("item, message", [
    ("use_alpha", "No matching } in 'image_map', use_alpha found instead"),
    ("filter 16, 0.5", "FILTER color register value out of range."),
    ("map_type 3", "map_type 3 is not one of POV-Ray's image map types"),
])
def test_sdl_image_map_refusals(tmp_path, item, message):
    with pytest.raises(SceneError) as e:
        _scene(tmp_path, f'plane {{ z, 0 pigment {{ image_map {{ png "test.png" {item} }} }} }}')
    assert message in str(e.value) and "s.pov:2:" in str(e.value)
