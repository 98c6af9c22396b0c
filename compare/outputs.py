"""The image file a render writes: its name and its format, as POV-Ray 3.7 makes them.

POV-Ray picks the format by ``+F`` (PNG unless told), never by the name's
extension, and derives the name from ``+O`` and the scene
(``source/frontend/imageprocessing.cpp``): no ``+O`` -> the scene's name
in the scene's folder; ``+Ofolder/`` -> the scene's name in that folder;
``+Oname`` -> that name, its last extension dropped only when it is the
format's own (case-sensitive) or a bare ``.``; the format's extension is
then added (``+Oa.png +FT`` writes ``a.png.tga``).  8- and 16-bit files
hold sRGB-encoded values, EXR (half floats, zip) and HDR linear light, as
POV-Ray writes them by default.
"""
from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from tracer.image import gamma_encode, quantize, write_pixels
from tracer.openimageio import openimageio

from .options import RenderOptions


@dataclass(frozen=True)
class FileType:
    """One of POV-Ray's output formats (+F letter), as OpenImageIO writes it."""

    extension: str
    writer: str          # OpenImageIO's format name
    linear: bool = False  # floats of linear light (EXR, HDR), not sRGB codes
    attributes: tuple = ()


# POV-Ray's +F letters (imageprocessing.cpp), with what POV-Ray's writers set: data.
FILE_TYPES = {
    "N": FileType(".png", "png"),
    "E": FileType(".exr", "openexr", linear=True, attributes=(("compression", "zip"),)),
    "H": FileType(".hdr", "hdr", linear=True),
    "T": FileType(".tga", "targa", attributes=(("compression", "none"),)),
    "C": FileType(".tga", "targa", attributes=(("compression", "rle"),)),
    "P": FileType(".ppm", "pnm", attributes=(("pnm:binary", 1),)),
    "B": FileType(".bmp", "bmp"),
    # POV-Ray's JPEG: quality 85, no chroma subsampling (base/image/jpeg.cpp).
    "J": FileType(".jpg", "jpeg", attributes=(("Compression", "jpeg:85"),
                                               ("jpeg:subsampling", "4:4:4"))),
}


# The formats POV-Ray writes an alpha channel in (+UA): PNG, Targa, BMP, OpenEXR.
ALPHA_TYPES = "NTCBE"


def output_path(options: RenderOptions, scene) -> Path:
    """The file POV-Ray would write for ``scene`` with these options."""
    ext = FILE_TYPES[options.output_type].extension
    scene_name = Path(scene).name
    given = options.output or ""
    folder, name = os.path.split(given)
    if name in ("", ext):
        stem = scene_name.rsplit(".", 1)[0] if "." in scene_name else scene_name
        folder = folder if given else str(Path(scene).parent)
    else:
        stem = name
        dot = name.rfind(".")
        if dot >= 0 and (dot == len(name) - 1 or name[dot:] == ext):
            stem = name[:dot]
    return Path(folder, stem + ext) if folder else Path(stem + ext)


def write_output(path, linear: np.ndarray, options: RenderOptions) -> None:
    """Write a render (linear light, (H, W, 3), or (H, W, 4) with +UA's straight alpha) in the
    options' format; raises OSError.  PNG, TGA and BMP keep the alpha straight, OpenEXR
    premultiplied, as POV-Ray's writers do; PPM, HDR and JPEG have none (premultiplied colours)."""
    oiio = openimageio()

    kind = FILE_TYPES[options.output_type]
    rgb = linear[..., :3]
    alpha = linear[..., 3:] if linear.shape[-1] == 4 else None
    if alpha is not None and options.output_type not in ALPHA_TYPES:
        rgb, alpha = rgb * alpha, None        # no alpha channel: the colours over black, as POV-Ray writes them
    if kind.linear:
        if alpha is not None:
            rgb = np.concatenate([rgb * alpha, alpha], axis=-1)
        pixels = np.ascontiguousarray(rgb, dtype=np.float32)
        fmt = oiio.HALF if options.output_type == "E" else oiio.FLOAT
        colorspace = None
    else:
        # POV-Ray's PNG and PPM writers take 16 bits; its others write 8 whatever is asked.
        bits = 16 if options.output_type in "NP" and options.bits_per_color == 16 else 8
        pixels = quantize(gamma_encode(rgb), bits)
        if alpha is not None:
            pixels = np.concatenate([pixels, quantize(alpha, bits)], axis=-1)    # alpha stays linear
        fmt, colorspace = (oiio.UINT16 if bits == 16 else oiio.UINT8), "sRGB"
    attributes = dict(kind.attributes)
    if alpha is not None and not kind.linear:
        attributes["oiio:UnassociatedAlpha"] = 1         # the colours are straight: written as they are
    write_pixels(path, pixels, fmt, colorspace=colorspace, attributes=attributes, file_format=kind.writer)


def check_writable(path: Path) -> None:
    """Raise OSError when ``path``'s folder does not exist or cannot be written (POV-Ray does
    not make folders)."""
    folder = path.parent if str(path.parent) else Path(".")
    if not folder.is_dir():
        raise OSError(f"cannot write {path}: no folder {folder}")
    if not os.access(folder, os.W_OK):
        raise OSError(f"cannot write {path}: folder {folder} is not writable")
