"""POV-Ray's internal functions (``functions.inc`` declares them as ``internal(N)``).

Each is a numpy function of (x, y, z, parameters...) on whole arrays.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Internal:
    name: str
    number: int
    arity: int
    implementation: object

    @property
    def python_name(self) -> str:
        return "_" + self.name


REGISTRY: dict[str, Internal] = {}
BY_NUMBER: dict[int, Internal] = {}


def internal(number: int, arity: int):
    def register(fn):
        entry = Internal(fn.__name__, number, arity, fn)
        REGISTRY[fn.__name__] = entry
        BY_NUMBER[number] = entry
        return fn
    return register


def lookup(name: str):
    return REGISTRY.get(name)


@internal(61, 4)
def f_sphere(x, y, z, radius):
    return np.sqrt(x * x + y * y + z * z) - radius


@internal(70, 5)
def f_torus(x, y, z, major, minor):
    return np.sqrt((np.sqrt(x * x + z * z) - major) ** 2 + y * y) - minor


@internal(60, 7)
def f_rounded_box(x, y, z, radius, sx, sy, sz):
    qx = np.maximum(np.abs(x) - (sx - radius), 0.0)
    qy = np.maximum(np.abs(y) - (sy - radius), 0.0)
    qz = np.maximum(np.abs(z) - (sz - radius), 0.0)
    return np.sqrt(qx * qx + qy * qy + qz * qz) - radius


@internal(66, 5)
def f_superellipsoid(x, y, z, ew, ns):
    xz = np.power(np.power(np.abs(x), 2.0 / ew) + np.power(np.abs(z), 2.0 / ew), ew / ns)
    return 1.0 - np.power(xz + np.power(np.abs(y), 2.0 / ns), ns / 2.0)
