"""The povc side of a comparison: compile a scene with ``sdl``, trace it with ``tracer``.

The counterpart of :mod:`compare.povray`; both sides see the same size and
library paths (the ``+L`` folders, then POV-Ray's include folder).
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

import sdl
import tracer
from sdl.clock import STILL
from sdl.checks import FLOAT32_MAX
from sdl.limits import exceeded

from tracer.image import to_uint8

from .options import OptionsError, RenderOptions
from .povray import include_dir
from .quality import at_quality

# What a render holds per pixel at its peak: the tracer's RGBA float64 image, the
# antialiasing samples' colours and the encoded copy written out (measured bound).
IMAGE_BYTES_PER_PIXEL = 96


def library_paths(options: RenderOptions) -> list[str]:
    """The ``+L`` folders, then POV-Ray's include folder when it is installed."""
    system = include_dir()
    return list(options.library_paths) + ([str(system)] if system else [])


def output_folder(scene, options: RenderOptions) -> str:
    """The folder the image goes to (+O's, else the scene's), where #fopen may also write."""
    if options.output:
        out = Path(options.output)
        return str(out if options.output.endswith("/") or out.is_dir() else out.parent)
    return str(Path(scene).resolve().parent)


def load(scene, options: RenderOptions, *, robust_isosurfaces: bool = False, clock=STILL):
    """Compile ``scene`` into a ``tracer.Scene`` as drawn at the options' +Q level, at the
    animation frame ``clock`` (``sdl.clock.SceneClock``); raises ``sdl.SceneError``."""
    check_image_memory(options)
    model = sdl.load_scene(scene, width=options.width, height=options.height,
                           library_paths=library_paths(options),
                           declares=dict(options.declares),
                           robust_isosurfaces=robust_isosurfaces,
                           output_folder=output_folder(scene, options),
                           read_paths=options.read_paths, write_paths=options.write_paths,
                           max_loop_iterations=options.max_loop_iterations,
                           clock=clock, limits=options.limits,
                           output_file_type=options.output_type)
    model.settings.output_alpha = options.output_alpha      # +UA (tracer/alpha.py)
    return at_quality(model, options.quality)


def check_image_memory(options: RenderOptions) -> None:
    """Refuse, before anything is parsed or allocated, an image larger than Max_Image_Memory."""
    needed = options.width * options.height * IMAGE_BYTES_PER_PIXEL
    limit = options.limits.image_memory_mb * 2 ** 20
    if needed > limit:
        raise OptionsError(exceeded(
            f"a {options.width}x{options.height} image needs about {needed / 2 ** 30:.1f} GiB "
            "to render", "image_memory_mb", options.limits.image_memory_mb).replace("=N", "=MB"))


def gradient_warnings(stats) -> list[str]:
    """POV-Ray's end-of-render isosurface warnings, from the gradients the searches measured."""
    out = []
    for iso in stats.get("isosurfaces", []):
        found, given = iso["gradient_found"], iso["max_gradient"]
        if found <= 1e-10 or given <= 1e-10:
            continue
        diff, ratio = given - found, given / found
        where = f"{iso['origin']}: " if iso["origin"] else ""
        found, given = _gradient(found), _gradient(given)
        if (ratio <= 0.9 and diff <= -0.5) or ((ratio <= 0.95 or diff <= -0.1) and given < 10):
            out.append(f"{where}warning: the maximum gradient found was {found:.3f}, but max_gradient "
                       f"of the isosurface was set to {given:.3f}; the isosurface may contain holes "
                       "(raise max_gradient, or render with --robust-isosurfaces)")
        elif diff >= 10 or (ratio >= 1.1 and diff >= 0.5):
            out.append(f"{where}warning: the maximum gradient found was {found:.3f}, but max_gradient "
                       f"of the isosurface was set to {given:.3f}; a lower max_gradient renders faster")
    return out


class _gradient(float):
    """A gradient as the warnings print it: POV-Ray's three decimals, 1e308 as 1e+308."""

    def __format__(self, spec):
        return float.__format__(self, spec if abs(self) < 1e9 else ".4g")


def trace(model, options: RenderOptions, *, progress=None):
    """Trace a compiled scene: (linear float (H, W, 3) image, stats dict)."""
    check_image_memory(options)
    render = tracer.render
    if not callable(render):
        # Importing the submodule tracer.render rebinds the package attribute
        # from the function to the module (reported to the tracer's owner).
        render = render.render_image
    area = options.render_area()
    if area is not None and model.settings.radiosity:
        # POV-Ray's pretrace samples only the area's blocks; povc's samples the whole image
        raise OptionsError("a partial render (+SC +EC +SR +ER) of a scene with radiosity is "
                           "not implemented")
    image, stats = render(model, options.width, options.height, progress=progress,
                          antialias=options.antialias_settings(),
                          area=None if area is None else area.as_tuple())
    return finite_image(image), stats


def finite_image(image: np.ndarray) -> np.ndarray:
    """The image with any NaN or infinite value written black, said on stderr: the last line
    of defence (scene numbers are checked where they enter), so that no file holds one."""
    bad = ~np.isfinite(image)
    if bad.any():
        pixels = int(bad.reshape(-1, image.shape[-1]).any(axis=1).sum()) if image.ndim == 3 else int(bad.sum())
        sys.stderr.write(f"povc: warning: {pixels} pixel(s) came out NaN or infinite and are "
                         "written black (a povc bug: please report the scene)\n")
        image = np.where(bad, 0.0, image)
    # a float image file holds 32-bit floats: larger values (a light of rgb 1e38) would be inf
    return np.clip(image, -FLOAT32_MAX, FLOAT32_MAX)


def encode_uint8(linear: np.ndarray) -> np.ndarray:
    """The 8-bit pixels a PNG written by ``tracer.image.write_image`` holds (no file needed)."""
    return to_uint8(linear)


def render_uint8(scene, options: RenderOptions) -> tuple[np.ndarray, dict]:
    """Compile, trace and encode ``scene``: (uint8 (H, W, 3), stats)."""
    image, stats = trace(load(Path(scene), options), options)
    return encode_uint8(image[..., :3]), stats
