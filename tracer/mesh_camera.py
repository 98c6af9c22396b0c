"""POV-Ray 3.7's mesh camera: one ray per pixel from a face of a mesh, along the face's normal.

``mesh_camera { rays_per_pixel distribution_type mesh { } ... }`` numbers the
pixels row by row and gives pixel k the k-th triangle of its mesh (in the
order written): the ray starts at the triangle's centroid, moved along its
normal by the camera's ``location.z``, and goes along the normal (backwards
when ``direction.z`` is negative), the mesh's transform applied (its normal
as a normal).  Pixels beyond the last face make no ray (black, transparent).

The distributions: 0, each of ``rays_per_pixel`` rays from the next mesh,
averaged; 1, the meshes' faces counted as one list (POV-Ray's extra rays
per pixel look beyond the list, so only the first ray is made); 2, the
meshes side by side across the image (a pixel's face index counts the
image's x, not the column within its mesh, as POV-Ray counts it).  Like
POV-Ray, the pixel position is taken after its half-pixel shift and clamped
to the image, then truncated: the first two rows both use the faces of row 0.
Distribution 3 (texture baking by uv coordinates) is refused by name (sdl).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .shapes.mesh import _planes
from .transform import IDENTITY, Transform

EPSILON = 1e-10


@dataclass
class CameraMesh:
    """One mesh of a mesh camera: its triangles as written (degenerate ones dropped, as POV-Ray drops
    them), in the mesh's space, and the mesh's transform."""
    centroids: np.ndarray           # (n, 3) of the single-precision vertices POV-Ray keeps
    normals: np.ndarray             # (n, 3) unit, single precision (POV-Ray's face normals)
    transform: Transform = IDENTITY

    @classmethod
    def from_triangles(cls, vertices, exact, faces, transform: Transform = IDENTITY) -> "CameraMesh":
        """From vertices (as kept, single precision), the points the faces' planes are computed from
        (``exact``, as read) and face indices (n, 3)."""
        vertices = np.asarray(vertices, np.float64).astype(np.float32).astype(np.float64)
        exact = np.asarray(exact, np.float64)
        faces = np.asarray(faces, np.int64).reshape(-1, 3)
        normal, _, _, _ = _planes(*(exact[faces[:, k]] for k in range(3)))
        kept = np.isfinite(normal).all(axis=1)
        corners = vertices[faces[kept]]
        centroids = (corners[:, 0] + corners[:, 1] + corners[:, 2]) / 3
        return cls(centroids, normal[kept].astype(np.float32).astype(np.float64), transform)

    @property
    def count(self) -> int:
        return len(self.centroids)


@dataclass
class MeshCamera:
    """``mesh_camera { rays_per_pixel distribution meshes }`` and the camera's two numbers it reads:
    ``offset`` (location.z, along the normal) and ``reverse`` (direction.z < 0)."""
    rays_per_pixel: int
    distribution: int
    meshes: list
    offset: float = 0.0
    reverse: bool = False

    def _faces(self, width: int, height: int, px, py, number: int):
        """(mesh number, face number, whether the pixel has a face) of ray ``number`` of pixel points."""
        x = np.trunc(np.clip(np.asarray(px, float) + 0.5, 0.0, width - 1.0)).astype(np.int64)
        y = np.trunc(np.clip(np.asarray(py, float) - 0.5, 0.0, height - 1.0)).astype(np.int64)
        counts = np.array([m.count for m in self.meshes])
        if self.distribution == 0:
            mesh = np.full(len(x), number)
            face = y * width + x
            return mesh, face, face < counts[number]
        if self.distribution == 1:
            face = y * width + x + number * counts.sum()
            ends = np.cumsum(counts)
            mesh = np.minimum(np.searchsorted(ends, face, side="right"), len(counts) - 1)
            starts = ends - counts
            return mesh, face - starts[mesh], face < ends[-1]
        mesh = np.trunc(x / (width / len(self.meshes))).astype(np.int64)
        face = y * (width // len(self.meshes)) + x
        return mesh, face, face < counts[mesh]

    def rays(self, width: int, height: int, px, py, number: int):
        """Origins, unit directions (N, 3) and whether each is made (N,) of ray ``number`` of pixel points
        (px, py) (pixel units)."""
        mesh, face, made = self._faces(width, height, px, py, number)
        o, d = np.zeros((len(mesh), 3)), np.tile((0.0, 0.0, 1.0), (len(mesh), 1))
        for k, m in enumerate(self.meshes):
            rows = np.flatnonzero(made & (mesh == k))
            if not rows.size:
                continue
            normal = m.normals[face[rows]]
            origin = m.centroids[face[rows]] + self.offset * normal
            if self.reverse:
                normal = -normal
            o[rows] = m.transform.point(origin)
            d[rows] = m.transform.normal(normal)
        return o, d / np.linalg.norm(d, axis=1)[:, None], made
