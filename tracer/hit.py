"""The closest hit of each ray in a batch: what shading needs to know."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class Hit:
    t: np.ndarray        # (N,) ray parameter, inf for a miss
    normal: np.ndarray   # (N, 3) in the caller's space, not normalised
    texture: np.ndarray  # (N,) int texture id, -1 while unresolved
    ppoint: np.ndarray   # (N, 3) point in the texture owner's parent space
    leaf: np.ndarray     # (N,) int id of the shape hit

    @classmethod
    def miss(cls, n: int) -> "Hit":
        return cls(np.full(n, np.inf), np.zeros((n, 3)), np.full(n, -1, np.int32),
                   np.zeros((n, 3)), np.full(n, -1, np.int32))

    @property
    def found(self) -> np.ndarray:
        return np.isfinite(self.t)

    def update(self, rows: np.ndarray, other: "Hit") -> None:
        """Take ``other`` (hits for the rays ``rows``) wherever it is closer."""
        closer = other.t < self.t[rows]
        if not closer.any():
            return
        r = rows[closer]
        self.t[r] = other.t[closer]
        self.normal[r] = other.normal[closer]
        self.texture[r] = other.texture[closer]
        self.ppoint[r] = other.ppoint[closer]
        self.leaf[r] = other.leaf[closer]
