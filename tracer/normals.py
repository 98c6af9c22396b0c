"""Normal perturbation: ``normal { bumps | dents | wrinkles }`` as POV-Ray 3.7 does it.

A normal pattern tilts the surface normal used for lighting and reflection
without moving the surface.  The work happens in pattern space: the hit
point goes there by the inverse of the pattern's chain of transforms (as a
pigment's point does), the normal by the transpose of the chain's linear part
(the inverse of the inverse transpose that carries normals forward).  There
the normal is made unit length, a noise vector is added to it, and it comes
back by the inverse transpose and is made unit length again.

    bumps:     n += amount * DNoise(p)
    dents:     n += amount * Noise(p)^3 * DNoise(p)
    wrinkles:  n += amount * sum_{i<10} |DNoise(2^i p)| / 2^i

The normal perturbed is the raw one after it has been turned to face the
ray; the result is not turned again.
"""
from __future__ import annotations

import copy
from dataclasses import dataclass

import numpy as np

from .transform import IDENTITY, Transform
from . import noise as _noise

KINDS = ("bumps", "dents", "wrinkles")


@dataclass
class Normal:
    """A normal pattern: ``kind`` with strength ``amount`` and its own ``transform``.

    ``transform`` maps pattern space to the texture's space (the texture's
    own transform and the frame of the owner come after it).
    ``noise_generator`` None means the scene's global one.
    """
    kind: str
    amount: float = 0.5
    transform: Transform = IDENTITY
    noise_generator: int | None = None

    def __post_init__(self):
        if self.kind not in KINDS:
            raise ValueError(f"the '{self.kind}' normal pattern is not supported yet")
        self.amount = float(self.amount)

    def copy(self) -> "Normal":
        return copy.copy(self)

    def transformed(self, t: Transform) -> "Normal":
        out = self.copy()
        out.transform = self.transform.then(t)
        return out


def _unit(v):
    length = np.sqrt(np.einsum("ij,ij->i", v, v))
    return v / np.where(length > 0, length, 1.0)[:, None]


def displacement(pattern: Normal, q, generator: int = 2) -> np.ndarray:
    """What ``pattern`` adds (N, 3) to pattern-space unit normals at pattern-space points ``q``."""
    q = np.asarray(q, dtype=np.float64)
    x, y, z = q[:, 0], q[:, 1], q[:, 2]
    if pattern.kind == "bumps":
        return pattern.amount * _noise.dnoise(x, y, z)
    if pattern.kind == "dents":
        gen = generator if pattern.noise_generator is None else pattern.noise_generator
        n = _noise.noise(x, y, z, gen)
        return (n * n * n * pattern.amount)[:, None] * _noise.dnoise(x, y, z)
    total = np.zeros_like(q)
    scale = 1.0
    for _ in range(10):
        total += np.abs(_noise.dnoise(x * scale, y * scale, z * scale) / scale)
        scale *= 2.0
    return pattern.amount * total


def perturb(pattern: Normal, chain: Transform, n, q, generator: int = 2) -> np.ndarray:
    """Perturbed unit normals (N, 3), in the frame of ``n``.

    ``chain`` maps pattern space to the frame of the normals ``n`` (N, 3);
    ``q`` are the hit points already in pattern space.
    """
    linear = chain.matrix[:3, :3]
    inverse = chain.inverse[:3, :3]
    m = _unit(_unit(n) @ linear)               # into pattern space: chain^T n
    m = m + displacement(pattern, q, generator)
    return _unit(_unit(m) @ inverse)           # back: chain^-T m


def normal_frames(objects) -> dict:
    """For each node whose own texture has a normal pattern: the transform (id(node) -> Transform)
    from the frame its texture's points are resolved in (its parent's space) to world space.

    povc resolves a texture's point in the space of the node's parent, while
    hit normals are in world space; the perturbation needs the transforms of
    every ancestor.  A node shared by placements with different transforms
    (an object instanced twice) has no single frame: ValueError.
    """
    frames = {}
    seen = set()

    def walk(node, frame):
        key = (id(node), frame.matrix.tobytes())
        if key in seen:
            return
        seen.add(key)
        texture = getattr(node, "texture", None)
        if texture is not None and texture.normal is not None:
            prev = frames.get(id(node))
            if prev is None:
                frames[id(node)] = frame
            elif not np.allclose(prev.matrix, frame.matrix):
                raise ValueError("normal{} inside a transformed instance is not supported yet "
                                 "(the object is placed more than once with different transforms)")
        inner = frame if node.transform is IDENTITY else node.transform.then(frame)
        for child in node.children():
            walk(child, inner)

    for obj in objects:
        walk(obj, IDENTITY)
    return frames
