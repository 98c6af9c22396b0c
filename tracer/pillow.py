"""Image files opened with Pillow, for what OpenImageIO does not give: palettes and their indices.

Only scenes with palette images (``use_index``, palette height fields) need Pillow, so it is
imported on the first file opened, not when povc starts.
"""
from __future__ import annotations


def open_picture(path):
    """``PIL.Image.open(path)``: use it as a context manager."""
    import PIL.Image   # keeps Pillow (0.03-0.05 s) off the start-up of scenes without image files
    return PIL.Image.open(path)
