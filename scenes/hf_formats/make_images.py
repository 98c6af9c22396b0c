"""Writes the small images of scenes/67_height_field_formats.pov (run once; the images are committed).

One relief per file type, each stored the way that type stores heights for POV-Ray: grey values,
red as the high byte and green as the low byte (8-bit colour), the grey formula (16-bit colour),
palette indices, floats.  OpenImageIO writes them; palette files are written by Pillow.
"""
from pathlib import Path

import numpy as np
import OpenImageIO as oiio
from PIL import Image

HERE = Path(__file__).resolve().parent
W, H = 20, 15


def relief(k):
    """A smooth relief in [0.1, 0.9], different for each file (k)."""
    y, x = np.mgrid[0:H, 0:W]
    r = np.hypot(x - W * (0.3 + 0.05 * k % 0.4), y - H * 0.5)
    return 0.5 + 0.3 * np.cos(r / (2.0 + 0.3 * k)) * np.exp(-r / 25.0) + 0.1 * np.sin(x / 4.0 + k)


def write(name, pixels, fmt):
    pixels = pixels[:, :, None] if pixels.ndim == 2 else pixels
    spec = oiio.ImageSpec(W, H, pixels.shape[2], fmt)
    out = oiio.ImageOutput.create(str(HERE / name))
    assert out.open(str(HERE / name), spec) and out.write_image(pixels), oiio.geterror()
    out.close()


def main():
    rng = np.random.default_rng(67)
    for k, (name, kind) in enumerate([("g8.pgm", "g8"), ("g16.pgm", "g16"), ("c8.ppm", "c8"), ("c16.ppm", "c16"),
                                      ("c8.tga", "c8"), ("g8.tga", "g8"), ("c8.bmp", "c8"), ("c8.jpg", "c8"),
                                      ("g8.jpg", "g8"), ("c8.tif", "c8"), ("g16.tif", "g16"), ("g16.png", "g16"),
                                      ("c16.png", "c16"), ("c8.png", "c8"), ("f.hdr", "f"), ("f.exr", "h")]):
        h = relief(k)
        noise = (rng.random((H, W)) * 255).astype(np.uint8)
        if kind == "g8":
            write(name, (h * 255).astype(np.uint8), oiio.UINT8)
        elif kind == "g16":
            write(name, (h * 65535).astype(np.uint16), oiio.UINT16)
        elif kind == "c8":        # red the high byte, green the low byte
            write(name, np.dstack([(h * 255).astype(np.uint8), noise, 255 - noise]), oiio.UINT8)
        elif kind == "c16":       # the grey formula of the three
            g = (h * 65535).astype(np.uint16)
            write(name, np.dstack([g, g // 2, 65535 - g // 3]).astype(np.uint16), oiio.UINT16)
        else:                     # floats: (r * 256 + g) * 255
            write(name, np.dstack([h * 0.9, noise / 255.0, h]).astype(np.float32),
                  oiio.FLOAT if kind == "f" else oiio.HALF)
    palette = (rng.random(768) * 255).astype(int).tolist()
    for ext in ("png", "bmp", "tga"):          # the same indices in the three
        index = Image.fromarray((relief(20) * 200).astype(np.uint8), mode="P")
        index.putpalette(palette)
        index.save(HERE / f"p.{ext}")


if __name__ == "__main__":
    main()
