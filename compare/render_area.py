"""The pixels a partial render draws (``+SC +EC +SR +ER``, ``Start_Column=`` ...), as POV-Ray 3.7
reads the four values.

A start value from 0 up to (not including) 1 is a fraction of the image's
width or height (``+SC0.5``: from the middle column), an end value from 0
to 1 inclusive too (``+EC1`` and ``+EC1.0``: to the last column); any other
value is a column or row number counted from 1, its fraction dropped
(``+SC1.5`` is column 1).  POV-Ray writes the whole image, the pixels
outside the area black.  An area that starts or ends outside the image
(any negative value, or past the last column or row) stops the render with
POV-Ray's message; an area that ends before it starts draws nothing, or
makes POV-Ray run out of memory where its block count wraps around
(:func:`_check_empty`).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# POV-Ray's render block side (Render_Block_Size's default), which decides when an area that
# ends before it starts makes POV-Ray run out of memory.
RENDER_BLOCK = 32


class RenderAreaError(ValueError):
    """An area POV-Ray refuses to render, with POV-Ray's message."""


@dataclass(frozen=True)
class RenderArea:
    """Pixels ``top:bottom`` by ``left:right`` of an image (0-based, ends excluded)."""

    top: int
    bottom: int
    left: int
    right: int

    def as_tuple(self) -> tuple[int, int, int, int]:
        """(first row, row past the last, first column, column past the last), as
        ``tracer.render``'s ``area`` takes it."""
        return self.top, self.bottom, self.left, self.right

    @property
    def empty(self) -> bool:
        return self.bottom <= self.top or self.right <= self.left


def _single(value: float) -> float:
    return float(np.float32(value))


def _start(value: float, size: int) -> int:
    """The first pixel (0-based); Python's int drops a fraction towards zero, as C's does."""
    return int(size * value) if 0.0 <= value < 1.0 else int(value - 1)


def _end(value: float, size: int) -> int:
    """The last pixel (0-based, included)."""
    return int(size * value) - 1 if 0.0 <= value <= 1.0 else int(value - 1)


def render_area(width: int, height: int, *, start_column: float = 1.0, start_row: float = 1.0,
                end_column: float | None = None, end_row: float | None = None) -> RenderArea:
    """The area of a ``width`` x ``height`` image the four values (POV-Ray's defaults: all of it)
    ask for; raises :class:`RenderAreaError` where POV-Ray stops."""
    # POV-Ray keeps the values as 32-bit floats: +SR0.3 of 60 rows is row 18, not 17
    start_column, start_row = _single(start_column), _single(start_row)
    end_column = float(width) if end_column is None else _single(end_column)
    end_row = float(height) if end_row is None else _single(end_row)
    left, top = _start(start_column, width), _start(start_row, height)
    right, bottom = _end(end_column, width), _end(end_row, height)
    # the checks compare with the unsigned image size: a negative start or end fails them too
    if not (0 <= left < width and 0 <= top < height):
        raise RenderAreaError("Invalid start column or row")
    if not (0 <= right < width and 0 <= bottom < height):
        raise RenderAreaError("Invalid end column or row")
    columns, rows = right - left + 1, bottom - top + 1
    if columns <= 0 or rows <= 0:
        _check_empty(columns, rows)
    return RenderArea(top, top + max(rows, 0), left, left + max(columns, 0))


def _check_empty(columns: int, rows: int) -> None:
    """An area that ends before it starts: POV-Ray splits it into blocks in 32-bit unsigned
    arithmetic; no block, and it draws nothing; a wrapped-around count, and it runs out of
    memory (a block side of 0, where both sides are 0, divides by zero)."""
    wrap = 2 ** 32
    width, height = columns % wrap, rows % wrap
    block = min(RENDER_BLOCK, max(width, height))
    if block == 0:
        raise RenderAreaError("the area has no columns and no rows (POV-Ray divides by zero)")
    blocks_across = ((width + block - 1) % wrap) // block
    blocks_down = ((height + block - 1) % wrap) // block
    if blocks_across and blocks_down:
        raise RenderAreaError("Out of memory (the area ends a whole render block or more "
                              "before it starts)")
