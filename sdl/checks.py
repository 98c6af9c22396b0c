"""Values checked where they enter a scene: finite where the tracer needs finite, in
POV-Ray's ranges, or changed as POV-Ray changes them (with its warning where it warns).

The tracer is given finite numbers only, so that no pixel can become NaN or
infinite from a scene's numbers; what POV-Ray takes and draws in its own way
(``ior 0``, ``roughness 0``, ``max_trace_level 1000``) is turned into the
equivalent value the kernels can divide by.
"""
from __future__ import annotations

import math
import sys

import numpy as np

# An index of refraction of 0 bends every entering ray into total internal reflection in
# POV-Ray (the ratio of indices is infinite); this tiny index gives the same, without dividing by 0.
TINY_IOR = 1e-150

# POV-Ray's bounds (configbackend.h, isosurf.h).
MAX_TRACE_LEVEL_LIMIT = 256
ISOSURFACE_MAX_TRACE = 10

# povc's bound on julia_fractal max_iteration (POV-Ray has none): the batch path keeps each
# ray's whole orbit, 32 bytes an iteration.
JULIA_MAX_ITERATION = 10_000


def warn_at(token, message: str) -> None:
    """A warning at the token's place, as POV-Ray gives it (the scene goes on)."""
    sys.stderr.write(f"{token.filename}:{token.line}:{token.column}: warning: {message}\n")


def refraction_index(value: float) -> float:
    """An interior's ior as the kernels take it: 0 as POV-Ray renders it (see TINY_IOR)."""
    return TINY_IOR if value == 0.0 else value


# The largest float POV-Ray stores in its single-precision fields (a pattern's frequency).
FLOAT32_MAX = float(np.finfo(np.float32).max)


def single_precision(what: str):
    """A check for a value POV-Ray keeps as a 32-bit float: a larger one would become inf."""
    def check(value: float) -> float:
        if not abs(value) <= FLOAT32_MAX:
            raise ValueError(f"{what} {value:g} is too large (POV-Ray keeps it as a 32-bit float, "
                             f"at most {FLOAT32_MAX:.3g})")
        return value
    return check


def positive(value: float, what: str, why: str = "") -> float:
    """``value``, or ValueError when it is not above 0."""
    if not value > 0.0:
        raise ValueError(f"{what} must be positive, got {value:g}{why}")
    return value


def trace_level(value: float, token) -> int:
    """max_trace_level as POV-Ray takes it: at least 1, at most 256 (with its warning)."""
    if value != value:
        raise ValueError("max_trace_level must be a number, got nan")
    if value > MAX_TRACE_LEVEL_LIMIT:
        warn_at(token, f"max_trace_level {value:g} is larger than POV-Ray's limit of "
                       f"{MAX_TRACE_LEVEL_LIMIT}; using {MAX_TRACE_LEVEL_LIMIT}")
        return MAX_TRACE_LEVEL_LIMIT
    return max(1, int(value)) if value > -math.inf else 1
