"""An image's alpha as POV-Ray 3.7 reads it (tracer/patterns/image_map.py): colours kept as the file
stores them, ``premultiplied`` (straight after the file name) and the formats that are
premultiplied by default (OpenEXR, TIFF), the blend divided by its opacity; ``use_alpha`` refused
outside an image_pattern with POV-Ray's parse error."""
import numpy as np
import OpenImageIO as oiio
import PIL.Image
import pytest

from sdl import SceneError
from sdl.loader import load_scene
from tracer.patterns.image_map import ImageMap, image_pixels, stores_premultiplied, straight


def _rgba(width=16, height=16):
    """Straight 8-bit colours with every alpha from 0 to 255 along the diagonals."""
    i, j = np.meshgrid(np.arange(width), np.arange(height))
    return np.stack([200 * (i % 4 == 0) + 40, 16 * i, 255 - 16 * j, 17 * ((i + j) % 16)], axis=-1).astype(np.uint8)


def _write_images(folder):
    straight_rgba = _rgba()
    PIL.Image.fromarray(straight_rgba).save(folder / "a.png")
    PIL.Image.fromarray(straight_rgba).save(folder / "a.tga")
    associated = straight_rgba.astype(np.float32) / 255
    associated[..., :3] *= associated[..., 3:]
    out = oiio.ImageOutput.create(str(folder / "a.exr"))
    out.open(str(folder / "a.exr"), oiio.ImageSpec(16, 16, 4, oiio.HALF))
    out.write_image(associated)
    out.close()
    return straight_rgba


def test_colours_are_read_as_the_file_stores_them(tmp_path):
    rgba = _write_images(tmp_path)
    pixels = image_pixels(tmp_path / "a.png")
    # not premultiplied on reading (OpenImageIO would associate a PNG's alpha)
    np.testing.assert_allclose(pixels[..., :3], rgba[..., :3] / 255.0, atol=1e-6)
    np.testing.assert_allclose(pixels[..., 4], 1.0 - rgba[..., 3] / 255.0, atol=1e-6)
    assert not stores_premultiplied(tmp_path / "a.png") and not stores_premultiplied(tmp_path / "a.tga")
    assert stores_premultiplied(tmp_path / "a.exr")


def test_straight_divides_by_the_single_precision_opacity():
    rgbft = np.array([[0.2, 0.1, 0.4, 0.0, 0.5],          # opacity 0.5: doubled
                      [0.2, 0.1, 0.4, 0.0, 1.2],          # no opacity (transmit all above it): kept
                      [0.2, 0.1, 0.4, 0.0, 0.99999999]])  # 1 - t is 0 in single precision: kept
    out = straight(rgbft)
    np.testing.assert_allclose(out[0, :3], [0.4, 0.2, 0.8], rtol=1e-6)
    np.testing.assert_allclose(out[1:, :3], rgbft[1:, :3], rtol=1e-6)
    blend = ImageMap(np.array([[[0.3, 0.3, 0.3, 0.0, 0.25]]]), premultiplied=True)
    assert blend.pattern_colors(np.array([[0.5, 0.5, 0.0]]))[0, 0] == pytest.approx(0.4)


def _load(tmp_path, image_map):
    path = tmp_path / "s.pov"
    path.write_text(f'#version 3.7;\nplane {{ z, 0 pigment {{ image_map {{ {image_map} }} }} }}')
    return load_scene(str(path)).objects[0].texture.pigment


def test_premultiplied_overrides_the_format(tmp_path):
    _write_images(tmp_path)
    assert not _load(tmp_path, 'png "a.png"').premultiplied
    assert _load(tmp_path, 'png "a.png" gamma 1.0 premultiplied on').premultiplied
    assert _load(tmp_path, 'exr "a.exr"').premultiplied
    assert not _load(tmp_path, 'exr "a.exr" premultiplied off interpolate 2').premultiplied


@pytest.mark.parametrize("image_map, message", [
    ('png "a.png" once premultiplied on', "No matching } in 'image_map', premultiplied found instead"),
    ('png "a.png" use_alpha', "No matching } in 'image_map', use_alpha found instead"),
    ('png "a.png" alpha 0.5', "Expected 'filter or transmit', color keyword 'alpha' found instead"),
])
def test_misplaced_options_are_povrays_parse_errors(tmp_path, image_map, message):
    _write_images(tmp_path)
    with pytest.raises(SceneError) as e:
        _load(tmp_path, image_map)
    assert message in str(e.value) and "s.pov:2:" in str(e.value)


MAPS = [(0, 0, 'png "a.png" interpolate 2 transmit all 0.2'),
        (1, 0, 'png "a.png" premultiplied on interpolate 2 transmit all 0.2'),
        (2, 0, 'exr "a.exr"'), (3, 0, 'exr "a.exr" premultiplied off interpolate 2'),
        (0, 1, 'tga "a.tga" interpolate 4'), (1, 1, 'tga "a.tga" premultiplied on interpolate 3'),
        (2, 1, 'exr "a.exr" interpolate 2 transmit all 0.2'), (3, 1, 'png "a.png" premultiplied true filter all 0.3')]


def test_alpha_matches_povray(render_both, tmp_path):
    _write_images(tmp_path)
    scene = ["#version 3.7;", "global_settings { assumed_gamma 1 }",
             "camera { orthographic location <2, 1, -2> look_at <2, 1, 0> right 4*x up 2*y }",
             "background { rgb <0, 0.3, 0> }"]
    for x, y, image_map in MAPS:
        scene.append(f"plane {{ z, 0 pigment {{ image_map {{ {image_map} }} translate <{x}, {y}, 0> }} "
                     f"finish {{ ambient 1 diffuse 0 }} clipped_by {{ box {{ <{x}, {y}, -1>, <{x + 1}, {y + 1}, 1> }} }} }}")
    path = tmp_path / "image_alpha.pov"
    path.write_text("\n".join(scene) + "\n")
    reference, ours = render_both(path, 128, 64)
    within = np.mean(np.all(np.abs(reference.astype(int) - ours.astype(int)) <= 2, axis=-1)) * 100
    assert within >= 99.5, within
