"""height_field: images (8/16-bit, grey, colour, palette) and functions, against POV-Ray.

The scene scenes/32_height_field_image.pov reads ``hf_test.png`` from its
own folder.  The tests write that image in several encodings (all from the
same terrain) into a temporary folder next to a copy of the scene, so each
encoding's height conversion is compared with POV-Ray's: 16-bit grey,
8-bit grey, 8-bit RGB (POV-Ray takes red as the high byte and green as the
low byte, not the luminance) and an 8-bit palette (the index * 256).
"""
from __future__ import annotations

import shutil
import struct
import zlib
from pathlib import Path

import numpy as np
import pytest

from compare.metrics import difference_metrics

SCENES = Path(__file__).resolve().parent.parent / "scenes"
IMAGE_SCENE = SCENES / "32_height_field_image.pov"
FUNCTION_SCENE = SCENES / "33_height_field_function.pov"


def terrain(size=512, seed=7):
    """A smooth, deterministic terrain in [0, 1], shape (size, size), image row 0 first."""
    rng = np.random.default_rng(seed)
    u = np.linspace(0, 1, size)
    x, y = np.meshgrid(u, u)
    h = 0.45 + 0.2 * np.sin(7 * x + 1) * np.cos(5 * y) + 0.12 * np.sin(19 * (x + 0.7 * y))
    for _ in range(6):
        cx, cy, r, a = rng.uniform(0, 1), rng.uniform(0, 1), rng.uniform(0.05, 0.2), rng.uniform(-0.2, 0.3)
        h += a * np.exp(-((x - cx) ** 2 + (y - cy) ** 2) / (r * r))
    h = (h - h.min()) / (h.max() - h.min())
    return 0.05 + 0.9 * h


def _write_oiio(path, pixels, fmt):
    import OpenImageIO as oiio
    pixels = np.ascontiguousarray(pixels)
    if pixels.ndim == 2:
        pixels = pixels[:, :, None]
    spec = oiio.ImageSpec(pixels.shape[1], pixels.shape[0], pixels.shape[2], fmt)
    out = oiio.ImageOutput.create(str(path))
    assert out.open(str(path), spec), oiio.geterror()
    assert out.write_image(pixels)
    out.close()


def _write_palette_png(path, index, palette):
    """An 8-bit palette PNG, written by hand (OpenImageIO writes no palettes)."""
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)
    h, w = index.shape
    raw = b"".join(b"\x00" + row.astype(np.uint8).tobytes() for row in index)
    data = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 3, 0, 0, 0))
            + chunk(b"PLTE", palette.astype(np.uint8).tobytes()) + chunk(b"IDAT", zlib.compress(raw))
            + chunk(b"IEND", b""))
    Path(path).write_bytes(data)


def write_hf_png(path, kind="grey16", size=512):
    h = terrain(size)
    if kind == "grey16":
        _write_oiio(path, np.round(h * 65535).astype(np.uint16), "uint16")
    elif kind == "grey8":
        _write_oiio(path, np.round(h * 255).astype(np.uint8), "uint8")
    elif kind == "rgb8":
        v = np.round(h * 65535).astype(np.int64)
        rgb = np.stack([v >> 8, v & 255, (v * 7) & 255], -1).astype(np.uint8)   # blue is ignored
        _write_oiio(path, rgb, "uint8")
    elif kind == "palette":
        index = np.round(h * 255).astype(np.int64)
        # a palette in a scrambled order, so that the index (not the colour) must be used
        palette = np.stack([(np.arange(256) * 37) % 256, np.arange(256)[::-1], np.full(256, 9)], -1)
        _write_palette_png(path, index, palette)
    else:
        raise ValueError(kind)


@pytest.fixture
def hf_scene(tmp_path):
    def make(kind):
        folder = tmp_path / kind
        folder.mkdir()
        scene = folder / IMAGE_SCENE.name
        shutil.copy(IMAGE_SCENE, scene)
        write_hf_png(folder / "hf_test.png", kind)
        return scene
    return make


# 8-bit grey quantises the terrain into terraces; their steps give isolated
# self-shadowing dots whose exact pixels depend on last-bit rounding of the
# shadow rays' origins (povc 98.97% at the time of writing), hence 98.5 there.
@pytest.mark.parametrize("kind, pct", [("grey16", 99.9), ("grey8", 98.5), ("rgb8", 99), ("palette", 99)])
def test_image_height_field_matches_povray(render_both, hf_scene, kind, pct):
    reference, ours = render_both(hf_scene(kind), 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= pct, m
    assert reference.std() > 10


def test_heights_from_colour_image_are_red_high_byte_green_low_byte(tmp_path):
    from tracer.height_images import heights_from_image
    rgb = np.array([[[1, 2, 200], [255, 255, 0]], [[0, 0, 0], [128, 7, 7]]], np.uint8)
    _write_oiio(tmp_path / "c.png", rgb, "uint8")
    h = heights_from_image(tmp_path / "c.png")
    assert h.tolist() == [[258, 65535], [0, 128 * 256 + 7]]


def test_heights_from_palette_image_are_index_times_256(tmp_path):
    from tracer.height_images import heights_from_image
    palette = np.array([[0, 0, 0], [255, 255, 255], [10, 20, 30]])
    _write_palette_png(tmp_path / "p.png", np.array([[0, 1], [2, 1]]), palette)
    assert heights_from_image(tmp_path / "p.png").tolist() == [[0, 256], [512, 256]]


def test_image_row_zero_is_at_z_one():
    from tracer.shapes.height_field import HeightField
    hf = HeightField(np.array([[65535, 65535], [0, 0]]))
    o = np.array([[0.5, 2.0, 0.9], [0.5, 2.0, 0.1]])
    d = np.array([[0.0, -1.0, 0.0]] * 2)
    t, _, _ = hf.crossings(o, d)
    y = 2.0 - t[:, 0]
    assert y[0] == pytest.approx(0.9 * 65535 / 65536, abs=1e-6)
    assert y[1] == pytest.approx(0.1 * 65535 / 65536, abs=1e-6)


def test_function_height_field_matches_povray(render_both):
    reference, ours = render_both(FUNCTION_SCENE, 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99, m


def test_512_field_renders(hf_scene):
    # (its speed is measured by the benchmark, not asserted here)
    from compare.options import RenderOptions
    from compare.povc import render_uint8
    image, _ = render_uint8(hf_scene("grey16"), RenderOptions(width=160, height=120))
    assert image.std() > 5
