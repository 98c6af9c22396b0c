"""Height field images of every type (tracer/height_images.py): the heights POV-Ray makes of each.

Each conversion is checked on a tiny file written here against the formula of POV-Ray's
image_height_at for the kind of image its reader builds; the scene of every type is compared
with POV-Ray at 320x240 (tests/test_scenes.py does 160x120).
"""
from pathlib import Path

import numpy as np
import pytest

from compare.metrics import difference_metrics
from sdl import load_scene
from sdl.errors import SceneError
from tracer.height_images import heights_from_image

SCENES = Path(__file__).resolve().parent.parent / "scenes"
SCENE = SCENES / "67_height_field_formats.pov"
GREY8 = np.array([[0, 1, 128], [200, 254, 255]], np.uint8)


def _write(path, pixels, fmt):
    import OpenImageIO as oiio
    pixels = np.ascontiguousarray(pixels)
    pixels = pixels[:, :, None] if pixels.ndim == 2 else pixels
    out = oiio.ImageOutput.create(str(path))
    assert out.open(str(path), oiio.ImageSpec(pixels.shape[1], pixels.shape[0], pixels.shape[2], fmt))
    assert out.write_image(pixels)
    out.close()
    return path


def _grey_value(v, top):
    """(HF_VAL)(v / top * 65535) in C floats."""
    return np.trunc(np.float32(v) / np.float32(top) * np.float32(65535)).astype(np.int64)


def _decoded(path):
    import OpenImageIO as oiio
    return oiio.ImageBuf(str(path)).get_pixels(oiio.UINT8)[:, :, 0]


@pytest.mark.parametrize("name", ["g.pgm", "g.jpg"])
def test_grey_images_are_the_grey_value_times_65535(tmp_path, name):
    path = _write(tmp_path / name, GREY8, "uint8")
    assert np.array_equal(heights_from_image(path), _grey_value(_decoded(path), 255))     # jpeg: as decoded


def test_sixteen_bit_grey_pgm(tmp_path):
    v = np.array([[0, 1, 40000], [65534, 65535, 7]], np.uint16)
    assert np.array_equal(heights_from_image(_write(tmp_path / "g.pgm", v, "uint16")), _grey_value(v, 65535))


@pytest.mark.parametrize("name", ["c.ppm", "c.tga", "c.bmp", "c.tif"])
def test_eight_bit_colour_is_red_high_byte_green_low_byte(tmp_path, name):
    rgb = np.array([[[1, 2, 200], [255, 255, 0]], [[0, 0, 0], [128, 7, 9]]], np.uint8)
    assert heights_from_image(_write(tmp_path / name, rgb, "uint8")).tolist() == [[258, 65535], [0, 128 * 256 + 7]]


def test_a_grey_tga_is_colour_to_povray(tmp_path):
    """POV-Ray's TGA reader makes an RGB image of a grey one: v * 256 + v."""
    assert np.array_equal(heights_from_image(_write(tmp_path / "g.tga", GREY8, "uint8")), GREY8.astype(np.int64) * 257)


def test_sixteen_bit_colour_is_the_grey_formula(tmp_path):
    rgb = np.array([[[65535, 0, 0], [0, 65535, 0], [1000, 2000, 3000]]], np.uint16)
    r, g, b = ((np.float32(rgb[..., c]) / np.float32(65535)).astype(float) for c in range(3))   # C floats, then doubles
    want = np.trunc((0.297 * r + 0.589 * g + 0.114 * b) * 65535.0)
    assert np.array_equal(heights_from_image(_write(tmp_path / "c.ppm", rgb, "uint16")), want)


def test_a_sixteen_bit_tiff_keeps_its_high_byte(tmp_path):
    """libtiff's 8-bit RGBA, which POV-Ray reads TIFFs through: grey (v >> 8) as 8-bit colour."""
    v = np.array([[0, 255, 256, 65535, 40000]], np.uint16)
    assert np.array_equal(heights_from_image(_write(tmp_path / "g.tif", v, "uint16")), (v.astype(np.int64) >> 8) * 257)


def test_float_images_are_eight_bit_colour_wrapped_to_sixteen_bits(tmp_path):
    rgb = np.array([[[0.5, 0.25, 0.0], [1.5, 0.0, 0.0]]], np.float32)
    h = heights_from_image(_write(tmp_path / "f.exr", rgb, "float"))
    assert h.tolist() == [[int((0.5 * 256 + 0.25) * 255), int(1.5 * 256 * 255) & 0xFFFF]]


def test_hdr_mantissas_are_centred_as_povray_decodes_them(tmp_path):
    """RGBE mantissa m with exponent e is (m + 1/2) 2^(e - 136) to POV-Ray."""
    rgb = np.array([[[128 / 256, 64 / 256, 0.0]]], np.float32)       # m = 128, 64, 0 at e = 128
    h = heights_from_image(_write(tmp_path / "f.hdr", rgb, "float"))
    r, g = np.float32(128.5 / 256), np.float32(64.5 / 256)
    assert h.tolist() == [[int((float(r) * 256 + float(g)) * 255)]]


def test_palette_files_are_their_indices_times_256():
    """The bmp and tga palette files of the scene were written from the same indices as its png."""
    want = heights_from_image(SCENES / "hf_formats" / "p.png")
    assert want.max() > 100 * 256 and (want % 256 == 0).all()
    for name in ("p.bmp", "p.tga"):
        assert np.array_equal(heights_from_image(SCENES / "hf_formats" / name), want)


@pytest.mark.parametrize("source, message", [
    ('gif "x.gif"', "File is not in GIF format"),         # (a pgm renamed: POV-Ray's reader's words)
    ('"x.gif"', "File is not in GIF format"),
    ('iff "x.iff"', "an iff image cannot make a height_field"),
    ('sys "x.png"', "'sys' image is not supported"),
])
def test_types_povc_does_not_read_are_refused_at_their_place(tmp_path, source, message):
    for name in ("x.gif", "x.iff", "x.png"):
        _write(tmp_path / "g.pgm", GREY8, "uint8").replace(tmp_path / name)
    path = tmp_path / "scene.pov"
    path.write_text(f"camera {{ location <0, 2, -3> look_at 0 }}\nheight_field {{ {source} }}\n")
    with pytest.raises(SceneError) as e:
        load_scene(str(path), width=16, height=12)
    assert message in str(e.value) and "scene.pov:2:" in str(e.value)


def test_scene_matches_povray_at_320x240(render_both):
    reference, ours = render_both(SCENE, 320, 240)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
    assert reference.std() > 10
