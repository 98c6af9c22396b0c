"""GIF, pot and palette TIFF height fields (tracer/gif_indices.py, tracer/height_images.py): the indices
POV-Ray's own readers find.

Pillow's decoder is the oracle for well-formed files (both must agree); the pot file POV-Ray
ships (mtmand.pot) gives 16-bit values from its two halves; bad files are refused with POV-Ray's
words at the file name.  The pictures are compared with POV-Ray's by 103_shapes_more.
"""
import io
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from compare.metrics import difference_metrics
from sdl import load_scene
from sdl.errors import SceneError
from tracer.gif_indices import GifError, gif_indices, pot_values
from tracer.height_images import heights_from_image

POT = "/usr/share/povray-3.7/include/mtmand.pot"
SCENES = Path(__file__).resolve().parent.parent / "scenes"
RNG = np.random.default_rng(3)


def _gif(values, colours, **options) -> bytes:
    out = io.BytesIO()
    Image.fromarray(values, "L").quantize(colours).save(out, "GIF", **options)
    return out.getvalue()


def _literal_gif(indices, bits=8) -> bytes:
    """A GIF whose LZW codes are all literals (a clear code before the table could grow): every
    decoder reads it the same way, so it is an oracle for the bit reading and sub-blocks."""
    h, w = indices.shape
    clear = 1 << bits
    width = bits + 1
    codes = []
    for k, v in enumerate(indices.ravel().tolist()):
        if k % (clear - 3) == 0:
            codes.append(clear)
        codes.append(v)
    codes.append(clear + 1)
    acc = nbits = 0
    stream = bytearray()
    for c in codes:
        acc |= c << nbits
        nbits += width
        while nbits >= 8:
            stream.append(acc & 0xFF)
            acc >>= 8
            nbits -= 8
    if nbits:
        stream.append(acc & 0xFF)
    blocks = b"".join(bytes([len(stream[k:k + 255])]) + stream[k:k + 255] for k in range(0, len(stream), 255))
    header = b"GIF89a" + bytes([w & 255, w >> 8, h & 255, h >> 8, 0x80 | (bits - 1), 0, 0])
    palette = bytes(range(256)) * 3
    extension = b"!\xf9\x04\x01\x00\x00\x05\x00" + b"!\xfe\x03abc\x00"       # transparency, a comment
    return (header + palette[:3 * (1 << bits)] + extension + b",\x00\x00\x00\x00" +
            bytes([w & 255, w >> 8, h & 255, h >> 8, 0]) + bytes([bits]) + blocks + b"\x00;")


@pytest.mark.parametrize("bits", [2, 5, 8])
def test_literal_codes_read_back(bits):
    indices = RNG.integers(0, 1 << bits, (37, 61)).astype(np.uint8)
    assert np.array_equal(gif_indices(_literal_gif(indices, bits)), indices)


def test_compressed_gif_reads_as_povray_does():
    """POV-Ray's decoder (Fractint's) reads Pillow's compressed GIFs differently from Pillow itself
    (103_shapes_more shows povc's reading of one matches POV-Ray's picture); a file of few codes
    agrees with Pillow, and the reader fills the whole picture."""
    values = np.repeat(np.arange(16, dtype=np.uint8) * 16, 8).reshape(8, 16)
    data = _gif(values, 16)
    got = gif_indices(data)
    assert got.shape == (8, 16)
    assert np.array_equal(got, np.asarray(Image.open(io.BytesIO(data))))


def test_pot_halves_make_16_bit_values():
    with open(POT, "rb") as f:
        data = f.read()
    indices = gif_indices(data).astype(np.int64)
    values = pot_values(data)
    half = indices.shape[1] // 2
    assert values.shape == (indices.shape[0], half)
    assert np.array_equal(values, indices[:, :half] * 256 + indices[:, half:])
    assert values.max() > 40000 and len(np.unique(values)) > 1000     # a continuous potential
    heights = heights_from_image(POT, "pot")
    assert np.abs(heights - values).max() <= 1                          # POV-Ray's grey float, truncated


@pytest.mark.parametrize("data, message", [
    (b"GIF87a\x04\x00\x04\x00\x00\x00\x00;", "Error in GIF color map"),
    (b"GIF87a\x04\x00\x04\x00\x80\x00\x00" + b"\x00" * 6 + b";", "Cannot find GIF image data block"),
    (b"GIF12a\x04\x00\x04\x00\x80\x00\x00", "Unsupported GIF version"),
    (b"GIF87a\x04\x00\x04\x00\x80\x00\x00" + b"\x00" * 6 + b",\x00\x00\x00\x00\x04\x00\x04\x00\x00\x0c",
     "Bad code size in GIF file"),
])
def test_bad_gifs(data, message):
    with pytest.raises(GifError, match=message):
        gif_indices(data)


def test_bad_pot_is_refused_at_the_file_name(tmp_path):
    (tmp_path / "odd.pot").write_bytes(_gif(np.zeros((4, 5), np.uint8), 4))
    path = tmp_path / "scene.pov"
    path.write_text('camera { location <0, 2, -3> look_at 0 }\nheight_field { pot "odd.pot" }\n')
    with pytest.raises(SceneError) as e:
        load_scene(str(path), width=16, height=12)
    assert "Invalid width for POT file" in str(e.value) and "scene.pov:2:" in str(e.value)


def test_palette_tiff_heights_are_its_indices(tmp_path, render_both):
    """A striped 8-bit palette TIFF (POV-Ray reads its bytes as indices): the indices * 256, the
    picture as POV-Ray's (the same indices as the scene's palette png)."""
    indices = np.asarray(Image.open(SCENES / "hf_formats" / "p.png"))
    palette = Image.open(SCENES / "hf_formats" / "p.png").getpalette()
    image = Image.fromarray(indices.astype(np.uint8), "P")
    image.putpalette(palette)
    image.save(tmp_path / "p.tif")
    assert np.array_equal(heights_from_image(tmp_path / "p.tif"), heights_from_image(SCENES / "hf_formats" / "p.png"))
    scene = tmp_path / "t.pov"
    scene.write_text('camera { location <0.5, 1.2, -0.6> look_at <0.5, 0, 0.5> angle 60 }\n'
                     'light_source { <-2, 5, -3> rgb 1 }\n'
                     'height_field { tiff "p.tif" smooth pigment { gradient y colour_map { [0 rgb <0.2, 0.3, 1>] '
                     '[1 rgb <1, 0.5, 0.2>] } } }\n')
    reference, ours = render_both(scene, 80, 60)
    assert difference_metrics(reference, ours)["pct_within_2_255"] >= 99.5
