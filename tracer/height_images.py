"""The heights POV-Ray makes of an image file for a height_field (imageutil.cpp's image_height_at).

The pixels are read by OpenImageIO; what matters is the kind of image
POV-Ray's own reader for the file type builds (a height field reads its
file without gamma correction), because each kind turns into heights its
own way (16-bit values, image row 0 first):

* **indexed** (png, bmp, tga with a palette): the palette index * 256;
* **grey** (pgm, grey jpeg, 16-bit grey png): the grey value in [0, 1]
  (a 32-bit float) * 65535;
* **8-bit grey png**: POV-Ray reads it through a grey palette whose
  entries are made from r, g, b by the grey formula and stored in 8 bits;
* **8-bit colour** (ppm, tga (grey ones too), bmp, colour jpeg, png, tiff): red is
  the high byte and green the low byte, (r * 256 + g) * 255 with r, g in [0, 1];
  POV-Ray reads every TIFF but a palette one through libtiff's 8-bit RGBA;
* **16-bit colour** (png, ppm): the grey 0.297 r + 0.589 g + 0.114 b, * 65535;
* **float** (hdr, exr): POV-Ray treats these as 8-bit colour, (r * 256 + g) * 255,
  cast to 16 bits as C does (through a 32-bit integer, so values wrap); it decodes
  an RGBE mantissa m as m + 1/2.

* **gif**: the palette index * 256, the indices as POV-Ray's own GIF reader finds
  them (``tracer/gif_indices.py``);
* **pot** (Fractint's continuous potential: a GIF twice as wide): the 16-bit
  value the two halves' indices make, read as a 16-bit grey value.

* **palette tiff** (striped, 8 bits a pixel): the palette index * 256.

iff (POV-Ray refuses it for a height field), sys and palette TIFFs of other depths are refused by name.

OpenImageIO expands palettes into colours; the palette is read from the
file's header and each colour is mapped back to its first index.
"""
from __future__ import annotations

import struct

import numpy as np

from .gif_indices import gif_indices, pot_values
from .openimageio import openimageio
from .pillow import open_picture

# the extensions that imply a file type (POV-Ray's InferFileTypeFromExt)
EXTENSIONS = {".tga": "tga", ".png": "png", ".pgm": "pgm", ".ppm": "ppm", ".pnm": "ppm",
              ".jpg": "jpeg", ".jpeg": "jpeg", ".tif": "tiff", ".tiff": "tiff", ".bmp": "bmp", ".exr": "exr",
              ".hdr": "hdr", ".gif": "gif"}
# the types POV-Ray knows but does not read for a height field, or povc does not
REFUSED = {"iff": "an iff image cannot make a height_field (POV-Ray: 'File type not supported here')",
           "sys": "a height_field from a 'sys' image is not supported (name the file type)",
           }


def float32(x):
    """x as 32-bit floats (POV-Ray computes these steps in C floats)."""
    return np.asarray(x, dtype=np.float32)


def hf_value(x):
    """C's (unsigned short) of a non-negative float, as POV-Ray's HF_VAL."""
    return np.clip(np.trunc(np.asarray(x, dtype=np.float64)), 0, 65535).astype(np.int64)


def wrapped_hf_value(x):
    """C's (unsigned short) of any float on x86: through a 32-bit integer, the low 16 bits."""
    with np.errstate(invalid="ignore"):
        t = np.trunc(np.nan_to_num(np.asarray(x, dtype=np.float64), nan=0.0))
    return np.clip(t, -2 ** 31, 2 ** 31 - 1).astype(np.int64) & 0xFFFF


# -- palettes, from the files' headers -----------------------------------------------------

def _png_palette(data):
    """(colour type, palette (n, 3) or None) from a PNG's chunks."""
    pos, ctype, plte = 8, None, None
    while pos + 8 <= len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            ctype = body[9]
        elif kind == b"PLTE":
            plte = np.frombuffer(body, np.uint8).reshape(-1, 3).astype(np.int64)
        elif kind == b"IDAT":
            break
        pos += 12 + length
    return ctype, plte


def _bmp_palette(data):
    """A BMP's palette (n, 3), or None for a true-colour BMP."""
    header = struct.unpack("<I", data[14:18])[0]
    bits = struct.unpack("<H", data[28:30])[0]
    if bits > 8:
        return None
    used = struct.unpack("<I", data[46:50])[0] if header >= 40 else 0
    n = used or (1 << bits)
    entry = 4 if header >= 40 else 3
    table = np.frombuffer(data[14 + header:14 + header + entry * n], np.uint8).reshape(-1, entry)
    return table[:, 2::-1].astype(np.int64)          # stored blue, green, red


def _tga_palette(data):
    """A TGA's colour map (n, 3), or None without one (only 24- and 32-bit maps)."""
    idlen, maptype, cmlen, cmsize = data[0], data[1], data[5] | (data[6] << 8), data[7]
    if not maptype or not cmlen:
        return None
    if cmsize not in (24, 32):
        raise ValueError(f"a TGA with a {cmsize}-bit colour map cannot make a height_field in povc")
    first = data[3] | (data[4] << 8)
    if first:
        raise ValueError("a TGA whose colour map does not start at 0 cannot make a height_field in povc")
    entry = cmsize // 8
    table = np.frombuffer(data[18 + idlen:18 + idlen + entry * cmlen], np.uint8).reshape(-1, entry)
    return table[:, 2::-1].astype(np.int64)


def _indices(rgb, palette):
    """Palette indices of expanded colours ``rgb`` (h, w, 3): each colour's first index."""
    key = (rgb[..., 0] << 16) | (rgb[..., 1] << 8) | rgb[..., 2]
    pkey = (palette[:, 0] << 16) | (palette[:, 1] << 8) | palette[:, 2]
    first = {}
    for i, k in enumerate(pkey.tolist()):
        first.setdefault(k, i)
    keys, inverse = np.unique(key, return_inverse=True)
    return np.array([first.get(k, 0) for k in keys.tolist()], np.int64)[inverse].reshape(key.shape)


# -- heights ------------------------------------------------------------------------------

def _read(path):
    """(pixels (h, w, channels), OpenImageIO's format name, its spec)."""
    oiio = openimageio()
    inp = oiio.ImageInput.open(str(path))
    if inp is None:
        raise ValueError(f"cannot read height field image {str(path)!r}: {oiio.geterror()}")
    try:
        spec = inp.spec()
        pixels = inp.read_image(spec.format)
    finally:
        inp.close()
    if pixels is None:
        raise ValueError(f"cannot read height field image {str(path)!r}")
    pixels = np.asarray(pixels)
    return (pixels[:, :, None] if pixels.ndim == 2 else pixels), str(spec.format), spec


def _tiff_rgba8(pixels, fmt):
    """What libtiff's TIFFReadRGBAImage (POV-Ray's TIFF reader) makes of the samples: 8 bits a channel,
    16-bit samples by their high byte, as libtiff gives them."""
    if fmt in ("uint16", "int16"):
        return pixels.astype(np.int64) >> 8
    if fmt in ("uint8", "int8"):
        return pixels.astype(np.int64)
    raise ValueError(f"a {fmt} TIFF cannot make a height_field in povc")


def _tiff_palette_indices(path, spec):
    """A palette TIFF's indices (rows, cols), as POV-Ray reads a striped one: a byte per pixel (its
    other palette TIFFs, tiled, through libtiff's RGBA like any TIFF)."""
    bits = spec.getattribute("oiio:BitsPerSample")
    if bits != 8:
        raise ValueError(f"a height_field from a TIFF with a palette of {bits} bits a pixel is not supported yet")
    with open_picture(path) as image:
        return np.asarray(image).astype(np.int64)


def _rgbe_centres(pixels):
    """Radiance RGBE pixels as POV-Ray decodes them: (mantissa + 1/2) * 2^(e - 136), where OpenImageIO
    gives mantissa * 2^(e - 136) (the largest mantissa of a pixel is at least 128)."""
    rgb = pixels[:, :, :3].astype(np.float64)
    top = rgb.max(axis=2)
    with np.errstate(divide="ignore"):
        step = np.where(top > 0, np.exp2(np.floor(np.log2(np.where(top > 0, top, 1.0))) - 7.0), 0.0)
    return float32(rgb + 0.5 * step[:, :, None])


def file_type(path, keyword=None):
    """The file type POV-Ray reads ``path`` as: the keyword given, else the one its extension implies."""
    if keyword:
        keyword = "jpeg" if keyword == "jpg" else keyword
        if keyword in REFUSED:
            raise ValueError(REFUSED[keyword])
        return keyword
    suffix = "." + str(path).rsplit(".", 1)[-1].lower() if "." in str(path) else ""
    if suffix == ".iff":
        raise ValueError(REFUSED[suffix[1:]])
    if suffix not in EXTENSIONS:
        raise ValueError(f"could not determine a height field image type from the extension of {str(path)!r}")
    return EXTENSIONS[suffix]


def grey16_heights(values):
    """The heights of 16-bit grey values: POV-Ray's grey in [0, 1] (a 32-bit float) * 65535."""
    return hf_value(float32(values) / np.float32(65535) * np.float32(65535))


def heights_of_rgb16(rgb16):
    """The heights of 16-bit colour pixels (..., 3): their grey 0.297 r + 0.589 g + 0.114 b, * 65535."""
    r, g, b = (float32(rgb16[..., c]) / np.float32(65535) for c in range(3))
    grey_value = 0.297 * r.astype(np.float64) + 0.589 * g.astype(np.float64) + 0.114 * b.astype(np.float64)
    return hf_value(grey_value * 65535.0)


def heights_from_image(path, keyword=None):
    """The raw heights (rows, cols) of an image file as POV-Ray computes them, image row 0 first."""
    kind = file_type(path, keyword)
    with open(path, "rb") as f:
        data = f.read()
    if kind == "gif":
        return gif_indices(data).astype(np.int64) * 256
    if kind == "pot":
        return grey16_heights(pot_values(data))
    pixels, fmt, spec = _read(path)
    palette = None
    if kind == "png" and data[:8] == b"\x89PNG\r\n\x1a\n":
        ctype, palette = _png_palette(data)
        if ctype != 3:
            palette = None
    elif kind == "tiff":
        if spec.getattribute("tiff:PhotometricInterpretation") == 3 and spec.tile_width == 0:
            return _tiff_palette_indices(path, spec) * 256
        pixels, fmt = _tiff_rgba8(pixels, fmt), "uint8"
    elif kind == "hdr":
        pixels = _rgbe_centres(pixels)
    elif kind == "bmp":
        palette = _bmp_palette(data)
    elif kind == "tga":
        palette = _tga_palette(data)
    if palette is not None:
        rgb = pixels[:, :, :3].astype(np.int64) if pixels.shape[2] >= 3 else np.repeat(pixels[:, :, :1], 3, 2)
        return _indices(rgb.astype(np.int64), palette) * 256
    grey = pixels.shape[2] <= 2
    if fmt in ("float", "half", "double"):
        r = float32(pixels[:, :, 0])
        g = r if grey else float32(pixels[:, :, 1])
        return wrapped_hf_value((r.astype(np.float64) * 256.0 + g) * 255.0)
    if fmt in ("uint8", "int8"):
        v = pixels.astype(np.int64)
        if grey and kind == "png":
            # through a grey palette: the grey formula of r = g = b, kept in 8 bits
            f = float32(v[:, :, 0]) / np.float32(255)
            g = f * np.float32(0.297) + f * np.float32(0.589) + f * np.float32(0.114)
            stored = np.clip(np.trunc(g * np.float32(255)), 0, 255)
            return hf_value(float32(stored) / np.float32(255) * np.float32(65535))
        if grey and kind in ("pgm", "jpeg"):
            return hf_value(float32(v[:, :, 0]) / np.float32(255) * np.float32(65535))
        r = (float32(v[:, :, 0]) / np.float32(255)).astype(np.float64)
        g = r if grey else (float32(v[:, :, 1]) / np.float32(255)).astype(np.float64)
        return hf_value((r * 256.0 + g) * 255.0)
    if fmt in ("uint16", "int16"):
        v = pixels.astype(np.int64)
        if grey:
            return grey16_heights(v[:, :, 0])
        return heights_of_rgb16(v[:, :, :3])
    raise ValueError(f"a {fmt} image cannot make a height_field in povc")


def heights_from_colors(colors, width, height):
    """``function W, H { pigment { … } }``: POV-Ray samples the pigment at (i / (W - 1), j / (H - 1), 0)
    into a 16-bit colour image (each channel * 65535, cast to 16 bits as C does), then reads that
    image's heights as it reads any 16-bit colour image.  ``colors(u, v, w)`` gives (n, >= 3) colours."""
    w, h = int(width + 0.5), int(height + 0.5)
    if w < 2 or h < 2:
        raise ValueError("a height field function needs at least 2 x 2 samples")
    uu, vv = np.meshgrid(np.arange(w) / (w - 1), np.arange(h) / (h - 1))
    rgb = np.asarray(colors(uu.ravel(), vv.ravel(), np.zeros(uu.size)), dtype=np.float64)[:, :3]
    stored = wrapped_hf_value(float32(rgb) * np.float32(65535))
    return heights_of_rgb16(stored.reshape(h, w, 3))
