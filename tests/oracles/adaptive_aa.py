"""Test oracle: POV-Ray's antialiasing method 2 written as its recursion (tracetask.cpp's
AdaptiveSupersamplingM2 and SubdivideOnePixel), one pixel at a time, each pixel with its own
buffer of samples.

tracer/adaptive_aa.py splits the squares of all pixels level by level and traces each point
of the image once; this follows the algorithm the way POV-Ray writes it.
"""
import numpy as np


def pixel(trace, distance, x, y, depth, threshold, jitter, jitter2d):
    """Pixel (x, y)'s colour: ``trace(sx, sy)`` -> colour (4,), ``distance(a, b)``."""
    size = 1 << depth
    scale = jitter / (size + 1)
    buffer = {(0, 0): trace(x - 0.5, y - 0.5), (0, size): trace(x - 0.5, y + 0.5),
              (size, 0): trace(x + 0.5, y - 0.5), (size, size): trace(x + 0.5, y + 0.5)}

    def sample(bx, by, sx, sy):
        if (bx, by) not in buffer:
            if scale > 0:
                jx, jy = jitter2d(sx, sy)
                buffer[bx, by] = trace(sx + jx * scale, sy + jy * scale)
            else:
                buffer[bx, by] = trace(sx, sy)

    def subdivide(cx, cy, d, bx, by, step, level):
        corners = [buffer[bx, by], buffer[bx, by + step], buffer[bx + step, by],
                   buffer[bx + step, by + step]]
        differ = any(distance(corners[i], corners[j]) >= threshold
                     for i in range(4) for j in range(i + 1, 4))
        if level <= 0 or not differ:
            return sum(corners) / 4.0
        half = step // 2
        sample(bx, by + half, cx - d, cy)
        sample(bx + half, by, cx, cy - d)
        sample(bx + step, by + half, cx + d, cy)
        sample(bx + half, by + step, cx, cy + d)
        sample(bx + half, by + half, cx, cy)
        d2 = d / 2
        return (subdivide(cx - d2, cy - d2, d2, bx, by, half, level - 1)
                + subdivide(cx - d2, cy + d2, d2, bx, by + half, half, level - 1)
                + subdivide(cx + d2, cy - d2, d2, bx + half, by, half, level - 1)
                + subdivide(cx + d2, cy + d2, d2, bx + half, by + half, half, level - 1)) / 4.0

    return subdivide(float(x), float(y), 0.5, 0, 0, size, depth - 1)


def image(trace, distance, rows, cols, depth, threshold, jitter, jitter2d):
    return np.array([[pixel(trace, distance, x, y, depth, threshold, jitter, jitter2d)
                      for x in cols] for y in rows])
